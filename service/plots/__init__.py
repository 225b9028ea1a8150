"""Figure drawing with matplotlib's object API (no pyplot state), one figure at a time
(see ``draw.DRAWING``).

Imported lazily by the routes that draw: matplotlib is slow to import.
"""

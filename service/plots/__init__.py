"""Figure drawing with matplotlib's object API (no pyplot state, safe in threads).

Imported lazily by the routes that draw: matplotlib is slow to import.
"""

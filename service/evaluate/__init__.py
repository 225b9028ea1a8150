"""The evaluation of a validated request, below the two front doors (the routes of
:mod:`service.api`, the jobs of :mod:`service.jobs`) and above the studies and the model.

It turns a request's plain data (the Pydantic models of :mod:`schemas`, dumped) into the
model's parameters (:mod:`.adapters`), runs the analyses its outputs need
(:mod:`.analyses`, :mod:`.columns`, and one module per endpoint family), shapes the
answers (:mod:`.results`, :mod:`.warnings`) and encodes tables (:mod:`.tables`). Its
errors (:mod:`.errors`) are plain exceptions: the routes answer them as problem+json, a
job records them as its chunk's failure. Nothing here knows HTTP.
"""

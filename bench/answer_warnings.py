"""What the warnings cost a single steady-state request, in one process.

Times the route function ``steady_state_single`` on the paper's conventional car
(validated body in, response out, no HTTP), and the same route without its warnings,
interleaved so that both see the same machine; then the two parts of the warnings
alone, and a 10 000-item batch's warnings. Prints microseconds and the ratio.

    PYTHONPATH=. python bench/answer_warnings.py [--repeat 100] [--number 2000]
"""

from __future__ import annotations

import argparse
import asyncio
import copy
import time
import timeit

from starlette.responses import Response

from schemas import SteadyStateRequest
from service.api import steady_state as route
from service.api.presets import PRESETS
from service.evaluate import steady_state as evaluated
from service.evaluate.adapters import steady_state_params
from service.evaluate.results import steady_state_json
from service.evaluate.warnings import field_warnings, steady_values, steady_warnings
from service.model.attitude import steady_state


async def _without_warnings(body: SteadyStateRequest) -> Response:
    vehicle, load = steady_state_params(body.model_dump(exclude_none=True))
    return Response(steady_state_json(vehicle, load, steady_state(vehicle, load)),
                    media_type="application/json")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=100)
    parser.add_argument("--number", type=int, default=2000)
    args = parser.parse_args()
    body = SteadyStateRequest.model_validate(PRESETS["paper-conventional"]["request"])
    loop = asyncio.new_event_loop()
    data = body.model_dump(exclude_none=True)
    vehicle, load = steady_state_params(data)
    result = steady_state(vehicle, load)
    async def calls(route_function, count):
        for _ in range(count):
            await route_function(body)

    def per_call(route_function, count=200) -> float:
        """Seconds per call of one loop run of ``count`` awaits (the route's own time,
        not the event loop's start-up)."""
        start = time.perf_counter()
        loop.run_until_complete(calls(route_function, count))
        return (time.perf_counter() - start) / count

    best = {"route with warnings": float("inf"), "route without": float("inf")}
    for _ in range(args.repeat):                     # interleaved: the same load on each
        best["route with warnings"] = min(best["route with warnings"],
                                          per_call(route.steady_state_single))
        best["route without"] = min(best["route without"], per_call(_without_warnings))
    parts = {
        "field rules alone": lambda: field_warnings(data, SteadyStateRequest),
        "answer checks alone": lambda: steady_warnings(steady_values(vehicle, load, result),
                                                       data),
    }
    for name, case in parts.items():
        best[name] = min(timeit.repeat(case, number=args.number, repeat=5)) / args.number
    for name, seconds in best.items():
        print(f"{name}: {seconds * 1e6:.1f} us")
    print(f"single request, with/without warnings: "
          f"{best['route with warnings'] / best['route without']:.3f}")
    items = [copy.deepcopy(PRESETS["paper-conventional"]["request"]) for _ in range(10_000)]
    for index, item in enumerate(items):
        item["longitudinal"]["force_ratio"] = 1.0 + index / 10_000
    groups: list = []
    columns = evaluated.batch_columns(items, groups)
    batch = min(timeit.repeat(lambda: evaluated.batch_warnings(items, columns, groups),
                              number=1, repeat=3))
    plain = min(timeit.repeat(lambda: evaluated.batch_columns(items), number=1, repeat=3))
    print(f"batch of 10 000: warnings {batch * 1e3:.1f} ms, its columns {plain * 1e3:.1f} ms")


if __name__ == "__main__":
    main()

"""Small timing helpers: medians of repeated runs, round-robin passes, percentiles, formatting."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence


def median_time(fn: Callable[[], object], repeats: int, warmup: int = 1) -> float:
    """Median wall time of `fn` in seconds over `repeats` runs after `warmup` unmeasured ones."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def round_robin_times(fns: Sequence[Callable[[], object]], passes: int, warmup: int = 1) -> list[list[float]]:
    """Wall times in seconds of each of `fns`, one run of each in turn per pass, over `passes` passes
    (after `warmup` unmeasured runs of each). This machine's speed drifts by up to 1.5x for tens of
    seconds at a time (the host's other tenants); back-to-back repeats of one function all land in
    the same spell, while passes spread each function's runs over the whole measurement, so a slow
    spell costs every function one or two passes instead of costing a few functions all of theirs.
    It is also the colder measure: nothing of a function stays cached from its previous run."""
    for fn in fns:
        for _ in range(warmup):
            fn()
    times: list[list[float]] = [[] for _ in fns]
    for _ in range(passes):
        for fn, spent in zip(fns, times, strict=True):
            t = time.perf_counter()
            fn()
            spent.append(time.perf_counter() - t)
    return times


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    k = min(len(ordered) - 1, max(0, round(q / 100 * (len(ordered) - 1))))
    return ordered[k]


def ms(seconds: float) -> str:
    return f"{seconds * 1000:.2f}"


def table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)

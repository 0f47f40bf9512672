"""bench/timing.py: the round-robin passes the D3D9 table times the library with."""

from __future__ import annotations

import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[2] / "bench"
sys.path.insert(0, str(BENCH))

from timing import round_robin_times  # noqa: E402


def test_round_robin_runs_every_function_once_per_pass_in_turn_after_its_warmup():
    calls: list[str] = []
    fns = [lambda: calls.append("a"), lambda: calls.append("b"), lambda: calls.append("c")]
    times = round_robin_times(fns, passes=3, warmup=2)
    assert calls == ["a", "a", "b", "b", "c", "c"] + ["a", "b", "c"] * 3
    assert [len(t) for t in times] == [3, 3, 3]


def test_round_robin_gives_each_function_its_own_times():
    import time

    times = round_robin_times([lambda: None, lambda: time.sleep(0.02)], passes=2, warmup=0)
    assert max(times[0]) < 0.02 <= min(times[1])

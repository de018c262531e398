"""Timing shared by the benchmark scripts: the best wall time of several runs."""

from __future__ import annotations

import time
from typing import Callable


def best_of(fn: Callable[[], object], repeat: int = 5) -> float:
    """The least wall time of ``repeat`` calls (at least 2: every contender runs twice or more)."""
    best = float("inf")
    for _ in range(max(2, repeat)):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best

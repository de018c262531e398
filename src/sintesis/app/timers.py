"""Timers (section 12.2): the analogue of ``glutTimerFunc(msecs, func, value)``.

``timer(ms, fn, value)`` calls ``fn(value)`` once, as soon as possible after
``ms`` milliseconds; a callback that wants to run again arms itself again
before returning, as the book says, and several timers may be pending at
once. Time comes from an injectable clock (seconds, monotonic), so tests
drive timers without waiting.
"""

from __future__ import annotations

import heapq
import itertools
import time as _time
from dataclasses import dataclass, field
from typing import Any, Callable

from ..errors import ParameterError

Clock = Callable[[], float]


class ManualClock:
    """A clock that moves only when told to (for tests and reproducible runs)."""

    def __init__(self, start: float = 0.0):
        self.now = float(start)

    def __call__(self) -> float:
        return self.now

    def advance(self, seconds: float) -> float:
        """Move the clock forward by ``seconds``; returns the new time."""
        if seconds < 0:
            raise ParameterError(f"a clock cannot go back ({seconds:g} s)")
        self.now += float(seconds)
        return self.now

    def advance_ms(self, ms: float) -> float:
        """Move the clock forward by ``ms`` milliseconds."""
        return self.advance(ms / 1000.0)


@dataclass(order=True)
class Timer:
    due: float
    seq: int
    fn: Callable[[Any], object] = field(compare=False)
    value: Any = field(compare=False, default=0)
    cancelled: bool = field(compare=False, default=False)

    def cancel(self) -> None:
        """Beyond GLUT (which has no way to cancel): forget this timer."""
        self.cancelled = True


class TimerQueue:
    """Pending timers ordered by due time, ties in the order they were armed."""

    def __init__(self, clock: Clock | None = None):
        self.clock: Clock = clock or _time.monotonic
        self._heap: list[Timer] = []
        self._seq = itertools.count()

    def add(self, ms: float, fn: Callable[[Any], object], value: Any = 0) -> Timer:
        """Arm a one-shot timer ``ms`` milliseconds from now (glutTimerFunc)."""
        if not callable(fn):
            raise ParameterError(f"timer callback must be callable, got {fn!r}")
        try:
            ms = float(ms)
        except (TypeError, ValueError):
            raise ParameterError(f"timer delay must be a number of milliseconds, got {ms!r}") from None
        if not ms >= 0:
            raise ParameterError(f"timer delay must be ≥ 0 ms, got {ms:g}")
        t = Timer(self.clock() + ms / 1000.0, next(self._seq), fn, value)
        heapq.heappush(self._heap, t)
        return t

    def run_due(self, now: float | None = None) -> int:
        """Fire every timer due by ``now`` (default: the clock), earliest first; return how many fired.

        Timers armed by the callbacks of this call wait for the next one, even
        with a 0 ms delay, so a timer that re-arms itself cannot spin forever.
        """
        now = self.clock() if now is None else now
        due: list[Timer] = []
        while self._heap and self._heap[0].due <= now:
            due.append(heapq.heappop(self._heap))
        fired = 0
        for t in due:
            if not t.cancelled:
                t.fn(t.value)
                fired += 1
        return fired

    def next_due(self) -> float | None:
        """Clock time of the next pending timer, or None."""
        while self._heap and self._heap[0].cancelled:
            heapq.heappop(self._heap)
        return self._heap[0].due if self._heap else None

    def __len__(self) -> int:
        return sum(1 for t in self._heap if not t.cancelled)

    def clear(self) -> None:
        """Drop every pending timer."""
        self._heap.clear()

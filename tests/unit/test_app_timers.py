"""Section 12.2 timers (glutTimerFunc) with an injected clock, and the frame-rate counter."""

from __future__ import annotations

import pytest

from sintesis.app import App, ManualClock, TimerQueue
from sintesis.app.viewer import FpsCounter
from sintesis.errors import ParameterError


def test_timers_fire_in_due_order_with_their_values():
    clock = ManualClock()
    app = App(clock=clock)
    fired = []
    app.timer(30, lambda v: fired.append(("c", v, clock())), 3)
    app.timer(10, lambda v: fired.append(("a", v, clock())), 1)
    app.timer(20, lambda v: fired.append(("b", v, clock())), 2)
    app.timer(10, lambda v: fired.append(("a2", v, clock())), 4)   # same time: in the order armed
    clock.advance_ms(5)
    assert app.tick() == 0 and fired == []
    clock.advance_ms(20)
    assert app.tick() == 3
    assert [f[:2] for f in fired] == [("a", 1), ("a2", 4), ("b", 2)]
    clock.advance_ms(100)
    app.tick()
    assert [f[0] for f in fired] == ["a", "a2", "b", "c"]


def test_a_timer_fires_once_unless_it_re_arms():
    clock = ManualClock()
    app = App(clock=clock)
    once, every = [], []

    def tick(n):
        every.append((n, round(clock() * 1000)))
        if n < 4:
            app.timer(25, tick, n + 1)                 # the book: the callback arms itself again

    app.timer(100, once.append, "x")
    app.timer(25, tick, 0)
    for _ in range(20):
        clock.advance_ms(10)
        app.tick()
    assert once == ["x"]
    assert [n for n, _ in every] == [0, 1, 2, 3, 4]
    # each period counted from when the callback ran (GLUT semantics), never early
    times = [t for _, t in every]
    assert all(b - a >= 25 for a, b in zip(times, times[1:]))
    assert len(app.timers) == 0


def test_several_repeating_timers_interleave():
    clock = ManualClock()
    app = App(clock=clock)
    log = []

    def make(name, period):
        def fn(v):
            log.append((name, round(clock() * 1000)))
            app.timer(period, fn, v)
        return fn

    # Steps of 1/8 s keep the clock exact in binary floating point.
    app.timer(375, make("slow", 375), 0)
    app.timer(250, make("fast", 250), 0)
    for _ in range(12):
        clock.advance_ms(125)
        app.tick()
    # Due together: the one armed earlier goes first (slow was re-armed at 375, fast at 500).
    assert log == [("fast", 250), ("slow", 375), ("fast", 500), ("slow", 750), ("fast", 750), ("fast", 1000),
                   ("slow", 1125), ("fast", 1250), ("slow", 1500), ("fast", 1500)]


def test_a_zero_delay_timer_that_re_arms_runs_once_per_tick():
    clock = ManualClock()
    q = TimerQueue(clock)
    count = []

    def again(v):
        count.append(v)
        q.add(0, again, v + 1)

    q.add(0, again, 0)
    assert q.run_due() == 1 and q.run_due() == 1 and count == [0, 1]


def test_cancel_and_next_due():
    clock = ManualClock(10.0)
    q = TimerQueue(clock)
    fired = []
    t = q.add(50, fired.append, "a")
    q.add(80, fired.append, "b")
    assert q.next_due() == pytest.approx(10.05)
    t.cancel()
    assert q.next_due() == pytest.approx(10.08) and len(q) == 1
    clock.advance(1)
    q.run_due()
    assert fired == ["b"]
    app = App(clock=ManualClock())
    app.timer(250, print)
    assert app.seconds_to_next_timer() == pytest.approx(0.25)


@pytest.mark.parametrize("ms", [-1, "soon", float("nan")])
def test_bad_delays_are_errors(ms):
    with pytest.raises(ParameterError, match="timer delay"):
        TimerQueue(ManualClock()).add(ms, print)


def test_clock_cannot_go_back():
    with pytest.raises(ParameterError):
        ManualClock().advance(-1)


def test_fps_counter_over_the_last_second():
    clock = ManualClock()
    fps = FpsCounter(clock)
    for _ in range(121):                       # two seconds at 60 frames per second
        fps.frame(0.004)
        clock.advance(1 / 60)
    assert fps.fps == pytest.approx(60.0, rel=1e-6)
    assert fps.frame_ms == pytest.approx(4.0)
    for _ in range(31):                        # then 30 per second for a second
        fps.frame()
        clock.advance(1 / 30)
    assert fps.fps == pytest.approx(30.0, rel=1e-6)

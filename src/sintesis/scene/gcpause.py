"""Pausing Python's cycle collector while a scene's many long-lived objects are made.

Loading a scene file of 10⁵ objects makes millions of small objects that all
stay alive; each full collection the interpreter starts meanwhile walks every
one of them, so with the collector running the load and the first frame cost
about twice as much (benchmark W8). Reference counting still frees whatever
is dropped; the collector runs again as soon as the outermost paused call
returns.
"""

from __future__ import annotations

import functools
import gc
from typing import Callable, TypeVar

F = TypeVar("F", bound=Callable)


def collector_paused(fn: F) -> F:
    """``fn`` run with the cycle collector off (nothing changes where it is off already)."""
    @functools.wraps(fn)
    def paused(*args, **kwargs):
        if not gc.isenabled():
            return fn(*args, **kwargs)
        gc.disable()
        try:
            return fn(*args, **kwargs)
        finally:
            gc.enable()
    return paused  # type: ignore[return-value]

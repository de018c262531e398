"""The progress bar and the summary line every command shares.

A bar appears on stderr only on a terminal and only once a job has run for :data:`DELAY` seconds, so
quick commands and pipes show none (``sintesis render --frames`` keeps its own ``--progress``). On
success a command prints one summary line on stdout: what it wrote and its size.
"""

from __future__ import annotations

from typing import Iterable, Iterator, TypeVar

T = TypeVar("T")

DELAY = 1.0  # seconds before a bar appears


def bar(total: int, desc: str, unit: str = "step"):
    """A progress bar of ``total`` steps (a context manager with ``update()``; nothing off a terminal)."""
    from ..animation.frames import progress_bar
    return progress_bar(total, None, desc=desc, unit=unit, delay=DELAY)


def track(items: Iterable[T], total: int, desc: str, unit: str = "frame") -> Iterator[T]:
    """``items`` as they come, advancing a bar of ``total`` steps."""
    with bar(total, desc, unit) as b:
        for item in items:
            yield item
            b.update(1)

"""Frame clock: frame numbers, frame ranges and the scene time of each frame.

Frame ``k`` of a film at ``fps`` frames per second is drawn at scene time
``t = k / fps`` — never from the wall clock — so a frame is the same image on
any machine, in any order and on any worker. A range is written ``a:b`` or
``a:b:step`` with ``0 ≤ a < b`` and ``step ≥ 1`` and, like a Python slice,
excludes ``b``: ``0:240`` is 240 frames, 0 … 239.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..limits import limit
from ..errors import ParameterError

MAX_FRAMES = 10_000_000  # the default; the limit in force is limits.limit("FRAMES")
_RANGE = re.compile(r"\s*(-?\d+)\s*:\s*(-?\d+)\s*(?::\s*(-?\d+)\s*)?")


def check_fps(fps: float) -> float:
    """``fps`` as a float, or a :class:`ParameterError` unless it is finite and > 0."""
    try:
        f = float(fps)
    except (TypeError, ValueError):
        raise ParameterError(f"fps {fps!r}: expected a positive number of frames per second") from None
    if not math.isfinite(f) or f <= 0:
        raise ParameterError(f"fps must be a positive number of frames per second, got {fps!r}")
    return f


def frame_time(frame: int, fps: float) -> float:
    """Scene time of frame ``frame``: ``frame / fps`` seconds."""
    return int(frame) / check_fps(fps)


@dataclass(frozen=True)
class FrameRange:
    """Frames ``start, start + step, …`` below ``stop`` (``stop`` excluded)."""

    start: int
    stop: int
    step: int = 1

    def __post_init__(self):
        if self.start < 0:
            raise ParameterError(f"frame range {self}: the first frame must be ≥ 0")
        if self.stop <= self.start:
            raise ParameterError(f"frame range {self}: expected a < b in a:b (b is excluded)")
        if self.step < 1:
            raise ParameterError(f"frame range {self}: the step must be ≥ 1")
        # Counted here, not by len(): a range past the platform integer (0:99999999999999999999) is refused,
        # not an OverflowError.
        if (self.stop - self.start + self.step - 1) // self.step > limit("FRAMES"):
            raise ParameterError(f"frame range {self}: more than {limit('FRAMES'):,} frames (SINTESIS_MAX_FRAMES)")

    @classmethod
    def parse(cls, text: str) -> "FrameRange":
        """``"a:b"`` or ``"a:b:step"``; any other text is a :class:`ParameterError`."""
        m = _RANGE.fullmatch(str(text))
        if not m:
            raise ParameterError(f"frame range {text!r}: expected a:b or a:b:step with integers, e.g. 0:240")
        if max(len(g or "") for g in m.groups()) > 30:  # int() refuses over 4300 digits; no film is that long
            raise ParameterError(f"frame range {text[:40]!r}…: numbers of more than 30 digits")
        a, b, s = int(m.group(1)), int(m.group(2)), int(m.group(3) or 1)
        return cls(a, b, s)

    def __str__(self) -> str:
        return f"{self.start}:{self.stop}" + (f":{self.step}" if self.step != 1 else "")

    def __len__(self) -> int:
        return max(0, (self.stop - self.start + self.step - 1) // self.step)

    def __iter__(self):
        return iter(range(self.start, self.stop, self.step))

    def frames(self) -> list[int]:
        """The frame numbers, in order."""
        return list(self)

    def times(self, fps: float) -> list[float]:
        """Each frame's scene time at ``fps``: ``k / fps``."""
        f = check_fps(fps)
        return [k / f for k in self]


def as_frame_range(frames) -> FrameRange:
    """A :class:`FrameRange` from a count (``48``: frames 0…47), a ``range``, ``"a:b[:step]"`` or a FrameRange."""
    if isinstance(frames, FrameRange):
        return frames
    if isinstance(frames, range):
        return FrameRange(frames.start, frames.stop, frames.step)
    if isinstance(frames, str):
        return FrameRange.parse(frames)
    if isinstance(frames, bool) or not isinstance(frames, int) and not hasattr(frames, "__index__"):
        raise ParameterError(f"frames {frames!r}: expected a frame count, a range, 'a:b[:step]' or a FrameRange")
    n = int(frames)
    if n < 1:
        raise ParameterError(f"frames: expected at least 1 frame, got {n}")
    return FrameRange(0, n)


__all__ = ["FrameRange", "frame_time", "check_fps", "as_frame_range", "MAX_FRAMES"]

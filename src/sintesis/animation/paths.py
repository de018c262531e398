"""Motion along a curve at constant speed: object and camera paths (chapters 11–12).

A :class:`MotionPath` is a Catmull-Rom spline through its points or a uniform
cubic B-spline with them as control points (:mod:`sintesis.curves`), traversed
by arc length so equal time steps cover equal distances (three.js's
``getPointAt``): at time ``t`` the fraction travelled is
``f = (t − start) / duration``, passed through the extrapolation (``"hold"``
stops at the end, ``"loop"`` starts again, ``"pingpong"`` comes back).

In a scene file::

    [[animation.paths]]
    name = "fly"
    points = [[6, 3, 0], [0, 4, 6], [-6, 3, 0], [0, 2, -6]]
    curve = "catmull-rom"      # or "bspline"
    closed = true
    duration = 8.0             # seconds per traversal
    extrapolate = "loop"

gives expressions ``fly.x``, ``fly.y``, ``fly.z`` (the position), ``fly.heading``
(degrees about +Y turning +Z onto the direction of travel), ``fly.pitch``
(degrees above the horizontal) and ``fly.s`` (the fraction travelled), and

    [animation.camera]
    path = "fly"               # the eye follows the path
    target = [0, 1, 0]         # a fixed point; or target_path = "other"; or look = "ahead"

moves the scene's camera along it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ParameterError, SintesisError

CURVES = ("catmull-rom", "bspline")
EXTRAPOLATIONS = ("hold", "loop", "pingpong")


@dataclass
class MotionPath:
    """Motion along a curve through ``points`` at constant speed (section 12.2): ``[[animation.paths]]``.

    ``curve`` is ``"catmull-rom"`` (through the points) or ``"bspline"``; one pass takes ``duration``
    seconds from ``start``; outside it the motion holds, loops or ping-pongs (``extrapolate``).
    Expressions see ``NAME.x``, ``NAME.y``, ``NAME.z`` and ``NAME.s`` (:meth:`env_values`).
    """

    points: np.ndarray
    curve: str = "catmull-rom"
    closed: bool = False
    duration: float = 1.0
    start: float = 0.0
    extrapolate: str = "hold"
    name: str = ""
    _curve: object = field(default=None, repr=False)
    _table: object = field(default=None, repr=False)

    def __post_init__(self):
        label = f"path {self.name!r}" if self.name else "path"
        if self.curve not in CURVES:
            raise ParameterError(f"{label}: curve {self.curve!r}: expected one of {', '.join(CURVES)}")
        if self.extrapolate not in EXTRAPOLATIONS:
            raise ParameterError(f"{label}: extrapolate {self.extrapolate!r}: expected one of "
                                 f"{', '.join(EXTRAPOLATIONS)}")
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ParameterError(f"{label}: duration must be a positive number of seconds, got {self.duration!r}")
        try:
            p = np.asarray(self.points, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(f"{label}: points must be a list of [x, y, z]") from None
        if p.ndim != 2 or p.shape[1] != 3:
            raise ParameterError(f"{label}: points must be a list of [x, y, z], got shape {p.shape}")
        from ..curves import BSpline, CatmullRom
        try:
            self._curve = (CatmullRom if self.curve == "catmull-rom" else BSpline)(p, closed=self.closed)
        except SintesisError as exc:
            raise ParameterError(f"{label}: {exc}") from None
        self.points = p
        self._table = self._curve.arc_length()
        if self._table.length == 0:
            raise ParameterError(f"{label}: all points are the same; the path has no length")

    @property
    def length(self) -> float:
        """The path's arc length."""
        return self._table.length

    def fraction(self, t: ArrayLike) -> np.ndarray | float:
        """Arc-length fraction travelled at time ``t`` (after extrapolation), in [0, 1]."""
        x = (np.asarray(t, dtype=np.float64) - self.start) / self.duration
        if self.extrapolate == "hold":
            f = np.clip(x, 0.0, 1.0)
        elif self.extrapolate == "loop":
            f = np.mod(x, 1.0)
        else:
            y = np.mod(x, 2.0)
            f = np.where(y > 1.0, 2.0 - y, y)
        return float(f) if np.ndim(f) == 0 else f

    def position(self, t: ArrayLike) -> np.ndarray:
        """The point on the path at time ``t`` (constant speed along the curve)."""
        return self._table.point_at(self.fraction(t))

    def tangent(self, t: ArrayLike) -> np.ndarray:
        """Unit direction of travel along the curve (pingpong's way back is not reversed)."""
        return self._table.tangent_at(self.fraction(t))

    def env_values(self, t: float) -> dict[str, float]:
        """The names a path gives expressions at time ``t``: ``NAME.x``, ``.y``, ``.z``, ``.s`` (fraction travelled), …"""
        f = self.fraction(t)
        p = self._table.point_at(f)
        d = self._table.tangent_at(f)
        n = self.name
        return {f"{n}.x": float(p[0]), f"{n}.y": float(p[1]), f"{n}.z": float(p[2]), f"{n}.s": float(f),
                f"{n}.heading": math.degrees(math.atan2(d[0], d[2])),
                f"{n}.pitch": math.degrees(math.asin(max(-1.0, min(1.0, float(d[1])))))}


def camera_on_path(camera, eye_path: MotionPath, t: float, target=None, target_path: MotionPath | None = None,
                   look: str = "target"):
    """``camera`` with its eye on ``eye_path`` at time ``t`` and its target fixed, on a path or ahead."""
    eye = eye_path.position(t)
    if target_path is not None:
        tgt = target_path.position(t)
    elif look == "ahead" or target is None:
        tgt = eye + eye_path.tangent(t)
    else:
        tgt = np.asarray(target, dtype=np.float64)
    return camera.with_(eye=tuple(float(x) for x in eye), target=tuple(float(x) for x in tgt))


__all__ = ["MotionPath", "camera_on_path", "CURVES"]

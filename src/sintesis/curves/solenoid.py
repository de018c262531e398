"""The solenoid of figure 11.1: a 3D curve, and the same curve as a sequence of cubic segments.

Section 11.1 motivates cubics as the lowest degree that makes 3D curves and
says a complex curve is a sequence of cubic segments; :func:`solenoid_curve`
is that sequence for the helix (Hermite segments with its exact tangents).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_order, as_params
from ..errors import CurveError
from .hermite import HermiteSpline


def _check(turns: float, radius: float, height: float) -> None:
    for name, v in (("turns", turns), ("radius", radius), ("height", height)):
        if not np.isfinite(v) or v <= 0:
            raise CurveError(f"solenoid: {name} must be a positive number, got {v!r}")


def solenoid(u, turns: float = 5.0, radius: float = 1.0, height: float = 3.0, derivative: int = 0) -> np.ndarray:
    """Points (or derivatives) of a helix about Y: (r·cos θ, h·u, −r·sin θ), θ = 2π·turns·u, u ∈ [0, 1].

    It winds counter-clockwise seen from above (+Y) and rises from y = 0 to y = height.
    Outside [0, 1] raises CurveError.
    """
    _check(turns, radius, height)
    k = as_order(derivative)
    flat, shape = as_params(u, (0.0, 1.0))
    w = 2 * np.pi * turns
    th = w * flat
    # d^k/du^k of cos(wu) is w^k·cos(wu + kπ/2), and likewise for sin.
    c = radius * w ** k * np.cos(th + k * np.pi / 2)
    s = radius * w ** k * np.sin(th + k * np.pi / 2)
    y = height * flat if k == 0 else (np.full_like(flat, height) if k == 1 else np.zeros_like(flat))
    return np.stack([c, y, -s], axis=-1).reshape(shape + (3,))


def solenoid_curve(turns: float = 5.0, radius: float = 1.0, height: float = 3.0,
                   segments_per_turn: int = 8) -> HermiteSpline:
    """The solenoid as C1 cubic Hermite segments (endpoints and tangents taken from the helix).

    The returned curve's parameter runs over [0, segments]; segment i matches
    the helix on u ∈ [i, i + 1]/segments, with its tangents scaled to that span.
    """
    _check(turns, radius, height)
    if isinstance(segments_per_turn, bool) or not isinstance(segments_per_turn, (int, np.integer)) \
            or segments_per_turn < 1:
        raise CurveError(f"solenoid: segments_per_turn must be an integer ≥ 1, got {segments_per_turn!r}")
    n = max(1, int(np.ceil(turns * segments_per_turn)))
    u = np.linspace(0.0, 1.0, n + 1)
    pts = solenoid(u, turns, radius, height)
    tan = solenoid(u, turns, radius, height, derivative=1) / n  # d/du over a span of 1/n in u
    return HermiteSpline(pts, tan)


__all__ = ["solenoid", "solenoid_curve"]

"""Arc-length reparameterisation: points at constant speed along any curve (Exercise 11.5).

A curve's own parameter u does not move at constant speed: equal steps in u
bunch up where |Q'(u)| is small. The table stores s(u) = ∫ |Q'(t)| dt at
nodes spread evenly in u (each interval by Gauss–Legendre quadrature); the
inverse u(s) starts from linear interpolation in the table and is refined by
Newton steps u ← u − (s(u) − s*)/|Q'(u)|, kept inside a bracket. This is three.js's ``getPointAt(u)``
beside ``getPoint(t)``, more accurate than its chord-length table.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._checks import as_params
from ..errors import CurveError

_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def _speed_integral(curve, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """∫_a^b |Q'(u)| du for each pair (a, b), by 8-point Gauss–Legendre."""
    half = (b - a) / 2.0
    mid = (a + b) / 2.0
    u = mid[:, None] + half[:, None] * _GL_X[None, :]
    speed = np.linalg.norm(curve._evaluate(u.reshape(-1), 1), axis=1).reshape(u.shape)
    return half * (speed @ _GL_W)


@dataclass
class ArcLengthTable:
    """Cumulative arc length ``s`` at parameters ``u`` (both (K+1,), s[0] = 0, s[-1] = length)."""

    curve: object
    u: np.ndarray
    s: np.ndarray

    @property
    def length(self) -> float:
        """The curve's total arc length."""
        return float(self.s[-1])

    def u_at(self, fraction, iterations: int = 40, tol: float = 1e-12) -> np.ndarray:
        """Parameter u where the arc length from the start is ``fraction``·length.

        ``fraction`` ∈ [0, 1] (scalar or array); outside raises CurveError.
        Safeguarded Newton: a step that leaves the bracket [u_lo, u_hi] known to
        hold the answer is replaced by bisection, so slow stretches of the
        curve (|Q'| near 0) cannot throw it off.
        """
        f, shape = as_params(fraction, (0.0, 1.0), "arc-length fraction")
        lo, hi = self.curve.domain
        if self.length == 0.0:  # a curve that never moves: any u is as good; keep u linear in s
            return (lo + f * (hi - lo)).reshape(shape)
        target = f * self.length
        # s is non-decreasing, so the table interval bracketing the target brackets the answer.
        k = np.clip(np.searchsorted(self.s, target, side="right") - 1, 0, len(self.s) - 2)
        a, b = self.u[k].copy(), self.u[k + 1].copy()
        u = np.interp(target, self.s, self.u)
        active = np.ones(len(u), bool)
        for _ in range(iterations):
            idx = np.nonzero(active)[0]
            if not len(idx):
                break
            ui = u[idx]
            err = self.s[k[idx]] + _speed_integral(self.curve, self.u[k[idx]], ui) - target[idx]
            speed = np.linalg.norm(self.curve._evaluate(ui, 1), axis=1)
            below = err < 0
            a[idx] = np.where(below, ui, a[idx])
            b[idx] = np.where(below, b[idx], ui)
            newton = ui - np.divide(err, speed, out=np.full_like(ui, np.inf), where=speed > 0)
            inside = (newton > a[idx]) & (newton < b[idx])
            done = (np.abs(err) <= tol * self.length) | (b[idx] - a[idx] <= tol * (hi - lo))
            u[idx] = np.where(done, ui, np.where(inside, newton, (a[idx] + b[idx]) / 2))
            active[idx[done]] = False
        return u.reshape(shape)

    def point_at(self, fraction) -> np.ndarray:
        """The point at arc-length ``fraction`` ∈ [0, 1] (three.js ``getPointAt``)."""
        return self.curve.point(self.u_at(fraction))

    def tangent_at(self, fraction) -> np.ndarray:
        """Unit tangent at arc-length ``fraction`` ∈ [0, 1]."""
        return self.curve.tangent(self.u_at(fraction))

    def spaced_points(self, count: int) -> np.ndarray:
        """``count`` points at equal arc-length spacing from start to end."""
        return self.point_at(np.linspace(0.0, 1.0, int(count)))


def arc_length_table(curve, samples: int | None = None) -> ArcLengthTable:
    """Arc-length table of ``curve`` (any object with ``domain`` and ``derivative``).

    Parameters
    ----------
    curve : a :class:`~sintesis.curves.curve.Curve`.
    samples : table intervals, evenly spaced in u (default 32 per segment).
    """
    if not hasattr(curve, "_evaluate") or not hasattr(curve, "domain"):
        raise CurveError(f"arc_length_table: expected a curve object (Bezier, BSpline, ...), got {type(curve).__name__}")
    samples = 32 * curve.segments if samples is None else samples
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or not 1 <= samples <= 10 ** 7:
        raise CurveError(f"arc_length_table: samples must be an integer in 1..10⁷, got {samples!r}")
    u = np.linspace(*curve.domain, int(samples) + 1)
    s = np.concatenate([[0.0], np.cumsum(_speed_integral(curve, u[:-1], u[1:]))])
    return ArcLengthTable(curve, u, s)


def point_at(curve, fraction, samples: int | None = None) -> np.ndarray:
    """Points of ``curve`` at arc-length fractions in [0, 1]: constant speed for equal steps."""
    return arc_length_table(curve, samples).point_at(fraction)


__all__ = ["ArcLengthTable", "arc_length_table", "point_at"]

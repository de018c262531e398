"""Bézier curves (section 11.3): cubic by U·M_B·G_B (eq 11.17), any degree by de Casteljau.

n + 1 control points define a curve of degree n (see the SPEC's errata). The
Bernstein sum of eq 11.22 is here too, as an independent check of the other two.
u ∈ [0, 1]; parameters outside it raise :class:`~sintesis.errors.CurveError`
(values within 1e-9 of an end are clamped).
"""

from __future__ import annotations

from math import comb

import numpy as np

from ._checks import as_order, as_params, as_points
from .basis import M_B, matrix_form
from .curve import Curve

_CHUNK = 4096  # samples per de Casteljau pass: the (chunk, n+1, d) working array stays in cache


def bernstein(n: int, k: int, u) -> np.ndarray:
    """The Bernstein polynomial b_{k,n}(u) = C(n, k)·u^k·(1 − u)^(n−k) (eqs 11.20–11.21)."""
    u = np.asarray(u, dtype=np.float64)
    return comb(n, k) * u ** k * (1.0 - u) ** (n - k)


def bernstein_matrix(n: int, u, order: int = 0) -> np.ndarray:
    """(N, n+1) matrix of b_{k,n}(u) (or its ``order``-th derivative) for k = 0..n.

    Derivatives use d/du b_{k,m} = m·(b_{k−1,m−1} − b_{k,m−1}), applied ``order`` times.
    """
    u = np.asarray(u, dtype=np.float64).reshape(-1)
    if order > n:
        return np.zeros((len(u), n + 1))
    d = n - order
    b = np.stack([bernstein(d, k, u) for k in range(d + 1)], axis=1)
    for m in range(d + 1, n + 1):
        padded = np.pad(b, ((0, 0), (1, 1)))
        b = m * (padded[:, :-1] - padded[:, 1:])
    return b


def bezier_bernstein(control_points, u) -> np.ndarray:
    """Q(u) = Σ_k P_k·C(n, k)·u^k·(1 − u)^(n−k) (eq 11.22), straight from the book."""
    p = as_points(control_points, "bezier", min_count=2)
    flat, shape = as_params(u, (0.0, 1.0))
    n = len(p) - 1
    q = sum(p[k] * bernstein(n, k, flat)[:, None] for k in range(n + 1))
    return q.reshape(shape + (p.shape[1],))


def _de_casteljau(p: np.ndarray, u: np.ndarray) -> np.ndarray:
    out = np.empty((len(u), p.shape[1]))
    for start in range(0, len(u), _CHUNK):
        t = u[start:start + _CHUNK, None]
        b = np.repeat(p[:, None, :], len(t), axis=1)  # (n+1, chunk, d): one contiguous slab per point
        # Each level replaces the polygon by the points dividing its legs in the ratio t : 1 − t,
        # (1 − t)·b_i + t·b_(i+1) = b_i + t·(b_(i+1) − b_i), written in place over the first k points.
        for k in range(len(p) - 1, 0, -1):
            leg = b[1:k + 1] - b[:k]
            leg *= t
            b[:k] += leg
        out[start:start + _CHUNK] = b[0]
    return out


def de_casteljau(control_points, u) -> np.ndarray:
    """Q(u) by de Casteljau's repeated linear interpolation, for any degree."""
    p = as_points(control_points, "bezier", min_count=2)
    flat, shape = as_params(u, (0.0, 1.0))
    return _de_casteljau(p, flat).reshape(shape + (p.shape[1],))


def hodograph(p: np.ndarray) -> np.ndarray:
    """Control points of the derivative curve: n·(P_{k+1} − P_k), degree n − 1."""
    return (len(p) - 1) * np.diff(p, axis=0)


class Bezier(Curve):
    """A Bézier curve of degree n from n + 1 control points; u ∈ [0, 1].

    Cubic curves are evaluated in the book's matrix form U·M_B·G_B, other
    degrees (and derivatives of them) by de Casteljau on the hodograph.
    """

    def __init__(self, control_points):
        self.control_points = as_points(control_points, "bezier", min_count=2)
        self.degree = len(self.control_points) - 1
        self.dim = self.control_points.shape[1]
        self.domain = (0.0, 1.0)
        self.segments = 1

    def _evaluate(self, u: np.ndarray, order: int) -> np.ndarray:
        if self.degree == 3:
            return matrix_form(u, M_B, self.control_points, order)
        if order > self.degree:
            return np.zeros((len(u), self.dim))
        p = self.control_points
        for _ in range(order):
            p = hodograph(p)
        if len(p) == 1:
            return np.broadcast_to(p[0], (len(u), self.dim)).copy()
        return _de_casteljau(p, u)


def bezier(control_points, u, derivative: int = 0) -> np.ndarray:
    """Points (or derivatives) of the Bézier curve of the given control points.

    Parameters
    ----------
    control_points : (n+1, d) array, n ≥ 1: a curve of degree n.
    u : parameters in [0, 1] (scalar or array); outside raises CurveError.
    derivative : 0 for points, 1 for Q'(u), 2 for Q''(u), ...

    Returns
    -------
    Array of shape ``u.shape + (d,)``.
    """
    return Bezier(control_points).derivative(u, as_order(derivative))


__all__ = ["Bezier", "bezier", "bezier_bernstein", "de_casteljau", "bernstein", "bernstein_matrix", "hodograph"]

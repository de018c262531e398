"""The common interface of every curve kind: ``point(u)``, ``derivative(u, order)``, ``domain``.

``point(u)`` follows the curve's own parameter (three.js ``getPoint(t)``);
``point_at(s)`` follows arc length, s ∈ [0, 1] a fraction of the length
(three.js ``getPointAt(u)``), which is what a camera path needs to move at
constant speed (Exercise 11.5).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_order, as_params


class Curve:
    """Base class: subclasses set ``domain``, ``dim``, ``segments`` and implement ``_evaluate``.

    Parameters outside ``domain`` raise :class:`~sintesis.errors.CurveError`
    (values within 1e-9 of the domain's length beyond an end are clamped).
    Results have the shape of ``u`` plus (dim,): a scalar u gives (dim,),
    an (N,) array gives (N, dim).
    """

    domain: tuple[float, float] = (0.0, 1.0)
    dim: int = 3
    segments: int = 1

    def _evaluate(self, u: np.ndarray, order: int) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def point(self, u) -> np.ndarray:
        """Q(u)."""
        return self.derivative(u, 0)

    __call__ = point

    def derivative(self, u, order: int = 1) -> np.ndarray:
        """The ``order``-th derivative of Q with respect to its parameter u (order 0 is Q)."""
        order = as_order(order)
        flat, shape = as_params(u, self.domain)
        return self._evaluate(flat, order).reshape(shape + (self.dim,))

    def tangent(self, u) -> np.ndarray:
        """Unit tangent Q'(u)/|Q'(u)| (zero where the curve stops, Q'(u) = 0)."""
        d = self.derivative(u, 1)
        n = np.linalg.norm(d, axis=-1, keepdims=True)
        return np.divide(d, n, out=np.zeros_like(d), where=n > 0)

    def sample(self, count: int | None = None) -> np.ndarray:
        """``count`` points evenly spaced in u over the whole domain (default 32 per segment + 1)."""
        count = 32 * self.segments + 1 if count is None else int(count)
        return self.point(np.linspace(*self.domain, max(count, 2)))

    def control_polygon(self) -> np.ndarray:
        """The control points in order (C11.7: drawn as a line strip beside the curve)."""
        return self.control_points.copy()

    # --- arc length (constant speed) -------------------------------------
    def arc_length(self, samples: int | None = None):
        """The arc-length table of this curve (cached per sample count)."""
        from .arclength import arc_length_table
        cache = self.__dict__.setdefault("_arc_tables", {})
        if samples not in cache:
            cache[samples] = arc_length_table(self, samples)
        return cache[samples]

    def length(self) -> float:
        """Arc length of the whole curve."""
        return self.arc_length().length

    def point_at(self, s) -> np.ndarray:
        """The point at arc-length fraction s ∈ [0, 1] (three.js ``getPointAt``)."""
        return self.arc_length().point_at(s)

    def u_at(self, s) -> np.ndarray:
        """The parameter u at arc-length fraction s ∈ [0, 1]."""
        return self.arc_length().u_at(s)

"""Uniform piecewise cubics: segment i of Q is U·M·[P(i) P(i+1) P(i+2) P(i+3)]ᵀ on u ∈ [i, i+1]."""

from __future__ import annotations

import numpy as np

from .basis import CHUNK as _CHUNK, power_row
from .curve import Curve


class UniformCubic(Curve):
    """A sequence of cubic segments sharing a basis matrix, each using four consecutive points.

    ``_points`` holds the points the segments read (the control points, with
    repeats or phantom ends already added); ``segments = len(_points) − 3``,
    ``domain = [0, segments]``. A parameter u falls in segment floor(u), clipped
    to the last segment so that u = segments is the curve's end.
    """

    basis: np.ndarray
    _points: np.ndarray

    def _setup(self, points: np.ndarray, basis: np.ndarray) -> None:
        self._points = points
        self.basis = basis
        self.dim = points.shape[1]
        self.segments = len(points) - 3
        self.domain = (0.0, float(self.segments))
        # C_i = M·G_i, the coefficient matrix of each segment (eq 11.4): Q(u) = U·C_i.
        windows = np.stack([points[i:i + 4] for i in range(self.segments)])
        self._coefficients = np.einsum("jk,skd->sjd", basis, windows)

    def segment_of(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Segment index i = floor(u) clipped to 0..segments−1, and the local parameter u − i."""
        i = np.clip(np.floor(u).astype(np.int64), 0, self.segments - 1)
        return i, u - i

    def geometry(self, i: int) -> np.ndarray:
        """The geometry vector G of segment i: four rows of points (eq 11.23 for B-splines)."""
        return self._points[i:i + 4]

    def _evaluate(self, u: np.ndarray, order: int) -> np.ndarray:
        out = np.empty((len(u), self.dim))
        # In chunks, so that the gathered per-sample coefficient matrices stay in cache.
        for start in range(0, len(u), _CHUNK):
            i, t = self.segment_of(u[start:start + _CHUNK])
            out[start:start + _CHUNK] = np.einsum("nk,nkd->nd", power_row(t, order), self._coefficients[i])
        return out

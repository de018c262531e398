"""The book's cubic basis matrices and the power row U = [u³ u² u 1] (eqs 11.3–11.4).

A cubic segment is Q(u) = U·M·G (eq 11.4): U the row of powers of u, M the
basis matrix of the curve's kind, G its geometry vector (4 rows of points or
tangents). Derivatives only change U: Q'(u) = [3u² 2u 1 0]·M·G,
Q''(u) = [6u 2 0 0]·M·G.
"""

from __future__ import annotations

import numpy as np

CHUNK = 8192  # samples per pass of the vectorised evaluations

#: Hermite basis (eq 11.10); G = [P1, P4, R1, R4].
M_H = np.array([[2, -2, 1, 1],
                [-3, 3, -2, -1],
                [0, 0, 1, 0],
                [1, 0, 0, 0]], dtype=np.float64)

#: Bézier control points to the Hermite geometry vector (eq 11.14): G_H = M_HB·G_B.
M_HB = np.array([[1, 0, 0, 0],
                 [0, 0, 0, 1],
                 [-3, 3, 0, 0],
                 [0, 0, -3, 3]], dtype=np.float64)

#: Bézier basis (eq 11.17) = M_H·M_HB; G = [P1, P2, P3, P4].
M_B = np.array([[-1, 3, -3, 1],
                [3, -6, 3, 0],
                [-3, 3, 0, 0],
                [1, 0, 0, 0]], dtype=np.float64)

#: Uniform non-rational cubic B-spline basis (eq 11.26); G = [P(i−3), P(i−2), P(i−1), P(i)].
M_BS = np.array([[-1, 3, -3, 1],
                 [3, -6, 3, 0],
                 [-3, 0, 3, 0],
                 [1, 4, 1, 0]], dtype=np.float64) / 6.0

#: Catmull-Rom basis (tension ½; not in the book): G = [P(i−1), P(i), P(i+1), P(i+2)],
#: a Hermite segment from P(i) to P(i+1) with tangents (P(i+1) − P(i−1))/2 and (P(i+2) − P(i))/2.
M_CR = np.array([[-1, 3, -3, 1],
                 [2, -5, 4, -1],
                 [-1, 0, 1, 0],
                 [0, 2, 0, 0]], dtype=np.float64) / 2.0

def power_row(u: np.ndarray, order: int = 0) -> np.ndarray:
    """The ``order``-th derivative of U = [u³ u² u 1] at each u: (N, 4).

    Order 1 gives [3u² 2u 1 0], order 2 [6u 2 0 0], order 3 [6 0 0 0], higher zeros.
    """
    u = np.asarray(u, dtype=np.float64).reshape(-1)
    out = np.zeros((len(u), 4))
    if order == 0:
        out[:, 3] = 1.0
        out[:, 2] = u
        np.multiply(u, u, out=out[:, 1])
        np.multiply(out[:, 1], u, out=out[:, 0])
    elif order == 1:
        out[:, 2] = 1.0
        out[:, 1] = 2.0 * u
        out[:, 0] = 3.0 * u * u
    elif order == 2:
        out[:, 1] = 2.0
        out[:, 0] = 6.0 * u
    elif order == 3:
        out[:, 0] = 6.0
    return out


def matrix_form(u: np.ndarray, basis: np.ndarray, geometry: np.ndarray, order: int = 0) -> np.ndarray:
    """Q(u) = U·M·G for one geometry vector (4, d) or one per sample (N, 4, d): (N, d).

    With one geometry vector, M·G is the coefficient matrix C of eq 11.4 (Q = U·C), formed once.
    """
    u = np.asarray(u, dtype=np.float64).reshape(-1)
    if geometry.ndim == 3:
        return np.einsum("nk,nkd->nd", power_row(u, order) @ basis, geometry)
    c = basis @ geometry
    out = np.empty((len(u), geometry.shape[1]))
    for start in range(0, len(u), CHUNK):  # in chunks: the (N, 4) rows of U stay in cache
        out[start:start + CHUNK] = power_row(u[start:start + CHUNK], order) @ c
    return out

"""Input checks shared by the curve and surface modules: one clear CurveError line each."""

from __future__ import annotations

import numpy as np

from ..errors import CurveError

# Parameters this close to an end of the domain (relative to its length) are
# clamped to it, so that rounding (np.linspace, u·n/n) never raises.
DOMAIN_EPS = 1e-9


def as_points(points, what: str, *, count: int | None = None, min_count: int | None = None,
              dim: int | None = None) -> np.ndarray:
    """``points`` as a finite float64 (K, d) array, d in 1..4, or a CurveError."""
    try:
        a = np.asarray(points, dtype=np.float64)
    except (ValueError, TypeError):
        raise CurveError(f"{what}: expected a (K, d) array of numbers (rows of equal length)") from None
    if a.ndim == 1 and count is None and min_count is None:
        a = a[:, None]
    if a.ndim != 2 or not 1 <= a.shape[1] <= 4:
        raise CurveError(f"{what}: expected a (K, d) array of points with d in 1..4, got shape {a.shape}")
    k = a.shape[0]
    if count is not None and k != count:
        raise CurveError(f"{what}: needs exactly {count} points, got {k}")
    if min_count is not None and k < min_count:
        raise CurveError(f"{what}: needs at least {min_count} control points, got {k}")
    if dim is not None and a.shape[1] != dim:
        raise CurveError(f"{what}: points must have {dim} coordinates, got {a.shape[1]}")
    if not np.all(np.isfinite(a)):
        raise CurveError(f"{what}: control points contain NaN or infinite coordinates")
    return a


def as_vectors(vectors: dict[str, object], what: str) -> np.ndarray:
    """Several same-dimension vectors (a geometry vector G) stacked as a (K, d) array."""
    rows = []
    for name, v in vectors.items():
        try:
            a = np.asarray(v, dtype=np.float64)
        except (ValueError, TypeError):
            raise CurveError(f"{what}: {name} must be a vector of numbers") from None
        if a.ndim != 1 or not 1 <= a.size <= 4:
            raise CurveError(f"{what}: {name} must be a vector of 1..4 numbers, got shape {a.shape}")
        rows.append((name, a))
    d = rows[0][1].size
    for name, a in rows:
        if a.size != d:
            raise CurveError(f"{what}: {name} has {a.size} coordinates but {rows[0][0]} has {d}")
    g = np.stack([a for _, a in rows])
    if not np.all(np.isfinite(g)):
        raise CurveError(f"{what}: the geometry vector contains NaN or infinite coordinates")
    return g


def as_grid(points, what: str, *, rows: int | None = None, cols: int | None = None,
            min_size: int = 2) -> np.ndarray:
    """A rectangular (R, C, 3) grid of finite control points, or a CurveError."""
    try:
        a = np.asarray(points, dtype=np.float64)
    except (ValueError, TypeError):
        raise CurveError(f"{what}: the control grid is not rectangular (rows of different lengths)") from None
    if a.ndim != 3 or a.shape[2] != 3:
        raise CurveError(f"{what}: expected an (R, C, 3) grid of 3D points, got shape {a.shape}")
    r, c = a.shape[:2]
    if rows is not None and (r, c) != (rows, cols):
        raise CurveError(f"{what}: needs a {rows}×{cols} grid, got {r}×{c}")
    if r < min_size or c < min_size:
        raise CurveError(f"{what}: needs at least {min_size}×{min_size} control points, got {r}×{c}")
    if not np.all(np.isfinite(a)):
        raise CurveError(f"{what}: control points contain NaN or infinite coordinates")
    return a


def as_params(u, domain: tuple[float, float], what: str = "u") -> tuple[np.ndarray, tuple[int, ...]]:
    """Flat float64 parameters inside ``domain`` and the input's shape.

    Values outside the domain raise CurveError; values within ``DOMAIN_EPS``
    of the domain's length beyond an end are clamped to that end.
    """
    try:
        a = np.asarray(u, dtype=np.float64)
    except (ValueError, TypeError):
        raise CurveError(f"{what}: parameters must be numbers") from None
    shape = a.shape
    flat = a.reshape(-1)
    if not np.all(np.isfinite(flat)):
        raise CurveError(f"{what}: parameters contain NaN or infinite values")
    lo, hi = domain
    eps = DOMAIN_EPS * max(hi - lo, 1.0)
    if flat.size and (flat.min() < lo - eps or flat.max() > hi + eps):
        raise CurveError(f"{what}: parameters must lie in [{lo:g}, {hi:g}], got values in "
                         f"[{flat.min():g}, {flat.max():g}]")
    return np.clip(flat, lo, hi), shape


def as_order(order) -> int:
    """A derivative order: an integer ≥ 0."""
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
        raise CurveError(f"derivative: the order must be an integer ≥ 0, got {order!r}")
    return int(order)


def as_divisions(divisions, what: str) -> tuple[int, int]:
    """Tessellation divisions (an int or a pair), each 1..4096."""
    pair = (divisions, divisions) if np.isscalar(divisions) else tuple(divisions)
    if len(pair) != 2:
        raise CurveError(f"{what}: divisions must be an integer or a pair (nu, nv), got {divisions!r}")
    out = []
    for d in pair:
        if isinstance(d, bool) or not isinstance(d, (int, np.integer)) or not 1 <= d <= 4096:
            raise CurveError(f"{what}: divisions must be integers in 1..4096, got {divisions!r}")
        out.append(int(d))
    return out[0], out[1]

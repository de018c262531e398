"""Procedural test images: the checkerboard every texture test and Figure 6.2 use."""

from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ParameterError

WHITE = (255, 255, 255)
BLACK = (0, 0, 0)


def _size(size) -> tuple[int, int]:
    pair = (size, size) if np.isscalar(size) else tuple(np.ravel(size).tolist())
    if len(pair) != 2:
        raise ParameterError(f"checkerboard size {size!r}: expected an integer or (width, height)")
    w, h = pair
    for v in (w, h):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= 16384:
            raise ParameterError(f"checkerboard size {size!r}: expected an integer (or width, height) in 1…16384")
    return int(w), int(h)


def checkerboard(size: int | tuple[int, int], squares: int | tuple[int, int] = 8,
                 colors: Sequence[ArrayLike] = (WHITE, BLACK)) -> np.ndarray:
    """A (H, W, C) uint8 checkerboard, first row = top, the top-left square in ``colors[0]``.

    ``size`` is the side in pixels (or (width, height)); ``squares`` how many
    squares along each side (or (across, down)). Pixel column ``x`` belongs
    to square ``⌊x · squares / width⌋``, so sizes need not divide evenly.
    """
    w, h = _size(size)
    sq = (squares, squares) if np.isscalar(squares) else tuple(np.ravel(squares).tolist())
    if len(sq) != 2:
        raise ParameterError(f"checkerboard squares {squares!r}: expected an integer or (across, down)")
    sx, sy = sq
    for v, n in ((sx, w), (sy, h)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= n:
            raise ParameterError(f"checkerboard squares {squares!r}: expected an integer 1…{n} (one square ≥ 1 pixel)")
    try:
        a, b = (np.asarray(c, dtype=np.float64).reshape(-1) for c in colors)
    except (TypeError, ValueError):
        a = b = np.zeros(0)
    if a.shape != b.shape or a.size not in (1, 3, 4) or not all(np.all((v >= 0) & (v <= 255)) for v in (a, b)):
        raise ParameterError(f"checkerboard colors {colors!r}: expected two colours of 1, 3 or 4 components in 0…255")
    a, b = np.round(a).astype(np.uint8), np.round(b).astype(np.uint8)
    col = (np.arange(w) * sx) // w
    row = (np.arange(h) * sy) // h
    odd = (row[:, None] + col[None, :]) % 2 == 1
    return np.where(odd[..., None], b, a).astype(np.uint8)

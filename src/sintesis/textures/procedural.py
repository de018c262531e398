"""Procedural test images: the checkerboard every texture test and Figure 6.2 use."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

WHITE = (255, 255, 255)
BLACK = (0, 0, 0)


def _size(size) -> tuple[int, int]:
    w, h = (size, size) if np.isscalar(size) else tuple(size)
    for v in (w, h):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= 16384:
            raise ParameterError(f"checkerboard size {size!r}: expected an integer (or width, height) in 1…16384")
    return int(w), int(h)


def checkerboard(size: int | tuple[int, int], squares: int | tuple[int, int] = 8,
                 colors=(WHITE, BLACK)) -> np.ndarray:
    """A (H, W, C) uint8 checkerboard, first row = top, the top-left square in ``colors[0]``.

    ``size`` is the side in pixels (or (width, height)); ``squares`` how many
    squares along each side (or (across, down)). Pixel column ``x`` belongs
    to square ``⌊x · squares / width⌋``, so sizes need not divide evenly.
    """
    w, h = _size(size)
    sx, sy = (squares, squares) if np.isscalar(squares) else tuple(squares)
    for v, n in ((sx, w), (sy, h)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= n:
            raise ParameterError(f"checkerboard squares {squares!r}: expected an integer 1…{n} (one square ≥ 1 pixel)")
    a, b = (np.asarray(c, dtype=np.uint8).reshape(-1) for c in colors)
    if a.shape != b.shape or a.size not in (1, 3, 4):
        raise ParameterError(f"checkerboard colors {colors!r}: expected two colours with 1, 3 or 4 components")
    col = (np.arange(w) * sx) // w
    row = (np.arange(h) * sy) // h
    odd = (row[:, None] + col[None, :]) % 2 == 1
    return np.where(odd[..., None], b, a).astype(np.uint8)

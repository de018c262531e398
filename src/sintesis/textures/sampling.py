"""What ``texture()`` returns, computed in numpy by the OpenGL specification's rules.

This is the reference the GLSL is tested against, and what numpy versions of
shaders (the solid textures of section 8.3) use to read a texture exactly as
the GPU does. The rules (OpenGL 4.5 core, section 8.14.2, Table 8.20) act on
integer texel coordinates after scaling by the size: ``u = s · N``.

- nearest: ``i = wrap(⌊u⌋)``
- linear: ``i0 = wrap(⌊u − ½⌋)``, ``i1 = wrap(⌊u − ½⌋ + 1)``, weight ``α = frac(u − ½)``
  (texel centres sit at ``(i + ½) / N``)
- repeat: ``i mod N``; clamp-to-edge: ``clamp(i, 0, N − 1)``;
  mirrored repeat: ``(N − 1) − mirror((i mod 2N) − N)`` with
  ``mirror(a) = a`` for ``a ≥ 0`` and ``−(1 + a)`` otherwise.

Arrays here are in GL order: axis 0 of a 2D array is t (row 0 = t near 0,
the bottom of the picture), axis 0 of a volume is r. :func:`sample_texture`
takes a :class:`~sintesis.textures.texture.Texture2D` (first row = top) and
flips for you.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..errors import ParameterError
from .texture import Texture2D, Texture3D, normalize_filter, normalize_wrap


def wrap_index(i: np.ndarray, n: int, mode: str) -> np.ndarray:
    """Wrap integer texel coordinates ``i`` into ``[0, n)`` by GL's rule for ``mode``."""
    i = np.asarray(i, dtype=np.int64)
    if mode == "repeat":
        return np.mod(i, n)
    if mode == "clamp":
        return np.clip(i, 0, n - 1)
    if mode == "mirror":
        a = np.mod(i, 2 * n) - n
        return (n - 1) - np.where(a >= 0, a, -(1 + a))
    raise ParameterError(f"wrap {mode!r}: expected repeat, clamp or mirror")


def _normalized(texels: np.ndarray) -> np.ndarray:
    # uint8 textures are unsigned-normalised: texture() returns value / 255.
    return texels.astype(np.float64) / 255.0 if texels.dtype == np.uint8 else texels.astype(np.float64)


def sample_grid(texels: np.ndarray, coords: np.ndarray, wraps: Sequence[str], filter: str = "linear") -> np.ndarray:
    """Sample a GL-ordered texel array at normalised coordinates.

    Parameters
    ----------
    texels : (N_n, …, N_1, C) array, axis 0 the last coordinate (t for 2D, r for 3D).
    coords : (..., n) coordinates in (s, t[, r]) order.
    wraps : one wrap mode per coordinate, in (s, t[, r]) order.
    filter : ``"nearest"`` or ``"linear"`` (one level; see :func:`sample_texture` for mipmaps).

    Returns
    -------
    (..., C) float64 values as ``texture()`` returns them (uint8 texels divided by 255).
    """
    n = texels.ndim - 1
    coords = np.asarray(coords, dtype=np.float64)
    if coords.shape[-1] != n or len(wraps) != n:
        raise ParameterError(f"sample_grid: {n}-D texels need (..., {n}) coordinates and {n} wrap modes, "
                             f"got coordinates {coords.shape} and {len(wraps)} wrap modes")
    wraps = [normalize_wrap(w) for w in wraps]
    filter = normalize_filter(filter)
    sizes = texels.shape[:n][::-1]          # (N_s, N_t[, N_r])
    values = _normalized(texels)
    lead = coords.shape[:-1]
    flat = coords.reshape(-1, n)
    if filter == "nearest":
        idx = [wrap_index(np.floor(flat[:, d] * sizes[d]), sizes[d], wraps[d]) for d in range(n)]
        out = values[tuple(idx[::-1])]
        return out.reshape(*lead, texels.shape[-1])
    u = [flat[:, d] * sizes[d] - 0.5 for d in range(n)]
    base = [np.floor(x) for x in u]
    alpha = [x - b for x, b in zip(u, base)]
    out = np.zeros((flat.shape[0], texels.shape[-1]))
    for corner in range(1 << n):
        w = np.ones(flat.shape[0])
        idx = []
        for d in range(n):
            bit = (corner >> d) & 1
            w = w * (alpha[d] if bit else 1.0 - alpha[d])
            idx.append(wrap_index(base[d] + bit, sizes[d], wraps[d]))
        out += w[:, None] * values[tuple(idx[::-1])]
    return out.reshape(*lead, texels.shape[-1])


def mipmap_chain(texels: np.ndarray) -> list[np.ndarray]:
    """Box-filtered mipmap levels (2×2 means, float64), level 0 first, down to 1 texel a side.

    What ``glGenerateMipmap`` does on power-of-two textures; odd sizes keep
    the last row/column out of the average (the specification leaves the
    filter open, so only power-of-two sizes are exact references).
    """
    levels = [np.asarray(texels, dtype=np.float64)]
    while max(levels[-1].shape[:-1]) > 1:
        a = levels[-1]
        h, w = a.shape[0], a.shape[1]
        h2, w2 = max(h // 2, 1), max(w // 2, 1)
        if h > 1:
            a = 0.5 * (a[0:2 * h2:2] + a[1:2 * h2:2])
        if w > 1:
            a = 0.5 * (a[:, 0:2 * w2:2] + a[:, 1:2 * w2:2])
        levels.append(a)
    return levels


def sample_texture(tex: Texture2D, st: np.ndarray, lod: float = 0.0) -> np.ndarray:
    """``texture(sampler2D, st)`` of a :class:`Texture2D` by GL's rules, (..., C) float64.

    ``lod`` is the level of detail the GPU would compute from the screen-space
    derivatives (log2 of texels per pixel); it matters for ``"mipmap"`` only,
    which uses linear magnification for ``lod ≤ 0`` and, above, blends the
    two nearest levels of a box-filtered chain (GL_LINEAR_MIPMAP_LINEAR).
    """
    gl_rows = tex.image[::-1]               # row 0 = t near 0 = bottom of the picture
    wraps = (tex.wrap_s, tex.wrap_t)
    if tex.filter != "mipmap" or lod <= 0.0:
        return sample_grid(gl_rows, st, wraps, "nearest" if tex.filter == "nearest" else "linear")
    base = gl_rows.astype(np.float64) / 255.0 if gl_rows.dtype == np.uint8 else gl_rows.astype(np.float64)
    levels = mipmap_chain(base)
    lod = min(float(lod), len(levels) - 1)
    lo = int(np.floor(lod))
    hi = min(lo + 1, len(levels) - 1)
    f = lod - lo
    a = sample_grid(levels[lo], st, wraps, "linear")
    if f == 0.0 or hi == lo:
        return a
    return (1.0 - f) * a + f * sample_grid(levels[hi], st, wraps, "linear")


def sample_volume(volume: np.ndarray | Texture3D, p: np.ndarray, wrap: str | Sequence[str] = "repeat",
                  filter: str = "linear") -> np.ndarray:
    """``texture(sampler3D, p)`` by GL's rules: trilinear with texel centres at (i + ½)/N.

    ``volume`` is (D, H, W[, C]) in GL order or a :class:`Texture3D` (its own
    wrap and filter then apply). Returns (...,) for one channel, else (..., C).
    """
    if isinstance(volume, Texture3D):
        wraps, filter, texels = (volume.wrap_s, volume.wrap_t, volume.wrap_r), volume.filter, volume.volume
    else:
        texels = np.asarray(volume)
        if texels.ndim == 3:
            texels = texels[..., None]
        wraps = (wrap,) * 3 if isinstance(wrap, str) else tuple(wrap)
    if filter == "mipmap":
        filter = "linear"
    out = sample_grid(texels, p, wraps, filter)
    return out[..., 0] if out.shape[-1] == 1 else out

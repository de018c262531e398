"""Normal maps for bump mapping (section 8.4): tangent-space normals from a height field.

Tangent space here is OpenGL's (the "+Y up" normal maps): x along +s (to the
right in the image), y along +t (towards the image's first row, since t = 0
is the bottom row once uploaded), z out of the surface. For a height field
``h`` sampled one texel apart and a ``strength`` (height units per texel), the
surface ``z = strength · h(x, y)`` has the unit normal

    n = normalize(−strength · ∂h/∂x, −strength · ∂h/∂y, 1)

with the derivatives taken by central differences. Encoded normals are
``rgb = (n + 1) / 2`` in 8 bits, what a fragment shader decodes as
``normalize(texture(normal_map, st).rgb * 2.0 - 1.0)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ImageError, ParameterError
from .noise import noise_texture2d
from .texture import normalize_wrap


def _height(height) -> np.ndarray:
    h = np.asarray(height)
    if h.ndim == 3 and h.shape[2] == 1:
        h = h[..., 0]
    if h.ndim != 2 or min(h.shape) < 2:
        raise ImageError(f"height field must be (H, W) with H, W ≥ 2, got shape {h.shape}")
    if h.dtype == np.uint8:
        return h.astype(np.float64) / 255.0
    if not np.issubdtype(h.dtype, np.number):
        raise ImageError(f"height field must be numeric, got {h.dtype}")
    h = h.astype(np.float64)
    if not np.all(np.isfinite(h)):
        raise ImageError("height field contains NaN or infinity")
    return h


def height_gradient(height: ArrayLike, wrap: str = "repeat") -> tuple[np.ndarray, np.ndarray]:
    """Central-difference ∂h/∂x (to the right) and ∂h/∂y (up, towards row 0), per texel.

    ``"repeat"`` wraps around the borders (tiling maps); ``"clamp"`` uses
    one-sided differences at the borders.
    """
    h = _height(height)
    wrap = normalize_wrap(wrap, "normal map wrap")
    if wrap == "repeat":
        dx = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) / 2.0
        d_row = (np.roll(h, -1, axis=0) - np.roll(h, 1, axis=0)) / 2.0
    elif wrap == "clamp":
        d_row, dx = np.gradient(h)
    else:
        raise ParameterError("normal map wrap 'mirror': expected repeat or clamp")
    return dx, -d_row   # rows go down the image, y goes up


def normal_map_from_height(height: ArrayLike, strength: float = 1.0, wrap: str = "repeat",
                           encode: bool = True) -> np.ndarray:
    """Tangent-space normal map (H, W, 3) from a height field (H, W), first row = top.

    ``encode=True`` gives uint8 RGB ``(n + 1)/2 · 255``; ``False`` the float32 unit normals.
    """
    try:
        k = float(strength)
    except (TypeError, ValueError):
        raise ParameterError(f"normal map strength {strength!r}: expected a number") from None
    if not np.isfinite(k):
        raise ParameterError(f"normal map strength {strength!r}: expected a finite number")
    dx, dy = height_gradient(height, wrap)
    n = np.stack([-k * dx, -k * dy, np.ones_like(dx)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    if not encode:
        return n.astype(np.float32)
    return encode_normals(n)


def encode_normals(normals: np.ndarray) -> np.ndarray:
    """Unit normals (..., 3) in [−1, 1] to uint8 RGB ``round((n + 1)/2 · 255)``."""
    n = np.asarray(normals, dtype=np.float64)
    return np.round(np.clip((n + 1.0) * 0.5, 0.0, 1.0) * 255.0).astype(np.uint8)


def decode_normal_map(rgb: ArrayLike) -> np.ndarray:
    """uint8 (or [0, 1] float) RGB normal map to float32 unit normals (..., 3)."""
    a = np.asarray(rgb)
    if a.ndim < 1 or a.shape[-1] < 3:
        raise ImageError(f"normal map must have 3 channels, got shape {a.shape}")
    a = a[..., :3]
    v = a.astype(np.float64) / 255.0 if a.dtype == np.uint8 else a.astype(np.float64)
    n = v * 2.0 - 1.0
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    return (n / np.where(length == 0, 1.0, length)).astype(np.float32)


def noise_normal_map(size: int = 128, seed: int = 0, scale: float = 8.0, octaves: int = 3,
                     strength: float = 8.0) -> np.ndarray:
    """A tileable uint8 normal map of fBm bumps (Figure 8.6's rippled plane), (size, size, 3)."""
    h = noise_texture2d(size, seed=seed, scale=scale, octaves=octaves, tileable=True)
    return normal_map_from_height(h, strength=strength, wrap="repeat")

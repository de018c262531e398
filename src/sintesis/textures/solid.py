"""Solid textures from a 3D noise texture (section 8.3, Figures 8.3 and 8.4): wood and marble.

The book reads the noise volume with the object-space point and two scale
factors::

    vec4 valor = texture(madera, coordVertice * S1) * S2;

S1 is the frequency (how many noise volumes fit in one object-space unit:
larger S1, finer detail) and S2 the amplitude (how strongly the noise
disturbs the pattern). These numpy functions are the references of
``shaders/common/solid_textures.glsl``: given the same volume they compute,
texel for texel, what the GLSL computes (the volume is read by
:func:`~sintesis.textures.sampling.sample_volume`, GL's trilinear rule with a
``"repeat"`` wrap), so a GL test can compare them within a few 8-bit levels.

- wood: rings around the object's y axis, ``r = |p.xz| · rings + S2 · n(p·S1)``,
  a triangle wave across each ring, dark at the ring boundaries, plus a
  fine grain stretched along y.
- marble: thin dark veins where ``sin(π (p.x · veins + S2 · T(p·S1)))`` crosses
  zero, with Perlin's turbulence T summed over 3 octaves of the same volume:
  the straight stripes ``sin(x)`` bent by turbulence, Perlin's marble.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ParameterError
from .noise import fbm
from .sampling import sample_volume

LIGHT_WOOD = (0.80, 0.56, 0.32)
DARK_WOOD = (0.42, 0.24, 0.10)
MARBLE_BASE = (0.93, 0.92, 0.88)
MARBLE_VEIN = (0.22, 0.24, 0.32)
#: Grain frequency relative to S1 across (x, y, z): long streaks along the trunk (y).
GRAIN_SCALE = (6.0, 0.75, 6.0)
TURBULENCE_OCTAVES = 3

NoiseSource = np.ndarray | Callable[[np.ndarray], np.ndarray] | None


def _noise_fn(noise: NoiseSource) -> Callable[[np.ndarray], np.ndarray]:
    """``q -> value in [0, 1]`` from a volume (sampled like GLSL), a callable, or the analytic default."""
    if noise is None:
        # The limit of noise_texture3d(scale=4, octaves=4, tileable): the same function, unsampled.
        return lambda q: np.clip(0.5 + 0.5 * fbm(q * 4.0, octaves=4, period=4), 0.0, 1.0)
    if callable(noise):
        return lambda q: np.asarray(noise(q), dtype=np.float64)
    vol = np.asarray(noise)
    if vol.ndim not in (3, 4):
        raise ParameterError(f"noise volume must be (D, H, W[, C]), got shape {vol.shape}")
    if vol.ndim == 4:
        vol = vol[..., :1]
    return lambda q: sample_volume(vol, q, "repeat", "linear")


def _p(p) -> np.ndarray:
    a = np.asarray(p, dtype=np.float64)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise ParameterError(f"solid texture points must have shape (..., 3), got {a.shape}")
    return a


def _mix(a, b, t) -> np.ndarray:
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    return a + (b - a) * np.asarray(t)[..., None]


def wood(p: ArrayLike, s1: float = 1.0, s2: float = 1.0, noise: NoiseSource = None, rings: float = 6.0,
         light: ArrayLike = LIGHT_WOOD, dark: ArrayLike = DARK_WOOD) -> np.ndarray:
    """Wood colour (..., 3) in [0, 1] at object-space points ``p`` (..., 3).

    ``rings`` rings per unit of distance from the y axis, displaced by
    ``s2 · noise(p · s1)``; ``noise`` is the volume the shader samples (GL
    order, ``"repeat"``), a function ``q -> [0, 1]`` or ``None`` for the
    analytic fBm the default volume stores.
    """
    p = _p(p)
    n = _noise_fn(noise)
    r = np.sqrt(p[..., 0] ** 2 + p[..., 2] ** 2) * rings + s2 * n(p * s1)
    tri = np.abs(2.0 * (r - np.floor(r)) - 1.0)         # 0 mid-ring, 1 at the boundary; continuous
    band = tri * tri * tri
    grain = n(p * s1 * np.asarray(GRAIN_SCALE))
    shade = 0.88 + 0.24 * (grain - 0.5)
    return np.clip(_mix(light, dark, band) * shade[..., None], 0.0, 1.0)


def turbulence_from(n: Callable[[np.ndarray], np.ndarray], q: np.ndarray,
                    octaves: int = TURBULENCE_OCTAVES) -> np.ndarray:
    """Σ 2⁻ᵒ |2·n(2ᵒ q) − 1| / Σ 2⁻ᵒ: turbulence from a [0, 1] noise source (the GLSL ``turbulence3``)."""
    total = np.zeros(q.shape[:-1])
    amp, norm = 1.0, 0.0
    for _ in range(octaves):
        total += amp * np.abs(2.0 * n(q) - 1.0)
        norm += amp
        q = q * 2.0
        amp *= 0.5
    return total / norm


def marble(p: ArrayLike, s1: float = 0.35, s2: float = 2.5, noise: NoiseSource = None, veins: float = 1.5,
           base: ArrayLike = MARBLE_BASE, vein: ArrayLike = MARBLE_VEIN) -> np.ndarray:
    """Marble colour (..., 3) in [0, 1] at object-space points ``p`` (..., 3).

    ``veins`` veins per unit along x, bent by ``s2 ·`` turbulence of
    ``noise(p · s1)``; a vein is where the sine crosses zero.
    """
    p = _p(p)
    n = _noise_fn(noise)
    t = turbulence_from(n, p * s1)
    k = 1.0 - np.abs(np.sin(np.pi * (p[..., 0] * veins + s2 * t)))
    k = k * k * k
    return np.clip(_mix(base, vein, k), 0.0, 1.0)


SOLID_TEXTURES = {"wood": wood, "marble": marble}

"""Gradient noise for 3D textures (section 8.3, Listing 8.4): improved Perlin noise in numpy.

The book asks for a noise function that "always gives the same output for the
same input and looks random", stored in a 3D texture the fragment shader
reads (``texture(madera, coordVertice * S1) * S2``). This is Perlin's
improved noise (2002): a permutation of 0…255 hashes each lattice point to
one of the 12 cube-edge gradients, the quintic fade ``6t⁵ − 15t⁴ + 10t³``
blends the eight corner contributions. The permutation comes from
``numpy.random.default_rng(seed)``, so a seed fixes the pattern everywhere.

Properties (tested): zero at every lattice point; with ``period`` it repeats
exactly (tileable, so a ``"repeat"`` 3D texture has no seams); over 10⁶
random points 3D values lie within about ±1 (measured ±1.0; the analytic bound
of these gradients is a little larger and is never reached in practice); 2D
noise uses eight unit gradients and is scaled by √2 to the same ±1.

Two evaluators compute the same function:

- :func:`perlin`, :func:`fbm`, :func:`turbulence` at arbitrary points (..., 2|3),
  vectorised over points;
- :func:`noise_texture3d` / :func:`noise_texture2d` on the texel centres of a
  grid, exploiting that the noise is separable per lattice cell: along each
  axis the fade weights form a 2-band matrix, so the volume is three matrix
  products per octave instead of eight gathers per texel (see
  ``benchmarks/bench_noise.py``). Volumes are cached on disk under
  ``$SINTESIS_CACHE`` (default ``~/.cache/sintesis``).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from functools import lru_cache
from pathlib import Path
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .._atomic import atomic_path
from ..errors import OutputError, ParameterError

#: Bump when the generated values change, so old cached volumes are not reused.
NOISE_VERSION = 1
MAX_SIZE_3D = 512
MAX_SIZE_2D = 8192
MAX_OCTAVES = 12
KINDS = ("fbm", "turbulence")


def _grad3_table() -> np.ndarray:
    # Perlin's grad(): h < 8 ? x : y, h < 4 ? y : (h == 12 || h == 14 ? x : z), signs from bits 0 and 1.
    g = np.zeros((16, 3), np.float64)
    for h in range(16):
        u = 0 if h < 8 else 1
        v = 1 if h < 4 else (0 if h in (12, 14) else 2)
        g[h, u] += -1.0 if h & 1 else 1.0
        g[h, v] += -1.0 if h & 2 else 1.0
    return g


GRAD3 = _grad3_table()
GRAD2 = np.stack([np.cos(np.arange(8) * np.pi / 4), np.sin(np.arange(8) * np.pi / 4)], axis=1)
SCALE2 = math.sqrt(2.0)  # 2D unit gradients peak at √2/2 at a cell centre


@lru_cache(maxsize=64)
def permutations(seed: int, count: int = 1) -> tuple[np.ndarray, ...]:
    """``count`` permutations of 0…255 (doubled to 512 entries) drawn from ``default_rng(seed)``.

    Octave ``o`` of :func:`fbm` uses the ``o``-th, so octaves are uncorrelated.
    """
    seed = _seed(seed)
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        p = rng.permutation(256).astype(np.int64)
        p2 = np.concatenate([p, p])
        p2.setflags(write=False)
        out.append(p2)
    return tuple(out)


def _seed(seed) -> int:
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"noise seed {seed!r}: expected a non-negative integer")
    return int(seed)


def fade(t: np.ndarray) -> np.ndarray:
    """Perlin's quintic 6t⁵ − 15t⁴ + 10t³ (zero first and second derivatives at 0 and 1)."""
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def _periods(period, dim: int) -> tuple[int | None, ...]:
    if period is None:
        return (None,) * dim
    ps = (period,) * dim if np.isscalar(period) else tuple(period)
    if len(ps) != dim:
        raise ParameterError(f"noise period {period!r}: expected one integer or {dim} of them")
    out = []
    for p in ps:
        if p is None:
            out.append(None)
            continue
        if float(p) != int(p) or int(p) < 1:
            raise ParameterError(f"noise period {p!r}: expected a positive integer number of lattice cells")
        out.append(int(p))
    return tuple(out)


def _lattice(i: np.ndarray, period: int | None) -> np.ndarray:
    """Lattice index → 0…255 for the permutation, wrapping at ``period`` first (tileable noise)."""
    if period is not None:
        i = np.mod(i, period)
    return np.bitwise_and(i, 255)


def _hash3(perm: np.ndarray, X, Y, Z) -> np.ndarray:
    return perm[perm[perm[X] + Y] + Z] & 15


def _hash2(perm: np.ndarray, X, Y) -> np.ndarray:
    return perm[perm[X] + Y] & 7


def _points(points, what: str = "noise") -> np.ndarray:
    p = np.asarray(points, dtype=np.float64)
    if p.ndim < 1 or p.shape[-1] not in (2, 3):
        raise ParameterError(f"{what}: points must have shape (..., 2) or (..., 3), got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ParameterError(f"{what}: points contain NaN or infinity")
    return p


def _perlin_points(p: np.ndarray, perm: np.ndarray, periods) -> np.ndarray:
    dim = p.shape[-1]
    cell = np.floor(p)
    f = p - cell
    cell = cell.astype(np.int64)
    u = fade(f)
    out = np.zeros(p.shape[:-1])
    for corner in range(1 << dim):
        bits = [(corner >> d) & 1 for d in range(dim)]
        idx = [_lattice(cell[..., d] + bits[d], periods[d]) for d in range(dim)]
        w = np.ones(p.shape[:-1])
        for d in range(dim):
            w = w * (u[..., d] if bits[d] else 1.0 - u[..., d])
        if dim == 3:
            g = GRAD3[_hash3(perm, *idx)]
        else:
            g = GRAD2[_hash2(perm, *idx)]
        dot = sum(g[..., d] * (f[..., d] - bits[d]) for d in range(dim))
        out += w * dot
    return out * SCALE2 if dim == 2 else out


def perlin(points: ArrayLike, seed: int = 0, period: int | Sequence[int] | None = None) -> np.ndarray:
    """Improved Perlin gradient noise at ``points`` (..., 2) or (..., 3); values within about ±1.

    ``period`` (lattice cells, one or per axis) makes the noise repeat:
    ``perlin(p + period) == perlin(p)``.
    """
    p = _points(points, "perlin")
    return _perlin_points(p, permutations(_seed(seed), 1)[0], _periods(period, p.shape[-1]))


def _octaves(octaves, lacunarity, gain, period, what):
    if isinstance(octaves, bool) or not isinstance(octaves, (int, np.integer)) or not 1 <= octaves <= MAX_OCTAVES:
        raise ParameterError(f"{what}: octaves {octaves!r}: expected an integer 1…{MAX_OCTAVES}")
    for name, v in (("lacunarity", lacunarity), ("gain", gain)):
        if not np.isfinite(v) or v <= 0:
            raise ParameterError(f"{what}: {name} {v!r}: expected a positive number")
    if period is not None and float(lacunarity) != int(lacunarity):
        raise ParameterError(f"{what}: tileable noise needs an integer lacunarity, got {lacunarity!r}")
    amps = [float(gain) ** o for o in range(int(octaves))]
    return int(octaves), amps, sum(amps)


def _octave_period(periods, lacunarity, o):
    return tuple(None if q is None else int(q * int(lacunarity) ** o) for q in periods)


def fbm(points: ArrayLike, seed: int = 0, octaves: int = 4, lacunarity: float = 2.0, gain: float = 0.5,
        period: int | Sequence[int] | None = None) -> np.ndarray:
    """Fractal sum ``Σ gainᵒ · noise(lacunarityᵒ · p) / Σ gainᵒ``, within about ±1.

    Octave ``o`` uses its own permutation (see :func:`permutations`); with
    ``period`` octave ``o`` repeats every ``period · lacunarityᵒ`` of its own
    cells, i.e. every ``period`` in ``p`` like the first.
    """
    p = _points(points, "fbm")
    n, amps, total = _octaves(octaves, lacunarity, gain, period, "fbm")
    perms = permutations(_seed(seed), n)
    periods = _periods(period, p.shape[-1])
    out = np.zeros(p.shape[:-1])
    for o in range(n):
        out += amps[o] * _perlin_points(p * lacunarity ** o, perms[o], _octave_period(periods, lacunarity, o))
    return out / total


def turbulence(points: ArrayLike, seed: int = 0, octaves: int = 4, lacunarity: float = 2.0, gain: float = 0.5,
               period: int | Sequence[int] | None = None) -> np.ndarray:
    """Perlin's turbulence ``Σ gainᵒ · |noise(lacunarityᵒ · p)| / Σ gainᵒ``, in [0, about 1]."""
    p = _points(points, "turbulence")
    n, amps, total = _octaves(octaves, lacunarity, gain, period, "turbulence")
    perms = permutations(_seed(seed), n)
    periods = _periods(period, p.shape[-1])
    out = np.zeros(p.shape[:-1])
    for o in range(n):
        out += amps[o] * np.abs(_perlin_points(p * lacunarity ** o, perms[o], _octave_period(periods, lacunarity, o)))
    return out / total


# --- grids of texel centres: separable evaluation ---------------------------------------------

def _axis_bands(n: int, freq: float) -> tuple[np.ndarray, np.ndarray, int, np.ndarray]:
    """Fade weights Φ and weighted offsets Ψ along one axis, both (n, L), 2 non-zeros per row.

    For texel centre x_i = (i + ½)/n · freq in cell c_i with fraction f_i:
    Φ[i, c_i] = 1 − fade(f_i), Φ[i, c_i+1] = fade(f_i); Ψ = Φ · (x_i − lattice index).
    The noise at (x_i, y_j, z_k) is then Σ over lattice points of
    Gx·Ψx·Φy·Φz + Gy·Φx·Ψy·Φz + Gz·Φx·Φy·Ψz. Also returns L (lattice points) and the cells c.
    """
    x = (np.arange(n, dtype=np.float64) + 0.5) / n * freq
    c = np.floor(x).astype(np.int64)
    f = x - c
    u = fade(f)
    L = int(c.max()) + 2
    phi = np.zeros((n, L))
    psi = np.zeros((n, L))
    rows = np.arange(n)
    phi[rows, c] = 1.0 - u
    phi[rows, c + 1] = u
    psi[rows, c] = (1.0 - u) * f
    psi[rows, c + 1] = u * (f - 1.0)
    return phi.astype(np.float32), psi.astype(np.float32), L, c


Octave = tuple  # (frequency, permutation, period or None, weight)


def _grid3(n: int, octaves: Sequence[Octave], block: int = 32) -> np.ndarray:
    """Σ weight · noise over ``octaves`` at the texel centres of an n³ grid, [k, j, i] order.

    Per block of z slices and per octave: the z step (a 2-band matrix against
    the lattice slab's gradients), then y, then all octaves' x steps at once
    as one matrix product, so the n³ output is written once.
    """
    bands = []
    for freq, perm, period, weight in octaves:
        phi, psi, L, c = _axis_bands(n, freq)
        right = np.concatenate([psi.T, phi.T], axis=0) * np.float32(weight)   # (2L, n): [Gx-term | Gy,Gz-terms]
        bands.append((phi, psi, L, c, _lattice(np.arange(L), period), perm, right))
    right = np.concatenate([b[-1] for b in bands], axis=0)
    g_table = GRAD3.astype(np.float32)
    out = np.empty((n, n, n), np.float32)
    for k0 in range(0, n, block):
        k1 = min(n, k0 + block)
        lefts = []
        for phi, psi, L, c, lat, perm, _ in bands:
            z0, z1 = int(c[k0]), int(c[k1 - 1]) + 2
            # Gradients of the lattice slab this block of z needs: (nz, L, L, 3) as [z, y, x].
            g = g_table[_hash3(perm, lat[None, None, :], lat[None, :, None], lat[z0:z1, None, None])]
            fz, sz = phi[k0:k1, z0:z1], psi[k0:k1, z0:z1]   # (b, nz)
            t1x = np.tensordot(fz, g[..., 0], axes=(1, 0))   # (b, L, L) [k, y, x]
            t1y = np.tensordot(fz, g[..., 1], axes=(1, 0))
            t1z = np.tensordot(sz, g[..., 2], axes=(1, 0))
            t2x = np.matmul(phi, t1x)                      # (b, n, L) [k, j, x]
            t2yz = np.matmul(psi, t1y) + np.matmul(phi, t1z)
            lefts += [t2x, t2yz]
        left = np.concatenate(lefts, axis=2).reshape((k1 - k0) * n, -1)
        out[k0:k1] = (left @ right).reshape(k1 - k0, n, n)
    return out


def _grid2(n: int, octaves: Sequence[Octave]) -> np.ndarray:
    """The 2D counterpart of :func:`_grid3`: (n, n) in [j, i] order (row 0 at t ≈ 0)."""
    lefts, rights = [], []
    for freq, perm, period, weight in octaves:
        phi, psi, L, _ = _axis_bands(n, freq)
        lat = _lattice(np.arange(L), period)
        g = GRAD2.astype(np.float32)[_hash2(perm, lat[None, :], lat[:, None])]   # (L, L, 2) [y, x]
        lefts.append(np.concatenate([phi @ g[..., 0], psi @ g[..., 1]], axis=1))  # (n, 2L) [j, ·]
        rights.append(np.concatenate([psi.T, phi.T], axis=0) * np.float32(weight * SCALE2))
    return np.concatenate(lefts, axis=1) @ np.concatenate(rights, axis=0)


def _check_grid(size, scale, octaves, lacunarity, gain, tileable, kind, limit, what):
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or not 2 <= size <= limit:
        raise ParameterError(f"{what}: size {size!r}: expected an integer 2…{limit}")
    try:
        scale = float(scale)
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: scale {scale!r}: expected a positive number of lattice cells") from None
    if not np.isfinite(scale) or scale <= 0:
        raise ParameterError(f"{what}: scale {scale!r}: expected a positive number of lattice cells")
    if tileable and scale != int(scale):
        raise ParameterError(f"{what}: a tileable volume needs a whole number of lattice cells, got scale={scale}")
    if kind not in KINDS:
        raise ParameterError(f"{what}: kind {kind!r}: expected one of {', '.join(KINDS)}")
    n, amps, total = _octaves(octaves, lacunarity, gain, int(scale) if tileable else None, what)
    top = scale * float(lacunarity) ** (n - 1)
    if top > size:
        # Past one lattice cell per texel an octave only aliases, and its lattice would outgrow the volume.
        raise ParameterError(f"{what}: the top octave has {top:g} lattice cells across {size} texels; "
                             f"keep scale·lacunarity^(octaves−1) ≤ size (fewer octaves or a smaller scale)")
    return int(size), scale, n, amps, total


def _grid_sum(grid_fn, size, seed, scale, n, amps, total, lacunarity, tileable, kind):
    perms = permutations(_seed(seed), n)
    octaves = []
    for o in range(n):
        freq = scale * lacunarity ** o
        octaves.append((freq, perms[o], int(round(freq)) if tileable else None, amps[o] / total))
    if kind == "fbm":
        out = grid_fn(size, octaves)          # a linear sum: all octaves in one pass
        out *= np.float32(0.5)
        out += np.float32(0.5)
    else:                                     # |noise| per octave, so one pass each
        out = None
        for freq, perm, period, weight in octaves:
            v = np.abs(grid_fn(size, [(freq, perm, period, 1.0)]))
            v *= np.float32(weight)
            out = v if out is None else out.__iadd__(v)
    np.clip(out, 0.0, 1.0, out=out)
    return out


def cache_dir() -> Path:
    """Where generated volumes are kept: ``$SINTESIS_CACHE`` or ``~/.cache/sintesis``."""
    return Path(os.environ.get("SINTESIS_CACHE") or Path.home() / ".cache" / "sintesis")


def _cache_file(kind: str, params: dict) -> Path:
    text = json.dumps({"v": NOISE_VERSION, **params}, sort_keys=True)
    digest = hashlib.sha256(text.encode()).hexdigest()[:20]
    return cache_dir() / "noise" / f"{kind}-{params['size']}-{digest}.npy"


def _load_cached(path: Path, shape: tuple) -> np.ndarray | None:
    try:
        a = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError):
        return None
    if a.shape != shape or a.dtype != np.float32:
        return None
    return a


def _store_cached(path: Path, a: np.ndarray) -> None:
    try:
        with atomic_path(path) as tmp:
            with open(tmp, "wb") as fh:
                np.save(fh, a, allow_pickle=False)
    except (OSError, OutputError):
        pass  # a cache that cannot be written only costs time


def noise_texture3d(size: int, seed: int = 0, scale: float = 4.0, octaves: int = 4, tileable: bool = True,
                    kind: str = "fbm", lacunarity: float = 2.0, gain: float = 0.5,
                    cache: bool = True) -> np.ndarray:
    """A (size, size, size) float32 noise volume in [0, 1], GL memory order ``[r, t, s]``.

    Texel (i, j, k) holds the noise at its centre ``p = ((i, j, k) + ½) / size · scale``,
    so ``scale`` is the number of lattice cells across the volume (the book's
    S1 then says how many volumes fit in a unit of object space). ``"fbm"``
    maps the octave sum from ±1 to [0, 1] (``0.5 + 0.5·v``); ``"turbulence"``
    is already in [0, 1]. ``tileable`` (integer ``scale``) makes the volume
    repeat seamlessly under a ``"repeat"`` wrap. The top octave may have at
    most one lattice cell per texel (``scale · lacunarity^(octaves−1) ≤ size``;
    finer octaves would only alias), and ``size ≤ 512``; both are checked
    before anything is allocated. Cached on disk (see :func:`cache_dir`),
    written atomically, unless ``cache=False``.
    """
    size, scale, n, amps, total = _check_grid(size, scale, octaves, lacunarity, gain, tileable, kind,
                                              MAX_SIZE_3D, "noise_texture3d")
    params = dict(size=size, seed=_seed(seed), scale=scale, octaves=n, tileable=bool(tileable), kind=kind,
                  lacunarity=float(lacunarity), gain=float(gain))
    path = _cache_file("noise3d", params) if cache else None
    if path is not None and path.is_file():
        a = _load_cached(path, (size,) * 3)
        if a is not None:
            return a
    a = _grid_sum(_grid3, size, seed, scale, n, amps, total, float(lacunarity), tileable, kind)
    if path is not None:
        _store_cached(path, a)
    return a


def noise_texture2d(size: int, seed: int = 0, scale: float = 4.0, octaves: int = 4, tileable: bool = True,
                    kind: str = "fbm", lacunarity: float = 2.0, gain: float = 0.5) -> np.ndarray:
    """A (size, size) float32 noise image in [0, 1], first row = top, like every image here.

    Pixel (row r, column i) holds the noise at ``(s, t) · scale`` with
    ``s = (i + ½)/size``, ``t = 1 − (r + ½)/size``, so ``Texture2D`` of it,
    uploaded, samples ``noise(st · scale)``. The 2D counterpart of
    :func:`noise_texture3d` (height fields for bump maps, particle
    turbulence); not cached, it is cheap.
    """
    size, scale, n, amps, total = _check_grid(size, scale, octaves, lacunarity, gain, tileable, kind,
                                              MAX_SIZE_2D, "noise_texture2d")
    grid = _grid_sum(_grid2, size, seed, scale, n, amps, total, float(lacunarity), tileable, kind)
    return np.ascontiguousarray(grid[::-1])   # the grid's row 0 is t ≈ 0, the bottom of the image


def texel_centres(size: int, scale: float, dim: int = 3) -> np.ndarray:
    """Lattice-space points where the grid evaluators sample: (size,)*dim + (dim,), GL order.

    Element ``[k, j, i]`` (3D) is ``((i, j, k) + ½) / size · scale`` in (s, t, r) order.
    """
    x = (np.arange(size) + 0.5) / size * scale
    axes = np.meshgrid(*([x] * dim), indexing="ij")   # axes[0] varies along array axis 0 (the last coordinate)
    return np.stack(axes[::-1], axis=-1)

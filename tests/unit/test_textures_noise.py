"""Improved Perlin noise, fBm, turbulence and the 3D noise texture of Listing 8.4."""

import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.textures import fbm, noise_texture2d, noise_texture3d, perlin, turbulence
from sintesis.textures import noise as N


def _perlin_scalar(x, y, z, perm):
    """Ken Perlin's 2002 reference ImprovedNoise.noise(), transcribed line by line (scalar)."""
    def fade(t):
        return t * t * t * (t * (t * 6 - 15) + 10)

    def lerp(t, a, b):
        return a + t * (b - a)

    def grad(h, x, y, z):
        h &= 15
        u = x if h < 8 else y
        v = y if h < 4 else (x if h in (12, 14) else z)
        return (u if h & 1 == 0 else -u) + (v if h & 2 == 0 else -v)

    X, Y, Z = int(np.floor(x)) & 255, int(np.floor(y)) & 255, int(np.floor(z)) & 255
    x, y, z = x - np.floor(x), y - np.floor(y), z - np.floor(z)
    u, v, w = fade(x), fade(y), fade(z)
    p = perm
    A = p[X] + Y; AA = p[A] + Z; AB = p[A + 1] + Z
    B = p[X + 1] + Y; BA = p[B] + Z; BB = p[B + 1] + Z
    return lerp(w, lerp(v, lerp(u, grad(p[AA], x, y, z), grad(p[BA], x - 1, y, z)),
                        lerp(u, grad(p[AB], x, y - 1, z), grad(p[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p[AA + 1], x, y, z - 1), grad(p[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(p[AB + 1], x, y - 1, z - 1), grad(p[BB + 1], x - 1, y - 1, z - 1))))


def test_matches_perlins_reference_implementation():
    perm = N.permutations(5, 1)[0]
    rng = np.random.default_rng(0)
    pts = rng.uniform(-20, 20, (200, 3))
    ref = np.array([_perlin_scalar(*p, perm) for p in pts])
    np.testing.assert_allclose(perlin(pts, seed=5), ref, atol=1e-12)


def test_permutation_is_a_seeded_numpy_permutation():
    p = N.permutations(42, 1)[0]
    assert np.array_equal(p[:256], np.random.default_rng(42).permutation(256))
    assert np.array_equal(p[256:], p[:256])


def test_deterministic_for_a_seed_and_different_across_seeds():
    pts = np.random.default_rng(1).uniform(-5, 5, (1000, 3))
    a, b, c = perlin(pts, seed=3), perlin(pts, seed=3), perlin(pts, seed=4)
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)
    v1 = noise_texture3d(16, seed=3, scale=4, octaves=2, cache=False)
    v2 = noise_texture3d(16, seed=3, scale=4, octaves=2, cache=False)
    v3 = noise_texture3d(16, seed=4, scale=4, octaves=2, cache=False)
    assert np.array_equal(v1, v2) and not np.allclose(v1, v3)


@pytest.mark.parametrize("dim", [2, 3])
def test_zero_at_lattice_points(dim):
    pts = np.random.default_rng(2).integers(-300, 300, (500, dim)).astype(np.float64)
    assert np.all(perlin(pts, seed=9) == 0.0)
    assert np.all(perlin(pts, seed=9, period=7) == 0.0)


@pytest.mark.parametrize("dim", [2, 3])
def test_range_on_a_million_samples(dim):
    pts = np.random.default_rng(dim).uniform(-100, 100, (1_000_000, dim))
    v = perlin(pts, seed=1)
    # measured: 3D within [−0.97, 1.00], 2D within [−1.00, 0.99]
    assert np.abs(v).max() <= 1.05
    assert np.abs(v).max() >= 0.9          # the scale is not shrunk either
    assert abs(v.mean()) < 0.01


@pytest.mark.parametrize("dim", [2, 3])
def test_tileable_with_a_period(dim):
    rng = np.random.default_rng(4)
    pts = rng.uniform(-10, 10, (2000, dim))
    period = (3, 5, 4)[:dim]
    v = perlin(pts, seed=2, period=period)
    np.testing.assert_allclose(perlin(pts + np.array(period), seed=2, period=period), v, atol=1e-9)
    f = fbm(pts, seed=2, octaves=3, period=period)
    np.testing.assert_allclose(fbm(pts + np.array(period), seed=2, octaves=3, period=period), f, atol=1e-9)
    # equal on opposite borders of the tile
    face = rng.uniform(0, 1, (200, dim)) * np.array(period)
    lo, hi = face.copy(), face.copy()
    lo[:, 0], hi[:, 0] = 0.0, period[0]
    np.testing.assert_allclose(fbm(lo, octaves=3, period=period), fbm(hi, octaves=3, period=period), atol=1e-12)


def test_fbm_and_turbulence_are_weighted_octave_sums():
    pts = np.random.default_rng(5).uniform(-4, 4, (300, 3))
    perms = N.permutations(6, 3)
    octs = [N._perlin_points(pts * 2.0 ** o, perms[o], (None,) * 3) for o in range(3)]
    w = np.array([1, 0.5, 0.25])
    np.testing.assert_allclose(fbm(pts, seed=6, octaves=3), sum(w[o] * octs[o] for o in range(3)) / w.sum())
    np.testing.assert_allclose(turbulence(pts, seed=6, octaves=3),
                               sum(w[o] * np.abs(octs[o]) for o in range(3)) / w.sum())
    np.testing.assert_allclose(fbm(pts, seed=6, octaves=1), perlin(pts, seed=6))


@pytest.mark.parametrize("kind", ["fbm", "turbulence"])
def test_grid_evaluation_equals_the_pointwise_noise(kind):
    n, scale = 20, 4
    vol = noise_texture3d(n, seed=8, scale=scale, octaves=3, kind=kind, cache=False)
    assert vol.shape == (n, n, n) and vol.dtype == np.float32
    pts = N.texel_centres(n, scale, 3)                 # [k, j, i] -> (s, t, r)
    fn = fbm if kind == "fbm" else turbulence
    ref = fn(pts, seed=8, octaves=3, period=scale)
    ref = 0.5 + 0.5 * ref if kind == "fbm" else ref
    np.testing.assert_allclose(vol, np.clip(ref, 0, 1), atol=2e-6)
    assert vol.min() >= 0.0 and vol.max() <= 1.0


def test_grid_2d_equals_the_pointwise_noise():
    img = noise_texture2d(24, seed=1, scale=3, octaves=2, tileable=False)
    pts = N.texel_centres(24, 3, 2)                    # row 0 at t ≈ 0; the image's first row is the top
    np.testing.assert_allclose(img[::-1], np.clip(0.5 + 0.5 * fbm(pts, seed=1, octaves=2), 0, 1), atol=2e-6)
    r, i = 2, 17                                       # pixel (row r, column i) is at s = (i+½)/24, t = 1 − (r+½)/24
    st = np.array([(i + 0.5) / 24, 1 - (r + 0.5) / 24]) * 3
    assert img[r, i] == pytest.approx(0.5 + 0.5 * fbm(st, seed=1, octaves=2), abs=1e-6)


def test_texture_axes_are_gl_memory_order():
    # volume[k, j, i] is the noise at texel (s=i, t=j, r=k)
    vol = noise_texture3d(8, seed=0, scale=2, octaves=1, cache=False)
    i, j, k = 1, 4, 6
    p = (np.array([i, j, k]) + 0.5) / 8 * 2
    assert vol[k, j, i] == pytest.approx(0.5 + 0.5 * perlin(p, seed=0, period=2), abs=1e-6)


def test_tileable_volume_has_no_seam():
    vol = noise_texture3d(32, seed=2, scale=4, octaves=3, cache=False)
    interior = np.abs(np.diff(vol, axis=2)).max()
    seam = np.abs(vol[:, :, 0] - vol[:, :, -1]).max()
    assert seam <= 1.2 * interior
    loose = noise_texture3d(32, seed=2, scale=4.5, octaves=1, tileable=False, cache=False)
    assert np.abs(loose[:, :, 0] - loose[:, :, -1]).max() > 2 * np.abs(np.diff(loose, axis=2)).max()


def test_volumes_are_cached_on_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("SINTESIS_CACHE", str(tmp_path))
    a = noise_texture3d(12, seed=1, scale=3, octaves=2)
    files = list((tmp_path / "noise").glob("*.npy"))
    assert len(files) == 1 and not list((tmp_path / "noise").glob(".*"))   # no temp file left behind

    def boom(*args, **kwargs):
        raise AssertionError("recomputed instead of read from the cache")
    monkeypatch.setattr(N, "_grid3", boom)
    assert np.array_equal(noise_texture3d(12, seed=1, scale=3, octaves=2), a)
    with pytest.raises(AssertionError):
        noise_texture3d(12, seed=2, scale=3, octaves=2)      # other parameters, other file
    monkeypatch.undo()
    monkeypatch.setenv("SINTESIS_CACHE", str(tmp_path))
    files[0].write_bytes(b"not an npy file")                 # a damaged cache entry is regenerated
    assert np.array_equal(noise_texture3d(12, seed=1, scale=3, octaves=2), a)


@pytest.mark.parametrize("kwargs, word", [
    (dict(size=0), "size"), (dict(size=513), "size"), (dict(size=2.5), "size"), (dict(size=True), "size"),
    (dict(size=8, scale=2.5), "whole number"), (dict(size=8, scale=-1), "scale"), (dict(size=8, scale="x"), "scale"),
    (dict(size=8, octaves=0), "octaves"), (dict(size=8, octaves=13), "octaves"),
    (dict(size=8, kind="worley"), "kind"), (dict(size=32, seed=-1), "seed"), (dict(size=32, seed=1.5), "seed"),
    (dict(size=8, scale=4, octaves=3), "top octave"), (dict(size=8, lacunarity=2.5), "lacunarity"),
])
def test_bad_parameters_raise_one_line_errors(kwargs, word):
    with pytest.raises(ParameterError) as e:
        noise_texture3d(cache=False, **kwargs)
    assert word in str(e.value) and "\n" not in str(e.value)


def test_size_limit_is_checked_before_allocating(monkeypatch):
    def no_alloc(*a, **k):
        raise AssertionError("allocated before checking the size")
    monkeypatch.setattr(N, "_grid3", no_alloc)
    with pytest.raises(ParameterError):
        noise_texture3d(4096, cache=False)


@pytest.mark.parametrize("bad", [np.zeros((3, 4)), [[np.nan, 0, 0]], np.zeros(3)[None, :1]])
def test_bad_points(bad):
    with pytest.raises(ParameterError):
        perlin(bad)


def test_bad_period():
    with pytest.raises(ParameterError):
        perlin(np.zeros((1, 3)), period=2.5)
    with pytest.raises(ParameterError):
        perlin(np.zeros((1, 3)), period=(2, 3))

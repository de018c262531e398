"""Wood and marble (section 8.3): the roles of S1 and S2, and the formulas, with controlled noise."""

import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.textures import marble, noise_texture3d, sample_volume, wood
from sintesis.textures.solid import DARK_WOOD, LIGHT_WOOD, MARBLE_BASE, MARBLE_VEIN


def const(value):
    return lambda q: np.full(q.shape[:-1], value)


def test_wood_rings_from_the_distance_to_the_y_axis():
    rings, s2 = 6.0, 1.0
    # with constant noise 0.5 and grain 0.5: r = |p.xz|·rings + s2·0.5
    centre_of_ring = (1.0 - 0.5 * s2 + 0.5) / rings          # r = 1.5: fract = ½, mid-ring, light
    boundary = (2.0 - 0.5 * s2) / rings                         # r = 2: a ring boundary, dark
    for radius, colour in ((centre_of_ring, LIGHT_WOOD), (boundary, DARK_WOOD)):
        for angle in (0.0, 1.0, 2.5):
            p = [radius * np.cos(angle), 7.3, radius * np.sin(angle)]   # height along y does not matter
            assert wood(p, 1.0, s2, noise=const(0.5), rings=rings) == pytest.approx(np.array(colour) * 0.88)


def test_s1_scales_where_the_noise_is_read_and_s2_how_much_it_counts():
    seen = []

    def spy(q):
        seen.append(q.copy())
        return np.full(q.shape[:-1], 0.25)
    p = np.array([[0.2, -0.4, 0.6]])
    wood(p, s1=3.0, s2=1.0, noise=spy)
    assert np.allclose(seen[0], p * 3.0)                        # the book's texture(madera, p * S1)
    # S2 = 0: no noise in the rings at all
    a = wood(p, 1.0, 0.0, noise=const(0.1))
    b = wood(p, 1.0, 0.0, noise=const(0.9))
    grain_only = (0.88 + 0.24 * (0.1 - 0.5)) / (0.88 + 0.24 * (0.9 - 0.5))
    assert np.allclose(a / b, grain_only)
    # S2 shifts the rings by S2 · noise: noise 0.5 with S2 = 2 equals radius + 1/rings with S2 = 0 … mod 1
    q = np.array([[0.31, 0.0, 0.0]])
    assert np.allclose(wood(q, 1.0, 2.0, noise=const(0.5)), wood(q, 1.0, 0.0, noise=const(0.5)))


def test_marble_veins_where_the_sine_crosses_zero():
    # constant noise n: turbulence |2n − 1| = 0.4 for n = 0.7; a vein at p.x·veins + s2·0.4 ∈ ℤ
    s2, veins = 2.5, 1.5
    x_vein = (2.0 - s2 * 0.4) / veins
    assert marble([x_vein, 0.3, -0.2], 0.35, s2, noise=const(0.7), veins=veins) == pytest.approx(MARBLE_VEIN)
    x_mid = (2.5 - s2 * 0.4) / veins
    assert marble([x_mid, 0.0, 0.0], 0.35, s2, noise=const(0.7), veins=veins) == pytest.approx(MARBLE_BASE)


def test_volume_noise_is_sampled_like_the_shader():
    vol = noise_texture3d(16, seed=2, scale=2, octaves=2, cache=False)
    p = np.random.default_rng(0).uniform(-2, 2, (50, 3))
    seen = []

    def spy(q):
        seen.append(q)
        return sample_volume(vol, q, "repeat", "linear")
    assert np.allclose(wood(p, 0.7, 1.5, noise=vol), wood(p, 0.7, 1.5, noise=spy))
    assert np.allclose(marble(p, 0.7, 1.5, noise=vol), marble(p, 0.7, 1.5, noise=spy))


def test_default_noise_is_the_unsampled_volume_function():
    # with noise=None the functions read the analytic fBm that noise_texture3d(scale=4, octaves=4)
    # stores at its texel centres, so at a texel centre the two agree exactly
    from sintesis.textures.solid import _noise_fn
    vol = noise_texture3d(32, seed=0, scale=4, octaves=4, cache=False)
    ijk = np.array([[3, 9, 20], [30, 1, 7], [0, 31, 16]])
    centres = (ijk + 0.5) / 32                                   # (s, t, r)
    np.testing.assert_allclose(_noise_fn(None)(centres), vol[ijk[:, 2], ijk[:, 1], ijk[:, 0]], atol=1e-6)
    np.testing.assert_allclose(_noise_fn(None)(centres + 1.0), _noise_fn(None)(centres), atol=1e-9)  # tiles


def test_output_range_and_shape():
    p = np.random.default_rng(1).uniform(-3, 3, (4, 5, 3))
    for fn in (wood, marble):
        c = fn(p)
        assert c.shape == (4, 5, 3) and c.min() >= 0 and c.max() <= 1


def test_bad_points_and_volumes():
    with pytest.raises(ParameterError):
        wood(np.zeros((3, 2)))
    with pytest.raises(ParameterError):
        marble(np.zeros((1, 3)), noise=np.zeros((4, 4)))

"""The numpy reference of texture(): GL's wrap rules and filters, checked against scipy and the 3.3 spec's formulas."""

import numpy as np
import pytest
from scipy import ndimage

from sintesis.textures import (Texture2D, checkerboard, mipmap_chain, sample_grid, sample_texture, sample_volume,
                               wrap_index)

SCIPY_MODE = {"repeat": "grid-wrap", "clamp": "nearest", "mirror": "reflect"}


def test_wrap_index_sequences():
    i = np.arange(-5, 10)
    assert wrap_index(i, 4, "repeat").tolist() == [3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1]
    assert wrap_index(i, 4, "clamp").tolist() == [0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3, 3]
    #                -5 -4 -3 -2 -1  0  1  2  3  4  5  6  7  8  9
    assert wrap_index(i, 4, "mirror").tolist() == [3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1]


def _away_from_texel_edges(coords, sizes, eps=1e-3):
    u = coords * np.asarray(sizes)
    return np.all(np.abs(u - np.round(u)) > eps, axis=-1)


def _nearest_33(s, n, mode):
    # OpenGL 3.3's coordinate-level formulation: wrap s first, then pick the texel.
    if mode == "repeat":
        s = s - np.floor(s)
    elif mode == "mirror":
        f = s - np.floor(s)
        s = np.where(np.floor(s) % 2 == 0, f, 1.0 - f)
    return np.clip(np.floor(s * n), 0, n - 1).astype(int)


@pytest.mark.parametrize("ws, wt", [("repeat", "repeat"), ("clamp", "mirror"), ("mirror", "repeat"),
                                    ("clamp", "clamp"), ("mirror", "mirror")])
def test_linear_matches_scipy_map_coordinates(ws, wt):
    rng = np.random.default_rng(7)
    tex = rng.random((5, 7, 2))                     # GL order [t, s]
    st = rng.uniform(-2.5, 3.5, (400, 2))
    got = sample_grid(tex, st, (ws, wt), "linear")
    # scipy's coordinate i is the centre of texel i, so u − ½; its 'reflect' is GL's mirrored repeat.
    rows = st[:, 1] * 5 - 0.5
    cols = st[:, 0] * 7 - 0.5
    for c in range(2):
        if ws == wt:
            ref = ndimage.map_coordinates(tex[..., c], [rows, cols], order=1, mode=SCIPY_MODE[ws])
        else:  # scipy has one mode for all axes: pad one axis by GL's rule, then index.
            pad = 40
            idx_r = wrap_index(np.arange(-pad, 5 + pad), 5, wt)
            idx_c = wrap_index(np.arange(-pad, 7 + pad), 7, ws)
            big = tex[..., c][np.ix_(idx_r, idx_c)]
            ref = ndimage.map_coordinates(big, [rows + pad, cols + pad], order=1, mode="nearest")
        np.testing.assert_allclose(got[:, c], ref, atol=1e-12)


@pytest.mark.parametrize("mode", ["repeat", "clamp", "mirror"])
def test_nearest_matches_the_coordinate_level_rule(mode):
    rng = np.random.default_rng(3)
    tex = rng.random((6, 5, 1))
    st = rng.uniform(-3, 4, (2000, 2))
    st = st[_away_from_texel_edges(st, (5, 6))]
    got = sample_grid(tex, st, (mode, mode), "nearest")[:, 0]
    ref = tex[_nearest_33(st[:, 1], 6, mode), _nearest_33(st[:, 0], 5, mode), 0]
    assert np.array_equal(got, ref)


def test_sample_texture_puts_t0_at_the_bottom_row():
    img = np.zeros((4, 4, 3), np.uint8)
    img[0] = 255                                     # top row of the file
    tex = Texture2D(img, filter="nearest")
    assert np.allclose(sample_texture(tex, [[0.5, 0.9]]), 1.0)    # t near 1: the top row
    assert np.allclose(sample_texture(tex, [[0.5, 0.1]]), 0.0)


def test_uint8_is_normalised():
    tex = Texture2D(np.full((2, 2, 1), 51, np.uint8), filter="linear")
    assert np.allclose(sample_texture(tex, [[0.3, 0.7]]), 0.2)


def test_mipmap_chain_of_a_texel_checkerboard_is_its_mean():
    c = checkerboard(16, 16, colors=((230, 40, 20), (20, 90, 240))).astype(np.float64)
    levels = mipmap_chain(c)
    assert [lv.shape[0] for lv in levels] == [16, 8, 4, 2, 1]
    for lv in levels[1:]:
        assert np.allclose(lv, [125, 65, 130])
    tex = Texture2D(c.astype(np.uint8), filter="mipmap")
    assert np.allclose(sample_texture(tex, [[0.37, 0.61]], lod=1.7) * 255, [125, 65, 130])
    # at lod ≤ 0 "mipmap" magnifies linearly
    lin = Texture2D(c.astype(np.uint8), filter="linear")
    st = np.array([[0.37, 0.61]])
    assert np.allclose(sample_texture(tex, st, lod=-1.0), sample_texture(lin, st))


@pytest.mark.parametrize("mode", ["repeat", "clamp", "mirror"])
def test_trilinear_volume_matches_scipy(mode):
    rng = np.random.default_rng(11)
    vol = rng.random((4, 5, 6)).astype(np.float32)  # [r, t, s]
    p = rng.uniform(-1.5, 2.5, (300, 3))
    got = sample_volume(vol, p, mode)
    coords = [p[:, 2] * 4 - 0.5, p[:, 1] * 5 - 0.5, p[:, 0] * 6 - 0.5]
    ref = ndimage.map_coordinates(vol.astype(np.float64), coords, order=1, mode=SCIPY_MODE[mode])
    np.testing.assert_allclose(got, ref, atol=1e-6)


def test_sample_grid_rejects_mismatched_coordinates():
    from sintesis.errors import ParameterError
    with pytest.raises(ParameterError):
        sample_grid(np.zeros((2, 2, 1)), np.zeros((3, 3)), ("repeat", "repeat"))

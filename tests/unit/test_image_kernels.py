"""Convolution kernels of chapter 9 without GL: parsing, presets, taps, separability, borders."""

import numpy as np
import pytest
import scipy.ndimage as ndi

from sintesis.errors import ParameterError
from sintesis.passes.image.convolution import (PRESETS, as_kernel, centre, even_note, parse_kernel, separate,
                                               taps)
from sintesis.passes.image.core import wrap_indices


def test_table_9_1_presets():
    np.testing.assert_allclose(PRESETS["blur"], np.ones((3, 3)) / 9)
    np.testing.assert_array_equal(PRESETS["sharpen"], [[0, -1, 0], [-1, 5, -1], [0, -1, 0]])
    np.testing.assert_array_equal(PRESETS["edges"], [[0, 1, 0], [1, -4, 1], [0, 1, 0]])


def test_parse_kernel_rows_and_fractions():
    k = parse_kernel("0,-1,0;-1,5,-1;0,-1,0")
    np.testing.assert_array_equal(k, PRESETS["sharpen"])
    k = parse_kernel("1/16 2/16 1/16\n2/16 4/16 2/16\n1/16 2/16 1/16")
    np.testing.assert_allclose(k, np.outer([1, 2, 1], [1, 2, 1]) / 16)
    assert parse_kernel("1,2,3,4").shape == (1, 4)
    assert parse_kernel("1;2;3").shape == (3, 1)
    assert parse_kernel("1e-1, .5, -2.").tolist() == [[0.1, 0.5, -2.0]]


@pytest.mark.parametrize("text, message", [
    ("1,2;3", "rows differ in length"),
    ("1,x;3,4", "'x' is not a number"),
    ("", "empty"),
    ("1,2;3,4/0", "not a finite number"),
])
def test_parse_kernel_errors(text, message):
    with pytest.raises(ParameterError, match=message):
        parse_kernel(text)


def test_as_kernel_names_arrays_and_normalize():
    np.testing.assert_allclose(as_kernel("1,1;1,1", normalize=True), np.full((2, 2), 0.25))
    assert as_kernel([1, 2, 3]).shape == (1, 3)
    with pytest.raises(ParameterError, match="sum to 0"):
        as_kernel("edges", normalize=True)
    with pytest.raises(ParameterError, match="not a preset"):
        as_kernel("gaussian")
    with pytest.raises(ParameterError):
        as_kernel(np.zeros((2, 2, 2)))
    with pytest.raises(ParameterError, match="finite"):
        as_kernel([[1.0, np.nan]])


def _correlate_with_taps(img: np.ndarray, kernel: np.ndarray, mode: str) -> np.ndarray:
    """Sum of shifted copies, using the taps' offsets in texels (what the shader does)."""
    h, w = img.shape
    center_weight, offsets, weights = taps(kernel, (w, h))
    pad = max(kernel.shape)
    padded = np.pad(img, pad, mode={"nearest": "edge", "wrap": "wrap", "reflect": "symmetric"}[mode])
    out = center_weight * img
    for (ox, oy), wgt in zip(offsets, weights):
        dx, dy = int(round(ox * w)), int(round(oy * h))
        out += wgt * padded[pad + dy:pad + dy + h, pad + dx:pad + dx + w]
    return out


@pytest.mark.parametrize("shape", [(3, 3), (4, 4), (2, 5), (5, 2), (1, 4), (6, 3)])
def test_tap_offsets_follow_scipy_origin_zero(shape):
    rng = np.random.default_rng(1)
    img = rng.random((23, 37))
    k = rng.normal(size=shape)
    k.flat[0] = 0.0  # a dropped zero tap must not shift the others
    for mode in ("nearest", "wrap", "reflect"):
        np.testing.assert_allclose(_correlate_with_taps(img, k, mode), ndi.correlate(img, k, mode=mode),
                                   atol=1e-5)


def test_taps_are_texel_steps_and_skip_zeros():
    center_weight, offsets, weights = taps(PRESETS["sharpen"], (40, 20))
    assert center_weight == 5
    assert len(weights) == 4  # the four zero corners are dropped, the centre is read on its own
    assert set(map(tuple, np.round(offsets * [40, 20]).astype(int))) == {(1, 0), (-1, 0), (0, 1), (0, -1)}
    np.testing.assert_allclose(np.abs(offsets).max(axis=0), [1 / 40, 1 / 20])  # 1/width, not 1/(width-1)


def test_even_kernel_centre_and_note():
    assert centre((4, 4)) == (2, 2)
    assert centre((3, 2)) == (1, 1)
    assert even_note(np.ones((3, 3))) is None
    note = even_note(np.ones((4, 2)))
    assert "row 2, column 1" in note and "\n" not in note


def test_separate_finds_rank_one_kernels():
    rng = np.random.default_rng(2)
    col, row = rng.normal(size=7), rng.normal(size=3)
    k = np.outer(col, row)
    c, r = separate(k)
    np.testing.assert_allclose(np.outer(c, r), k, atol=1e-12)
    assert np.isclose(np.abs(r).sum(), 1.0)  # the row pass has unit gain
    assert separate(PRESETS["blur"]) is not None
    assert separate(PRESETS["sharpen"]) is None
    assert separate(PRESETS["edges"]) is None
    assert separate(np.ones((1, 5))) is None  # already one pass


@pytest.mark.parametrize("wrap, pad_mode", [("clamp", "edge"), ("repeat", "wrap"), ("mirror", "symmetric")])
def test_wrap_indices_match_numpy_pad(wrap, pad_mode):
    n = 7
    idx = wrap_indices(-10, n + 10, n, wrap)
    np.testing.assert_array_equal(idx, np.pad(np.arange(n), 10, mode=pad_mode))


def test_mirror_is_scipy_reflect_not_mirror():
    # GL's MIRRORED_REPEAT repeats the edge texel: d c b a | a b c d, scipy's 'reflect'.
    x = np.arange(5.0)
    shift = np.array([1.0, 0.0, 0.0])
    via_gl_rule = x[wrap_indices(-1, 4, 5, "mirror")]
    np.testing.assert_array_equal(ndi.correlate(x, shift, mode="reflect"), via_gl_rule)
    assert not np.array_equal(ndi.correlate(x, shift, mode="mirror"), via_gl_rule)

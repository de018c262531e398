"""Convolution (eq 9.1, Exercise 9.2), chains, tiles and post-processing textures against scipy.ndimage."""

import numpy as np
import pytest
import scipy.ndimage as ndi

from sintesis import imaging
from sintesis.errors import ParameterError
from sintesis.gl.context import get_context
from sintesis.passes.image.color import Blend
from sintesis.passes.image.convolution import Convolution
from sintesis.passes.image.core import upload

SCIPY_MODE = {"clamp": "nearest", "repeat": "wrap", "mirror": "reflect"}
RNG = np.random.default_rng(11)
KERNELS = {
    "blur": "blur",
    "sharpen": "sharpen",
    "edges": "edges",
    "3x4": RNG.normal(size=(3, 4)) / 4,
    "5x2": RNG.normal(size=(5, 2)) / 3,
    "4x4": RNG.random((4, 4)) / 8,
    "1x5": np.array([[1, -2, 3, -2, 1]]) / 3,
    "1x1": np.array([[1.5]]),
    "zero centre 2x3": np.array([[1, 0, -1], [2, 0, -2]]) / 3,
    "7x7 gaussian": np.outer(*(2 * [np.exp(-np.linspace(-2, 2, 7) ** 2)])) / np.exp(-np.linspace(-2, 2, 7) ** 2).sum() ** 2,
}


@pytest.fixture(scope="module")
def rgba():
    img = np.random.default_rng(5).integers(0, 256, (23, 37, 4), dtype=np.uint8)
    img[..., 3] = np.random.default_rng(6).integers(100, 256, (23, 37))
    return img


def reference(img: np.ndarray, kernel, wrap: str) -> np.ndarray:
    k = imaging.as_kernel(kernel)
    out = ndi.correlate(img[..., :3].astype(np.float64), k[:, :, None], mode=SCIPY_MODE[wrap])
    return np.clip(np.round(out), 0, 255)


@pytest.mark.parametrize("wrap", ["clamp", "repeat", "mirror"])
@pytest.mark.parametrize("name", list(KERNELS))
def test_convolution_matches_scipy_correlate(rgba, name, wrap):
    out = imaging.convolve(rgba, KERNELS[name], wrap=wrap)
    err = np.abs(out[..., :3].astype(np.int32) - reference(rgba, KERNELS[name], wrap))
    assert err.max() <= 1, f"max error {err.max()} levels"
    np.testing.assert_array_equal(out[..., 3], rgba[..., 3])  # opacity kept


def test_float_convolution_is_not_clamped(rgba):
    f = rgba.astype(np.float32) / 255
    out = imaging.convolve(f, "edges", wrap="mirror")
    ref = ndi.correlate(f[..., :3].astype(np.float64), imaging.PRESETS["edges"][:, :, None], mode="reflect")
    np.testing.assert_allclose(out[..., :3], ref, atol=2e-6)
    assert out.min() < 0 and out.dtype == np.float32


def test_normalize_and_kernel_strings(rgba):
    a = imaging.convolve(rgba, "1,2,1;2,4,2;1,2,1", normalize=True)
    b = imaging.convolve(rgba, np.outer([1, 2, 1], [1, 2, 1]) / 16)
    assert np.abs(a.astype(int) - b).max() <= 1


@pytest.mark.parametrize("wrap", ["clamp", "repeat", "mirror"])
def test_separable_path_equals_general_path(rgba, wrap):
    g = np.exp(-np.linspace(-2, 2, 5) ** 2)
    formats = set()
    for kernel in (np.outer(g, g) / g.sum() ** 2, np.outer([1, 2, 1], [-1, 0, 1]) / 4,
                   np.outer(np.linspace(0.2, 1, 7), [0.3, 0.9, 0.5]) / 5):
        sep = Convolution(kernel, wrap, separable=True)
        assert sep.uses_separable
        formats.add(sep.intermediate("f1"))
        one = imaging.convolve(rgba, kernel, wrap=wrap, separable=False)
        two = imaging.convolve(rgba, kernel, wrap=wrap, separable=True)
        assert np.abs(one.astype(int) - two).max() <= 1
        assert np.abs(two[..., :3].astype(int) - reference(rgba, kernel, wrap)).max() <= 1
    assert formats == {"f1", "f2", "f4"}  # 8-bit, half and full float intermediates all checked
    assert Convolution(np.ones((5, 5)) / 25).uses_separable      # chosen by itself when it saves taps
    assert not Convolution("blur").uses_separable                 # 9 taps: one pass is cheaper
    assert not Convolution("sharpen").uses_separable              # rank 2


@pytest.mark.parametrize("wrap", ["clamp", "repeat", "mirror"])
def test_tiles_with_halo_equal_the_whole_image(rgba, wrap):
    kernel = RNG.normal(size=(5, 4)) / 5
    whole = imaging.convolve(rgba, kernel, wrap=wrap)
    tiled = imaging.convolve(rgba, kernel, wrap=wrap, tile=12)  # interior tiles of 12 − 2·2 = 8 pixels
    np.testing.assert_array_equal(tiled, whole)


def test_tiles_for_chains_and_two_images(rgba):
    steps = ["grayscale", ("convolve", "edges", {"wrap": "repeat"}), ("brightness", 1.6), "convolve:blur:mirror"]
    np.testing.assert_array_equal(imaging.chain(rgba, steps, tile=9), imaging.chain(rgba, steps))
    other = rgba[::-1].copy()
    np.testing.assert_array_equal(imaging.blend(rgba, other, 0.33, tile=8), imaging.blend(rgba, other, 0.33))
    with pytest.raises(ParameterError, match="cannot be processed in tiles"):
        imaging.swirl(rgba, tile=16)
    with pytest.raises(ParameterError, match="too many for tiles"):
        imaging.convolve(rgba, np.ones((9, 9)), tile=8)


def test_chain_equals_effects_one_by_one(rgba):
    out = imaging.chain(rgba, ["grayscale", ("convolve", "edges"), ("brightness", 1.6)])
    step = imaging.brightness(imaging.convolve(imaging.grayscale(rgba), "edges"), 1.6)
    np.testing.assert_array_equal(out, step)
    out = imaging.chain(rgba, ["negative", "flip:horizontal", ("scale", 0.5), "convolve:sharpen:mirror"])
    step = imaging.convolve(imaging.scale(imaging.flip(imaging.negative(rgba), "horizontal"), 0.5), "sharpen",
                            wrap="mirror")
    assert out.shape == (12, 19, 4)
    np.testing.assert_array_equal(out, step)
    with pytest.raises(ParameterError, match="two images"):
        imaging.chain(rgba, [("negative",), Blend(0.5)])


def test_apply_post_on_a_texture(rgba):
    ctx = get_context()
    src = upload(ctx, rgba)
    src.filter = (ctx.LINEAR, ctx.LINEAR)
    try:
        out = imaging.apply_post(src, ["negative", ("convolve", "blur")])
        try:
            got = np.frombuffer(out.read(alignment=1), np.uint8).reshape(rgba.shape)
        finally:
            out.release()
        expected = imaging.convolve(imaging.negative(rgba), "blur")
        np.testing.assert_array_equal(got, expected)
        assert src.filter == (ctx.LINEAR, ctx.LINEAR)  # the caller's sampling is given back
    finally:
        src.release()
    np.testing.assert_array_equal(imaging.apply_post(rgba, ["negative"]), imaging.negative(rgba))

"""The CPU image backend (OpenCV) gives the GLSL passes' pixels: within one level on every effect, border
mode, channel count and dtype, equal on the book's presets; ``auto`` picks it on a software rasteriser."""

import numpy as np
import pytest
import scipy.ndimage as ndi

from sintesis import imaging
from sintesis.errors import ParameterError
from sintesis.gl import context
from sintesis.images import read_image, write_image
from sintesis.passes.image import chain as gl_chain
from sintesis.passes.image import cpu

pytest.importorskip("cv2")

RNG = np.random.default_rng(21)
WRAPS = ["clamp", "repeat", "mirror"]
SCIPY_MODE = {"clamp": "nearest", "repeat": "wrap", "mirror": "reflect"}
GAUSS = np.exp(-np.linspace(-2, 2, 5) ** 2)
GAUSS15 = np.exp(-np.linspace(-2, 2, 15) ** 2)
KERNELS = {
    "5x5 gaussian (rank 1)": np.outer(GAUSS, GAUSS) / GAUSS.sum() ** 2,
    "7x5 random": RNG.normal(size=(7, 5)) / 5,
    "4x2 even": RNG.normal(size=(4, 2)) / 3,
    "1x5 row": np.array([[1, -2, 3, -2, 1]]) / 3,
    "3x3 rank 1, negative": np.outer([1, 2, 1], [-1, 0, 1]) / 4,
    "15x15 gaussian": np.outer(GAUSS15, GAUSS15) / GAUSS15.sum() ** 2,
    "29x3 taller than the image": RNG.random((29, 3)) / 40,
}
PRESETS = ["blur", "sharpen", "edges"]


def image(channels: int, dtype=np.uint8, shape=(23, 37)) -> np.ndarray:
    a = RNG.integers(0, 256, (*shape, channels), dtype=np.uint8)
    if channels in (2, 4):
        a[..., -1] = RNG.integers(90, 256, shape)
    return a if dtype == np.uint8 else a.astype(np.float32) / 255.0


def assert_close(gl, cv, exact: bool = False):
    assert gl.shape == cv.shape and gl.dtype == cv.dtype
    if gl.dtype == np.uint8:
        err = np.abs(gl.astype(np.int32) - cv.astype(np.int32))
        assert err.max() <= (0 if exact else 1), f"{err.max()} levels apart ({np.count_nonzero(err)} values)"
    else:
        np.testing.assert_allclose(cv, gl, atol=2e-6, rtol=2e-6)


def both(fn, *images, **kw):
    return fn(*images, backend="gl", **kw), fn(*images, backend="cpu", **kw)


EFFECTS = {
    "brightness 1.6": lambda *im, **kw: imaging.brightness(*im, 1.6, **kw),
    "brightness 0.37": lambda *im, **kw: imaging.brightness(*im, 0.37, **kw),
    "negative": imaging.negative,
    "grayscale": imaging.grayscale,
    "grayscale rec709": lambda *im, **kw: imaging.grayscale(*im, "rec709", **kw),
    "grayscale custom": lambda *im, **kw: imaging.grayscale(*im, (0.5, -0.25, 0.9), **kw),
    "flip horizontal": lambda *im, **kw: imaging.flip(*im, "horizontal", **kw),
    "flip vertical": lambda *im, **kw: imaging.flip(*im, "vertical", **kw),
    "flip both": lambda *im, **kw: imaging.flip(*im, "both", **kw),
    "chain": lambda *im, **kw: imaging.chain(*im, ["negative", ("convolve", "blur", "mirror"), "grayscale",
                                                   ("brightness", 1.3), ("flip", "vertical")], **kw),
    # after greyscale the CPU path works on one channel: every effect that follows, and the way back to four
    "grey chain": lambda *im, **kw: imaging.chain(*im, ["grayscale", ("grayscale", (0.5, 0.3, 0.4)), "negative",
                                                        ("convolve", "sharpen", "repeat"), ("brightness", 0.8),
                                                        ("convolve", np.ones((2, 3)) / 6, "mirror")], **kw),
    "grey then flip": lambda *im, **kw: imaging.chain(*im, ["grayscale", ("convolve", "edges"), ("flip", "both")],
                                                      **kw),
}


@pytest.mark.parametrize("dtype", [np.uint8, np.float32])
@pytest.mark.parametrize("channels", [1, 2, 3, 4])
@pytest.mark.parametrize("name", list(EFFECTS))
def test_one_image_effects_agree(name, channels, dtype):
    assert_close(*both(EFFECTS[name], image(channels, dtype)))


@pytest.mark.parametrize("dtype", [np.uint8, np.float32])
@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_two_image_effects_agree(channels, dtype):
    a, b = image(channels, dtype), image(channels, dtype)
    for alpha in (0.0, 0.33, 0.5, 1.0):
        assert_close(*both(imaging.blend, a, b, alpha=alpha))
    assert_close(*both(imaging.difference, a, b))
    gl, cv = both(imaging.difference, a, image(4, dtype))  # mixed channel counts: the larger opacity kept
    assert_close(gl, cv)


@pytest.mark.parametrize("wrap", WRAPS)
@pytest.mark.parametrize("name", list(KERNELS))
def test_convolution_agrees_on_every_border_mode(name, wrap):
    img = image(4)
    gl, cv = both(imaging.convolve, img, KERNELS[name], wrap=wrap)
    assert_close(gl, cv)
    np.testing.assert_array_equal(cv[..., 3], img[..., 3])  # the centre pixel's opacity
    # and against an independent reference: scipy's correlate with the same border and centre
    ref = np.clip(np.round(ndi.correlate(img[..., :3].astype(np.float64), KERNELS[name][:, :, None],
                                         mode=SCIPY_MODE[wrap])), 0, 255)
    assert np.abs(cv[..., :3] - ref).max() <= 1
    f = image(3, np.float32)
    assert_close(*both(imaging.convolve, f, KERNELS[name], wrap=wrap))


@pytest.mark.parametrize("wrap", WRAPS)
@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("channels", [1, 3, 4])
def test_book_presets_are_identical(preset, wrap, channels):
    img = image(channels, shape=(48, 64))
    assert_close(*both(imaging.convolve, img, preset, wrap=wrap), exact=True)


def test_book_chain_is_identical():
    y, x = np.mgrid[0:96, 0:128]
    photo = image(4, shape=(96, 128)) // 2
    photo[..., :3] += (((x // 16 + y // 16) % 2) * 120).astype(np.uint8)[..., None]  # edges to find
    steps = ["grayscale", ("convolve", "edges"), ("brightness", 1.6)]
    gl, cv = both(imaging.chain, photo, steps)
    assert_close(gl, cv, exact=True)
    assert cv[..., :3].std() > 10  # not a blank frame


def test_normalize_and_forced_one_pass():
    img = image(4)
    k = np.ones((3, 5))
    assert_close(*both(imaging.convolve, img, k, normalize=True))
    assert_close(*both(imaging.convolve, img, KERNELS["5x5 gaussian (rank 1)"], separable=False))


def test_opaque_images_keep_full_opacity_through_kernels_that_do_not_sum_to_one():
    img = image(4)
    img[..., 3] = 255
    out = imaging.chain(img, [("convolve", "edges"), ("convolve", np.full((3, 3), 0.2)), ("brightness", 0.5)],
                        backend="cpu")
    assert np.all(out[..., 3] == 255)
    np.testing.assert_array_equal(out, imaging.chain(img, [("convolve", "edges"), ("convolve", np.full((3, 3), 0.2)),
                                                           ("brightness", 0.5)], backend="gl"))


def test_flat_and_float64_images_come_back_in_their_own_shape_and_type():
    grey = image(1)[..., 0]
    out = imaging.convolve(grey, "sharpen", backend="cpu")
    assert out.shape == grey.shape and out.dtype == np.uint8
    np.testing.assert_array_equal(out, imaging.convolve(grey, "sharpen", backend="gl"))
    f64 = image(3, np.float32).astype(np.float64)
    out = imaging.negative(f64, backend="cpu")
    assert out.dtype == np.float64
    np.testing.assert_allclose(out, 1.0 - f64, atol=1e-6)


# --------------------------------------------------------------------------- choosing

def test_auto_runs_on_the_cpu_on_a_software_rasteriser(monkeypatch):
    assert context.is_software_renderer()  # these tests run on llvmpipe
    monkeypatch.delenv("SINTESIS_IMAGE_BACKEND", raising=False)

    def no_gl(*a, **k):
        raise AssertionError("the GL path ran")

    monkeypatch.setattr(imaging, "process", no_gl)
    img = image(4)
    np.testing.assert_array_equal(imaging.convolve(img, "blur"), imaging.convolve(img, "blur", backend="cpu"))
    assert imaging.choose_backend(["grayscale", "convolve:edges"]) == "cpu"
    # effects without a CPU path stay on GL, and a chain holding one runs wholly on GL
    assert imaging.choose_backend(["swirl"]) == "gl"
    assert imaging.choose_backend(["negative", "scale:0.5"]) == "gl"
    for fn in (lambda: imaging.scale(img, 0.5), lambda: imaging.swirl(img), lambda: imaging.fxaa(img)):
        with pytest.raises(AssertionError, match="GL path"):
            fn()


def test_auto_keeps_gl_on_a_hardware_gpu(monkeypatch):
    monkeypatch.setattr(imaging, "is_software_renderer", lambda: False)
    assert imaging.choose_backend(["negative"], "auto") == "gl"
    assert imaging.choose_backend(["negative"], "cpu") == "cpu"
    monkeypatch.setenv("SINTESIS_IMAGE_BACKEND", "auto")
    assert imaging.choose_backend(["negative"]) == "gl"


@pytest.mark.parametrize("renderer, software", [
    ("llvmpipe (LLVM 15.0.6, 256 bits)", True), ("softpipe", True), ("Mesa X11 swrast", True),
    ("Google SwiftShader", True),
    ("ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)), SwiftShader driver)", True),
    ("NVIDIA H100 80GB HBM3/PCIe/SSE2", False), ("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 17.0.6)", False),
    ("Mesa Intel(R) UHD Graphics 620 (KBL GT2)", False),
])
def test_software_renderers_are_told_from_the_renderer_string(renderer, software):
    class Fake:
        info = {"GL_RENDERER": renderer}
    assert context.is_software_renderer(Fake()) is software


def test_without_opencv_auto_falls_back_to_gl_and_cpu_names_the_extra(monkeypatch):
    monkeypatch.setattr(cpu, "_cv2", lambda: None)
    img = image(3)
    assert imaging.choose_backend(["negative"], "auto") == "gl"
    np.testing.assert_array_equal(imaging.negative(img, backend="auto"), 255 - img)
    with pytest.raises(ParameterError, match=r"pip install 'sintesis\[cpu\]'"):
        imaging.negative(img, backend="cpu")


def test_bad_backends_are_refused(monkeypatch):
    with pytest.raises(ParameterError, match="backend 'vulkan'"):
        imaging.negative(image(3), backend="vulkan")
    with pytest.raises(ParameterError, match="swirl 180 has no cpu backend"):
        imaging.swirl(image(3), backend="cpu")
    monkeypatch.setenv("SINTESIS_IMAGE_BACKEND", "gpu")
    with pytest.raises(ParameterError, match="SINTESIS_IMAGE_BACKEND='gpu'"):
        imaging.negative(image(3))


# --------------------------------------------------------------------------- the command line

def test_cli_backend_option(tmp_path, run_cli, monkeypatch):
    img = image(3, shape=(40, 52))
    write_image(tmp_path / "a.png", img)
    for backend in ("cpu", "gl", "auto"):
        code, _, err = run_cli("image", "convolve", "--kernel", "1,2;3,-4;0,1", "--wrap", "repeat",
                               tmp_path / "a.png", "-o", tmp_path / f"{backend}.png", "--backend", backend)
        assert code == 0, err
    cv, gl = read_image(tmp_path / "cpu.png"), read_image(tmp_path / "gl.png")
    np.testing.assert_array_equal(cv, imaging.convolve(img, [[1, 2], [3, -4], [0, 1]], wrap="repeat", backend="cpu"))
    assert np.abs(cv.astype(int) - gl).max() <= 1
    code, _, err = run_cli("image", "chain", tmp_path / "a.png", "-o", tmp_path / "c.png", "grayscale",
                           "convolve:edges", "brightness:1.6", "--backend", "cpu")
    assert code == 0, err
    np.testing.assert_array_equal(read_image(tmp_path / "c.png"),
                                  imaging.chain(img, ["grayscale", ("convolve", "edges"), ("brightness", 1.6)]))
    # an effect with no CPU path, and OpenCV missing: one line, exit 2, no output
    code, _, err = run_cli("image", "swirl", tmp_path / "a.png", "-o", tmp_path / "s.png", "--backend", "cpu")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "no cpu backend" in err
    assert not (tmp_path / "s.png").exists()
    monkeypatch.setattr(cpu, "_cv2", lambda: None)
    code, _, err = run_cli("image", "negative", tmp_path / "a.png", "-o", tmp_path / "n.png", "--backend", "cpu")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "sintesis[cpu]" in err
    assert not (tmp_path / "n.png").exists()
    code, _, err = run_cli("image", "negative", tmp_path / "a.png", "-o", tmp_path / "n.png", "--backend", "auto")
    assert code == 0, err
    np.testing.assert_array_equal(read_image(tmp_path / "n.png"), 255 - img)

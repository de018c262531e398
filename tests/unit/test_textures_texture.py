"""Texture2D / Texture3D plain data, load_texture (Listing 6.1) and the checkerboard."""

import numpy as np
import pytest

from sintesis.errors import ImageError, ParameterError, SintesisError
from sintesis.images import write_image
from sintesis.textures import Texture2D, Texture3D, checkerboard, load_texture


def one_line(exc_info):
    msg = str(exc_info.value)
    assert "\n" not in msg and msg
    return msg


@pytest.mark.parametrize("given, expected", [
    ("repeat", "repeat"), ("GL_REPEAT", "repeat"), ("clamp", "clamp"), ("GL_CLAMP", "clamp"),
    ("GL_CLAMP_TO_EDGE", "clamp"), ("mirror", "mirror"), ("GL_MIRRORED_REPEAT", "mirror"),
    ("mirrored_repeat", "mirror"),
])
def test_wrap_names_accept_the_books_gl_names(given, expected):
    t = Texture2D(np.zeros((2, 2, 3), np.uint8), wrap_s=given, wrap_t=given)
    assert t.wrap_s == expected and t.wrap_t == expected


@pytest.mark.parametrize("given, expected", [
    ("nearest", "nearest"), ("GL_NEAREST", "nearest"), ("GL_LINEAR", "linear"), ("linear", "linear"),
    ("mipmap", "mipmap"), ("GL_LINEAR_MIPMAP_LINEAR", "mipmap"), ("trilinear", "mipmap"),
])
def test_filter_names(given, expected):
    assert Texture2D(np.zeros((2, 2), np.uint8), filter=given).filter == expected


def test_bad_wrap_lists_the_valid_names():
    with pytest.raises(ParameterError) as e:
        Texture2D(np.zeros((2, 2, 3), np.uint8), wrap_t="wrapp")
    msg = one_line(e)
    assert "wrap_t" in msg and "'wrapp'" in msg
    for name in ("repeat", "clamp", "mirror"):
        assert name in msg


def test_bad_filter_lists_the_valid_names():
    with pytest.raises(ParameterError) as e:
        Texture2D(np.zeros((2, 2, 3), np.uint8), filter="cubic")
    msg = one_line(e)
    for name in ("nearest", "linear", "mipmap"):
        assert name in msg


@pytest.mark.parametrize("aniso", [0.5, float("nan"), "x"])
def test_bad_anisotropy(aniso):
    with pytest.raises(ParameterError) as e:
        Texture2D(np.zeros((2, 2, 3), np.uint8), anisotropy=aniso)
    one_line(e)


def test_image_shapes_and_types():
    t = Texture2D(np.zeros((3, 5), np.uint8))
    assert (t.height, t.width, t.channels) == (3, 5, 1)
    f = Texture2D(np.zeros((2, 2, 4), np.float64))
    assert f.image.dtype == np.float32
    for bad in (np.zeros((2, 2, 5), np.uint8), np.zeros((2,), np.uint8), np.zeros((0, 2, 3), np.uint8)):
        with pytest.raises(ImageError) as e:
            Texture2D(bad)
        one_line(e)
    with pytest.raises(ImageError) as e:
        Texture2D(np.zeros((2, 2, 3), np.int32))
    assert "uint8 or float32" in one_line(e)


def test_texture3d_size_order_and_wraps():
    v = Texture3D(np.zeros((4, 3, 2), np.float32), wrap_r="GL_CLAMP")
    assert v.size == (2, 3, 4) and v.channels == 1 and v.wrap_r == "clamp"
    with pytest.raises(ParameterError):
        Texture3D(np.zeros((2, 2, 2), np.float32), wrap_s="bogus")


def test_load_png_and_raw_rgb(tmp_path):
    img = checkerboard((6, 4), (3, 2), colors=((10, 20, 30), (200, 100, 50)))
    write_image(tmp_path / "c.png", img)
    t = load_texture(tmp_path / "c.png", wrap="mirror", filter="nearest")
    assert np.array_equal(t.image, img)
    assert (t.wrap_s, t.wrap_t, t.filter) == ("mirror", "mirror", "nearest")
    write_image(tmp_path / "c.rgb", img)          # Listing 6.1's raw RGB bytes
    assert (tmp_path / "c.rgb").stat().st_size == 6 * 4 * 3
    r = load_texture(tmp_path / "c.rgb", width=6, height=4)
    assert np.array_equal(r.image, img)


def test_load_raw_rgb_needs_its_size(tmp_path):
    write_image(tmp_path / "c.rgb", checkerboard(4, 2))
    with pytest.raises(ImageError) as e:
        load_texture(tmp_path / "c.rgb")
    assert "width and height" in one_line(e)
    with pytest.raises(ImageError) as e:
        load_texture(tmp_path / "c.rgb", width=5, height=4)
    assert "48 bytes" in one_line(e)


def test_load_errors(tmp_path):
    with pytest.raises(ImageError):
        load_texture(tmp_path / "missing.png")
    write_image(tmp_path / "c.png", checkerboard(4, 2))
    with pytest.raises(ParameterError) as e:
        load_texture(tmp_path / "c.png", wrapping="repeat")
    assert "wrapping" in one_line(e)
    with pytest.raises(SintesisError):
        load_texture(tmp_path / "c.png", filter="smooth")


def test_checkerboard_layout():
    c = checkerboard(8, 4)
    assert c.shape == (8, 8, 3) and c.dtype == np.uint8
    assert (c[0, 0] == 255).all() and (c[0, 2] == 0).all() and (c[2, 0] == 0).all() and (c[2, 2] == 255).all()
    # exactly half the texels of each colour; squares of 2×2
    assert (c[..., 0] == 255).sum() == 32
    assert np.array_equal(c[::2, ::2], c[1::2, 1::2])
    # independent construction: parity of (row // 2 + col // 2)
    rows, cols = np.indices((8, 8))
    assert np.array_equal(c[..., 0] == 0, ((rows // 2 + cols // 2) % 2) == 1)


def test_checkerboard_uneven_and_errors():
    c = checkerboard((5, 3), (2, 3), colors=((1, 2, 3, 4), (5, 6, 7, 8)))
    assert c.shape == (3, 5, 4)
    assert (c[0, :3] == (1, 2, 3, 4)).all() and (c[0, 3:] == (5, 6, 7, 8)).all()
    for args in ((0, 2), (4, 5), (4, 0), ((4, 4, 4), 2)):
        with pytest.raises(ParameterError):
            checkerboard(*args)


def test_with_sampler_keeps_pixels_and_revalidates():
    t = Texture2D(checkerboard(4, 2), name="board")
    m = t.with_sampler(wrap_s="GL_MIRRORED_REPEAT", filter="nearest")
    assert m.image is t.image and (m.wrap_s, m.wrap_t, m.filter) == ("mirror", "repeat", "nearest")
    with pytest.raises(ParameterError) as e:
        t.with_sampler(filter="blurry")
    assert "board" in one_line(e)


def test_example_textures_load_and_match_their_generator(tmp_path):
    from pathlib import Path
    import importlib.util
    from sintesis.textures import load_cubemap
    folder = Path(__file__).resolve().parents[2] / "examples" / "textures"
    spec = importlib.util.spec_from_file_location("make_textures", folder / "make_textures.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.main(tmp_path)                                       # regenerate elsewhere and compare
    for name in ("checker.png", "bumps_height.png", "bumps_normal.png"):
        assert np.array_equal(load_texture(folder / name).image, load_texture(tmp_path / name).image), name
    raw = load_texture(folder / "checker.rgb", width=32, height=32)
    assert np.array_equal(raw.image, checkerboard(32, 4, colors=((235, 235, 225), (40, 60, 110))))
    cube = load_cubemap(folder / "cube")
    assert cube.size == 64 and cube.faces.shape == (6, 64, 64, 3)
    assert sum(p.stat().st_size for p in folder.rglob("*") if p.is_file()) < 200_000

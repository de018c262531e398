"""Textures through the renderer (chapter 6): texels land where the texture coordinates say."""

import numpy as np
import pytest

from sintesis.errors import SceneError
from sintesis.images import write_image
from sintesis.render import render_scene
from sintesis.scene import build_scene
from sintesis.textures import Texture2D, checkerboard, sample_texture

N = 48


def textured_quad(tmp_path, wrap, filt, scale, shading=None, lights=()):
    img = checkerboard(8, 4)  # 8×8 texels, 2-texel squares: nearest and linear differ at edges
    img[0, 0] = (255, 0, 0)   # a marker texel: top-left of the image = t near 1
    write_image(tmp_path / "check.png", img)
    obj = {"mesh": "quad", "color": [1, 1, 1], "texture": {"file": "check.png", "wrap": wrap, "filter": filt,
                                                             "scale": list(scale)}}
    if shading:
        obj["material"] = {"color": [1, 1, 1], "ka": [0, 0, 0], "ks": [0, 0, 0], "shading": shading}
    doc = {"render": {"size": [N, N]}, "lights": list(lights),
           "camera": {"projection": "ortho", "eye": [0, 0, 2], "left": -1, "right": 1, "bottom": -1, "top": 1},
           "objects": [obj]}
    return build_scene(doc, tmp_path / "scene.toml"), img


@pytest.mark.parametrize("wrap", ["repeat", "clamp", "mirror"])
@pytest.mark.parametrize("filt", ["nearest", "linear"])
@pytest.mark.parametrize("scale", [(1, 1), (2.5, 1.5)])
def test_texels_land_where_the_texture_coordinates_say(tmp_path, wrap, filt, scale):
    scene, img = textured_quad(tmp_path, wrap, filt, scale)
    out = render_scene(scene).astype(float) / 255
    # The quad's texture coordinates go 0..1 over the image, times the scale.
    c = (np.arange(N) + 0.5) / N
    s, t = np.meshgrid(c * scale[0], (1 - c) * scale[1])
    ref = sample_texture(Texture2D(img, wrap_s=wrap, wrap_t=wrap, filter=filt), np.stack([s, t], -1))
    np.testing.assert_allclose(out[..., :3], ref, atol=2.5 / 255)


def test_texture_is_modulated_by_lighting_figure_6_1(tmp_path):
    light = {"type": "directional", "direction": [0, 0, -1], "La": [0, 0, 0], "Ld": [0.5, 0.5, 0.5], "Ls": [0, 0, 0]}
    scene, img = textured_quad(tmp_path, "repeat", "nearest", (1, 1), shading="phong", lights=[light])
    out = render_scene(scene).astype(float) / 255
    unlit, _ = textured_quad(tmp_path, "repeat", "nearest", (1, 1))
    plain = render_scene(unlit).astype(float) / 255
    np.testing.assert_allclose(out[..., :3], plain[..., :3] * 0.5, atol=1.5 / 255)


def test_two_texture_units_multiply(tmp_path):
    scene, img = textured_quad(tmp_path, "repeat", "nearest", (1, 1))
    half = np.full((4, 4, 3), 128, np.uint8)
    half[..., 2] = 0  # kills blue
    write_image(tmp_path / "tint.png", half)
    doc_scene = build_scene({"render": {"size": [N, N]},
                             "camera": {"projection": "ortho", "eye": [0, 0, 2], "left": -1, "right": 1,
                                        "bottom": -1, "top": 1},
                             "objects": [{"mesh": "quad", "texture": [{"file": "check.png", "filter": "nearest"},
                                                                      {"file": "tint.png", "unit": 3, "filter": "nearest"}]}]},
                            tmp_path / "scene.toml")
    a = render_scene(scene).astype(float)
    b = render_scene(doc_scene).astype(float)
    np.testing.assert_allclose(b[..., 0], a[..., 0] * 128 / 255, atol=1.5)
    assert b[..., 2].max() == 0


def test_missing_texture_file_is_a_scene_error(tmp_path):
    with pytest.raises(SceneError, match="no such image file"):
        build_scene({"objects": [{"mesh": "quad", "texture": "nope.png"}]}, tmp_path / "s.toml")


def test_srgb_output_option():
    def grey(output):
        sc = build_scene({"render": {"size": [8, 8], "background": [0, 0, 0], "output": output},
                          "camera": {"projection": "ortho", "eye": [0, 0, 2], "left": -1, "right": 1,
                                     "bottom": -1, "top": 1},
                          "objects": [{"mesh": "quad", "color": [0.5, 0.2, 0.001]}]})
        return render_scene(sc)[4, 4, :3].astype(float)

    def encode(c):  # the sRGB transfer function
        return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)

    np.testing.assert_allclose(grey("linear"), np.round(np.array([0.5, 0.2, 0.001]) * 255), atol=1)
    np.testing.assert_allclose(grey("srgb"), np.round(encode(np.array([0.5, 0.2, 0.001])) * 255), atol=1)

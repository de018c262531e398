"""Transparency (section 7.1): eqs 7.1/7.2 at known pixels, back-to-front sorting, weighted blended OIT."""

import itertools

import numpy as np
import pytest

from sintesis.render import Renderer
from sintesis.scene import build_scene

N = 32
BG = (0.2, 0.4, 0.6)
ORTHO = {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -2, "right": 2, "bottom": -2,
         "top": 2, "near": 1, "far": 10}


def q8(c):
    """What an 8-bit framebuffer stores for a colour in [0, 1]."""
    return np.round(np.clip(np.asarray(c, float), 0, 1) * 255) / 255


def quad(color, alpha, z=0.0, x=0.0, blend="alpha", size=1.0):
    return {"mesh": "quad", "color": list(color), "alpha": alpha, "blend": blend,
            "transform": [{"translate": [x, 0, z]}, {"scale": size}]}


def render(objects, render_section=None, n=N):
    sc = build_scene({"render": {"background": list(BG), **(render_section or {})}, "camera": ORTHO,
                      "objects": objects})
    with Renderer(n, n) as r:
        return r.render(sc)[..., :3].astype(float) / 255


@pytest.mark.parametrize("alpha", [0.1, 0.4, 0.7])
def test_alpha_blending_is_eq_7_1_over_the_background_and_over_an_opaque_object(alpha):
    cs = (1.0, 0.5, 0.0)
    opaque = {"mesh": "quad", "color": [0.1, 0.9, 0.3], "transform": [{"translate": [1.0, 0, -1]}]}
    img = render([opaque, quad(cs, alpha, size=1.2)])
    over_bg = img[N // 2, N // 4]          # x = −1: the transparent quad over the background only
    over_opaque = img[N // 2, N // 2 + 2]  # x ≈ 0.25: over the opaque quad
    expected_bg = alpha * np.asarray(cs) + (1 - alpha) * q8(BG)
    expected_op = alpha * np.asarray(cs) + (1 - alpha) * q8((0.1, 0.9, 0.3))
    assert np.abs(over_bg - expected_bg).max() <= 1 / 255 + 1e-9
    assert np.abs(over_opaque - expected_op).max() <= 1 / 255 + 1e-9


def test_additive_blending_is_eq_7_2_and_saturates():
    cs = (0.9, 0.5, 0.1)
    img = render([quad(cs, 0.6, blend="additive", size=0.9)])
    expected = np.clip(0.6 * np.asarray(cs) + q8(BG), 0, 1)
    assert np.abs(img[N // 2, N // 2] - expected).max() <= 1 / 255 + 1e-9


def test_additive_blending_saturates_at_one():
    img = render([quad((1.0, 1.0, 1.0), 0.9, blend="additive", size=0.9)])
    assert np.all(img[N // 2, N // 2] == 1.0)


def test_two_overlapping_quads_give_the_sorted_result_in_either_file_order():
    near = quad((1.0, 0.0, 0.0), 0.5, z=0.5, x=-0.3)
    far = quad((0.0, 0.0, 1.0), 0.6, z=-0.5, x=0.3)
    a = render([near, far])
    b = render([far, near])
    # Sorted back to front: the far quad over the background, then the near one over that.
    behind = 0.6 * np.array([0, 0, 1.0]) + 0.4 * q8(BG)
    expected = 0.5 * np.array([1.0, 0, 0]) + 0.5 * q8(behind)
    wrong = 0.6 * np.array([0, 0, 1.0]) + 0.4 * q8(0.5 * np.array([1.0, 0, 0]) + 0.5 * q8(BG))
    assert np.abs(expected - wrong).max() > 0.1  # the order matters for eq 7.1 …
    px = (N // 2, N // 2)  # x = 0: both quads
    for img in (a, b):    # … and the renderer sorts, whatever order the file gives
        assert np.abs(img[px] - expected).max() <= 1.5 / 255
    assert np.array_equal(a, b)


def test_additive_blending_does_not_depend_on_the_order():
    near = quad((0.6, 0.1, 0.0), 0.5, z=0.5, x=-0.3, blend="additive")
    far = quad((0.0, 0.2, 0.5), 0.6, z=-0.5, x=0.3, blend="additive")
    assert np.array_equal(render([near, far]), render([far, near]))


# --- weighted blended OIT -----------------------------------------------------------------------

def oit_weight(z, a):
    """passes/oit_output.glsl's weight, in numpy."""
    return np.clip((min(1.0, a * 10.0) + 0.01) ** 3 * 1e8 * (1.0 - z * 0.9) ** 3, 1e-2, 3e3)


def window_depth(z_world):
    """Window depth of a point at z (eye on +Z at 5, ortho near 1, far 10)."""
    z_eye = z_world - 5.0
    z_ndc = (-2.0 / 9.0) * z_eye - 11.0 / 9.0
    return (z_ndc + 1) / 2


LAYERS = [((1.0, 0.0, 0.0), 0.5, 0.5, -0.3), ((0.0, 0.0, 1.0), 0.6, -0.5, 0.3), ((0.1, 0.9, 0.1), 0.3, 0.0, 0.0)]


def test_weighted_oit_is_independent_of_the_object_order():
    objects = [quad(c, a, z=z, x=x) for c, a, z, x in LAYERS]
    images = [render(list(p), {"transparency": "weighted"}) for p in itertools.permutations(objects)]
    for img in images[1:]:
        assert np.abs(img - images[0]).max() <= 1 / 255 + 1e-9


def test_weighted_oit_equals_the_paper_formula_where_three_surfaces_overlap():
    objects = [quad(c, a, z=z, x=x) for c, a, z, x in LAYERS]
    img = render(objects, {"transparency": "weighted"})
    acc, wsum, reveal = np.zeros(3), 0.0, 1.0
    for c, a, z, _ in LAYERS:
        w = oit_weight(window_depth(z), a)
        acc += w * a * np.asarray(c)
        wsum += w * a
        reveal *= 1 - a
    expected = (1 - reveal) * acc / wsum + reveal * q8(BG)
    assert np.abs(img[N // 2, N // 2] - expected).max() <= 1.5 / 255


def test_weighted_oit_of_one_surface_is_eq_7_1():
    img = render([quad((1.0, 0.5, 0.0), 0.4, size=0.9)], {"transparency": "weighted"})
    expected = 0.4 * np.array([1.0, 0.5, 0.0]) + 0.6 * q8(BG)
    assert np.abs(img[N // 2, N // 2] - expected).max() <= 1.5 / 255
    assert np.all(img[1, 1] == q8(BG))  # no transparent surface: the opaque image is untouched


def test_weighted_oit_hides_transparent_surfaces_behind_opaque_ones():
    opaque = {"mesh": "quad", "color": [0.1, 0.9, 0.3], "transform": [{"translate": [0, 0, 0.5]}]}
    img = render([opaque, quad((1.0, 0.0, 0.0), 0.5, z=-0.5)], {"transparency": "weighted"})
    assert np.abs(img[N // 2, N // 2] - q8((0.1, 0.9, 0.3))).max() <= 1 / 255


@pytest.mark.parametrize("blend", ["alpha", "additive"])
def test_translucent_layers_over_an_opaque_background_keep_the_image_opaque(blend):
    """The image's own opacity composes "over" (A = αs + (1 − αs)·Ad): however many translucent
    layers are drawn over the opaque background, the PNG stays opaque (it used to fall towards
    αs² per layer, so smoke came out see-through in an image viewer)."""
    layers = [quad((1.0, 0.5, 0.0), 0.3, z=-0.1 * k, blend=blend, size=1.5) for k in range(5)]
    sc = build_scene({"render": {"background": list(BG)}, "camera": ORTHO, "objects": layers})
    with Renderer(N, N) as r:
        alpha = r.render(sc)[..., 3]
    assert alpha.min() == 255

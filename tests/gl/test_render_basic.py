"""Rendered pixels of known scenes (chapters 1–4): positions, depth, clipping, winding, modes."""

import numpy as np
import pytest

from sintesis import transforms as T
from sintesis.render import Renderer
from sintesis.scene import build_scene, load_scene

from ..conftest import EXAMPLES

ORTHO = {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -1, "right": 1,
         "bottom": -1, "top": 1, "near": 0.1, "far": 10}
RED, BLUE, GREEN, WHITE = [1, 0, 0], [0, 0, 1], [0, 1, 0], [1, 1, 1]


def scene(objects, camera=ORTHO, size=(32, 32), **render):
    return build_scene({"render": {"size": list(size), "background": WHITE, **render}, "camera": camera,
                        "objects": objects})


def draw(sc, size=None):
    w, h = size or sc.size
    with Renderer(w, h) as r:
        return r.render(sc)


def quad(z, color, half=0.8, name=""):
    return {"name": name, "mesh": "quad", "color": color, "double_sided": True,
            "transform": [{"translate": [0, 0, z]}, {"scale": [half, half, 1]}]}


def test_ortho_red_cube_on_white():
    img = draw(load_scene(EXAMPLES / "scenes" / "red_cube.toml"))
    assert img.shape == (64, 64, 4) and img.dtype == np.uint8
    np.testing.assert_array_equal(img[32, 32], [255, 0, 0, 255])
    for y, x in ((0, 0), (0, 63), (63, 0), (63, 63)):
        np.testing.assert_array_equal(img[y, x], [255, 255, 255, 255])
    # The unit cube spans NDC −0.5..0.5 → pixels 16..47 exactly (pixel centres at +0.5).
    red = np.all(img[..., :3] == [255, 0, 0], axis=-1)
    ys, xs = np.nonzero(red)
    assert (ys.min(), ys.max(), xs.min(), xs.max()) == (16, 47, 16, 47)


def test_first_row_is_top_of_image():
    sc = scene([{"mesh": "quad", "color": RED, "transform": [{"translate": [0, 0.5, 0]},
                                                              {"scale": [1, 0.5, 1]}]}])
    img = draw(sc)
    assert np.all(img[:16, :, 0] == 255) and np.all(img[:16, :, 1] == 0)   # top half red
    assert np.all(img[16:, :, 1] == 255)                                   # bottom half white


def test_point_lands_at_pixel_predicted_by_the_matrices():
    cam = {"eye": [3, 2, 6], "target": [0, 0, 0], "fovy": 50, "near": 0.5, "far": 20}
    p = np.array([0.4, -0.3, 0.7])
    sc = scene([{"mesh": {"positions": [p.tolist()], "mode": "points"}, "color": [0, 0, 0]}], cam, size=(64, 48))
    img = draw(sc)
    view = T.look_at(cam["eye"], cam["target"], [0, 1, 0])
    proj = T.perspective(np.radians(50), 64 / 48, 0.5, 20)
    ndc = T.transform_points(proj @ view, [p])[0]
    win = T.transform_points(T.viewport(0, 0, 64, 48), [ndc])[0]
    dark = np.all(img[..., :3] < 128, axis=-1)
    # A 4-pixel point covers the pixels whose centres lie within ±2 of the window position.
    cols = [c for c in range(64) if win[0] - 2 <= c + 0.5 < win[0] + 2]
    rows_up = [r for r in range(48) if win[1] - 2 <= r + 0.5 < win[1] + 2]
    expected = np.zeros_like(dark)
    for r in rows_up:
        expected[48 - 1 - r, cols] = True  # window y is up, image rows go down
    np.testing.assert_array_equal(dark, expected)


@pytest.mark.parametrize("order", [(0, 1), (1, 0)])
def test_depth_test_independent_of_draw_order(order):
    quads = [quad(0.5, RED, 0.6), quad(-0.5, BLUE, 0.9)]  # red is nearer the eye (z = +5)
    img = draw(scene([quads[i] for i in order]))
    np.testing.assert_array_equal(img[16, 16, :3], [255, 0, 0])     # centre: the near red quad
    np.testing.assert_array_equal(img[2, 2, :3], [0, 0, 255])       # rim: only blue is there


def test_without_depth_test_last_drawn_wins_figure_4_5():
    img = draw(scene([quad(0.5, RED, 0.6), quad(-0.5, BLUE, 0.9)], depth_test=False))
    np.testing.assert_array_equal(img[16, 16, :3], [0, 0, 255])


@pytest.mark.parametrize("near,far,centre", [(0.1, 10, RED), (4.7, 10, BLUE), (0.1, 5.2, RED), (4.7, 5.2, WHITE)])
def test_near_and_far_clipping(near, far, centre):
    # Red at distance 4.5 from the eye, blue at 5.5.
    cam = dict(ORTHO, near=near, far=far)
    img = draw(scene([quad(0.5, RED, 0.6), quad(-0.5, BLUE, 0.9)], cam))
    if far < 5.5:
        centre_expected = WHITE if near > 4.5 else RED
    else:
        centre_expected = BLUE if near > 4.5 else RED
    assert centre == centre_expected
    np.testing.assert_array_equal(img[16, 16, :3], np.array(centre) * 255)


def test_object_partly_outside_the_view_volume_is_clipped_not_dropped():
    # A quad three times wider than the view: it fills the whole width.
    img = draw(scene([{"mesh": "quad", "color": RED, "transform": [{"scale": [3, 0.25, 1]}]}]))
    row = img[16, :, :3]
    assert np.all(row == [255, 0, 0])


def test_negative_scale_keeps_faces_visible_exercise_3_1():
    cube = {"mesh": "cube", "color": RED}
    flipped = dict(cube, transform=[{"scale": [-1, 1, 1]}])
    a, b = draw(scene([cube])), draw(scene([flipped]))
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(b[16, 16, :3], [255, 0, 0])


def test_back_faces_are_culled_unless_double_sided():
    facing_away = {"mesh": "quad", "color": RED, "transform": [{"rotate_y": 180}]}
    img = draw(scene([facing_away]))
    np.testing.assert_array_equal(img[16, 16, :3], [255, 255, 255])
    img = draw(scene([dict(facing_away, double_sided=True)]))
    np.testing.assert_array_equal(img[16, 16, :3], [255, 0, 0])


SQUARE = [[-0.45, -0.45, 0], [0.45, -0.45, 0], [0.45, 0.45, 0], [-0.45, 0.45, 0]]
# On a 64×64 image, x = ±0.45 falls in columns 17 and 46, y = ±0.45 in rows 46 (bottom) and 17 (top).


def _mode_image(mode, positions=SQUARE):
    sc = scene([{"mesh": {"positions": positions, "mode": mode}, "color": [0, 0, 0], "double_sided": True}],
               size=(64, 64))
    return np.all(draw(sc)[..., :3] < 128, axis=-1)


def test_every_primitive_mode_is_drawn():
    bottom, right, top, left = (46, 32), (32, 46), (17, 32), (32, 17)  # (row, col) on each edge
    pts = _mode_image("points")
    assert pts.sum() == 4 * 16  # four 4×4 points
    lines = _mode_image("lines")  # segments 0–1 (bottom) and 2–3 (top)
    assert lines[bottom] and lines[top] and not lines[right] and not lines[left]
    strip = _mode_image("line_strip")
    loop = _mode_image("line_loop")
    assert strip[bottom] and strip[right] and strip[top] and not strip[left]
    assert loop[left] and loop.sum() > strip.sum()
    tris = _mode_image("triangles", SQUARE[:3])
    assert tris[40, 40] and not tris[24, 24]
    fan = _mode_image("triangle_fan")
    assert fan[24, 24] and fan[40, 40] and fan.sum() == 28 * 28  # pixel centres 18.5 … 45.5 inside 17.6 … 46.4
    strip_sq = [SQUARE[0], SQUARE[1], SQUARE[3], SQUARE[2]]
    tstrip = _mode_image("triangle_strip", strip_sq)
    assert tstrip.sum() == fan.sum()


def test_vertex_colours_are_interpolated_exercise_2_3():
    sc = scene([{"mesh": {"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]],
                          "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}], size=(64, 64))
    img = draw(sc).astype(float)
    # Barycentric interpolation at a pixel centre: compare with the analytic mix.
    row, col = 40, 32
    x, y = (col + 0.5) / 32 - 1, 1 - (row + 0.5) / 32
    # Barycentric weights of (x, y) for the vertices (−1,−1), (1,−1), (0,1): columns are the vertices.
    weights = np.linalg.solve(np.array([[-1, 1, 0], [-1, -1, 1], [1, 1, 1]], float), [x, y, 1])
    np.testing.assert_allclose(img[row, col, :3] / 255, weights, atol=2 / 255)


def test_wireframe_overlay_draws_edges_over_the_fill():
    sc = scene([{"mesh": "quad", "color": RED, "wireframe": [0, 0, 1], "transform": [{"scale": [0.8, 0.8, 1]}]}],
               size=(64, 64))
    img = draw(sc)
    blue = np.all(img[..., :3] == [0, 0, 255], axis=-1)
    red = np.all(img[..., :3] == [255, 0, 0], axis=-1)
    assert blue[:, 32].any() and red.sum() > 1000
    assert blue.sum() > 4 * 40  # the four edges and the diagonal


def test_multiple_views_exercise_4_2():
    views = [{"viewport": [0, 0, 0.5, 1], "camera": ORTHO},
             {"viewport": [0.5, 0, 0.5, 1], "camera": dict(ORTHO, eye=[5, 0, 0])}]
    sc = build_scene({"render": {"size": [64, 32], "background": WHITE}, "views": views,
                      "objects": [{"mesh": "quad", "color": RED, "double_sided": True,
                                   "transform": [{"scale": [0.5, 0.5, 1]}]}]})
    img = draw(sc)
    np.testing.assert_array_equal(img[16, 16, :3], [255, 0, 0])      # front view: the quad
    # Side view sees the quad edge-on: at most a 1-pixel line.
    red_right = np.all(img[:, 32:, :3] == [255, 0, 0], axis=-1)
    assert red_right.sum(axis=1).max() <= 2


@pytest.mark.parametrize("asked", [0, 1, 2, 3, 4, 8, 64])
def test_samples_obtained_are_what_the_driver_gave(ctx, asked):
    from sintesis.gl.target import RenderTarget
    max_samples = ctx.info["GL_MAX_SAMPLES"]
    with RenderTarget(ctx, 8, 8, samples=asked) as t:
        assert t.requested_samples == asked
        if asked <= 1:
            assert t.samples == 0
        else:
            assert 2 <= t.samples <= max_samples and (t.samples >= min(asked, max_samples))
        t.clear((0, 1, 0, 1))
        np.testing.assert_array_equal(t.read()[0, 0], [0, 255, 0, 255])


def test_msaa_smooths_an_edge():
    from sintesis.scene import build_scene
    sc = build_scene({"render": {"size": [32, 32], "background": [1, 1, 1]}, "camera": ORTHO,
                      "objects": [{"mesh": {"positions": [[-1, -1, 0], [1, -0.6, 0], [-1, 1, 0]]}, "color": [0, 0, 0]}]})
    with Renderer(32, 32, samples=4) as r:
        assert r.samples >= 4
        smooth = r.render(sc)
    hard = draw(sc)
    levels = lambda img: len(np.unique(img[..., 0]))  # noqa: E731
    assert levels(hard) == 2 and levels(smooth) > 2  # partial coverage appears only with MSAA

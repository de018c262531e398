"""The teaching overlays of ``[debug]`` (C13.7) land where the matrices say, and bad input is one line.

Every expected pixel is computed here with numpy from the scene's camera
(``transforms.look_at`` / ``perspective``) and the overlay's own definition —
a normal's end point, a view volume's corners, an axis's tip, a label's
anchor — and the overlay's colour must be within 2 pixels of it.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

from sintesis import transforms as T
from sintesis.render import Renderer
from sintesis.scene import build_scene
from sintesis.scene.sections.debug import AXIS_COLORS, NORMAL_COLOR, VECTOR_COLORS
from sintesis.textures.font import ADVANCE, CHARACTERS, GLYPH_H, glyph, glyph_atlas

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

W, H = 240, 180
EYE, TARGET, UP, FOVY = (3.0, 2.5, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), 45.0
HEAD = f"""
[render]
size = [{W}, {H}]
background = [1.0, 1.0, 1.0]
[camera]
eye = {list(EYE)}
target = {list(TARGET)}
fovy = {FOVY}
near = 0.1
far = 50.0
[[lights]]
type = "point"
position = [2.0, 3.0, 2.0]
"""


def scene_of(text: str):
    return build_scene(tomllib.loads(HEAD + text))


def render(scene) -> np.ndarray:
    with Renderer(W, H) as r:
        return r.render(scene)[..., :3]


def pixel(p, eye=EYE, target=TARGET, fovy=FOVY, size=(W, H)) -> tuple[float, float]:
    """(column, row from the top) of a world point seen from the scene camera, with numpy."""
    w, h = size
    clip = T.perspective(np.radians(fovy), w / h, 0.1, 50.0).astype(np.float64) @ \
        T.look_at(eye, target, UP).astype(np.float64) @ np.r_[np.asarray(p, float), 1.0]
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * w, h - (ndc[1] + 1) / 2 * h


def has_colour_near(img, p, colour, radius=2, tol=6) -> bool:
    x, y = pixel(p)
    c = np.round(np.asarray(colour) * 255)
    x0, x1 = max(0, int(x) - radius), min(W, int(x) + radius + 1)
    y0, y1 = max(0, int(y) - radius), min(H, int(y) + radius + 1)
    patch = img[y0:y1, x0:x1].astype(int)
    return bool(np.any(np.all(np.abs(patch - c) <= tol, axis=-1)))


def count_colour(img, colour, tol=6) -> int:
    c = np.round(np.asarray(colour) * 255)
    return int(np.sum(np.all(np.abs(img.astype(int) - c) <= tol, axis=-1)))


# --- where the overlays are drawn ----------------------------------------------------------------

def test_the_axes_tips_are_in_their_colours():
    img = render(scene_of("[debug]\naxes = 1.5\nauto_labels = false\n"))
    for k in range(3):
        tip = np.zeros(3)
        tip[k] = 1.5
        assert has_colour_near(img, tip, AXIS_COLORS[k]), "XYZ"[k]
        assert has_colour_near(img, tip * 0.5, AXIS_COLORS[k]), "XYZ"[k]  # the axis's middle too
    assert count_colour(img, AXIS_COLORS[0]) > 30


def test_no_debug_section_draws_nothing_and_the_technique_is_what_draws():
    scene = scene_of("[debug]\naxes = 1.5\n")
    with Renderer(W, H, techniques=()) as r:
        plain = r.render(scene)[..., :3]
    assert count_colour(plain, AXIS_COLORS[0]) == 0
    assert count_colour(render(scene), AXIS_COLORS[0]) > 30


@pytest.mark.parametrize("kind", ["face", "vertex"])
def test_a_normal_line_ends_where_the_normal_matrix_says(kind):
    text = """
[[objects]]
name = "box"
mesh = "cube"
color = [0.7, 0.7, 0.7]
transform = [ { rotate_y = 30 }, { scale = [1.6, 0.8, 1.0] } ]
[debug]
normals = { objects = ["box"], kind = "%s", length = 0.6 }
""" % kind
    scene = scene_of(text)
    img = render(scene)
    item = scene.collect()[0]
    m = np.asarray(item.model, float)
    mesh = item.mesh
    if kind == "face":
        tris = mesh.triangles()
        starts = mesh.positions[tris].mean(axis=1)
        normals = mesh.face_normals()
    else:
        starts, normals = mesh.positions, mesh.attributes["normal"]
    n = normals @ np.linalg.inv(m[:3, :3])  # (M⁻ᵀ n) row by row
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    ends = T.transform_points(m, starts) + 0.6 * n
    view_dir = np.subtract(EYE, TARGET)
    facing = [e for e, nn in zip(ends, n) if np.dot(nn, view_dir) > 0.3]  # ends not hidden behind other lines
    assert facing
    for e in facing:
        assert has_colour_near(img, e, NORMAL_COLOR), e
    assert count_colour(img, NORMAL_COLOR) > 50


def _volume_corners(P: np.ndarray, V: np.ndarray) -> np.ndarray:
    inv = np.linalg.inv(P.astype(np.float64) @ V.astype(np.float64))
    ndc = np.array([[x, y, z, 1.0] for z in (-1, 1) for x in (-1, 1) for y in (-1, 1)])
    w = ndc @ inv.T
    return w[:, :3] / w[:, 3:]


def test_the_frustum_of_a_second_camera_has_its_corners_where_its_matrices_put_them():
    eye2, target2 = (0.0, 0.3, 2.5), (0.0, 0.0, -1.0)
    text = f"""
[debug.view_volume]
eye = {list(eye2)}
target = {list(target2)}
fovy = 40
near = 0.5
far = 3.0
aspect = 1.5
color = [1.0, 0.0, 0.0]
camera = false
"""
    img = render(scene_of(text))
    P = T.perspective(np.radians(40.0), 1.5, 0.5, 3.0)
    V = T.look_at(eye2, target2, UP)
    for c in _volume_corners(P, V):
        assert has_colour_near(img, c, (1.0, 0.0, 0.0)), c
    assert has_colour_near(img, eye2, (1.0, 0.0, 0.0))  # the pyramid's apex: lines from the eye


def test_an_ortho_view_volume_is_a_box_with_its_corners_in_place():
    text = """
[debug.view_volume]
projection = "ortho"
eye = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
left = -1.0
right = 0.6
bottom = -0.5
top = 0.8
near = 1.0
far = 4.0
color = [0.0, 0.0, 1.0]
camera = false
"""
    img = render(scene_of(text))
    # eye at z = 3 looking down −Z: x in [left, right], y in [bottom, top], z in [3 − far, 3 − near]
    for x in (-1.0, 0.6):
        for y in (-0.5, 0.8):
            for z in (2.0, -1.0):
                assert has_colour_near(img, (x, y, z), (0.0, 0.0, 1.0)), (x, y, z)


def test_a_view_volume_can_name_a_view_and_a_view_does_not_draw_its_own():
    text = """
[[views]]
name = "book"
viewport = [0.0, 0.0, 0.5, 1.0]
camera = { eye = [0.0, 0.0, 3.0], target = [0.0, 0.0, 0.0], fovy = 30.0, near = 1.0, far = 4.0 }
[[views]]
name = "outside"
viewport = [0.5, 0.0, 0.5, 1.0]
camera = { eye = [6.0, 4.0, 6.0], target = [0.0, 0.0, -0.5], fovy = 45.0 }
[debug]
view_volume = { view = "book", color = [1.0, 0.0, 0.0] }
"""
    img = render(scene_of(text))
    left, right = img[:, : W // 2], img[:, W // 2:]
    assert count_colour(left, (1.0, 0.0, 0.0)) == 0
    assert count_colour(right, (1.0, 0.0, 0.0)) > 50


def test_n_l_r_v_start_at_the_nearest_vertex_and_point_where_figure_5_2_says():
    text = """
[[objects]]
name = "ball"
mesh = "sphere"
color = [0.7, 0.7, 0.7]
[debug]
vectors = { object = "ball", point = [0.3, 0.9, 0.4], length = 1.2 }
auto_labels = false
"""
    scene = scene_of(text)
    img = render(scene)
    mesh = scene.collect()[0].mesh
    i = int(np.argmin(np.linalg.norm(mesh.positions - [0.3, 0.9, 0.4], axis=1)))
    P = mesh.positions[i].astype(float)
    N = mesh.attributes["normal"][i].astype(float)
    N /= np.linalg.norm(N)
    L = np.subtract((2.0, 3.0, 2.0), P)
    L /= np.linalg.norm(L)
    R = 2 * np.dot(N, L) * N - L
    V = np.subtract(EYE, P)
    V /= np.linalg.norm(V)
    for name, vec in zip("NLRV", (N, L, R, V)):
        assert has_colour_near(img, P + 1.2 * vec, VECTOR_COLORS[name]), name
        assert has_colour_near(img, P + 0.6 * vec, VECTOR_COLORS[name]), name
    assert abs(np.dot(R, N) - np.dot(L, N)) < 1e-9  # R is L mirrored about N


def test_a_label_s_glyph_pixels_are_beside_its_projected_anchor():
    at = (0.4, 0.3, -0.2)
    text = f'[debug]\nlabels = [{{ text = "NL", at = {list(at)}, color = [1.0, 0.0, 0.0], size = 2, ' \
           f'offset = [4, 4], halo = false }}]\n'
    img = render(scene_of(text))
    x, y = pixel(at)
    red = np.all(img.astype(int) == [255, 0, 0], axis=-1)
    ys, xs = np.nonzero(red)
    expected = 4 * (int(glyph("N").sum()) + int(glyph("L").sum()))  # every glyph texel is 2×2 pixels
    assert len(xs) == expected
    # The text's lower-left corner is 4 pixels right of and above the anchor's pixel (±1 for rounding).
    assert abs(xs.min() - (int(x) + 4)) <= 1
    assert abs(ys.max() - (int(y) - 4)) <= 1
    assert xs.max() - xs.min() + 1 == (2 * ADVANCE - 1) * 2
    assert ys.max() - ys.min() + 1 == GLYPH_H * 2


def test_axis_labels_are_drawn_with_a_halo_near_the_tips():
    img = render(scene_of("[debug]\naxes = 1.2\n"))
    with_labels = count_colour(img, AXIS_COLORS[1])
    bare = count_colour(render(scene_of("[debug]\naxes = 1.2\nauto_labels = false\n")), AXIS_COLORS[1])
    assert with_labels > bare + 20  # the Y's glyph pixels


def test_local_frames_sit_at_each_object_s_origin_along_its_axes():
    text = """
[[objects]]
name = "arm"
transform = [ { translate = [0.5, 0.2, 0.0] }, { rotate_z = 90 }, { scale = 3.0 } ]
  [[objects.children]]
  name = "hand"
  mesh = "cube"
  transform = [ { translate = [0.4, 0.0, 0.0] } ]
[debug]
frames = { objects = ["arm"], length = 0.8 }
"""
    img = render(scene_of(text))
    origin = np.array([0.5, 0.2, 0.0])
    # rotate_z 90: local X is world +Y, local Y is world −X; the scale does not lengthen the axes
    assert has_colour_near(img, origin + [0.0, 0.8, 0.0], AXIS_COLORS[0])
    assert has_colour_near(img, origin + [-0.8, 0.0, 0.0], AXIS_COLORS[1])
    assert has_colour_near(img, origin + [0.0, 0.0, 0.8], AXIS_COLORS[2])


def test_lights_are_drawn_at_their_positions():
    from sintesis.scene.sections.debug import LIGHT_COLOR
    img = render(scene_of('[[lights]]\ntype = "point"\nposition = [0.5, 1.0, -0.5]\n[debug]\nlights = 0.3\n'))
    for p in ((0.5, 1.0, -0.5), (0.8, 1.0, -0.5), (0.5, 0.7, -0.5)):  # the star's centre and two of its points
        assert has_colour_near(img, p, LIGHT_COLOR), p


def test_every_character_of_the_font_has_a_cell_and_the_halo_surrounds_the_glyph():
    atlas, cells = glyph_atlas()
    assert set(cells) == set(CHARACTERS)
    for ch in "AXN0θ":
        x, y = cells[ch]
        cell = atlas[y:y + 9, x:x + 7]
        assert np.array_equal(cell[1:8, 1:6, 0] > 0, glyph(ch))
        assert np.all(cell[..., 1][cell[..., 0] > 0] > 0)
        assert cell[..., 1].sum() > cell[..., 0].sum()


# --- bad input: one line naming the key, exit status 2, no image ---------------------------------

BAD = [
    ("nromals = true", "debug.nromals: unknown key"),
    ('axes = "yes"', "debug.axes"),
    ("normals = { objects = true, kind = \"edges\" }", "debug.normals.kind"),
    ("normals = { objects = [\"nope\"] }", "debug.normals.objects: no object named 'nope'"),
    ("frames = [\"arm\"]", "debug.frames: no object named 'arm'"),
    ("vectors = { object = \"ghost\", point = [0, 1, 0] }", "debug.vectors.object: no object named 'ghost'"),
    ("vectors = { object = \"ball\", point = [0, 1] }", "debug.vectors.point"),
    ("vectors = { object = \"ball\", point = [0, 1, 0], light = 4 }", "debug.vectors.light"),
    ("view_volume = { view = \"side\" }", "debug.view_volume.view: no view named 'side'"),
    ("view_volume = { eye = [1, 1, 1], target = [1, 1, 1] }", "debug.view_volume"),
    ("labels = [{ text = \"ñ\", at = [0, 0, 0] }]", "debug.labels[0].text"),
    ("labels = [{ text = \"x\", at = [0, 0, 0], colour = [1, 0, 0] }]", "debug.labels[0].colour: unknown key"),
    ("width = 0", "debug.width"),
    ("views = [\"side\"]", "debug.views: no view named 'side'"),
    ("labels = [{ text = \"x\", at = [0, 0, 0], object = \"arm\" }]", "debug.labels[0].object: no object named"),
]


@pytest.mark.parametrize("line,message", BAD, ids=[b[1].split(":")[0] + "-" + str(i) for i, b in enumerate(BAD)])
def test_bad_debug_input_is_one_line_naming_the_key(run_cli, tmp_path, line, message):
    path = tmp_path / "scene.toml"
    path.write_text(HEAD + '[[objects]]\nname = "ball"\nmesh = "sphere"\n[debug]\n' + line + "\n")
    out = tmp_path / "out.png"
    code, _, err = run_cli("render", path, "-o", out)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert "scene.toml" in lines[0] and message in lines[0], lines[0]
    assert not out.exists()


def test_a_label_can_follow_an_object_and_overlays_can_keep_to_named_views():
    text = """
[[views]]
name = "left"
viewport = [0.0, 0.0, 0.5, 1.0]
camera = { eye = [3.0, 2.5, 4.0], target = [0.0, 0.0, 0.0], fovy = 45.0 }
[[views]]
name = "right"
viewport = [0.5, 0.0, 0.5, 1.0]
camera = { eye = [3.0, 2.5, 4.0], target = [0.0, 0.0, 0.0], fovy = 45.0 }
[[objects]]
name = "arm"
transform = [ { translate = [0.5, 0.0, 0.0] }, { rotate_z = 90 } ]
[debug]
views = ["right"]
labels = [{ text = "X", object = "arm", at = [0.6, 0.0, 0.0], color = [1.0, 0.0, 0.0], halo = false }]
"""
    img = render(scene_of(text))
    red = np.all(img.astype(int) == [255, 0, 0], axis=-1)
    assert not red[:, : W // 2].any()  # not in the view "left"
    ys, xs = np.nonzero(red)
    assert len(xs) == 4 * int(glyph("X").sum())
    # the right view is W/2 wide: project (0.5, 0.6, 0) — the arm's local (0.6, 0, 0) — into it
    x, y = pixel((0.5, 0.6, 0.0), size=(W // 2, H))
    assert abs(xs.min() - (W // 2 + int(x) + 4)) <= 1
    assert abs(ys.max() - (int(y) - 4)) <= 1

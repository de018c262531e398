"""The Python API as a new user meets it (issue: defaults that show something, one meaning per key).

References are independent of the renderer: Lambert's law at the sphere's nearest point (its normal
points at the eye, so N·L is the eye-space light direction's z), and the scene file's own meaning of
the same material.
"""

from __future__ import annotations

import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import sintesis
from sintesis import Camera, Light, Material, Mesh, Node, Renderer, Scene, make_primitive, render_scene
from sintesis.errors import ContextError, ParameterError, SintesisError
from sintesis.scene.scene import DEFAULT_LIGHT_EYE_DIRECTION

ROOT = Path(__file__).resolve().parents[2]


def _lambert_centre(kd, ka_la, n_dot_l):
    return np.clip(np.asarray(ka_la) + np.asarray(kd) * max(n_dot_l, 0.0), 0, 1) * 255


def _sphere_scene(**kw):
    return Scene(nodes=[Node("b", make_primitive("sphere", segments=64, rings=32), **kw)])


def test_a_sphere_with_no_light_material_or_camera_is_lit_grey_framed_and_not_blank():
    img = render_scene(_sphere_scene(), 120, 90)
    rgb = img[..., :3].astype(float)
    background = np.all(img[..., :3] == 255, axis=2)
    assert 0.15 < 1 - background.mean() < 0.9  # the camera framed it: a good part of the picture, not all
    d = np.asarray(DEFAULT_LIGHT_EYE_DIRECTION, float)
    n_dot_l = -d[2] / np.linalg.norm(d)  # N = +z (towards the eye) at the centre; L = -direction
    expected = _lambert_centre((0.8,) * 3, (0.2 * 0.8 * 0.2,) * 3, n_dot_l)
    assert np.allclose(rgb[45, 60], expected, atol=6), (rgb[45, 60], expected)
    ys, xs = np.nonzero(~background)
    cy, cx = ys.mean(), xs.mean()
    upper_left = rgb[ys[(ys < cy) & (xs < cx)], xs[(ys < cy) & (xs < cx)]]
    lower_right = rgb[ys[(ys > cy) & (xs > cx)], xs[(ys > cy) & (xs > cx)]]
    assert upper_left.mean() > lower_right.mean() + 40  # the key light comes from above left of the camera


def test_the_default_light_is_off_with_the_switch_and_when_any_light_is_given():
    dark = render_scene(Scene(nodes=_sphere_scene().nodes, default_light=False), 120, 90)
    assert dark[45, 60, :3].max() <= 2  # no light, no ambient: black, as the book's equations say
    behind = Light(type="directional", direction=(0.0, 0.0, 1.0), La=(0.0, 0.0, 0.0))  # rays towards the eye
    img = render_scene(Scene(nodes=_sphere_scene().nodes, lights=[behind], camera=Camera(eye=(0, 0, 5))), 120, 90)
    assert img[45, 60, :3].max() <= 2  # only the given light: it lights the far side


def test_material_kd_means_what_a_scene_file_material_table_means(tmp_path):
    (tmp_path / "s.toml").write_text(
        "[camera]\neye = [0, 0, 4]\n[[lights]]\ndirection = [-0.3, -0.5, -1]\n"
        "[[objects]]\nmesh = { primitive = \"sphere\", segments = 48, rings = 24 }\nmaterial = { kd = [1, 0, 0] }\n")
    from_file = sintesis.load_scene(tmp_path / "s.toml")
    mat = from_file.nodes[0].material
    assert mat.shading == "phong" and Material(kd=(1, 0, 0)).shading == "phong"
    python = Scene(nodes=[Node("", make_primitive("sphere", segments=48, rings=24), Material(kd=(1, 0, 0), color=(1, 1, 1)))],
                   camera=from_file.camera, lights=from_file.lights)
    a, b = render_scene(from_file, 96, 72), render_scene(python, 96, 72)
    assert np.array_equal(a, b)
    assert a[36, 48, 0] > 150 and a[36, 48, 1] < 40  # lit red, not the unlit white or black


def test_a_numpy_mesh_without_normals_is_lit_with_smooth_normals():
    ball = make_primitive("sphere", segments=48, rings=24)
    bare = Mesh({"position": ball.positions}, ball.indices)
    assert not bare.has("normal")
    img = render_scene(Scene(nodes=[Node("n", bare, Material(kd=(1, 0, 0)))]), 120, 90)
    d = np.asarray(DEFAULT_LIGHT_EYE_DIRECTION, float)
    expected = _lambert_centre((1, 0, 0), (0.2 * 0.8 * 0.2,) * 3, -d[2] / np.linalg.norm(d))
    assert np.allclose(img[45, 60, :3], expected, atol=8), (img[45, 60, :3], expected)
    lit = img[..., 0][img[..., 1] < 200]
    assert lit.max() - lit.min() > 100  # shaded across the sphere, not one flat (black) colour


def test_trimesh_objects_and_anything_with_vertices_and_faces_are_meshes():
    trimesh = pytest.importorskip("trimesh")
    ico = trimesh.creation.icosphere(subdivisions=3)
    box = trimesh.creation.box(extents=(1, 1, 1))
    box.apply_translation((3, 0, 0))
    scene = trimesh.Scene([ico, box])

    class Plain:
        vertices, faces = ico.vertices, ico.faces

    imgs = [render_scene(Scene(nodes=[Node("t", m, Material(color="tomato"))]), 80, 60) for m in (ico, Plain())]
    assert np.array_equal(imgs[0], imgs[1])
    assert imgs[0][30, 40, 0] > imgs[0][30, 40, 2] + 80  # red-orange
    node = Node("both", scene)
    lo, hi = node.mesh.bounds()
    assert np.allclose(lo, [-1, -1, -1], atol=1e-6) and np.allclose(hi, [3.5, 1, 1], atol=1e-6)
    with pytest.raises(SintesisError, match="vertices and faces"):
        Node("x", object())


def test_textures_from_numpy_arrays_and_pillow_images():
    from PIL import Image
    check = np.zeros((2, 2, 3), np.uint8)
    check[0, 0] = check[1, 1] = (255, 0, 0)
    check[0, 1] = check[1, 0] = (0, 0, 255)
    plane = make_primitive("plane")
    out = []
    for tex in (check, Image.fromarray(check)):
        mat = Material(color=(1, 1, 1), shading="unlit", textures=[tex])  # modulate: texel × colour
        mat.textures[0] = mat.textures[0].with_sampler(filter="nearest")
        out.append(render_scene(Scene(nodes=[Node("p", plane, mat)]), 64, 64))
    assert np.array_equal(out[0], out[1])
    rgb = out[0][..., :3].reshape(-1, 3)
    colours = {tuple(int(x) for x in c) for c in rgb}
    assert {(255, 0, 0), (0, 0, 255)} <= colours  # the texels themselves (nearest filtering)


def test_renderer_misuse_is_one_line_sintesis_errors():
    r = Renderer(16, 16)
    with pytest.raises(ParameterError, match="expected a sintesis Scene"):
        r.render(None)
    r.release()
    with pytest.raises(ContextError, match="released"):
        r.render(Scene())
    with pytest.raises(ParameterError, match="positive whole numbers"):
        render_scene(Scene(), 0, 0)
    with pytest.raises(ParameterError, match="expected a sintesis Scene"):
        render_scene(None)


def test_a_renderer_used_from_another_thread_says_so():
    r = Renderer(16, 16)
    caught = []

    def use():
        try:
            r.render(Scene())
        except SintesisError as exc:
            caught.append(exc)
    t = threading.Thread(target=use)
    t.start()
    t.join()
    try:
        assert len(caught) == 1 and isinstance(caught[0], ContextError)
        assert "thread" in str(caught[0]) and "\n" not in str(caught[0])
        assert r.render(Scene()).shape == (16, 16, 4)  # still fine in its own thread
    finally:
        r.release()


def test_render_animation_and_animation_frames(tmp_path):
    pytest.importorskip("imageio")
    sc = Scene(nodes=[Node("c", make_primitive("cube"), Material(color="tomato"), [{"rotate_y": "time * 90"}])],
               size=(48, 32))
    assert sc.frames(3, fps=4) == [(0, 0.0), (1, 0.25), (2, 0.5)]
    report = sintesis.render_animation(sc, tmp_path / "out.gif", frames=4, fps=4, progress=False)
    assert report.rendered == [0, 1, 2, 3] and report.size == (48, 32)
    from sintesis.animation.video import read_video
    film = read_video(tmp_path / "out.gif")
    frames = list(sintesis.animation_frames(sc, frames=4, fps=4))
    assert film.shape == (4, 32, 48, 3) and len(frames) == 4
    assert np.abs(film[0].astype(int) - frames[0][..., :3]).mean() < 8  # the GIF's palette, no more
    assert np.abs(frames[0].astype(int) - frames[2]).max() > 50  # it turns
    with pytest.raises(ParameterError, match="frames"):
        sintesis.render_animation(sc, tmp_path / "x.gif", frames=0)


def test_python_dash_m_sintesis_help():
    import os
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    out = subprocess.run([sys.executable, "-m", "sintesis", "--help"], capture_output=True, text=True, env=env,
                         timeout=120)
    assert out.returncode == 0 and "usage: sintesis" in out.stdout and "render" in out.stdout


@pytest.mark.parametrize("time", ["x", float("nan"), float("inf"), None])
def test_render_times_must_be_finite_numbers(time):
    with Renderer(8, 8) as r:
        with pytest.raises(ParameterError, match="time must be a finite number"):
            r.render(Scene(), time=time)


def test_a_scene_file_without_lights_gets_the_default_light_unless_render_default_light_is_false(tmp_path):
    body = "[camera]\neye = [0, 0, 4]\n[[objects]]\nmesh = \"sphere\"\nmaterial = { kd = [1, 0, 0] }\n"
    (tmp_path / "lit.toml").write_text(body)
    (tmp_path / "dark.toml").write_text("[render]\ndefault_light = false\n" + body)
    lit = render_scene(sintesis.load_scene(tmp_path / "lit.toml"), 96, 72)
    dark = render_scene(sintesis.load_scene(tmp_path / "dark.toml"), 96, 72)
    assert lit[36, 48, 0] > 100 and lit[36, 48, 1] < 40  # the default light on a red sphere
    assert dark[36, 48, :3].max() <= 2  # the switch: no light at all, black as the equations say

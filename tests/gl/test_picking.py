"""Picking (section 10.3): ID colours, nearest wins, thousands of objects, triangle, depth and world position."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.geometry.primitives import make_primitive
from sintesis.render import Renderer
from sintesis.render.picking import MAX_ID, Picker, draw_ids, pick, picker_for, unproject
from sintesis.scene import Camera, Material, Node, Scene, build_scene

from ..conftest import EXAMPLES

QUAD = make_primitive("quad")  # (−1, −1)…(1, 1) in z = 0, facing +Z; triangles (0,1,2), (0,2,3)


def flat_scene(nodes, camera, size=(64, 64)) -> Scene:
    return Scene(nodes=list(nodes), camera=camera, size=size)


def node(name, z, x=0.0, y=0.0, s=1.0, mesh=QUAD, pickable=True) -> Node:
    m = np.eye(4, dtype=np.float32)
    m[:3, :3] *= s
    m[:3, 3] = (x, y, z)
    return Node(name=name, mesh=mesh, material=Material(color=(1, 1, 1), shading="unlit"), transform=m,
                pickable=pickable)


ORTHO = Camera(projection="ortho", eye=(0, 0, 10), target=(0, 0, 0), left=-2, right=2, bottom=-2, top=2,
               near=1, far=20)


# --- the encoding ---------------------------------------------------------------
@pytest.mark.parametrize("ident", [1, 255, 256, 0xFFFF, 0x10000, 0x7F7F7F, 0xABCDEF, MAX_ID - 1, MAX_ID])
def test_large_ids_survive_the_gl_conversion(ident):
    scene = flat_scene([node("big", 0.0, s=3.0)], ORTHO, (2, 1))
    with Renderer(2, 1) as r:
        p = Picker(r)
        frame = r.frames(scene, target=p.target)[0]
        p.target.clear()
        draw_ids(r, frame, frame.items[0], ident)
        got, prim, inst, depth = p.target.read_pixel(1, 0)
    assert got == ident and prim in (0, 1) and inst == 0
    assert depth == pytest.approx((10 - 1) / (20 - 1), abs=1e-6)  # parallel: depth is linear in distance


def test_picking_id_out_of_range_is_an_error():
    scene = flat_scene([node("a", 0.0)], ORTHO, (2, 2))
    with Renderer(2, 2) as r:
        p = Picker(r)
        frame = r.frames(scene, target=p.target)[0]
        with pytest.raises(ParameterError, match="24 bits"):
            draw_ids(r, frame, frame.items[0], MAX_ID + 1)


# --- nearest wins ---------------------------------------------------------------------
@pytest.mark.parametrize("order", ["near first", "far first"])
@pytest.mark.parametrize("camera", ["ortho", "perspective"])
def test_overlapping_objects_nearest_wins_in_both_draw_orders(order, camera):
    near = node("near", 1.0, x=-0.5)      # covers x in [-1.5, 0.5]
    far = node("far", -1.0, x=0.5)        # covers x in [-0.5, 1.5]
    nodes = [near, far] if order == "near first" else [far, near]
    cam = ORTHO if camera == "ortho" else Camera(eye=(0, 0, 10), target=(0, 0, 0), fovy=30, near=1, far=30)
    scene = flat_scene(nodes, cam)
    with Renderer(64, 64) as r:
        p = Picker(r)
        buf = p.id_buffer(scene)
        names = {i: it.name for i, it in buf.items.items()}
        # Window x of world x, from the camera's own projection (y = 0 row is the image's middle).
        def col(wx, wz):
            m = cam.projection_matrix(1.0) @ cam.view_matrix()
            q = m @ np.array([wx, 0.0, wz, 1.0])
            return int((q[0] / q[3] + 1) / 2 * 64)
        row = 32
        assert names[int(buf.ids[row, col(0.0, 1.0)])] == "near"          # overlap: the nearer one
        assert names[int(buf.ids[row, col(1.2, -1.0)])] == "far"          # only the far one
        assert names[int(buf.ids[row, col(-1.2, 1.0)])] == "near"
        assert p.pick(scene, col(0.0, 1.0), row).name == "near"
        assert p.pick(scene, col(1.2, -1.0), row).name == "far"
        assert p.pick(scene, 0, 0) is None                                 # background


def test_unpickable_objects_still_hide_what_is_behind_them():
    scene = flat_scene([node("glass", 1.0, pickable=False), node("behind", -1.0)], ORTHO)
    with Renderer(64, 64) as r:
        assert Picker(r).pick(scene, 32, 32) is None
    scene = flat_scene([node("glass", 1.0, x=-5, pickable=False), node("behind", -1.0)], ORTHO)
    with Renderer(64, 64) as r:
        assert Picker(r).pick(scene, 32, 32).name == "behind"


# --- thousands of objects ---------------------------------------------------------
def test_4096_one_pixel_objects_each_give_back_their_id():
    n = 64
    cam = Camera(projection="ortho", eye=(0, 0, 5), target=(0, 0, 0), left=0, right=n, bottom=0, top=n,
                 near=1, far=10)
    nodes = []
    for row in range(n):          # row 0 at the top of the image
        for c in range(n):
            nodes.append(node(f"q{row}_{c}", 0.0, x=c + 0.5, y=n - row - 0.5, s=0.4))
    scene = flat_scene(nodes, cam, (n, n))
    with Renderer(n, n) as r:
        p = Picker(r)
        buf = p.id_buffer(scene)
        # A single pick draws only the objects whose bounds reach its pixel: same answers.
        rng = np.random.default_rng(3)
        for x, y in rng.integers(0, n, size=(6, 2)):
            assert p.pick(scene, x, y).id == buf.ids[y, x]
    expected = np.arange(1, n * n + 1, dtype=np.uint32).reshape(n, n)   # DrawItem.id: 1-based, in order
    np.testing.assert_array_equal(buf.ids, expected)
    assert buf.at(5, 7).name == "q7_5" and buf.at(63, 0).name == "q0_63"
    assert len(np.unique(buf.ids)) == n * n


# --- triangle, instance, depth and world position -----------------------------------------
def test_the_triangle_under_the_pixel():
    scene = flat_scene([node("quad", 0.0)], ORTHO)
    with Renderer(64, 64) as r:
        p = Picker(r)
        lower_right = p.pick(scene, 40, 40)   # below the diagonal from (−1,−1) to (1,1): triangle (0, 1, 2)
        upper_left = p.pick(scene, 24, 24)    # above it: triangle (0, 2, 3)
    assert lower_right.primitive == 0 and list(lower_right.triangle) == [0, 1, 2]
    assert upper_left.primitive == 1 and list(upper_left.triangle) == [0, 2, 3]
    for hit in (lower_right, upper_left):     # the world point lies inside the triangle reported
        a, b, c = (QUAD.positions[i].astype(np.float64) for i in hit.triangle)
        w = np.linalg.solve(np.c_[b - a, c - a][:2], (hit.world - a)[:2])
        assert w.min() >= 0 and w.sum() <= 1


def test_the_instance_under_the_pixel():
    scene = flat_scene([node("row", 0.0, x=-1.5, s=0.4)], ORTHO)
    with Renderer(64, 64) as r:
        p = Picker(r)
        frame = r.frames(scene, target=p.target)[0]
        p.target.clear()
        draw_ids(r, frame, frame.items[0], 7, instances=3, instance_step=(3.75, 0, 0))  # copies at x = −1.5, 0, 1.5
        ids, prim, inst, _ = p.target.read_all()
    cols = [int((x + 2) / 4 * 64) for x in (-1.5, 0.0, 1.5)]
    assert [int(ids[32, c]) for c in cols] == [7, 7, 7]
    assert [int(inst[32, c]) for c in cols] == [0, 1, 2]
    assert inst[0, 0] == 0 and prim[0, 0] == -1 and ids[0, 0] == 0


@pytest.mark.parametrize("px", [(10, 50), (32, 40), (55, 60), (3, 33)])
def test_world_position_of_a_click_on_a_plane_is_the_ray_plane_intersection(px):
    eye, target, fovy = np.array([0.0, 4.0, 6.0]), np.array([0.0, 0.0, -1.0]), 50.0
    cam = Camera(eye=tuple(eye), target=tuple(target), fovy=fovy, near=0.5, far=40)
    floor = Node(name="floor", mesh=make_primitive("plane"), material=Material(shading="unlit"),
                 transform=np.diag([40.0, 1.0, 40.0, 1.0]).astype(np.float32))
    scene = flat_scene([floor], cam, (64, 64))
    with Renderer(64, 64) as r:
        hit = Picker(r).pick(scene, *px)
    # The analytic point: the ray from the eye through the pixel's centre, met with y = 0.
    f = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(f, [0, 1, 0])
    right /= np.linalg.norm(right)
    up = np.cross(right, f)
    t = math.tan(math.radians(fovy) / 2)
    nx, ny = (px[0] + 0.5) / 64 * 2 - 1, 1 - (px[1] + 0.5) / 64 * 2
    d = f + right * nx * t + up * ny * t
    point = eye + d * (-eye[1] / d[1])
    assert hit.name == "floor"
    np.testing.assert_allclose(hit.world, point, atol=2e-3 * np.linalg.norm(point - eye))
    # and its depth is the projection's depth of that point
    z_eye = -np.dot(point - eye, f)
    n_, f_ = 0.5, 40.0
    z_ndc = (-(f_ + n_) / (f_ - n_) * z_eye - 2 * f_ * n_ / (f_ - n_)) / -z_eye
    assert hit.depth == pytest.approx((z_ndc + 1) / 2, abs=2e-6)


def test_unproject_inverts_projection():
    cam = Camera(eye=(1, 2, 3), target=(0, 0, 0), fovy=60, near=0.1, far=50)
    view, proj = cam.view_matrix(), cam.projection_matrix(1.5)
    p = np.array([0.3, -0.2, 0.4, 1.0])
    c = proj.astype(np.float64) @ view.astype(np.float64) @ p
    ndc = c[:3] / c[3]
    vp = (10, 20, 300, 200)
    x, y = (ndc[0] + 1) / 2 * vp[2] + vp[0], (ndc[1] + 1) / 2 * vp[3] + vp[1]
    np.testing.assert_allclose(unproject(x, y, (ndc[2] + 1) / 2, view, proj, vp), p[:3], atol=1e-5)


# --- the pass is drawn only when asked ----------------------------------------------------
def test_picking_is_rendered_only_on_request_and_matches_the_image():
    from sintesis.app import ManualClock, Viewer
    from sintesis.scene import load_scene
    scene = load_scene(EXAMPLES / "scenes" / "picking.toml")
    messages = []
    v = Viewer(scene, 64, 48, clock=ManualClock(), out=messages.append)
    with Renderer(64, 48) as r:
        v.attach_renderer(r)
        for _ in range(3):
            v.render()
        assert v.picker.renders == 0
        plain = r.target.read()
        buf = picker_for(r).id_buffer(scene, camera=v.camera)
        assert v.picker.renders == 1
        sphere = next(i for i, it in buf.items.items() if it.name == "sphere")
        ys, xs = np.nonzero(buf.ids == sphere)
        x, y = int(np.median(xs)), int(np.median(ys))
        v.dispatch_mouse("left", "down", x, y)
        v.dispatch_mouse("left", "up", x, y)
        assert v.picker.renders == 2 and v.selection.name == "sphere" and messages == ["selected: sphere"]
        v.dispatch_mouse("left", "down", 5, 5)          # a drag never picks
        v.dispatch_motion(30, 5)
        v.dispatch_mouse("left", "up", 30, 5)
        assert v.picker.renders == 2
        v.control.reset()
        v.render()
        lit = r.target.read()
    # the highlight tints the selected object towards orange, and only it
    mask = buf.ids == sphere
    diff = lit[..., :3].astype(int) - plain[..., :3].astype(int)
    assert diff[mask][:, 0].mean() > 30
    assert np.abs(diff[~mask]).mean() < 3


def test_pick_matches_render_of_multi_view_scenes():
    raw = {"render": {"size": [64, 32]},
           "views": [{"viewport": [0, 0, 0.5, 1], "camera": {"eye": [0, 0, 5], "fit": True}},
                     {"viewport": [0.5, 0, 0.5, 1], "camera": {"eye": [5, 0, 0], "fit": True}}],
           "objects": [{"name": "ball", "mesh": "sphere", "transform": [{"translate": [0, 0, 0]}]}]}
    scene = build_scene(raw)
    left, right, none = pick(scene, 16, 16), pick(scene, 48, 16), pick(scene, 31, 1)
    assert left.name == right.name == "ball" and none is None
    assert (left.view, right.view) == (0, 1)
    # each view unprojects with its own camera: a point on the unit sphere, facing that view's eye
    np.testing.assert_allclose(np.linalg.norm(left.world), 1.0, atol=0.02)
    np.testing.assert_allclose(np.linalg.norm(right.world), 1.0, atol=0.02)
    assert left.world[2] > 0.9 and right.world[0] > 0.9


def test_pixels_outside_the_image_are_one_line_errors():
    scene = flat_scene([node("a", 0.0)], ORTHO)
    for x, y in ((64, 0), (-1, 3), (0, 64)):
        with pytest.raises(ParameterError, match="outside the 64x64 image"):
            pick(scene, x, y, 64, 64)


def test_the_instanced_id_pass_equals_one_draw_per_object(monkeypatch):
    """Objects sharing a mesh go through one instanced ID draw; ids, primitives, instances and depth are those
    of the one-draw-per-object pass, with mirrored, two-sided, unpickable and overlapping objects among them."""
    from sintesis import transforms as T
    from sintesis.render import batching
    cube = make_primitive("cube")
    rng = np.random.default_rng(8)
    nodes = []
    for i in range(40):
        m = T.translate(rng.uniform(-3, 3, 3)) @ T.rotate(rng.uniform(0, 6), rng.uniform(-1, 1, 3)) @ T.scale(0.6)
        if i % 5 == 0:
            m = m @ T.scale([-1, 1, 1])  # a mirroring matrix: its faces wind the other way
        mat = Material(shading="phong", color=(0.5, 0.5, 0.5), double_sided=(i % 7 == 0))
        nodes.append(Node(f"c{i}", cube, mat, m, pickable=(i % 9 != 0)))
    scene = Scene(nodes=nodes, camera=Camera(eye=(0, 0, 12), fovy=50), size=(96, 96))
    calls = []
    from sintesis.gl.resources import GpuMesh
    real = GpuMesh.render_instanced
    monkeypatch.setattr(GpuMesh, "render_instanced", lambda self, *a, **k: (calls.append(1), real(self, *a, **k))[1])
    with Renderer(96, 96) as r:
        inst = Picker(r).id_buffer(scene)
    assert calls  # the instanced path ran
    monkeypatch.setattr(batching, "MIN_INSTANCES", 10 ** 9)
    with Renderer(96, 96) as r:
        single = Picker(r).id_buffer(scene)
    for a, b in ((inst.ids, single.ids), (inst.primitive, single.primitive), (inst.instance, single.instance)):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_allclose(inst.depth, single.depth, atol=1e-6)
    seen = set(np.unique(inst.ids)) - {0}
    assert len(seen) > 15 and not seen & {i + 1 for i in range(40) if i % 9 == 0}  # unpickable: background

"""Chapter 11: curves and surfaces — Hermite, Bézier, B-spline curves and patches, the teapot."""

from __future__ import annotations

import numpy as np

from . import entry, px, render
from .compose import label, tile

CURVE = (0.1, 0.25, 0.75)
POLYGON = (0.6, 0.6, 0.6)
POINTS = (0.85, 0.15, 0.1)


def _ribbon(mesh, half: float):
    """A line mesh (strip, loop or lines, in z = 0) as quads ``2·half`` wide, points as small squares.

    Core-profile GL draws lines one pixel wide; the figures want them thicker.
    """
    from ..geometry import Mesh
    p = mesh.positions[:, :2].astype(np.float64)
    if mesh.mode == "points":
        d = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * half * 1.8
        quads = p[:, None, :] + d[None]
    else:
        if mesh.mode == "lines":
            seg = mesh.indices.reshape(-1, 2) if mesh.indices is not None else np.arange(len(p)).reshape(-1, 2)
        else:
            k = np.arange(len(p))
            seg = np.stack([k[:-1], k[1:]], 1)
            if mesh.mode == "line_loop":
                seg = np.vstack([seg, [len(p) - 1, 0]])
        a, b = p[seg[:, 0]], p[seg[:, 1]]
        t = b - a
        t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
        n = np.stack([-t[:, 1], t[:, 0]], 1) * half
        ext = t * half  # overlap the ends so joints have no notches
        quads = np.stack([a - n - ext, b - n + ext, b + n + ext, a + n - ext], 1)
    pos = np.concatenate([quads.reshape(-1, 2), np.zeros((quads.size // 2, 1))], 1)
    base = 4 * np.arange(len(quads))[:, None]
    idx = (base + np.array([0, 1, 2, 0, 2, 3])).reshape(-1)
    return Mesh({"position": pos}, idx)


def _nodes(*parts, half=None):
    """Scene nodes for (mesh, colour[, shading]) parts; lines and points unlit (as ribbons if ``half``)."""
    from ..scene import Material, Node
    out = []
    for k, part in enumerate(parts):
        mesh, color = part[0], part[1]
        shading = part[2] if len(part) > 2 else "unlit"
        if half is not None and not mesh.is_surface:
            mesh = _ribbon(mesh, half * (1.6 if mesh.mode == "points" else 1.0))
        mat = Material(color=color, shading=shading, double_sided=True,
                       ks=(0.35, 0.35, 0.35) if shading != "unlit" else (0, 0, 0), shininess=40.0,
                       features={"point_size": px(6.0)})
        out.append(Node(f"part{k}", mesh, mat))
    return out


def _flat(parts, bounds, size=(120, 120)):
    """Render 2D curves (z = 0) in an orthographic view of ``bounds`` = (xmin, xmax, ymin, ymax) with margins
    (``size`` that of the small picture: the lines are as thick, for their size, at any gallery scale)."""
    from ..scene import Camera, Scene
    x0, x1, y0, y1 = bounds
    w, h = size
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    half = max((x1 - x0) / 2 * h / w, (y1 - y0) / 2) * 1.12  # fit both ways, keep the aspect
    cam = Camera(projection="ortho", eye=(cx, cy, 5.0), target=(cx, cy, 0.0),
                 left=-half * w / h, right=half * w / h, bottom=-half, top=half, near=0.1, far=10.0)
    px = 2 * half / h  # world units per pixel
    # Later parts are drawn on top: give each a little z so depth testing keeps the order.
    nodes = _nodes(*parts, half=0.75 * px)
    from .. import transforms as T
    for k, node in enumerate(nodes):
        node.transform = T.translate((0.0, 0.0, 0.01 * k))
    return render(Scene(nodes=nodes, camera=cam, background=(1, 1, 1)), w, h, samples=4)


def _lit(parts, eye, target=(0, 0, 0), size=(120, 120), fovy=40.0, fit=False):
    from ..scene import Camera, Light, Scene
    cam = Camera(eye=eye, target=target, fovy=fovy)
    lights = [Light(direction=(-0.4, -1.0, -0.6), La=(0.35, 0.35, 0.35))]
    return render(Scene(nodes=_nodes(*parts), camera=cam, lights=lights, background=(1, 1, 1), fit=fit),
                  size[0], size[1], samples=4)


def _with_polygon(curve, points, closed=False):
    from ..curves import curve_mesh, points_mesh, polygon_mesh
    return [(polygon_mesh(points, closed=closed), POLYGON), (points_mesh(points), POINTS),
            (curve_mesh(curve, 64 * curve.segments + 1), CURVE)]


def _bounds(*arrays):
    p = np.concatenate([np.asarray(a)[:, :2] for a in arrays])
    return p[:, 0].min(), p[:, 0].max(), p[:, 1].min(), p[:, 1].max()


@entry("fig-11.1", "A solenoid: a 3D curve (figure 11.1)", spec=("C11.1",), chapter=11, source="Figure 11.1")
def figure_11_1() -> np.ndarray:
    from ..curves import solenoid_curve, tube_mesh
    curve = solenoid_curve(turns=5, radius=1.0, height=3.0, segments_per_turn=8)
    tube = tube_mesh(curve, radius=0.12, samples=400, sides=14)
    img = _lit([(tube, (0.8, 0.55, 0.2), "phong")], eye=(4.2, 3.6, 5.2), target=(0, 1.5, 0), size=(200, 200),
               fovy=38)
    return label(img, "40 cubic Hermite segments")


@entry("curves-11.2-11.4", "Hermite, Bézier and B-spline curves with their control polygons",
       spec=("C11.3", "C11.4", "C11.5", "C11.7"), chapter=11, source="Sections 11.2–11.4")
def curve_kinds() -> np.ndarray:
    from ..curves import BSpline, Bezier, Hermite, curve_mesh, points_mesh, polygon_mesh
    p1, p4, r1, r4 = np.array([0.0, 0.0]), np.array([3.0, 0.0]), np.array([3.0, 4.0]), np.array([3.0, -4.0])
    h = Hermite(p1, p4, r1, r4)
    k = 0.25  # tangents drawn at a quarter of their length
    tangents = np.array([p1, p1 + k * r1, p4, p4 + k * r4])
    from ..geometry import Mesh
    arrows = Mesh({"position": np.pad(tangents, ((0, 0), (0, 1)))}, mode="lines")
    herm = _flat([(arrows, (0.1, 0.6, 0.2)), (points_mesh([p1, p4]), POINTS), (curve_mesh(h, 129), CURVE)],
                 _bounds(tangents, h.sample(65)), (120, 104))
    bp = np.array([[0, 0], [0.6, 2.2], [2.6, 2.4], [3.0, 0.2]])
    bez = _flat(_with_polygon(Bezier(bp), bp), _bounds(bp), (120, 104))
    sp = np.array([[0, 0], [0.5, 2], [1.6, 2.3], [2.2, 0.3], [3.2, 0.1], [3.6, 2.0]])
    bsp = _flat(_with_polygon(BSpline(sp), sp), _bounds(sp), (120, 104))
    deg = np.array([[0, 0], [0.3, 2], [1, 2.4], [1.6, -0.4], [2.3, 2.6], [3.0, 1.8], [3.3, 0]])
    bez6 = _flat(_with_polygon(Bezier(deg), deg), _bounds(deg, Bezier(deg).sample(65)), (120, 104))
    return tile([herm, bez, bsp, bez6], ["Hermite P1 P4 R1 R4", "cubic Bézier", "B-spline, 6 points",
                                         "Bézier, degree 6"], cols=2)


@entry("bspline-open-closed", "An open and a closed uniform cubic B-spline on the same control points",
       spec=("C11.5", "C11.7"), chapter=11, source="Section 11.4")
def bspline_open_closed() -> np.ndarray:
    from ..curves import BSpline
    ang = np.radians(np.arange(0, 360, 45) + 10)
    r = np.where(np.arange(8) % 2 == 0, 1.0, 0.55)
    pts = np.stack([r * np.cos(ang), r * np.sin(ang)], 1)
    b = _bounds(pts)
    open_ = _flat(_with_polygon(BSpline(pts), pts), b)
    closed = _flat(_with_polygon(BSpline(pts, closed=True), pts, closed=True), b)
    return tile([open_, closed], ["open, 5 segments", "closed, 8 segments"])


@entry("exercise-11.5", "Equal steps in u against equal steps of arc length along a B-spline",
       spec=("C11.1",), chapter=11, source="Exercise 11.5")
def arc_length() -> np.ndarray:
    from ..curves import BSpline, curve_mesh, points_mesh
    # Control points bunched at the ends: equal steps in u crowd there and spread in the middle.
    pts = np.array([[0, 0], [0.1, 0.6], [0.2, 1.2], [0.3, 1.8], [3.5, 2.0], [4, 0], [4.1, 0.2]])
    c = BSpline(pts)
    n = 15
    by_u = c.point(np.linspace(0, c.segments, n))
    by_s = c.point_at(np.linspace(0, 1, n))
    b = _bounds(c.sample(200))
    left = _flat([(curve_mesh(c, 200), CURVE), (points_mesh(by_u), POINTS)], b, (120, 100))
    right = _flat([(curve_mesh(c, 200), CURVE), (points_mesh(by_s), POINTS)], b, (120, 100))
    return tile([left, right], ["point(u): equal du", "point_at(s): equal ds"])


@entry("continuity-joins", "Joins of two Bézier curves built C0, G1, C1, C2, labelled with what is measured at the join",
       spec=("C11.2",), chapter=11, source="Section 11.1.2")
def continuity_joins() -> np.ndarray:
    from ..curves import Bezier, continuity, curve_mesh, points_mesh, polygon_mesh
    a = np.array([[0.0, 0.0], [0.5, 1.5], [1.5, 1.8], [2.0, 1.0]])
    p1, p2, p3 = a[1], a[2], a[3]
    joins = {
        "C0": np.array([p3, [2.8, 2.0], [3.6, 1.6], [4.0, 0.2]]),
        "G1": np.array([p3, p3 + 0.4 * (p3 - p2), [3.2, -0.2], [4.0, 0.4]]),
        "C1": np.array([p3, 2 * p3 - p2, [3.6, 1.4], [4.0, 0.4]]),
        "C2": np.array([p3, 2 * p3 - p2, p1 - 4 * p2 + 4 * p3, [4.0, 0.4]]),
    }
    imgs, labels = [], []
    for name, b in joins.items():
        ca, cb = Bezier(a), Bezier(b)
        both = np.concatenate([a, b])
        parts = [(polygon_mesh(a), POLYGON), (polygon_mesh(b), POLYGON), (points_mesh(both), POINTS),
                 (curve_mesh(ca, 65), CURVE), (curve_mesh(cb, 65), (0.1, 0.55, 0.25))]
        imgs.append(_flat(parts, _bounds(both), (120, 84)))
        labels.append(" ".join(h for h in continuity(ca, cb).holds if h != "G0"))  # G0 is C0
    return tile(imgs, labels, cols=2)


def _wavy_grid(rows, cols, scale=1.0):
    # u along +x and v along −z, so that ∂u × ∂v points up (+y), towards the camera.
    x, z = np.meshgrid(np.linspace(-1.5, 1.5, rows), np.linspace(1.5, -1.5, cols), indexing="ij")
    y = 0.9 * np.sin(1.4 * x) * np.cos(1.1 * z) * scale
    return np.stack([x, y, z], -1)


@entry("fig-11.2", "A bicubic Bézier patch and its 16 control points (figure 11.2)",
       spec=("C11.6", "C11.7"), chapter=11, source="Figure 11.2")
def figure_11_2() -> np.ndarray:
    from ..curves import control_net_mesh, points_mesh
    from ..curves.surfaces import bezier_patch
    x, z = np.meshgrid(np.linspace(-1.5, 1.5, 4), np.linspace(1.5, -1.5, 4), indexing="ij")  # u × v = +y
    y = np.array([[0.0, 0.4, 0.2, 0.0], [0.3, 1.8, 1.2, 0.2], [0.2, 1.0, 1.6, 0.4], [0.0, 0.3, 0.5, 0.1]])
    g = np.stack([x, y, z], -1)  # the surface rises towards the four inner points but does not reach them
    mesh = bezier_patch(g, 24)
    img = _lit([(mesh, (0.3, 0.55, 0.85), "phong"), (control_net_mesh(g), (0.25, 0.25, 0.25)),
                (points_mesh(g.reshape(-1, 3)), POINTS)], eye=(3.4, 4.2, 4.6), target=(0, 0.4, 0),
               size=(200, 180), fovy=40)
    return label(img, "U·M·G·Mᵀ·Vᵀ, 16 control points")


@entry("patches-hermite-bspline", "A Hermite patch (corners, tangents, twists) and a B-spline surface on a 7×7 grid",
       spec=("C11.6", "C11.7"), chapter=11, source="Sections 11.6, 11.8")
def hermite_and_bspline_patches() -> np.ndarray:
    from ..curves import control_net_mesh, points_mesh
    from ..curves.surfaces import HermitePatch, bspline_patch
    from ..geometry import Mesh
    # Corner (a, b) at u = a, v = b; u runs along +x and v along −z so that ∂u × ∂v points up.
    corners = np.array([[[-1.5, 0.0, 1.5], [-1.5, 0.0, -1.5]], [[1.5, 0.0, 1.5], [1.5, 0.0, -1.5]]])
    tu = np.array([[[3.0, 2.5, 0.0]] * 2, [[3.0, -2.5, 0.0]] * 2])   # rising at u = 0, falling at u = 1
    tv = np.array([[[0.0, 1.5, -3.0], [0.0, -1.5, -3.0]]] * 2)        # the same across v: a rounded hump
    hp = HermitePatch.from_corners(corners, tu, tv)
    k = 0.25
    c = corners.reshape(-1, 3)
    arrows = np.concatenate([np.stack([c, c + k * tu.reshape(-1, 3)], 1), np.stack([c, c + k * tv.reshape(-1, 3)], 1)])
    eye = (3.4, 4.4, 4.6)
    herm = _lit([(hp.mesh(24), (0.85, 0.5, 0.3), "phong"),
                 (Mesh({"position": arrows.reshape(-1, 3)}, mode="lines"), (0.1, 0.5, 0.2)),
                 (points_mesh(c), POINTS)], eye=eye, size=(120, 120), fit=True)
    g = _wavy_grid(7, 7, 0.9)
    bs = _lit([(bspline_patch(g, 8), (0.35, 0.7, 0.45), "phong"), (control_net_mesh(g), (0.3, 0.3, 0.3))],
              eye=eye, size=(120, 120), fit=True)
    return tile([herm, bs], ["Hermite patch", "B-spline 7×7"])


@entry("fig-1.1-teapot", "The Utah teapot from its 32 Bézier patches, shaded and in wireframe (figures 1.1, 2.2)",
       spec=("C2.6", "C11.6", "C2.7"), chapter=11, source="Figures 1.1, 2.2")
def teapot_figure() -> np.ndarray:
    from ..geometry import make_primitive
    from ..scene import Camera, Light, Material, Node, Scene
    smooth = make_primitive("teapot", divisions=10)
    coarse = make_primitive("teapot", divisions=4)
    cam = Camera(eye=(5.5, 4.6, 6.5), target=(0.2, 1.4, 0), fovy=38)
    lights = [Light(direction=(-0.5, -1.0, -0.6), La=(0.3, 0.3, 0.3))]
    imgs = []
    for mesh, mat in ((smooth, Material(color=(0.8, 0.5, 0.25), shading="phong", ks=(0.6, 0.6, 0.6), shininess=60)),
                      (coarse, Material(color=(0.85, 0.85, 0.85), shading="phong", ks=(0.2, 0.2, 0.2),
                                        wireframe=(0.1, 0.1, 0.35)))):
        sc = Scene(nodes=[Node("teapot", mesh, mat)], camera=cam, lights=lights, background=(1, 1, 1))
        imgs.append(render(sc, 124, 124, samples=4))
    return tile(imgs, ["shaded (Phong)", f"{coarse.triangle_count} triangles"])

"""Chapter 2: polygonal modelling — meshes, primitives, strips, wireframe, vertex colours."""

from __future__ import annotations

import numpy as np

from . import entry, render_file
from .compose import tile


def _lit_scene(mesh, color=(0.3, 0.6, 0.9), wireframe=None, eye=(2.2, 1.6, 2.8), shading="phong"):
    from ..scene import Camera, Light, Material, Node, Scene
    mat = Material(color=color, shading=shading, ks=(0.3, 0.3, 0.3), wireframe=wireframe)
    cam = Camera(eye=eye, target=(0, 0, 0), fovy=40)
    light = Light(direction=(-0.5, -1.0, -0.7), La=(0.4, 0.4, 0.4))
    return Scene(nodes=[Node(mesh.name, mesh, mat)], camera=cam, lights=[light], background=(1, 1, 1), fit=True)


def _render(scene, w=128, h=128):
    from ..render import render_scene
    return render_scene(scene, w, h)


@entry("exercise-2.1", "The OBJ cube of Exercise 2.1, with its edges", spec=("C2.1", "C2.4", "C2.7"), chapter=2,
       source="Exercise 2.1")
def exercise_2_1() -> np.ndarray:
    return render_file("exercise_2_1.toml", (192, 192))


@entry("exercise-2.3", "Interpolated vertex colours (Exercise 2.3)", spec=("C2.8",), chapter=2, source="Exercise 2.3")
def exercise_2_3() -> np.ndarray:
    return render_file("exercise_2_3.toml", (192, 192))


@entry("primitives", "Primitives: cube, sphere, torus, cone, cylinder, plane", spec=("C2.6",), chapter=2,
       source="Section 2.1")
def primitives() -> np.ndarray:
    from ..geometry import make_primitive
    names = ["cube", "sphere", "torus", "cone", "cylinder", "plane"]
    imgs = []
    for n in names:
        sc = _lit_scene(make_primitive(n), eye=(2.2, 1.8, 2.8))
        if n == "plane":
            sc.nodes[0].material.double_sided = True
        imgs.append(_render(sc, 80, 80))
    return tile(imgs, names, cols=3)


@entry("figure-2.2-wireframe", "Wireframe overlay on a shaded mesh (figure 2.2 style)", spec=("C2.7",), chapter=2,
       source="Figure 2.2")
def wireframe_overlay() -> np.ndarray:
    from ..geometry import make_primitive
    m = make_primitive("torus", segments=24, sides=12)
    shaded = _render(_lit_scene(m, color=(0.9, 0.6, 0.2)), 120, 120)
    over = _render(_lit_scene(m, color=(0.9, 0.6, 0.2), wireframe=(0.1, 0.1, 0.1)), 120, 120)
    return tile([shaded, over], ["shaded", "shaded + wireframe"])


@entry("primitive-modes", "The seven primitive modes on the same six vertices", spec=("C2.2",), chapter=2,
       source="Section 2.2")
def primitive_modes() -> np.ndarray:
    from ..geometry import Mesh
    from ..render import render_scene
    from ..scene import Camera, Material, Node, Scene
    ang = np.radians([90, 150, 210, 270, 330, 30])
    hexagon = np.stack([np.cos(ang), np.sin(ang), np.zeros(6)], 1) * 0.85
    strip = hexagon[[1, 0, 2, 5, 3, 4]]
    cam = Camera(projection="ortho", eye=(0, 0, 1), left=-1, right=1, bottom=-1, top=1)
    imgs, labels = [], []
    for mode in ("points", "lines", "line_strip", "line_loop", "triangles", "triangle_strip", "triangle_fan"):
        pts = strip if mode == "triangle_strip" else hexagon
        colors = np.linspace([0.9, 0.2, 0.1], [0.1, 0.3, 0.9], len(pts))
        mesh = Mesh({"position": pts, "color": colors}, mode=mode)
        sc = Scene(nodes=[Node(mode, mesh, Material(double_sided=True, features={"point_size": 8.0}))], camera=cam)
        imgs.append(render_scene(sc, 72, 72))
        labels.append(mode)
    return tile(imgs, labels, cols=4)


@entry("exercise-2.2-strips", "Triangle strips of a sphere (Exercise 2.2), one colour per strip", spec=("C2.5",),
       chapter=2, source="Exercise 2.2")
def strips() -> np.ndarray:
    from ..geometry import Mesh, make_primitive, stripify
    from ..geometry.mesh import RESTART
    sphere = make_primitive("sphere", segments=16, rings=8)
    st, count = stripify(sphere)
    # Give each strip its own colour: duplicate the vertices strip by strip.
    rng = np.random.default_rng(7)
    runs = np.split(st.indices, np.nonzero(st.indices == RESTART)[0])
    pos, nor, col, idx = [], [], [], []
    base = 0
    for run in runs:
        run = run[run != RESTART]
        c = rng.uniform(0.2, 1.0, 3)
        pos.append(sphere.positions[run])
        nor.append(sphere.attributes["normal"][run])
        col.append(np.tile(c, (len(run), 1)))
        idx += list(range(base, base + len(run))) + [RESTART]
        base += len(run)
    m = Mesh({"position": np.concatenate(pos), "normal": np.concatenate(nor), "color": np.concatenate(col)},
             np.array(idx[:-1], dtype=np.uint32), "triangle_strip", restart=True)
    from . import compose
    img = _render(_lit_scene(m, shading="gouraud", eye=(2.0, 2.2, 2.6)), 160, 160)
    return compose.label(img, f"{count} strips for {sphere.triangle_count} triangles")


@entry("listing-2.3-program", "Listing 2.3 as a program file (book:listing-2.3): position and colour attributes, "
       "beside the built-in unlit program", spec=("C13.5", "C2.8"), chapter=2, source="Listing 2.3")
def listing_2_3_program() -> np.ndarray:
    import tomllib
    from ..render import render_scene
    from ..scene import build_scene
    from . import scene_path
    path = scene_path("exercise_2_3.toml")
    with open(path, "rb") as f:
        table = tomllib.load(f)
    # Like Listing 1.2 the listing uses the position as given (clip coordinates); an ortho view of −1..1
    # from +Z maps x and y to themselves, so the built-in program, drawn through it, shows the same.
    table["camera"].update(left=-1.0, right=1.0, bottom=-1.0, top=1.0)
    builtin = render_scene(build_scene(table, path), 128, 128)
    table["objects"][0]["program"] = "book:listing-2.3"
    book = render_scene(build_scene(table, path), 128, 128)
    return tile([book, builtin], ["book:listing-2.3", "built-in unlit"])


def _quad_edges(rings: int, segments: int) -> np.ndarray:
    """Line indices along the rows and the columns of a primitive's (rings+1)×(segments+1) grid: its quads' edges."""
    w = segments + 1
    idx = [(r * w + s, r * w + s + 1) for r in range(rings + 1) for s in range(segments)]
    idx += [(r * w + s, (r + 1) * w + s) for s in range(segments + 1) for r in range(rings)]
    return np.asarray(idx, np.uint32).ravel()


@entry("figure-2.1", "The same torus as quadrilaterals and as triangles (figure 2.1)", spec=("C2.1", "C2.7"),
       chapter=2, source="Figure 2.1")
def figure_2_1() -> np.ndarray:
    from ..geometry import make_primitive
    from ..geometry.mesh import Mesh
    from ..render import render_scene
    from ..scene import Camera, Light, Material, Node, Scene
    sides, segments = 8, 16
    ball = make_primitive("torus", radius=1.0, tube=0.42, segments=segments, sides=sides)
    n = ball.attributes["normal"]
    edges = Mesh({"position": ball.attributes["position"] + 0.004 * n}, _quad_edges(sides, segments),
                 mode="lines", name="quad edges")
    shade = Material(color=(0.3, 0.6, 0.9), shading="gouraud", ks=(0.3, 0.3, 0.3))
    cam = Camera(eye=(0.0, 2.3, 2.6), target=(0, 0, 0), fovy=45)
    light = Light(direction=(-0.5, -1.0, -0.7), La=(0.4, 0.4, 0.4))
    quads = Scene(nodes=[Node("ball", ball, shade), Node("edges", edges, Material(color=(0.05, 0.05, 0.1)))],
                  camera=cam, lights=[light], background=(1, 1, 1))
    tris = Scene(nodes=[Node("ball", ball, shade.with_(wireframe=(0.05, 0.05, 0.1)))], camera=cam, lights=[light],
                 background=(1, 1, 1))
    q = render_scene(quads, 192, 192, samples=4)
    t = render_scene(tris, 192, 192, samples=4)
    return tile([q, t], [f"{sides * segments} quadrilaterals", f"{ball.triangle_count} triangles"])

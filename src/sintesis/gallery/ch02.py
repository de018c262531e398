"""Chapter 2: polygonal modelling — meshes, primitives, strips, wireframe, vertex colours."""

from __future__ import annotations

import numpy as np

from . import entry, px, render, render_file
from .compose import tile


def _lit_scene(mesh, color=(0.3, 0.6, 0.9), wireframe=None, eye=(2.2, 1.6, 2.8), shading="phong"):
    from ..scene import Camera, Light, Material, Node, Scene
    mat = Material(color=color, shading=shading, ks=(0.3, 0.3, 0.3), wireframe=wireframe)
    cam = Camera(eye=eye, target=(0, 0, 0), fovy=40)
    light = Light(direction=(-0.5, -1.0, -0.7), La=(0.4, 0.4, 0.4))
    return Scene(nodes=[Node(mesh.name, mesh, mat)], camera=cam, lights=[light], background=(1, 1, 1), fit=True)


def _render(scene, w=128, h=128):
    return render(scene, w, h)


def _numbers(image: np.ndarray, camera, points, names, size: int = 11, hidden=()) -> np.ndarray:
    """Write each name beside its 3D point as ``camera`` projects it (vertex numbers on a figure);
    the points listed in ``hidden`` (behind the object) get grey numbers."""
    from PIL import Image, ImageDraw
    from .compose import _font
    img = np.asarray(image)[..., :3]
    h, w = img.shape[:2]
    pts = np.c_[np.asarray(points, float), np.ones(len(points))]
    clip = pts @ (camera.projection_matrix(w / h) @ camera.view_matrix()).T
    xy = (clip[:, :2] / clip[:, 3:4] * [0.5, -0.5] + 0.5) * [w, h]
    centre = xy.mean(axis=0)
    canvas = Image.fromarray(np.ascontiguousarray(img))
    draw, font = ImageDraw.Draw(canvas), _font(px(size))
    for k, ((x, y), name) in enumerate(zip(xy, names)):
        d = np.array([x, y]) - centre
        x, y = np.array([x, y]) + px(9) * d / max(float(np.linalg.norm(d)), 1e-6)  # outwards from the middle
        ink = (150, 150, 150) if k in hidden else (0, 0, 0)
        draw.text((x, y), str(name), fill=ink, font=font, anchor="mm", stroke_width=px(2), stroke_fill=(255, 255, 255))
    return np.asarray(canvas)


def _book_object():
    from ..geometry import load_mesh
    from . import scene_path
    return load_mesh(scene_path("meshes/cube.obj"))


def _front_and_back(mesh, camera) -> np.ndarray:
    """``mesh`` with the front of each face (its vertices counter-clockwise towards the eye) blue,
    its back red: drawn twice with back faces culled, once as wound and once wound the other way."""
    from ..geometry import Mesh
    from ..scene import Light, Material, Node, Scene
    turned = Mesh({"position": mesh.positions}, mesh.triangles()[:, [0, 2, 1]].reshape(-1), name="back")
    nodes = [Node("front", mesh.with_flat_normals(), Material(color=(0.25, 0.5, 0.95), shading="phong",
                                                              wireframe=(0, 0, 0))),
             Node("back", turned.with_flat_normals(), Material(color=(0.95, 0.3, 0.25), shading="phong",
                                                               wireframe=(0, 0, 0)))]
    sx, _, sz = np.sign(np.subtract(camera.eye, camera.target))
    light = Light(direction=(-0.8 * sx, -1.2, -1.0 * sz), La=(0.4, 0.4, 0.4))  # from above, on the eye's side
    return _render(Scene(nodes=nodes, camera=camera, lights=[light], background=(1, 1, 1)), 150, 150)


@entry("exercise-2.1", "The object of Exercise 2.1: a cube with no top; the face z = 1 is wound the other way "
       "(front faces blue, back faces red)", spec=("C2.1", "C2.3", "C2.4", "C2.7"), chapter=2, source="Exercise 2.1")
def exercise_2_1() -> np.ndarray:
    from ..scene import load_scene
    from . import scene_path
    book = _book_object()
    numbers = range(1, book.vertex_count + 1)
    camera = load_scene(scene_path("exercise_2_1.toml")).camera
    behind = camera.with_(eye=(1 - camera.eye[0], camera.eye[1], 1 - camera.eye[2]))
    drawn = _numbers(render_file("exercise_2_1.toml", (150, 150)), camera, book.positions, numbers)
    front = _numbers(_front_and_back(book, camera), camera, book.positions, numbers)
    back = _numbers(_front_and_back(book, behind), behind, book.positions, numbers)
    return tile([drawn, front, back], ["both sides lit", "front blue, back red", "the same, from behind"])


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
        sc = Scene(nodes=[Node(mode, mesh, Material(color=(1, 1, 1), shading="unlit", double_sided=True, features={"point_size": px(8.0)}))], camera=cam)
        imgs.append(render(sc, 72, 72))
        labels.append(mode)
    return tile(imgs, labels, cols=4)


def _strips_mesh(mesh, strips: list[list[int]], rng) -> "Mesh":
    """The strips as one GL_TRIANGLE_STRIP mesh with primitive restart, a colour per strip
    (the vertices are duplicated strip by strip)."""
    from ..geometry import Mesh
    from ..geometry.mesh import RESTART
    attrs = {k: [] for k in mesh.attributes}
    col, idx, base = [], [], 0
    palette = [(0.98, 0.72, 0.35), (0.45, 0.68, 0.98), (0.62, 0.9, 0.5), (0.9, 0.55, 0.8)]
    for k, s in enumerate(strips):
        c = palette[k] if len(strips) <= len(palette) else rng.uniform(0.3, 1.0, 3)
        for name in attrs:
            attrs[name].append(mesh.attributes[name][s])
        col.append(np.tile(c, (len(s), 1)))
        idx += list(range(base, base + len(s))) + [RESTART]
        base += len(s)
    attrs = {k: np.concatenate(v) for k, v in attrs.items()}
    attrs["color"] = np.concatenate(col)
    return Mesh(attrs, np.array(idx[:-1], dtype=np.uint32), "triangle_strip", restart=True)


def _strip_paths(mesh, strips: list[list[int]], sides: tuple[float, ...], width: float = 0.022) -> list:
    """Each strip's path as a thin black ribbon on the surface: from the centre of each triangle over
    the middle of the edge it shares with the next, with a square where the strip starts. It is lifted a
    little off the faces, to the front (+1 in ``sides``), the back (−1) or both."""
    from ..geometry import Mesh
    from ..scene import Material, Node
    p = mesh.positions.astype(np.float64)
    quads = []

    def ribbon(a, b, n, side, w=width):
        across = np.cross(n, b - a)
        across *= w / max(float(np.linalg.norm(across)), 1e-12)
        lift = side * 0.012 * n
        quads.append([a - across + lift, a + across + lift, b + across + lift, b - across + lift])

    for s in strips:
        tri = [s[i:i + 3] for i in range(len(s) - 2)]
        centre = [p[t].mean(axis=0) for t in tri]
        normal = []
        for i, t in enumerate(tri):
            n = np.cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]) * (-1 if i % 2 else 1)  # odd ones read backwards
            normal.append(n / np.linalg.norm(n))
        for side in sides:
            e1 = p[tri[0][1]] - p[tri[0][0]]
            e1 *= 0.06 / np.linalg.norm(e1)
            e2 = np.cross(normal[0], e1)
            c = centre[0] + side * 0.012 * normal[0]
            quads.append([c - e1 - e2, c + e1 - e2, c + e1 + e2, c - e1 + e2])  # a square where it starts
            for i in range(len(tri) - 1):
                mid = (p[s[i + 1]] + p[s[i + 2]]) / 2  # the edge triangles i and i + 1 share
                ribbon(centre[i], mid, normal[i], side)
                ribbon(mid, centre[i + 1], normal[i + 1], side)
    q = np.array(quads).reshape(-1, 3)
    idx = (np.arange(len(quads))[:, None] * 4 + [0, 1, 2, 0, 2, 3]).reshape(-1)
    return [Node("strip paths", Mesh({"position": q}, idx), Material(color=(0, 0, 0), shading="unlit", double_sided=True))]


@entry("exercise-2.2-strips", "Exercise 2.2: the fewest triangle strips, one colour per strip, each with its path "
       "(a square where it starts) — 3 for the book's object, 1 of 14 vertices for a closed cube; a sphere",
       spec=("C2.5",), chapter=2, source="Exercise 2.2")
def strips() -> np.ndarray:
    from ..geometry import load_mesh, make_primitive
    from ..geometry.strips import find_strips
    from ..scene import Material, Node, Scene, load_scene
    from . import scene_path
    rng = np.random.default_rng(7)
    camera = load_scene(scene_path("exercise_2_1.toml")).camera
    imgs, labels = [], []
    for mesh, open_top in ((_book_object(), True), (load_mesh(scene_path("meshes/closed_cube.obj")), False)):
        found = find_strips(mesh)
        cam = camera if open_top else camera.with_(target=(0.0, -0.05, 0.0),
                                                   eye=tuple(np.subtract(camera.eye, camera.target)))
        faces = Node(mesh.name, _strips_mesh(mesh, found.strips, rng),
                     Material(color=(1, 1, 1), shading="unlit", double_sided=open_top, wireframe=(0.5, 0.5, 0.5)))
        paths = _strip_paths(mesh, found.strips, (1.0, -1.0) if open_top else (1.0,))
        img = _render(Scene(nodes=[faces, *paths], camera=cam, background=(1, 1, 1)), 150, 150)
        # A closed cube hides the corner farthest from the eye: its number is greyed.
        far = int(np.argmax(np.linalg.norm(mesh.positions - np.array(cam.eye), axis=1)))
        imgs.append(_numbers(img, cam, mesh.positions, range(1, mesh.vertex_count + 1),
                             hidden=() if open_top else (far,)))
        labels.append(f"{mesh.name}.obj: {found.count} strip{'s' if found.count != 1 else ''}")
    sphere = make_primitive("sphere", segments=16, rings=8)
    found = find_strips(sphere)
    m = _strips_mesh(sphere, found.strips, rng)
    imgs.append(_render(_lit_scene(m, shading="gouraud", eye=(2.0, 2.2, 2.6)), 150, 150))
    labels.append(f"sphere: {found.count} for {sphere.triangle_count} triangles")
    return tile(imgs, labels)


@entry("listing-2.3-program", "Listing 2.3 as a program file (book:listing-2.3): position and colour attributes, "
       "beside the built-in unlit program", spec=("C13.5", "C2.8"), chapter=2, source="Listing 2.3")
def listing_2_3_program() -> np.ndarray:
    from ..scene import build_scene
    from . import scene_path, scene_table
    path = scene_path("exercise_2_3.toml")
    table = scene_table(path.name)
    # Like Listing 1.2 the listing uses the position as given (clip coordinates); an ortho view of −1..1
    # from +Z maps x and y to themselves, so the built-in program, drawn through it, shows the same.
    table["camera"].update(left=-1.0, right=1.0, bottom=-1.0, top=1.0)
    builtin = render(build_scene(table, path), 128, 128)
    table["objects"][0]["program"] = "book:listing-2.3"
    book = render(build_scene(table, path), 128, 128)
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
    from ..scene import Camera, Light, Material, Node, Scene
    sides, segments = 8, 16
    ball = make_primitive("torus", radius=1.0, tube=0.42, segments=segments, sides=sides)
    n = ball.attributes["normal"]
    edges = Mesh({"position": ball.attributes["position"] + 0.004 * n}, _quad_edges(sides, segments),
                 mode="lines", name="quad edges")
    shade = Material(color=(0.3, 0.6, 0.9), shading="gouraud", ks=(0.3, 0.3, 0.3))
    cam = Camera(eye=(0.0, 2.3, 2.6), target=(0, 0, 0), fovy=45)
    light = Light(direction=(-0.5, -1.0, -0.7), La=(0.4, 0.4, 0.4))
    quads = Scene(nodes=[Node("ball", ball, shade), Node("edges", edges, Material(color=(0.05, 0.05, 0.1), shading="unlit"))],
                  camera=cam, lights=[light], background=(1, 1, 1))
    tris = Scene(nodes=[Node("ball", ball, shade.with_(wireframe=(0.05, 0.05, 0.1)))], camera=cam, lights=[light],
                 background=(1, 1, 1))
    q = render(quads, 192, 192, samples=4)
    t = render(tris, 192, 192, samples=4)
    return tile([q, t], [f"{sides * segments} quadrilaterals", f"{ball.triangle_count} triangles"])


@entry("mesh-file-textured", "A mesh file with its own material and texture: the teapot as an OBJ with its .mtl "
       "and .png, each face corner its own v/vt/vn (right); one texture coordinate per position smears the seams "
       "(left)", spec=("C2.4", "C6.3"), chapter=2, source="Section 2.2, Chapter 6")
def mesh_file_textured() -> np.ndarray:
    import trimesh
    from ..geometry import Mesh
    from ..scene import load_scene
    from . import scene_path
    right = render_file("mesh_file_teapot.toml", (240, 180))
    # The same file as a reader that keeps one vertex per "v" line sees it (what sintesis did before).
    scene = load_scene(scene_path("mesh_file_teapot.toml"))
    node = scene.nodes[0]
    tm = trimesh.load(scene_path("meshes/teapot_textured.obj"), process=False, maintain_order=True)
    node.mesh = Mesh({"position": tm.vertices, "texcoord": tm.visual.uv}, np.asarray(tm.faces).reshape(-1),
                     name="teapot").with_smooth_normals()
    left = render(scene, 240, 180)
    return tile([left, right], ["one vt per position", "v/vt/vn corners, the file's material"])

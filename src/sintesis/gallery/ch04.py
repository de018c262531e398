"""Chapter 4: viewing in 3D — parallel views, projection switching, depth buffer, clipping."""

from __future__ import annotations

import numpy as np

from . import entry, render, render_file
from .compose import tile


@entry("exercise-4.2", "Four parallel views of the crane: along X, Y, Z and (1, 1, 1) (Exercise 4.2)",
       spec=("C4.1", "C4.5"), chapter=4, source="Exercise 4.2")
def exercise_4_2() -> np.ndarray:
    return render_file("crane_views.toml", (256, 256))


@entry("exercise-4.3", "Perspective ⇄ parallel with the same camera matrix (Exercise 4.3)", spec=("C4.1", "C4.5"),
       chapter=4, source="Exercise 4.3")
def exercise_4_3() -> np.ndarray:
    from ..scene import load_scene
    from . import scene_path
    sc = load_scene(scene_path("crane.toml"), ("crane.ground=0",))
    cam = sc.camera.fit(*sc.bounds(), aspect=4 / 3)
    persp = render(sc.__class__(**{**sc.__dict__, "camera": cam}), 128, 96)
    par = render(sc.__class__(**{**sc.__dict__, "camera": cam.as_projection("ortho")}), 128, 96)
    return tile([persp, par], ["perspective", "parallel, same lookAt"])


@entry("figure-4.5", "Depth buffer off and on (figure 4.5, Listing 4.1)", spec=("C4.2", "C4.5"), chapter=4,
       source="Figure 4.5")
def figure_4_5() -> np.ndarray:
    off = render_file("depth_test.toml", (128, 128), ("render.depth_test=false",))
    on = render_file("depth_test.toml", (128, 128))
    return tile([off, on], ["without depth test", "with depth test"])


@entry("clipping", "Clipping against the view volume: near plane cutting the crane", spec=("C4.3",), chapter=4,
       source="Section 4.3")
def clipping() -> np.ndarray:
    full = render_file("crane.toml", (160, 120))
    # The crane lies 25.5 to 31.3 units in front of the eye: the near plane cuts off the jib and the
    # top of the mast, the far plane the back of the base and the ground behind it.
    cut = render_file("crane.toml", (160, 120), ("camera.near=26.3", "camera.far=29.0"))
    return tile([full, cut], ["near 0.5, far 200", "near 26.3, far 29"])


@entry("reshape-aspect", "Reshape keeps the projection's aspect equal to the viewport's", spec=("C4.4",), chapter=4,
       source="Section 4.4")
def reshape() -> np.ndarray:
    wide = render_file("exercise_3_2.toml", (200, 100))
    tall = render_file("exercise_3_2.toml", (100, 200))
    return tile([wide, tall], ["200×100", "100×200"])


@entry("figure-4.2", "A cube seen (a) in perspective and (b) in parallel projection (figure 4.2)",
       spec=("C4.1",), chapter=4, source="Figure 4.2")
def figure_4_2() -> np.ndarray:
    from .compose import tile
    from ..geometry import make_primitive
    from ..scene import Camera, Light, Material, Node, Scene
    from ..geometry.mesh import Mesh
    cube = make_primitive("cube")
    lo, hi = cube.attributes["position"].min(0), cube.attributes["position"].max(0)
    corners = np.array([[(lo, hi)[i >> 2 & 1][0], (lo, hi)[i >> 1 & 1][1], (lo, hi)[i & 1][2]] for i in range(8)])
    pairs = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]  # the 12 edges
    edges = Mesh({"position": corners * 1.003}, np.asarray(pairs, np.uint32).ravel(), mode="lines", name="edges")
    mat = Material(color=(0.85, 0.55, 0.25), shading="phong", ks=(0.2, 0.2, 0.2))
    dark = Material(color=(0.1, 0.1, 0.1), shading="unlit")
    light = Light(direction=(-0.4, -0.8, -0.6), La=(0.4, 0.4, 0.4))
    eye = (1.6, 1.3, 1.9)
    images = []
    for projection in ("perspective", "ortho"):
        cam = Camera(eye=eye, target=(0, 0, 0), fovy=50, projection=projection, ortho_height=0.95)
        images.append(render(Scene(nodes=[Node("cube", cube, mat), Node("edges", edges, dark)], camera=cam,
                                   lights=[light],
                                   background=(1, 1, 1)), 192, 192, samples=4))
    return tile(images, ["(a) perspective view", "(b) parallel view"])


def _full_size(name: str) -> np.ndarray:
    """An example scene at its own size (labelled diagrams need more than 256 pixels)."""
    from ..scene import load_scene
    from . import scene_path
    return render(load_scene(scene_path(name)))


@entry("figure-4.1", "The camera's parameters (figure 4.1): eye p, target i, up, fovy and the view volume, "
       "seen from a second camera", spec=("C13.7", "C4.1"), chapter=4, source="Figure 4.1")
def figure_4_1() -> np.ndarray:
    return _full_size("debug_camera.toml")


@entry("figure-4.3", "The view volume of a parallel projection (figure 4.3): a box with left, right, bottom, top, "
       "near, far", spec=("C13.7", "C4.1"), chapter=4, source="Figure 4.3")
def figure_4_3() -> np.ndarray:
    return _full_size("debug_view_volume_parallel.toml")


@entry("figure-4.4", "The view volume of a perspective projection (figure 4.4): near, far, fovy and the aspect "
       "of its base", spec=("C13.7", "C4.1"), chapter=4, source="Figure 4.4")
def figure_4_4() -> np.ndarray:
    return _full_size("debug_view_volume_perspective.toml")

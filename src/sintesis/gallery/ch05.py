"""Chapter 5: lighting and shading — the Phong model's terms, shininess, lights, shading models, materials."""

from __future__ import annotations

import numpy as np

from . import entry, render, scene_path
from .compose import tile


def _sphere_scene(material, light=None, segments=64, rings=32, mesh=None):
    from ..geometry import make_primitive
    from ..scene import Camera, Light, Node, Scene
    light = light or Light(direction=(-1.0, -0.8, -1.0), La=(1, 1, 1), Ld=(1, 1, 1), Ls=(1, 1, 1))
    mesh = mesh or make_primitive("sphere", segments=segments, rings=rings)
    cam = Camera(eye=(0, 0, 4.2), target=(0, 0, 0), fovy=35)
    return Scene(nodes=[Node("ball", mesh, material)], camera=cam, lights=[light], background=(1, 1, 1))


def _render(scene, w=96, h=96):
    return render(scene, w, h)


BASE = dict(ka=(0.25, 0.1, 0.05), kd=(0.8, 0.35, 0.15), ks=(0.9, 0.9, 0.9), shininess=40.0)


@entry("figure-5.1", "Ambient, + diffuse, + specular (figure 5.1)", spec=("C5.1", "C5.4"), chapter=5,
       source="Figure 5.1")
def figure_5_1() -> np.ndarray:
    from ..scene import Material
    zero = (0.0, 0.0, 0.0)
    mats = [Material(shading="phong", **dict(BASE, kd=zero, ks=zero)),
            Material(shading="phong", **dict(BASE, ks=zero)),
            Material(shading="phong", **BASE)]
    return tile([_render(_sphere_scene(m)) for m in mats], ["ambient", "+ diffuse", "+ specular"])


@entry("figure-5.3", "Specular exponent α = 3, 10, 100 (figure 5.3)", spec=("C5.1",), chapter=5, source="Figure 5.3")
def figure_5_3() -> np.ndarray:
    from ..scene import Material
    imgs = [_render(_sphere_scene(Material(shading="phong", **dict(BASE, shininess=a)))) for a in (3, 10, 100)]
    return tile(imgs, ["α = 3", "α = 10", "α = 100"])


@entry("figure-5.4", "A positional light and a spot light on a floor (figures 5.4, 5.5)", spec=("C5.3",), chapter=5,
       source="Figure 5.4")
def figure_5_4() -> np.ndarray:
    from ..geometry import make_primitive
    from ..scene import Camera, Light, Material, Node, Scene
    from .. import transforms as T
    floor = make_primitive("plane", size=4.0, divisions=40)
    ball = make_primitive("sphere", segments=48, rings=24)
    mat = Material(shading="phong", ka=(0.1, 0.1, 0.1), kd=(0.8, 0.8, 0.8), ks=(0.3, 0.3, 0.3), shininess=20)
    red = mat.with_(kd=(0.8, 0.2, 0.2), ka=(0.1, 0.02, 0.02))
    nodes = [Node("floor", floor, mat), Node("ball", ball, red, T.translate([0, 0.5, 0]) @ T.scale(0.5))]
    cam = Camera(eye=(0, 3.2, 4.2), target=(0, 0, 0), fovy=40)
    point = Light(type="point", position=(1.0, 1.5, 1.0), La=(0.2,) * 3, attenuation=(1.0, 0.1, 0.05))
    spot = Light(type="spot", position=(1.0, 2.0, 1.0), direction=(-1.0, -2.0, -1.0), cutoff=25, exponent=10,
                 La=(0.2,) * 3)
    imgs = [_render(Scene(nodes=nodes, camera=cam, lights=[l], background=(0, 0, 0)), 128, 96) for l in (point, spot)]
    return tile(imgs, ["positional", "spot: 25°, exp. 10"])


@entry("figure-5.6", "Gouraud versus Phong shading on a coarse sphere (figure 5.6)", spec=("C5.4",), chapter=5,
       source="Figure 5.6")
def figure_5_6() -> np.ndarray:
    from ..scene import Material
    imgs = [_render(_sphere_scene(Material(shading=s, **BASE), segments=12, rings=6), 112, 112)
            for s in ("flat", "gouraud", "phong")]
    return tile(imgs, ["flat", "Gouraud (5.2)", "Phong (5.3)"])


@entry("table-5.1", "The twelve materials of Table 5.1", spec=("C5.2",), chapter=5, source="Table 5.1")
def table_5_1() -> np.ndarray:
    from ..scene import Light, Material
    from ..scene.material import MATERIAL_NAMES
    light = Light(direction=(-1.0, -0.8, -1.0), La=(1, 1, 1), Ld=(1, 1, 1), Ls=(1, 1, 1))
    imgs = [_render(_sphere_scene(Material.named(n), light), 60, 60) for n in MATERIAL_NAMES]
    return tile(imgs, list(MATERIAL_NAMES), cols=6, gap=2)


@entry("exercise-5.1", "The crane lit: Gouraud and Phong (Exercise 5.1)", spec=("C5.4",), chapter=5,
       source="Exercise 5.1")
def exercise_5_1() -> np.ndarray:
    from ..geometry import make_primitive
    from ..scene import Light, load_scene
    # A point light near big faces, shiny materials and a coarse sphere for the load: the highlight of
    # a face with few vertices falls between them, where Gouraud only interpolates the corners' colours
    # and Phong evaluates the model per fragment (a directional light on flat faces shows no difference).
    light = Light(type="point", position=(6.0, 8.0, 4.0), La=(0.5, 0.5, 0.5), Ld=(0.9, 0.9, 0.9),
                  Ls=(1.0, 1.0, 1.0), attenuation=(1.0, 0.0, 0.004))
    ball = make_primitive("sphere", radius=1.2, segments=10, rings=5)
    imgs = []
    for shading in ("gouraud", "phong"):
        sc = load_scene(scene_path("crane.toml"), ("crane.hoist=3",))
        sc.lights = [light]
        for _, node in sc.walk():
            if node.name == "load":
                node.mesh = ball
            if node.material.lit:
                node.material = node.material.with_(shading=shading, ks=(0.9, 0.9, 0.9), shininess=40.0)
        imgs.append(render(sc, 160, 120))
    return tile(imgs, ["Gouraud", "Phong"])


# The book's own shaders (shaders/book/), drawn through the reader's-program path beside the built-in
# programs. The listings are written for one point light (Lp a position); the light is not attenuated,
# as Listing 5.1 leaves the factor out.
LISTING_LIGHT = {"type": "point", "position": [3.0, 2.5, 4.0], "La": [0.4, 0.4, 0.4], "Ld": [1.0, 1.0, 1.0],
                 "Ls": [1.0, 1.0, 1.0]}
LISTING_MATERIAL = {"ka": [0.25, 0.1, 0.05], "kd": [0.8, 0.35, 0.15], "ks": [0.9, 0.9, 0.9], "shininess": 40.0}


def listing_sphere(shading: str = "phong", program: str | None = None, segments: int = 24, rings: int = 12):
    """A sphere lit by one point light, drawn with a built-in ``shading`` or a ``program`` (``"book:…"``)."""
    from ..scene import build_scene
    obj = {"mesh": {"primitive": "sphere", "segments": segments, "rings": rings},
           "material": dict(LISTING_MATERIAL, shading=shading)}
    if program is not None:
        obj["program"] = program
    return build_scene({"render": {"background": [1.0, 1.0, 1.0]},
                        "camera": {"eye": [0.0, 0.0, 4.2], "target": [0.0, 0.0, 0.0], "fovy": 35.0},
                        "lights": [LISTING_LIGHT], "objects": [obj]})


@entry("listing-5.2-program", "Listing 5.2 (with 5.1's phong) as a program file beside the built-in Gouraud",
       spec=("C13.5", "C5.4"), chapter=5, source="Listings 5.1, 5.2")
def listing_5_2_program() -> np.ndarray:
    imgs = [_render(listing_sphere(program="book:listing-5.2"), 112, 112),
            _render(listing_sphere("gouraud"), 112, 112)]
    return tile(imgs, ["book:listing-5.2", "built-in Gouraud"])


@entry("listing-5.3-program", "Listing 5.3 (with 5.1's phong) as a program file beside the built-in Phong",
       spec=("C13.5", "C5.4"), chapter=5, source="Listings 5.1, 5.3")
def listing_5_3_program() -> np.ndarray:
    imgs = [_render(listing_sphere(program="book:listing-5.3"), 112, 112),
            _render(listing_sphere("phong"), 112, 112)]
    return tile(imgs, ["book:listing-5.3", "built-in Phong"])


@entry("figure-5.2", "The geometry of the Phong model (figure 5.2): N, L, R and V at a point of a sphere",
       spec=("C13.7", "C5.1"), chapter=5, source="Figure 5.2")
def figure_5_2() -> np.ndarray:
    """examples/scenes/debug_phong_vectors.toml: the ``[debug]`` vectors at the vertex nearest P."""
    from ..scene import load_scene
    return render(load_scene(scene_path("debug_phong_vectors.toml")))

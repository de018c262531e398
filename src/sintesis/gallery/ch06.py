"""Chapter 6: 2D textures — textures and lighting, wrap modes, texture coordinates, filters, several units."""

from __future__ import annotations

import numpy as np

from . import entry, render, scene_path
from .compose import tile


def _quad_scene(textures, shading="unlit", eye=(0, 0, 2.2), target=(0, 0, 0), mesh="quad", lights=(),
                projection="ortho", transform=None, fovy=45.0):
    from ..scene import build_scene
    cam = {"projection": projection, "eye": list(eye), "target": list(target), "near": 0.1, "far": 50}
    if projection == "ortho":
        cam.update(left=-1.05, right=1.05, bottom=-1.05, top=1.05)
    else:
        cam["fovy"] = fovy
    obj = {"mesh": mesh, "texture": textures, "transform": transform or []}
    if shading != "unlit":
        obj["material"] = {"color": [1, 1, 1], "ks": [0.4, 0.4, 0.4], "shininess": 30.0, "shading": shading}
    return build_scene({"render": {"background": [1, 1, 1]}, "camera": cam, "lights": list(lights),
                        "objects": [obj]}, scene_path("textures.toml"))


def _render(scene, w=96, h=96):
    return render(scene, w, h)


SUN = {"type": "directional", "direction": [-0.6, -0.8, -1.0], "La": [0.35, 0.35, 0.35], "Ld": [0.9, 0.9, 0.9]}


@entry("figure-6.1", "A texture combined with lighting (figure 6.1)", spec=("C6.1", "C6.3"), chapter=6,
       source="Figure 6.1")
def figure_6_1() -> np.ndarray:
    plain = _render(_quad_scene({"file": "cat.jpg"}, "unlit", eye=(2.2, 1.8, 2.6), mesh="cube",
                                projection="perspective", fovy=38), 112, 112)
    lit = _render(_quad_scene({"file": "cat.jpg"}, "phong", eye=(2.2, 1.8, 2.6), mesh="cube",
                              projection="perspective", lights=[SUN], fovy=38), 112, 112)
    return tile([plain, lit], ["texture only", "texture × Phong"])


@entry("figure-6.2", "Wrap modes: repeat in s, in t, in both; and mirror (figure 6.2)", spec=("C6.2",), chapter=6,
       source="Figure 6.2, Listing 6.2")
def figure_6_2() -> np.ndarray:
    cases = [("repeat", "clamp", "repeat in s"), ("clamp", "repeat", "repeat in t"),
             ("repeat", "repeat", "repeat in both"), ("mirror", "mirror", "mirrored repeat")]
    imgs = [_render(_quad_scene({"file": "cat.jpg", "wrap": [ws, wt], "scale": [3, 3], "filter": "linear"}))
            for ws, wt, _ in cases]
    return tile(imgs, [c[2] for c in cases])


@entry("figure-6.3", "Texture coordinates per vertex: from the mesh, planar, spherical (figure 6.3)",
       spec=("C6.3",), chapter=6, source="Figure 6.3")
def figure_6_3() -> np.ndarray:
    imgs = [render(figure_6_3_scene(mode), 96, 96) for mode in ("mesh", "planar", "spherical")]
    return tile(imgs, ["mesh (u, v)", "planar", "spherical"])


def figure_6_3_scene(mode: str):
    """The textured sphere of figure 6.3 with ``texcoords = mode`` (``mesh``, ``planar``, ``spherical``)."""
    from ..scene import build_scene
    ball = {"mesh": "sphere", "texcoords": mode, "material": {"color": [1, 1, 1], "ks": [0.2, 0.2, 0.2]},
            "texture": {"file": "cat.jpg", "filter": "linear"}}
    if mode == "mesh":
        # The sphere's u starts (and ends: its seam) on +Z, toward the camera: turn the seam away.
        ball["transform"] = [{"rotate_y": 180}]
    return build_scene({"render": {"background": [1, 1, 1]}, "camera": {"eye": [0, 0.8, 3.2], "fovy": 40},
                        "lights": [SUN], "objects": [ball]},
                       scene_path("textures.toml"))


@entry("texture-filters", "Nearest, linear and mipmap filtering on a receding plane", spec=("C6.2",), chapter=6,
       source="Section 6.2")
def filters() -> np.ndarray:
    from ..scene import build_scene
    from ..images import write_image
    from ..textures import checkerboard
    import tempfile
    from pathlib import Path
    imgs = []
    with tempfile.TemporaryDirectory() as d:
        write_image(Path(d) / "checker.png", checkerboard(256, 16))
        for f in ("nearest", "linear", "mipmap"):
            sc = build_scene({"render": {"background": [1, 1, 1]},
                              "camera": {"eye": [0, 0.35, 1.2], "target": [0, 0, -3], "fovy": 50},
                              "objects": [{"mesh": {"primitive": "plane", "size": 12.0}, "double_sided": True,
                                           "texture": {"file": "checker.png", "filter": f, "scale": [12, 12]}}]},
                             Path(d) / "s.toml")
            imgs.append(render(sc, 112, 84))
    return tile(imgs, ["nearest", "linear", "mipmap"])


@entry("listing-6.3", "Two texture units in one shader (Listing 6.3)", spec=("C6.2",), chapter=6,
       source="Listing 6.3")
def listing_6_3() -> np.ndarray:
    one = _render(_quad_scene([{"file": "brick.jpg"}]))
    two = _render(_quad_scene([{"file": "brick.jpg"}, {"file": "cat.jpg", "unit": 1}]))
    cat = _render(_quad_scene([{"file": "cat.jpg"}]))
    return tile([one, cat, two], ["unit 0", "unit 1", "unit 0 × unit 1"])


@entry("listing-6.3-program", "Listing 6.3 as a program file (book:listing-6.3) beside the built-in unlit texture",
       spec=("C13.5", "C6.3"), chapter=6, source="Listing 6.3")
def listing_6_3_program() -> np.ndarray:
    from ..scene import build_scene
    texture = {"file": "brick.jpg", "filter": "linear"}
    builtin = _quad_scene(texture, eye=(0.6, 0.4, 2.2), projection="perspective", fovy=50)
    # The listing's sampler is called Img: the program's uniforms give it the image (read with linear
    # filtering, as the built-in texture here is).
    table = {"render": {"background": [1, 1, 1]},
             "camera": {"eye": [0.6, 0.4, 2.2], "target": [0, 0, 0], "fovy": 50, "near": 0.1, "far": 50},
             "programs": {"textured": {"vertex": "book:listing-6.3", "fragment": "book:listing-6.3",
                                       "uniforms": {"Img": "brick.jpg"}}},
             "objects": [{"mesh": "quad", "program": "textured"}]}
    book = build_scene(table, scene_path("textures.toml"))
    return tile([_render(book, 112, 112), _render(builtin, 112, 112)], ["book:listing-6.3", "built-in unlit"])

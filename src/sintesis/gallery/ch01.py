"""Chapter 1: OpenGL and GLSL — the first program and the minimal shaders."""

from __future__ import annotations

import numpy as np

from . import entry, px, render, render_file


@entry("listing-1.2", "Minimal shaders: pass-through vertex, constant red (Listing 1.2)", spec=("C1.3", "C1.5"),
       chapter=1, source="Listing 1.2")
def listing_1_2() -> np.ndarray:
    return render_file("listing_1_2.toml", (128, 128))


@entry("listing-1.1", "First program: a cleared, reshaped viewport (Listing 1.1)", spec=("C1.1", "C1.2"),
       chapter=1, source="Listing 1.1")
def listing_1_1() -> np.ndarray:
    from ..scene import Scene
    # The first program only clears the window to a colour, glClearColor(1, 1, 0, 1): an empty yellow scene.
    return render(Scene(background=(1.0, 1.0, 0.0)), 128, 96)


@entry("listing-1.2-program", "Listing 1.2 as a program file (book:listing-1.2) beside the built-in unlit program",
       spec=("C13.5", "C1.3"), chapter=1, source="Listing 1.2")
def listing_1_2_program() -> np.ndarray:
    from ..scene import build_scene
    from . import scene_path, scene_table
    from .compose import tile
    path = scene_path("listing_1_2.toml")
    table = scene_table(path.name)
    # The listing does not transform the vertex: the triangle's coordinates are already clip coordinates,
    # and the scene's camera (an ortho view of −1..1 from +Z) maps x and y to themselves.
    table["objects"][0]["program"] = "book:listing-1.2"
    book = render(build_scene(table, path), 128, 128)
    return tile([book, render_file("listing_1_2.toml", (128, 128))], ["book:listing-1.2", "built-in unlit"])


@entry("own-shader-wave", "A reader's own program from a scene file (examples/scenes/own_shader.toml): a vertex "
       "wave whose amplitude is an expression over time, an image uniform, sintesis's Phong included",
       spec=("C13.1", "C13.2"), chapter=1, source="Sections 1.5, 1.6")
def own_shader_wave() -> np.ndarray:
    from .compose import tile
    times = (0.0, 0.5, 1.2)
    images = [render_file("own_shader.toml", (128, 128), time=t) for t in times]
    return tile(images, [f"time = {t:g} s" for t in times])


@entry("figure-1.2", "Objects drawn with shaders (figure 1.2): a contact sheet of sintesis's own renders",
       spec=("C1.3", "C13.5"), chapter=1, source="Figure 1.2")
def figure_1_2() -> np.ndarray:
    from .compose import tile
    scenes = [("ch8_environment.toml", "environment map"), ("ch8_lattice.toml", "lattice (discard)"),
              ("ch8_bump.toml", "bump mapping"), ("ch8_solid.toml", "solid texture"),
              ("ch7_mirror.toml", "mirror (stencil)"), ("own_shader.toml", "a program of your own")]
    images = [render_file(name, (128, 128), time=0.5) for name, _ in scenes]
    return tile(images, [t for _, t in scenes], cols=3)


def _pipeline_scene(mode: str, colours: bool, labels: bool):
    """Figure 1.3's triangle (three coloured vertices) drawn as ``mode``, seen through a 2×2 ortho view."""
    from ..scene import build_scene
    v = [[-0.65, -0.6, 0.0], [0.65, -0.4, 0.0], [-0.05, 0.7, 0.0]]
    mesh = {"positions": v, "colors": [[0.9, 0.1, 0.1], [0.1, 0.7, 0.1], [0.1, 0.2, 0.9]], "mode": mode}
    doc = {"render": {"background": [1.0, 1.0, 1.0]},
           "camera": {"projection": "ortho", "eye": [0.0, 0.0, 2.0], "target": [0.0, 0.0, 0.0], "height": 1.0},
           "objects": [{"name": "triangle", "mesh": mesh, "shading": "unlit", "vertex_colors": colours,
                        "color": [0.55, 0.55, 0.55]}]}
    if labels:
        doc["debug"] = {"labels": [{"text": f"v{i}", "at": p, "offset": off, "size": 1}
                                   for i, (p, off) in enumerate(zip(v, ([-14, -10], [2, -10], [4, 0])))]}
    scene = build_scene(doc)
    node = scene.nodes[0]  # the renderer's 4-pixel points, at the gallery's scale
    node.material = node.material.with_(features={**node.material.features, "point_size": px(4.0)})
    return scene


def _fragments(image: np.ndarray, k: int) -> np.ndarray:
    """A low-resolution frame magnified k times, with the pixel grid drawn: each square is a fragment."""
    big = np.repeat(np.repeat(image[..., :3], k, axis=0), k, axis=1).copy()
    big[::k, :] = (np.asarray(big[::k, :], np.int16) * 3 // 4).astype(np.uint8)
    big[:, ::k] = (np.asarray(big[:, ::k], np.int16) * 3 // 4).astype(np.uint8)
    return big


@entry("figure-1.3", "The pipeline's basic sequence (figure 1.3): vertices, primitive, fragments, fragment shader, "
       "framebuffer", spec=("C13.7", "C1.3"), chapter=1, source="Figure 1.3")
def figure_1_3() -> np.ndarray:
    """The stages of figure 1.3 as sintesis renders them, one panel each: the vertices the vertex shader
    outputs (labelled by the teaching overlays), the primitive they are assembled into, the fragments
    rasterization makes (a 14×14 frame, magnified), the colours the fragment shader gives them, and the
    framebuffer at full resolution."""
    from .compose import tile
    n, k = 14, 8
    # The fragments are the subject: always a 14×14 frame without multisampling, magnified more when larger.
    panels = [render(_pipeline_scene("points", True, True), n * k, n * k),
              render(_pipeline_scene("line_loop", True, True), n * k, n * k),
              _fragments(render(_pipeline_scene("triangles", False, False), n, n, fixed=True), px(k)),
              _fragments(render(_pipeline_scene("triangles", True, False), n, n, fixed=True), px(k)),
              render(_pipeline_scene("triangles", True, False), n * k, n * k)]
    return tile(panels, ["vertex shader →", "primitive →", "raster: fragments →", "fragment shader →",
                         "framebuffer"])

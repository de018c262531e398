"""A skybox (section 8.1): the ``[skybox]`` cube map drawn behind the scene.

``[skybox] map = "cubemap/"`` (six faces, Listing 8.2). The pass runs before
the opaque objects: one triangle over the viewport, with depth test and
depth writes off, looks up each pixel's view direction in the cube map, so
the environment is infinitely far and only the camera's rotation matters.
Reflective objects with ``environment = true`` reflect the same map, and a
mirror (section 7.2) shows it mirrored.
"""

from __future__ import annotations

import numpy as np

from ..render.frame import Frame
from ..render.technique import BACKGROUND, Technique
from ..scene.sections import realism
from ._fullscreen import draw_fullscreen
from ._units import ENVIRONMENT_UNIT


def inverse_view_projection(view: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """inverse(projection · view with its translation removed): NDC on the far plane → a direction."""
    rot = np.eye(4)
    rot[:3, :3] = np.asarray(view, dtype=np.float64)[:3, :3]
    return np.linalg.inv(np.asarray(projection, dtype=np.float64) @ rot).astype(np.float32)


def draw_skybox(renderer, frame: Frame, view: np.ndarray | None = None) -> None:
    """Draw the scene's skybox with ``view`` (the frame's by default; a mirror passes its reflected one)."""
    sky = realism.skybox(frame.scene.extras["skybox"])
    prog = renderer.shaders.get("passes/skybox")
    renderer.textures.get(sky.cube).use(location=ENVIRONMENT_UNIT)
    prog["environment_map"] = ENVIRONMENT_UNIT
    prog["inverse_view_projection"] = inverse_view_projection(frame.view if view is None else view, frame.projection)
    prog.set_if_present("srgb_output", frame.scene.output == "srgb")
    draw_fullscreen(renderer, prog, frame, depth_test=False, depth_write=False)


class Skybox(Technique):
    name = "skybox"
    stage = BACKGROUND
    section = realism.SKYBOX

    def run(self, renderer, frame: Frame) -> None:
        draw_skybox(renderer, frame)


SKYBOX = Skybox()

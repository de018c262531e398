"""Environment mapping with a cube map (section 8.1, Listings 8.1 and 8.2): reflective objects.

``environment = "cubemap/"`` (a folder of six faces, read by
:func:`sintesis.textures.load_cubemap`), ``environment = true`` (the
``[skybox]`` map) or ``environment = { map, space, amount }`` on an object.
The fragment shader reflects the view vector about the normal and samples
the cube map with it (``materials/features/environment.glsl``):

- ``space = "world"`` (default): the eye-space reflection is turned back to
  world space, so the environment stays put when the camera moves and matches
  the skybox;
- ``space = "eye"``: the eye-space vector as Listing 8.1 prints it — the
  environment turns with the camera.

``amount`` mixes the reflection over the lit colour (1 = a perfect mirror).
Face selection follows the OpenGL rule (see the Errata about eq 8.1).
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..render.technique import MATERIAL, Technique
from ..scene.sections import realism as sections
from ._units import ENVIRONMENT_UNIT


def cube_for(renderer, frame, spec: sections.Environment):
    """The GPU cube map an environment uses: its own, or the scene's skybox's."""
    cube = spec.cube
    if cube is None:
        sky = frame.scene.extras.get("skybox")
        if sky is None:
            raise ParameterError("environment = true needs a [skybox] map (or give environment its own map)")
        cube = sections.skybox(sky).cube
    return renderer.textures.get(cube)


def rotation(view: np.ndarray, space: str, reflection: np.ndarray | None = None) -> np.ndarray:
    """Eye → lookup space: the inverse of the view's rotation (world), or the identity (eye).

    Inside a mirror's reflected scene (``reflection`` = M of eq 7.3) the world direction is mirrored
    back, M·R, so the reflected object shows what the real one reflects.
    """
    if space == "eye":
        return np.eye(3, dtype=np.float32)
    r = np.linalg.inv(np.asarray(view, dtype=np.float64)[:3, :3])  # the transpose for a rigid camera
    if reflection is not None:
        r = np.asarray(reflection, dtype=np.float64)[:3, :3] @ r
    return r.astype(np.float32)


class Environment(Technique):
    name = "environment"
    stage = MATERIAL
    section = sections.ENVIRONMENT
    shadings = ("phong",)

    def defines(self, item, spec: sections.Environment) -> dict:
        return {"ENVIRONMENT": True}

    def bind(self, renderer, prog, item, frame, spec: sections.Environment) -> None:
        if "environment_map" not in prog:
            return  # a pass's own program (shadows, picking, …) has no such block
        cube_for(renderer, frame, spec).use(location=ENVIRONMENT_UNIT)
        prog["environment_map"] = ENVIRONMENT_UNIT
        prog["environment_rotation"] = rotation(frame.view, spec.space, frame.reflection)
        prog["environment_amount"] = float(spec.amount)


ENVIRONMENT = Environment()

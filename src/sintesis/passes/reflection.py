"""Planar reflections (section 7.2, eq 7.3, Listing 7.2, Figures 7.2 and 7.3).

``[[mirrors]] object = "floor"`` names a planar object (its vertices must be
coplanar: checked when the scene loads); ``alpha`` is how much of the
mirror's own colour covers the reflection (0: a perfect mirror; the book's
optional translucent mirror), ``stencil = false`` shows what happens
without the stencil (Figure 7.3, left). Before the opaque pass, for each
mirror:

1. the mirror is drawn into the stencil only (colour and depth writes off),
   setting its pixels to 1;
2. the scene is drawn mirrored by the matrix of eq 7.3
   (``sintesis.transforms.mirror``), where the stencil is 1: every model
   matrix multiplied on the left by M, the lights mirrored too (so the
   reflection is lit as the real objects are), front faces swapped (M
   reverses the winding), and a clip plane so that only what is in front of
   the mirror is reflected; the skybox, if any, is mirrored as well;
3. the mirror itself is drawn over its reflection, blended with ``alpha``
   (or into the depth buffer only, for a perfect mirror), so objects behind
   the mirror stay hidden.

The renderer then draws the normal scene without the mirror. The mirror
matrix is an involution (M·M = I) with det(M) = −1.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import replace

import numpy as np

from ..geometry.planes import mirror_matrix
from ..gl.state import Stencil, clear_stencil
from ..render.frame import Frame
from ..render.lights import pack_lights
from ..render.technique import BEFORE_OPAQUE, Technique
from ..scene.sections import realism as sections
from . import transparency
from .planar_shadow import item_plane, matches


@contextmanager
def clip_plane(renderer, frame: Frame, plane: np.ndarray):
    """Clip everything drawn inside the block to ``plane`` (world space, kept where ≥ 0)."""
    frame.uniforms["clip_plane"] = tuple(float(x) for x in plane)
    frame.defines["CLIP_PLANE"] = True  # the programs drawn inside write gl_ClipDistance (shaders/passes/clip_plane.glsl)
    try:
        with renderer.state(clip_distance=True):
            yield
    finally:
        frame.uniforms.pop("clip_plane", None)
        frame.defines.pop("CLIP_PLANE", None)


@contextmanager
def mirrored(renderer, frame: Frame, M: np.ndarray, lights: list):
    """Inside the block the frame draws the world mirrored by M: lights, shadow-map lookups, environment maps."""
    renderer.lights_ubo.write(pack_lights(lights, frame.view @ M))  # the lights mirrored too
    world_to_map = frame.shadow_world_to_map
    real_shadow = frame.uniforms.get("shadow_matrix")
    if world_to_map is not None:  # a shadow map looks up the real point, M·(reflected point)
        frame.uniforms["shadow_matrix"] = (world_to_map @ M @ np.linalg.inv(frame.view)).astype(np.float32)
    frame.reflection = M  # environment maps look up M·R (passes/environment.py)
    try:
        yield
    finally:
        frame.reflection = None
        renderer.lights_ubo.write(pack_lights(lights, frame.view))
        if world_to_map is not None:
            frame.uniforms["shadow_matrix"] = real_shadow


def camera_position(view: np.ndarray) -> np.ndarray:
    return (np.linalg.inv(np.asarray(view, dtype=np.float64)) @ np.array([0.0, 0.0, 0.0, 1.0]))[:3]


def draw_mirrors(renderer, frame: Frame, planes: dict) -> None:
    specs = sections.mirrors(frame.scene.extras["mirrors"])
    mirror_items = {it.id: (it, spec) for spec in specs for it in frame.items if matches(it, spec.object)}
    eye = camera_position(frame.view)
    lights = frame.lights
    for it, spec in mirror_items.values():
        got = mirror_matrix(*item_plane(planes, it, spec.tolerance, "mirror"), eye)
        if got is None:
            continue  # seen edge-on: nothing to reflect, the mirror is drawn as an ordinary object
        M, plane = got
        clear_stencil(0)
        inside = None
        if spec.stencil:
            # 1. The mirror into the stencil only (Listing 7.2: colour and depth writes off, stencil ← 1).
            renderer.draw_item(it, frame, program=renderer.program_for("unlit"), color_write=False,
                               depth_write=False, cull=False, stencil=Stencil("always", 1, zpass="replace"))
            inside = Stencil("equal", 1)  # glStencilFunc(GL_EQUAL, 1, ~0); glStencilOp(KEEP, KEEP, KEEP)
        # 2. The mirrored scene, only where the stencil is 1, lit by the mirrored lights.
        others = [o for o in frame.items if o.id not in mirror_items]
        with renderer.state(stencil=inside), mirrored(renderer, frame, M, lights):
            if "skybox" in frame.scene.extras:
                from .skybox import draw_skybox
                draw_skybox(renderer, frame, view=frame.view @ M)
            with clip_plane(renderer, frame, plane):
                M32 = M.astype(np.float32)
                renderer.draw_batched([o for o in others if not o.material.transparent], frame, pre=M32)
                transparency.draw_sorted(renderer, frame, [o for o in others if o.material.transparent], pre=M32)
        # 3. The mirror over its reflection: translucent (alpha), or depth only for a perfect mirror.
        if spec.alpha > 0:
            surface = replace(it, material=it.material.with_(alpha=spec.alpha))
            renderer.draw_item(surface, frame, blend="alpha" if spec.alpha < 1 else None)
        else:
            renderer.draw_item(it, frame, color_write=False)
        frame.drawn.add(it.id)


class _State:
    """The mirrors' object-space planes, fitted once per mesh."""

    def __init__(self):
        self.planes: dict = {}

    def release(self) -> None:
        self.planes.clear()


class Mirrors(Technique):
    name = "mirrors"
    stage = BEFORE_OPAQUE
    section = sections.MIRRORS

    def create_state(self, renderer) -> _State:
        return _State()

    def run(self, renderer, frame: Frame) -> None:
        draw_mirrors(renderer, frame, renderer.technique_state(self).planes)


MIRRORS = Mirrors()

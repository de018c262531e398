"""Shadow mapping: shadows on receivers of any shape (beyond section 7.3).

The book's projective shadows (eq 7.4) only fall on a plane; on a sphere or
a terrain they fail, and users expect shadows there too. ``[shadows]
method = "map"`` (``light``, ``size``, ``pcf``, ``bias``):

1. before the opaque pass, the scene is drawn from the light into a depth
   texture of ``size``² texels (``passes/shadow_depth``): an orthographic
   view around the scene's bounds for a directional light, a perspective
   one from the light's position for point and spot lights, with a slope
   scaled polygon offset against self-shadowing ("acne");
2. every lit object drawn with the Phong program then compares its depth
   from the light with the map (``passes/shadow_sampling.glsl``): where the
   light saw something nearer, that light's diffuse and specular terms are
   taken away and its ambient term stays. Percentage-closer filtering
   averages ``(2·pcf + 1)²`` comparisons (each already bilinear), so edges
   are soft rather than stair-stepped.

Objects with Gouraud shading are drawn with the Phong program while a shadow
map is on (per-vertex lighting cannot be shadowed per pixel); flat and
unlit objects receive no shadows. Displacement is not applied in the depth
pass. A point light inside the scene's bounds sees at most a 150° cone.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import transforms as T
from ..render.frame import Frame
from ..scene.sections import realism as sections
from ._units import SHADOW_UNIT

DEPTH_OFFSET = (2.0, 4.0)   # glPolygonOffset in the depth pass: slope-scaled, against acne
MAX_FOV = np.radians(150.0)
# [-1, 1]³ (NDC) → [0, 1]³ (texture coordinates and depth)
NDC_TO_TEXTURE = np.array([[0.5, 0, 0, 0.5], [0, 0.5, 0, 0.5], [0, 0, 0.5, 0.5], [0, 0, 0, 1]], dtype=np.float64)


class DepthTarget:
    """A depth texture and its framebuffer (what :meth:`Renderer.draw_item` needs of a target: ``fbo``)."""

    def __init__(self, ctx, size: int):
        self.size = (size, size)
        self.depth = ctx.depth_texture(self.size)
        self.depth.compare_func = "<="   # sampler2DShadow: texture() returns ref ≤ stored, filtered
        self.depth.repeat_x = self.depth.repeat_y = False
        # gl_state sets a colour mask, which moderngl refuses on a framebuffer without colour: a
        # one-channel renderbuffer nobody reads keeps every draw going through the same state code.
        self.color = ctx.renderbuffer(self.size, components=1)
        self.fbo = ctx.framebuffer(color_attachments=[self.color], depth_attachment=self.depth)

    def release(self) -> None:
        self.fbo.release()
        self.color.release()
        self.depth.release()


def light_matrices(light, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(view, projection) of the light that sees the whole box [lo, hi]."""
    center = (np.asarray(lo, np.float64) + np.asarray(hi, np.float64)) / 2
    radius = max(float(np.linalg.norm(np.asarray(hi) - np.asarray(lo))) / 2, 1e-3)
    if light.type == "directional":
        d = np.asarray(light.direction, np.float64)
        d /= np.linalg.norm(d)
        eye = center - d * 2.0 * radius
        view = T.look_at(eye, center, _up(d))
        proj = T.ortho(-radius, radius, -radius, radius, radius * 0.5, radius * 3.5)
        return view, proj
    pos = np.asarray(light.position, np.float64)
    to_center = center - pos
    dist = float(np.linalg.norm(to_center))
    if dist < 1e-6:
        to_center, dist = np.array([0.0, -1.0, 0.0]), 1.0
    fov = MAX_FOV if dist <= radius else min(MAX_FOV, 2.0 * np.arcsin(radius / dist) * 1.05)
    near = max(dist - radius, dist * 0.02, 1e-3)
    view = T.look_at(pos, pos + to_center / dist, _up(to_center / dist))
    return view, T.perspective(fov, 1.0, near, dist + radius)


def _up(d: np.ndarray) -> np.ndarray:
    return np.array([0.0, 0.0, 1.0]) if abs(d[1]) > 0.9 * np.linalg.norm(d) else np.array([0.0, 1.0, 0.0])


def prepare(renderer, frame: Frame, spec: sections.Shadows, targets: dict) -> None:
    """Draw the depth from the light and turn on ``SHADOW_MAP`` for this frame's material programs."""
    lights = frame.lights
    light = sections.resolve_light(lights, spec.light)
    index = next(i for i, l in enumerate(lights) if l is light)
    casters = [it for it in frame.items if not it.material.transparent
               and it.mesh.is_surface]
    lo, hi = frame.scene.bounds(items=frame.items)
    light_view, light_proj = light_matrices(light, lo, hi)
    target = targets.get(spec.size)
    if target is None:
        target = targets[spec.size] = DepthTarget(renderer.ctx, spec.size)
    depth_prog = renderer.shaders.get("passes/shadow_depth")
    light_frame = replace(frame, view=light_view, projection=light_proj, viewport=(0, 0, *target.size),
                          target=target, defines={}, uniforms={}, drawn=set(), per_fragment=False)
    ctx = renderer.ctx
    ctx.scissor = None  # the frame's scissor is its viewport in the image, not in the map
    with renderer.state(framebuffer=target.fbo, depth_test=True):
        target.fbo.clear(depth=1.0)
        for it in casters:
            renderer.draw_item(it, light_frame, program=renderer.depth_program(it, depth_prog),
                               polygon_offset=DEPTH_OFFSET, cull=False)
    ctx.scissor = frame.viewport
    frame.target.use()
    ctx.viewport = frame.viewport
    target.depth.use(location=SHADOW_UNIT)
    world_to_map = NDC_TO_TEXTURE @ light_proj @ light_view
    frame.shadow_world_to_map = world_to_map  # a mirror needs it for its reflected scene
    frame.defines["SHADOW_MAP"] = True
    frame.per_fragment = True  # per-vertex lighting cannot be shadowed per pixel
    frame.uniforms.update(
        shadow_map=SHADOW_UNIT, shadow_matrix=(world_to_map @ np.linalg.inv(frame.view)).astype(np.float32),
        shadow_light=index, shadow_pcf=int(spec.pcf), shadow_bias=float(spec.bias))

"""Weighted blended order-independent transparency (McGuire and Bavoil, 2013).

``[render] transparency = "weighted"``. Sorting (Listing 7.1) is by object,
so interpenetrating or nested transparent objects still come out wrong, and
the sort costs time every frame. This pass needs no order at all: every
transparent fragment adds itself to two off-screen targets,

- accumulation (RGBA float, blend ONE, ONE): ``Σ w·(α·C, α)``,
- revealage (float, blend ZERO, ONE_MINUS_SRC_ALPHA): ``Π (1 − α)``,

with a weight w(z, α) that falls with depth (``passes/oit_output.glsl``);
both are sums and products, so any order gives the same result. A last
full-screen pass (``passes/oit_composite``) lays the weighted average colour
``Σ w·α·C / Σ w·α`` over the opaque image with opacity ``1 − Π(1 − α)``. For
a single transparent surface that is exactly eq 7.1; where several overlap
it approximates the sorted result (the weights favour the nearest).

The off-screen targets share the opaque pass's depth (copied with
``glBlitFramebuffer``), so transparent fragments behind opaque ones are
hidden. Objects with ``blend = "additive"`` (eq 7.2, order-independent
already) are added afterwards as usual. Each transparent object is drawn
twice (one pass per target), which works on any OpenGL 3.3.
"""

from __future__ import annotations

from dataclasses import replace

from ..gl import _glcalls as glc
from ..gl.target import RenderTarget
from ..render.renderer import Frame
from ..scene.scene import DrawItem
from . import transparency
from ._fullscreen import draw_fullscreen

# The two blend equations of the method, as gl_state presets.

READ_FRAMEBUFFER, DRAW_FRAMEBUFFER = 0x8CA8, 0x8CA9
DEPTH_BUFFER_BIT, NEAREST = 0x00000100, 0x2600
ACCUMULATION_UNIT, REVEALAGE_UNIT = 0, 1


class _Targets:
    def __init__(self, ctx, size: tuple[int, int]):
        self.size = size
        self.accumulation = RenderTarget(ctx, *size, dtype="f4")
        self.revealage = RenderTarget(ctx, *size, dtype="f4")

    def release(self) -> None:
        self.accumulation.release()
        self.revealage.release()


def _targets(renderer, size: tuple[int, int]) -> _Targets:
    t = renderer.resources.get("oit.targets")
    if t is None or t.size != tuple(size):
        if t is not None:
            t.release()
        t = renderer.resources["oit.targets"] = _Targets(renderer.ctx, tuple(size))
    return t


def copy_depth(src, dst, viewport: tuple[int, int, int, int]) -> None:
    """The opaque pass's depth into ``dst`` (resolving a multisampled source), within the viewport."""
    gl = glc.lib()
    x, y, w, h = viewport
    gl.glBindFramebuffer(READ_FRAMEBUFFER, src.glo)
    gl.glBindFramebuffer(DRAW_FRAMEBUFFER, dst.glo)
    gl.glBlitFramebuffer(x, y, x + w, y + h, x, y, x + w, y + h, DEPTH_BUFFER_BIT, NEAREST)
    gl.glBindFramebuffer(glc.FRAMEBUFFER, 0)


def draw_weighted(renderer, frame: Frame, items: list[DrawItem], **state) -> None:
    additive = [it for it in items if it.material.blend == "additive"]
    weighted = [it for it in items if it.material.blend != "additive"]
    if weighted:
        t = _targets(renderer, frame.target.size)
        t.accumulation.clear((0.0, 0.0, 0.0, 0.0))
        t.revealage.clear((1.0, 1.0, 1.0, 1.0))
        for rt in (t.accumulation, t.revealage):
            copy_depth(frame.target.fbo, rt.fbo, frame.viewport)
        state = {"depth_write": False, **state}
        into_accumulation = replace(frame, target=t.accumulation)
        for it in weighted:
            renderer.draw_item(it, into_accumulation, defines={"OIT_PASS": 1}, blend="oit_accumulate", **state)
        into_revealage = replace(frame, target=t.revealage)
        for it in weighted:
            renderer.draw_item(it, into_revealage, defines={"OIT_PASS": 2}, blend="oit_revealage", **state)
        prog = renderer.shaders.get("passes/oit_composite")
        t.accumulation.color.use(location=ACCUMULATION_UNIT)
        t.revealage.color.use(location=REVEALAGE_UNIT)
        prog["accumulation"] = ACCUMULATION_UNIT
        prog["revealage"] = REVEALAGE_UNIT
        frame.target.use()
        draw_fullscreen(renderer, prog, frame, depth_test=False, depth_write=False, blend="alpha")
    if additive:
        transparency.draw_sorted(renderer, frame, additive, **state)

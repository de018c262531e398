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

from ..gl.target import RenderTarget, blit_depth
from ..render.frame import Frame
from ..render.technique import TRANSPARENT, Technique
from ..scene.scene import DrawItem
from . import transparency
from ._fullscreen import draw_fullscreen

ACCUMULATION_UNIT, REVEALAGE_UNIT = 0, 1


class _Targets:
    """The accumulation and revealage targets, remade when the frame's size changes."""

    def __init__(self):
        self.size: tuple[int, int] | None = None
        self.accumulation = self.revealage = None

    def at(self, ctx, size: tuple[int, int]) -> "_Targets":
        if self.size != tuple(size):
            self.release()
            self.size = tuple(size)
            self.accumulation = RenderTarget(ctx, *size, dtype="f4")
            self.revealage = RenderTarget(ctx, *size, dtype="f4")
        return self

    def release(self) -> None:
        if self.accumulation is not None:
            self.accumulation.release()
            self.revealage.release()
        self.size = self.accumulation = self.revealage = None


def draw_weighted(renderer, frame: Frame, items: list[DrawItem], targets: _Targets) -> None:
    # Additive blending is order-independent already; a reader's program writes its own colour, not the
    # method's two outputs: both are drawn sorted after the composite.
    additive = [it for it in items if it.material.blend == "additive" or it.node.program is not None]
    weighted = [it for it in items if it not in additive]
    if weighted:
        t = targets.at(renderer.ctx, frame.target.size)
        t.accumulation.clear((0.0, 0.0, 0.0, 0.0))
        t.revealage.clear((1.0, 1.0, 1.0, 1.0))
        for rt in (t.accumulation, t.revealage):
            blit_depth(frame.target.fbo, rt.fbo, frame.viewport)  # transparent fragments behind opaque ones hidden
        with renderer.state(depth_write=False):
            into_accumulation = replace(frame, target=t.accumulation)
            for it in weighted:
                renderer.draw_item(it, into_accumulation, defines={"OIT_PASS": 1}, blend="oit_accumulate")
            into_revealage = replace(frame, target=t.revealage)
            for it in weighted:
                renderer.draw_item(it, into_revealage, defines={"OIT_PASS": 2}, blend="oit_revealage")
        prog = renderer.shaders.get("passes/oit_composite")
        t.accumulation.color.use(location=ACCUMULATION_UNIT)
        t.revealage.color.use(location=REVEALAGE_UNIT)
        prog["accumulation"] = ACCUMULATION_UNIT
        prog["revealage"] = REVEALAGE_UNIT
        frame.target.use()
        draw_fullscreen(renderer, prog, frame, depth_test=False, depth_write=False, blend="alpha")
    if additive:
        transparency.draw_sorted(renderer, frame, additive)


class Weighted(Technique):
    """``[render] transparency = "weighted"``: order-independent."""

    name = "weighted"
    stage = TRANSPARENT

    def active(self, scene) -> bool:
        return scene.transparency == self.name

    def create_state(self, renderer) -> _Targets:
        return _Targets()

    def draw(self, renderer, frame: Frame, items: list[DrawItem]) -> None:
        draw_weighted(renderer, frame, items, renderer.technique_state(self))


WEIGHTED = Weighted()

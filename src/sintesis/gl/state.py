"""GL state presets applied with ``with``: depth, blend, cull, stencil, offset.

A technique's pass states what it needs in one readable block, the way the
book's listings do (Listing 7.2)::

    with renderer.state(depth_write=False, stencil=Stencil("equal", 1)):
        draw(...)

Blocks nest, and each restores on exit exactly what the enclosing block had
(:class:`GLState`). moderngl has no stencil API and no clip distances, so
:class:`Stencil` and ``clip_distance`` are applied by direct GL calls on
moderngl's own context.
"""

from __future__ import annotations

import weakref
from contextlib import contextmanager
from dataclasses import dataclass, replace
from typing import Iterator

import moderngl

from . import _glcalls as glc
from .context import set_clip_distance
from ..errors import ParameterError

BLEND_MODES = {
    # eq 7.1: C = α·Cs + (1−α)·Cd on the colour; the image's own opacity composes "over",
    # A = αs + (1−αs)·Ad, so a translucent object in front of an opaque background stays opaque
    "alpha": (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA, moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA),
    # eq 7.2: C = α·Cs + Cd; the opacity adds up the same way as in "alpha"
    "additive": (moderngl.SRC_ALPHA, moderngl.ONE, moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA),
    "premultiplied": (moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA),
    # weighted blended OIT (passes/oit.py): sum the weighted colours; multiply the revealage
    "oit_accumulate": (moderngl.ONE, moderngl.ONE),
    "oit_revealage": (moderngl.ZERO, moderngl.ONE_MINUS_SRC_ALPHA),
}


@dataclass(frozen=True)
class Stencil:
    """Stencil test and update: ``func(ref & mask, stored & mask)`` then the ops.

    ``fail``/``zfail``/``zpass`` are what to do with the stored value when the
    stencil test fails, when it passes but depth fails, and when both pass.
    """

    func: str = "always"
    ref: int = 0
    mask: int = 0xFF
    fail: str = "keep"
    zfail: str = "keep"
    zpass: str = "keep"
    write_mask: int = 0xFF

    def __post_init__(self):
        if self.func not in glc.FUNCS:
            raise ParameterError(f"stencil func {self.func!r}: expected one of {', '.join(glc.FUNCS)}")
        for op in (self.fail, self.zfail, self.zpass):
            if op not in glc.OPS:
                raise ParameterError(f"stencil op {op!r}: expected one of {', '.join(glc.OPS)}")

    def apply(self) -> None:
        """Enable the stencil test with these settings."""
        glc.lib().glEnable(glc.STENCIL_TEST)
        self.set_parameters()

    def set_parameters(self) -> None:
        """The function, operations and write mask, without enabling the test."""
        gl = glc.lib()
        gl.glStencilFunc(glc.FUNCS[self.func], self.ref, self.mask)
        gl.glStencilOp(glc.OPS[self.fail], glc.OPS[self.zfail], glc.OPS[self.zpass])
        gl.glStencilMask(self.write_mask)


def stencil_off() -> None:
    """Disable the stencil test and let every stencil bit be written again."""
    gl = glc.lib()
    gl.glDisable(glc.STENCIL_TEST)
    gl.glStencilMask(0xFF)


def clear_stencil(value: int = 0) -> None:
    """Clear the bound framebuffer's stencil buffer (moderngl's clear does not)."""
    gl = glc.lib()
    gl.glStencilMask(0xFF)
    gl.glClearStencil(value)
    gl.glClear(glc.STENCIL_BUFFER_BIT)


def primitive_restart(enabled: bool, index: int = 0xFFFFFFFF) -> None:
    """Turn primitive restart (triangle strips in one draw, Exercise 2.2) on or off."""
    gl = glc.lib()
    (gl.glEnable if enabled else gl.glDisable)(glc.PRIMITIVE_RESTART)
    if enabled:
        gl.glPrimitiveRestartIndex(index)


def _set_color_mask(fbo, write: bool) -> None:
    """moderngl wants one RGBA mask per colour attachment when there are several."""
    attachments = getattr(fbo, "color_attachments", None)
    n = len(attachments or ())
    if attachments is not None and n == 0:
        return  # depth-only framebuffer (a shadow map): no colour to mask
    fbo.color_mask = ((write,) * 4,) * n if n > 1 else (write,) * 4


_NO_STENCIL = Stencil()  # GL's initial stencil function, operations and mask

#: Every setting a block may change, and the value it has outside all blocks.
DEFAULTS: dict = {"depth_test": True, "depth_write": True, "blend": None, "cull": False, "front_face": "ccw",
                  "stencil": None, "color_write": True, "polygon_offset": None, "wireframe": False,
                  "point_size": True, "clip_distance": False, "framebuffer": None}


def _flags(s: dict) -> int:
    return (moderngl.DEPTH_TEST if s["depth_test"] else 0) | (moderngl.CULL_FACE if s["cull"] else 0) \
        | (moderngl.BLEND if s["blend"] else 0) | (moderngl.PROGRAM_POINT_SIZE if s["point_size"] else 0)


class GLState:
    """The draw state of one context, changed in blocks that nest: each restores exactly what it changed.

    ``with state(depth_write=False, stencil=Stencil("equal", 1)):`` sets those two and
    keeps everything else as the enclosing block has it; on exit the enclosing block's
    values come back (not fixed defaults). Settings are the keys of :data:`DEFAULTS`:
    ``depth_test``, ``depth_write``, ``blend`` (a :data:`BLEND_MODES` name or None),
    ``cull``, ``front_face``, ``stencil`` (a :class:`Stencil` or None), ``color_write``,
    ``polygon_offset`` ((factor, units) or None), ``wireframe``, ``point_size``
    (shaders set gl_PointSize), ``clip_distance`` (GL_CLIP_DISTANCE0, section 7.2's
    clip plane) and ``framebuffer`` (where the block draws; its depth and colour masks
    follow ``depth_write`` and ``color_write``). Only what differs from the enclosing
    block is sent to GL. One tracker per context (:func:`state_of`): GL state changed
    behind its back is not seen.
    """

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self.current = dict(DEFAULTS)
        # The blend function and stencil parameters GL holds (they outlive a disabled test): a block
        # that changed them puts the previous ones back, so glGet reads what it read before.
        self._blend_in_gl: str | None = None
        self._stencil_in_gl = _NO_STENCIL
        ctx.enable_only(_flags(self.current))
        ctx.blend_func = (moderngl.ONE, moderngl.ZERO)
        ctx.blend_equation = moderngl.FUNC_ADD
        ctx.front_face = "ccw"
        ctx.polygon_offset = (0.0, 0.0)
        ctx.wireframe = False
        stencil_off()
        _NO_STENCIL.set_parameters()
        set_clip_distance(0, False)

    @contextmanager
    def __call__(self, **changes) -> Iterator[None]:
        for k, v in changes.items():
            if k not in DEFAULTS:
                raise ParameterError(f"GL state {k!r}: expected one of {', '.join(DEFAULTS)}")
        blend = changes.get("blend")
        if blend and blend not in BLEND_MODES:
            raise ParameterError(f"blend {blend!r}: expected one of {', '.join(BLEND_MODES)}")
        before = self.current
        after = {**before, **changes}
        blend_in_gl, stencil_in_gl = self._blend_in_gl, self._stencil_in_gl
        self._switch(before, after, entering=True)
        self.current = after
        try:
            yield
        finally:
            self._switch(after, before, entering=False)
            self.current = before
            if self._blend_in_gl != blend_in_gl:
                self.ctx.blend_func = BLEND_MODES[blend_in_gl] if blend_in_gl else (moderngl.ONE, moderngl.ZERO)
                self._blend_in_gl = blend_in_gl
            if self._stencil_in_gl != stencil_in_gl:
                stencil_in_gl.set_parameters()
                self._stencil_in_gl = stencil_in_gl

    def _switch(self, a: dict, b: dict, entering: bool) -> None:
        ctx = self.ctx
        if _flags(a) != _flags(b):
            ctx.enable_only(_flags(b))
        if b["blend"] and b["blend"] != self._blend_in_gl:
            ctx.blend_func = BLEND_MODES[b["blend"]]
            ctx.blend_equation = moderngl.FUNC_ADD
            self._blend_in_gl = b["blend"]
        if b["front_face"] != a["front_face"]:
            ctx.front_face = b["front_face"]
        if b["polygon_offset"] != a["polygon_offset"]:
            ctx.polygon_offset = tuple(b["polygon_offset"]) if b["polygon_offset"] else (0.0, 0.0)
        if b["wireframe"] != a["wireframe"]:
            ctx.wireframe = b["wireframe"]
        if b["stencil"] != a["stencil"]:
            if b["stencil"] is not None:
                b["stencil"].apply()
                self._stencil_in_gl = b["stencil"]
            else:
                stencil_off()  # the function and operations stay in GL; the write mask is 0xFF again
                self._stencil_in_gl = replace(self._stencil_in_gl, write_mask=0xFF)
        if b["clip_distance"] != a["clip_distance"]:
            set_clip_distance(0, b["clip_distance"])
        # The masks live on moderngl's framebuffer objects and are sent when one is bound: the block's
        # framebuffer gets the block's masks; one left on exit gets its masks back to the defaults.
        fa, fb = a["framebuffer"], b["framebuffer"]
        target = fb if fb is not None else fa
        if target is None:
            target = ctx.fbo
        if fa is not None and fa is not fb and fb is not None and not entering:
            fa.depth_mask = True
            _set_color_mask(fa, True)
        target.depth_mask = b["depth_write"]
        _set_color_mask(target, b["color_write"])
        target.use()


_trackers: "weakref.WeakKeyDictionary[moderngl.Context, GLState]" = weakref.WeakKeyDictionary()


def state_of(ctx: moderngl.Context) -> GLState:
    """The one :class:`GLState` of ``ctx``."""
    tracker = _trackers.get(ctx)
    if tracker is None:
        tracker = _trackers[ctx] = GLState(ctx)
    return tracker


def gl_state(ctx: moderngl.Context, **changes):
    """``with gl_state(ctx, depth_write=False, …):`` — a nested block of ``ctx``'s :class:`GLState`."""
    return state_of(ctx)(**changes)

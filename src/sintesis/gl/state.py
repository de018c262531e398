"""GL state presets applied with ``with``: depth, blend, cull, stencil, offset.

A technique's pass states what it needs in one readable block, the way the
book's listings do (Listing 7.2)::

    with gl_state(ctx, depth_write=False, stencil=Stencil("equal", 1)):
        draw(...)

and the previous state is restored on exit. moderngl has no stencil API, so
:class:`Stencil` is applied by direct GL calls on moderngl's own context.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from typing import Iterator

import moderngl

from . import _glcalls as glc
from ..errors import ParameterError

BLEND_MODES = {
    # eq 7.1: C = α·Cs + (1−α)·Cd
    "alpha": (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA),
    # eq 7.2: C = α·Cs + Cd
    "additive": (moderngl.SRC_ALPHA, moderngl.ONE),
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
        gl = glc.lib()
        gl.glEnable(glc.STENCIL_TEST)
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


def _set_color_mask(fbo: moderngl.Framebuffer, write: bool) -> None:
    """moderngl wants one RGBA mask per colour attachment when there are several."""
    attachments = getattr(fbo, "color_attachments", None)
    n = len(attachments or ())
    if attachments is not None and n == 0:
        return  # depth-only framebuffer (a shadow map): no colour to mask
    fbo.color_mask = ((write,) * 4,) * n if n > 1 else (write,) * 4


@contextmanager
def gl_state(ctx: moderngl.Context, *, depth_test: bool = True, depth_write: bool = True,
             blend: str | None = None, cull: bool = False, front_face: str = "ccw",
             stencil: Stencil | None = None, color_write: bool = True,
             polygon_offset: tuple[float, float] | None = None, wireframe: bool = False,
             point_size: bool = True, framebuffer: moderngl.Framebuffer | None = None) -> Iterator[None]:
    """Set the state a draw needs; restore the renderer's defaults afterwards."""
    fbo = framebuffer or ctx.fbo
    flags = (moderngl.DEPTH_TEST if depth_test else 0) | (moderngl.CULL_FACE if cull else 0) \
        | (moderngl.BLEND if blend else 0) | (moderngl.PROGRAM_POINT_SIZE if point_size else 0)
    ctx.enable_only(flags)
    if blend:
        if blend not in BLEND_MODES:
            raise ParameterError(f"blend {blend!r}: expected one of {', '.join(BLEND_MODES)}")
        ctx.blend_func = BLEND_MODES[blend]
        ctx.blend_equation = moderngl.FUNC_ADD
    ctx.front_face = front_face
    fbo.depth_mask = depth_write
    _set_color_mask(fbo, color_write)
    fbo.use()  # moderngl applies the masks when the framebuffer is bound
    if polygon_offset:
        ctx.polygon_offset = polygon_offset
    ctx.wireframe = wireframe
    if stencil:
        stencil.apply()
    try:
        yield
    finally:
        if stencil:
            stencil_off()
        if polygon_offset:
            ctx.polygon_offset = (0.0, 0.0)
        ctx.wireframe = False
        fbo.depth_mask = True
        _set_color_mask(fbo, True)
        fbo.use()
        ctx.enable_only(moderngl.DEPTH_TEST | moderngl.PROGRAM_POINT_SIZE)

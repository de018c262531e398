"""A window's OpenGL context and its default framebuffer (the viewer's, made by GLFW).

GLFW makes the context and the window's double-buffered default framebuffer;
:func:`create_window_context` wraps that context for moderngl and makes it
the one sintesis renders with. A frame is drawn into the renderer's own
target and copied to the window by :func:`blit_to_window`;
:func:`read_window` reads back what the window shows (a screenshot).
"""

from __future__ import annotations

import ctypes

import moderngl
import numpy as np

from . import _glcalls as glc
from .context import REQUIRE, use_context
from ..errors import ContextError

READ_FRAMEBUFFER, DRAW_FRAMEBUFFER = 0x8CA8, 0x8CA9
COLOR_BUFFER_BIT, NEAREST = 0x4000, 0x2600
PACK_ALIGNMENT, RGB, UNSIGNED_BYTE = 0x0D05, 0x1907, 0x1401


def create_window_context(backend: str = "glfw") -> moderngl.Context:
    """Wrap the context current on this thread and render with it from now on (``use_context``)."""
    try:
        ctx = moderngl.create_context(require=REQUIRE)
    except Exception as exc:  # moderngl.Error, or glcontext's plain Exception when no context is current
        raise ContextError(f"cannot use the window's OpenGL context ({' '.join(str(exc).split()) or type(exc).__name__}); "
                           "the viewer needs OpenGL 3.3 core") from None
    use_context(ctx, backend)
    return ctx


def blit_to_window(src: moderngl.Framebuffer, src_size: tuple[int, int], window_size: tuple[int, int]) -> None:
    """Copy ``src``'s colour (``src_size``) onto the whole window's back buffer, scaled by nearest texel."""
    gl = glc.lib()
    sw, sh = src_size
    fw, fh = window_size
    gl.glBindFramebuffer(READ_FRAMEBUFFER, src.glo)
    gl.glBindFramebuffer(DRAW_FRAMEBUFFER, 0)
    gl.glBlitFramebuffer(0, 0, sw, sh, 0, 0, fw, fh, COLOR_BUFFER_BIT, NEAREST)
    gl.glBindFramebuffer(READ_FRAMEBUFFER, 0)


def read_window(size: tuple[int, int]) -> np.ndarray:
    """The window's back buffer as (height, width, 3) uint8, first row = top.

    Read from framebuffer 0 directly: moderngl's read selects
    GL_COLOR_ATTACHMENT0, which the default framebuffer does not have.
    """
    w, h = size
    buf = np.empty((h, w, 3), np.uint8)
    gl = glc.lib()
    gl.glBindFramebuffer(READ_FRAMEBUFFER, 0)
    gl.glPixelStorei(PACK_ALIGNMENT, 1)
    gl.glReadPixels(0, 0, w, h, RGB, UNSIGNED_BYTE, buf.ctypes.data_as(ctypes.c_void_p))
    return np.ascontiguousarray(buf[::-1])

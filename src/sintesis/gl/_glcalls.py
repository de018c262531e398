"""Direct OpenGL entry points for what moderngl has no API for (stencil, FBO assembly).

They act on whichever context is current, which is moderngl's own: the
library is the vendor-neutral libOpenGL (libglvnd) that dispatches to it.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from functools import lru_cache

from ..errors import ContextError

# Enums (OpenGL 3.3 core).
STENCIL_TEST = 0x0B90
STENCIL_BUFFER_BIT = 0x00000400
RENDERBUFFER = 0x8D41
FRAMEBUFFER = 0x8D40
DEPTH24_STENCIL8 = 0x88F0
DEPTH_STENCIL_ATTACHMENT = 0x821A
COLOR_ATTACHMENT0 = 0x8CE0
TEXTURE_2D = 0x0DE1
FRAMEBUFFER_COMPLETE = 0x8CD5
PRIMITIVE_RESTART = 0x8F9D

FUNCS = {"never": 0x0200, "less": 0x0201, "equal": 0x0202, "lequal": 0x0203,
         "greater": 0x0204, "notequal": 0x0205, "gequal": 0x0206, "always": 0x0207}
OPS = {"keep": 0x1E00, "zero": 0, "replace": 0x1E01, "incr": 0x1E02, "decr": 0x1E03,
       "invert": 0x150A, "incr_wrap": 0x8507, "decr_wrap": 0x8508}


@lru_cache(maxsize=1)
def lib() -> ctypes.CDLL:
    for name in ("libOpenGL.so.0", "libGL.so.1", ctypes.util.find_library("OpenGL"), ctypes.util.find_library("GL")):
        if not name:
            continue
        try:
            return ctypes.CDLL(name)
        except OSError:
            continue
    raise ContextError("cannot load libOpenGL.so.0 or libGL.so.1 for stencil calls; "
                       "install libopengl0 (Debian/Ubuntu: apt-get install libopengl0 libegl1)")


def gen_renderbuffer() -> int:
    rb = ctypes.c_uint()
    lib().glGenRenderbuffers(1, ctypes.byref(rb))
    return rb.value


def gen_framebuffer() -> int:
    fb = ctypes.c_uint()
    lib().glGenFramebuffers(1, ctypes.byref(fb))
    return fb.value


def delete_renderbuffer(glo: int) -> None:
    lib().glDeleteRenderbuffers(1, ctypes.byref(ctypes.c_uint(glo)))


def delete_framebuffer(glo: int) -> None:
    lib().glDeleteFramebuffers(1, ctypes.byref(ctypes.c_uint(glo)))

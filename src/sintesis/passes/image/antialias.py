"""Antialiasing (section 9.3): multisampled drawing, and FXAA as a post-process.

Multisampling is asked for when the framebuffer is made (the book's
``GLUT_MULTISAMPLE``), enabled with ``GL_MULTISAMPLE`` and checked with
``GL_SAMPLE_BUFFERS`` and ``GL_SAMPLES``: :func:`draw_lines` and
:func:`draw_triangles` draw flat 2-D shapes into a :class:`RenderTarget`
with the samples asked for and report the samples the driver gave (it may
give fewer: llvmpipe's maximum is 4).

:class:`Fxaa` is a pass like any other image effect: it smooths the edges of
a finished, aliased image.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ...errors import ParameterError
from ...gl.context import set_multisample
from ...gl.resources import MODES
from ...gl.sampling import set_sampling
from ...gl.state import gl_state
from ...gl.target import RenderTarget, bound_samples
from .core import Pass, fullscreen, image_gl


@dataclass
class Fxaa(Pass):
    """Fast approximate antialiasing (FXAA 3.11 quality, ``shaders/image/fxaa.frag.glsl``)."""

    name = "fxaa"
    halo = None  # the walk along an edge may go far: not cut into tiles

    def apply(self, gl, sources, out, pool):
        src = sources[0]
        set_sampling(src, "linear", "clamp")
        fullscreen(gl, gl.program("fxaa"), {"image": src}, out, {"texel": (1.0 / src.width, 1.0 / src.height)})


def query_samples(target: RenderTarget) -> tuple[int, int]:
    """(GL_SAMPLE_BUFFERS, GL_SAMPLES) of ``target``'s framebuffer, as the book checks them."""
    target.use()
    return bound_samples()


def line_triangles(segments, width: float = 1.0) -> np.ndarray:
    """Each segment (x0, y0, x1, y1) as a quad ``width`` pixels wide: (6·N, 2) triangle vertices.

    Wide lines are not portable in a core profile, so lines are drawn as thin quads.
    """
    s = np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    p0, p1 = s[:, :2], s[:, 2:]
    d = p1 - p0
    length = np.linalg.norm(d, axis=1, keepdims=True)
    if np.any(length == 0):
        raise ParameterError("a line segment has zero length")
    n = np.stack([-d[:, 1], d[:, 0]], axis=1) / length * (width / 2.0)
    a, b, c, e = p0 - n, p0 + n, p1 + n, p1 - n
    return np.stack([a, b, c, a, c, e], axis=1).reshape(-1, 2)


def draw_triangles(vertices, size: tuple[int, int] = (128, 128), samples: int = 0,
                   color=(0.0, 0.0, 0.0, 1.0), background=(1.0, 1.0, 1.0, 1.0)) -> tuple[np.ndarray, int]:
    """Draw filled triangles (vertices (3·N, 2) in pixels, y down) into a target with ``samples``.

    Returns the image (H, W, 4) uint8, first row at the top, and the number of
    samples per pixel the framebuffer has, as ``GL_SAMPLES`` reports it
    (0 = not multisampled).
    """
    w, h = (int(v) for v in size)
    v = np.asarray(vertices, dtype="f4").reshape(-1, 2)
    if len(v) == 0 or len(v) % 3:
        raise ParameterError(f"triangles need a multiple of 3 vertices, got {len(v)}")
    ig = image_gl()
    ctx = ig.ctx
    prog = ig.program("solid")
    c = tuple(float(x) for x in color) + (1.0,) * (4 - len(color))
    with RenderTarget(ctx, w, h, samples=samples) as target:
        vbo = ctx.buffer(np.ascontiguousarray(v).tobytes())
        vao = ctx.vertex_array(prog.gl, [(vbo, "2f", "in_position")])
        try:
            target.clear(tuple(background))
            with gl_state(ctx, depth_test=False, depth_write=False, framebuffer=target.fbo):
                ctx.viewport = (0, 0, w, h)
                set_multisample(True)  # on by default in a core profile; the book enables it
                prog["size"] = (float(w), float(h))
                prog["color"] = c
                vao.render(MODES["triangles"])
            _, got = query_samples(target)
            image = target.read()
        finally:
            vao.release()
            vbo.release()
        # The driver may round the request up (llvmpipe gives 4 when asked for 2): report what it gave.
        return image, got if target.samples else 0


def draw_lines(segments: Sequence, size: tuple[int, int] = (128, 128), samples: int = 0, width: float = 1.0,
               color=(0.0, 0.0, 0.0, 1.0), background=(1.0, 1.0, 1.0, 1.0)) -> tuple[np.ndarray, int]:
    """Draw line segments (x0, y0, x1, y1 in pixels, y down) ``width`` pixels wide, with ``samples``.

    Figure 9.4: with 0 samples the lines show stairs, with 4 or 8 they are
    smoothed. Returns (image, samples obtained).
    """
    if width <= 0:
        raise ParameterError(f"line width must be > 0, got {width}")
    return draw_triangles(line_triangles(segments, width), size, samples, color, background)

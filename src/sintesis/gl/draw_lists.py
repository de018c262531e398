"""2D draw lists drawn into a framebuffer: the triangles a user interface hands its renderer.

An immediate-mode interface (imgui, which draws the viewer's pop-up menu and overlays) lays
itself out on the CPU and hands over, every frame, lists of textured, coloured triangles in
pixel coordinates (origin at the top left, y down), each run of indices with its own clip
rectangle and texture. :class:`DrawListRenderer` draws them with one program
(``shaders/interface/draw_list``): the vertex colour times the texture (the font atlas, whose
alpha is the glyphs), blended over what the framebuffer holds, each run clipped by a scissor
rectangle. The window has its toolkit's own backend; this is the same drawing into any
framebuffer, headless, so that a menu can be an image (figure 10.1).

A vertex is 20 bytes, interleaved as imgui's ``ImDrawVert``: position (2 floats), texture
coordinate (2 floats), colour (4 bytes, RGBA, normalised). Indices are 16 or 32-bit.
Textures are RGBA8, row 0 at texture coordinate v = 0, linearly filtered.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Sequence

import moderngl
import numpy as np

from ..errors import ParameterError
from .shaders import ShaderLibrary
from .state import gl_state

PROGRAM = "interface/draw_list"
VERTEX_FORMAT = "2f 2f 4f1"  # position, texture coordinate, colour (bytes → [0, 1])
VERTEX_SIZE = 20


@dataclass(frozen=True)
class DrawCommand:
    """A run of indices: ``count`` from ``first``, with the texture ``texture`` (a key of
    :meth:`DrawListRenderer.set_texture`), clipped to ``clip`` = (x0, y0, x1, y1) in pixels."""

    texture: int
    clip: tuple[float, float, float, float]
    count: int
    first: int = 0


@dataclass
class DrawList:
    """Interleaved vertices, indices and the runs that draw them."""

    vertices: bytes
    indices: bytes
    commands: list[DrawCommand] = field(default_factory=list)


class DrawListRenderer:
    """Draws :class:`DrawList` s into a framebuffer; owns its program's textures (:meth:`release`)."""

    def __init__(self, ctx: moderngl.Context, shaders: ShaderLibrary | None = None):
        self.ctx = ctx
        self._own_shaders = shaders is None
        self.shaders = shaders if shaders is not None else ShaderLibrary(ctx)
        self.program = self.shaders.get(PROGRAM, vertex=None)
        self.textures: dict[int, moderngl.Texture] = {}

    def set_texture(self, key: int, rgba: np.ndarray) -> None:
        """Upload (or replace) texture ``key``: an (height, width, 4) uint8 array, row 0 at v = 0."""
        rgba = np.ascontiguousarray(rgba, dtype=np.uint8)
        if rgba.ndim != 3 or rgba.shape[2] != 4:
            raise ParameterError(f"draw list texture {key}: expected (height, width, 4) RGBA, got {rgba.shape}")
        h, w = rgba.shape[:2]
        old = self.textures.get(key)
        if old is not None and old.size == (w, h):
            old.write(rgba.tobytes())
            return
        if old is not None:
            old.release()
        tex = self.ctx.texture((w, h), 4, rgba.tobytes())
        tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
        tex.repeat_x = tex.repeat_y = False
        self.textures[key] = tex

    def remove_texture(self, key: int) -> None:
        """Release texture ``key`` (nothing when there is none)."""
        tex = self.textures.pop(key, None)
        if tex is not None:
            tex.release()

    def draw(self, fbo: moderngl.Framebuffer, lists: Iterable[DrawList], display_size: Sequence[float],
             framebuffer_size: Sequence[int] | None = None, index_size: int = 4) -> int:
        """Draw ``lists`` over what ``fbo`` holds; return the number of runs drawn.

        ``display_size`` is the interface's size in its own units (pixels when
        ``framebuffer_size``, the framebuffer's size in pixels, is the same, as by default).
        """
        if index_size not in (2, 4):
            raise ParameterError(f"draw list indices are 2 or 4 bytes, got {index_size}")
        dw, dh = float(display_size[0]), float(display_size[1])
        fw, fh = (int(framebuffer_size[0]), int(framebuffer_size[1])) if framebuffer_size else (int(dw), int(dh))
        if dw <= 0 or dh <= 0 or fw <= 0 or fh <= 0:
            return 0
        sx, sy = fw / dw, fh / dh
        ctx, prog = self.ctx, self.program
        prog["display_size"] = (dw, dh)
        prog["atlas"] = 0
        drawn = 0
        with gl_state(ctx, blend="alpha", depth_test=False, depth_write=False, cull=False, framebuffer=fbo):
            ctx.viewport = (0, 0, fw, fh)
            try:
                for dl in lists:
                    if not dl.commands or not dl.indices:
                        continue
                    vbo = ctx.buffer(dl.vertices)
                    ibo = ctx.buffer(dl.indices)
                    vao = ctx.vertex_array(prog.gl, [(vbo, VERTEX_FORMAT, "in_position", "in_uv", "in_color")],
                                           index_buffer=ibo, index_element_size=index_size)
                    try:
                        for c in dl.commands:
                            x0, y0 = max(0, int(c.clip[0] * sx)), max(0, int(c.clip[1] * sy))
                            x1, y1 = min(fw, int(np.ceil(c.clip[2] * sx))), min(fh, int(np.ceil(c.clip[3] * sy)))
                            if c.count <= 0 or x1 <= x0 or y1 <= y0:
                                continue
                            tex = self.textures.get(c.texture)
                            if tex is None:
                                raise ParameterError(f"draw list: no texture {c.texture} (set_texture first)")
                            tex.use(location=0)
                            ctx.scissor = (x0, fh - y1, x1 - x0, y1 - y0)  # GL counts rows from the bottom
                            vao.render(moderngl.TRIANGLES, vertices=c.count, first=c.first)
                            drawn += 1
                    finally:
                        vao.release()
                        ibo.release()
                        vbo.release()
            finally:
                ctx.scissor = None
        return drawn

    def release(self) -> None:
        """Release the textures (and the program, when this renderer compiled it)."""
        for tex in self.textures.values():
            tex.release()
        self.textures.clear()
        if self._own_shaders:
            self.shaders.release()

    def __enter__(self) -> "DrawListRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.release()

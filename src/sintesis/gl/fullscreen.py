"""The full-screen triangle: one draw that runs a fragment shader once for every pixel of the viewport.

Image effects, the skybox, the OIT composite and the texture tests all draw
the same thing: the triangle of ``shaders/common/fullscreen.glsl``, three
vertices made from ``gl_VertexID`` with no vertex buffer. Programs that need
nothing else in their vertex stage use ``shaders/common/fullscreen.vert.glsl``
(:data:`VERTEX`), which also hands the fragment stage ``v_texcoord``, the
pixel's centre in [0, 1]²; :class:`~sintesis.gl.shaders.ShaderLibrary` picks
it for a program that has no ``NAME.vert.glsl`` of its own.

One triangle rather than a two-triangle rectangle: no diagonal seam where the
two meet, and each pixel is shaded once.
"""

from __future__ import annotations

import moderngl

from .shaders import Program

VERTEX = "common/fullscreen"  # the shared vertex stage, shaders/common/fullscreen.vert.glsl
VERTICES = 3


class Fullscreen:
    """Draws the full-screen triangle with any program; owns one (attribute-less) vertex array per program.

    The vertex arrays are made on first use and freed by :meth:`release`
    (a renderer's resource or an owner's ``release``). :meth:`draw` sets no
    state: the caller binds the framebuffer, viewport and textures first.
    """

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        # id(program.gl) → (program.gl, its vertex array): holding the program object keeps its id
        # from being reused by a later program while the entry exists.
        self._vaos: dict[int, tuple[moderngl.Program, moderngl.VertexArray]] = {}

    def draw(self, program: Program) -> None:
        """Draw the triangle with ``program`` into the bound framebuffer and viewport."""
        hit = self._vaos.get(id(program.gl))
        if hit is None:
            hit = self._vaos[id(program.gl)] = (program.gl, self.ctx.vertex_array(program.gl, []))
        hit[1].render(moderngl.TRIANGLES, vertices=VERTICES)

    def __len__(self) -> int:
        return len(self._vaos)

    def release(self) -> None:
        """Free the vertex arrays."""
        for _, vao in self._vaos.values():
            vao.release()
        self._vaos.clear()

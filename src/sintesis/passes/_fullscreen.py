"""Drawing one viewport-covering triangle with a pass's own program (skybox, OIT composite)."""

from __future__ import annotations

import moderngl

from ..gl.state import gl_state


class _Vaos(dict):
    def release(self) -> None:
        for v in self.values():
            v.release()
        self.clear()


def draw_fullscreen(renderer, prog, frame, **state) -> None:
    """Draw ``passes/fullscreen.glsl``'s triangle with ``prog`` into the frame's target and viewport."""
    vaos = renderer.resources.setdefault("passes.fullscreen", _Vaos())
    vao = vaos.get(id(prog.gl))
    if vao is None:
        vao = vaos[id(prog.gl)] = renderer.ctx.vertex_array(prog.gl, [])
    with gl_state(renderer.ctx, framebuffer=frame.target.fbo, **state):
        renderer.ctx.viewport = frame.viewport
        vao.render(moderngl.TRIANGLES, vertices=3)

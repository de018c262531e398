"""Drawing the full-screen triangle with a pass's own program (skybox, OIT composite), in a frame."""

from __future__ import annotations

from ..gl.fullscreen import Fullscreen


def draw_fullscreen(renderer, prog, frame, **state) -> None:
    """Draw :mod:`sintesis.gl.fullscreen`'s triangle with ``prog`` into the frame's target and viewport."""
    triangle = renderer.resources.get(Fullscreen)
    if triangle is None:
        triangle = renderer.resources[Fullscreen] = Fullscreen(renderer.ctx)
    with renderer.state(framebuffer=frame.target.fbo, **state):
        renderer.ctx.viewport = frame.viewport
        triangle.draw(prog)

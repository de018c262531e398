"""Fixtures and helpers for the GL tests that drive shaders directly."""

from __future__ import annotations

import pytest

from sintesis.gl.context import check_error, get_context
from sintesis.gl.fullscreen import Fullscreen
from sintesis.gl.shaders import ShaderLibrary
from sintesis.gl.target import RenderTarget


@pytest.fixture(scope="module")
def gl():
    """(context, shader library) for one test module; the library is released and no GL error may be left."""
    ctx = get_context()
    lib = ShaderLibrary(ctx)
    yield ctx, lib
    lib.release()
    check_error(ctx)


def render_fullscreen(ctx, prog, size, textures, uniforms=None):
    """Draw the full-screen triangle with ``prog`` into a fresh target; return RGB, first row at the top.

    ``textures`` maps sampler uniform names to GPU textures, bound to units 0, 1, … in that
    order and released afterwards.
    """
    w, h = size
    triangle = Fullscreen(ctx)
    try:
        with RenderTarget(ctx, w, h) as rt:
            rt.clear()
            for unit, (name, tex) in enumerate(textures.items()):
                tex.use(unit)
                prog[name] = unit
            for k, v in (uniforms or {}).items():
                prog[k] = v
            triangle.draw(prog)
            return rt.read()[..., :3]
    finally:
        triangle.release()
        for tex in textures.values():
            tex.release()

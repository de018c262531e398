"""Nestable GL state (gl/state.py): a block restores exactly what the enclosing block had, read back with glGet."""

from __future__ import annotations

import ctypes

import pytest

from sintesis.gl import _glcalls as glc
from sintesis.gl.state import DEFAULTS, Stencil, state_of
from sintesis.gl.target import RenderTarget

BLEND, CULL_FACE, STENCIL_TEST, DEPTH_TEST, CLIP_DISTANCE0, POLYGON_OFFSET_FILL = \
    0x0BE2, 0x0B44, 0x0B90, 0x0B71, 0x3000, 0x8037
DEPTH_WRITEMASK, COLOR_WRITEMASK, FRONT_FACE, BLEND_SRC_RGB, BLEND_DST_RGB = 0x0B72, 0x0C23, 0x0B46, 0x80C9, 0x80C8
STENCIL_FUNC, STENCIL_REF, POLYGON_OFFSET_FACTOR, POLYGON_MODE = 0x0B92, 0x0B97, 0x8038, 0x0B40
CW, CCW, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, EQUAL, FILL, LINE = \
    0x0900, 0x0901, 1, 0x0302, 0x0303, 0x0202, 0x1B02, 0x1B01


def read() -> dict:
    gl = glc.lib()
    ints = (ctypes.c_int * 4)()
    bools = (ctypes.c_ubyte * 4)()
    floats = (ctypes.c_float * 4)()

    def i(name):
        gl.glGetIntegerv(name, ints)
        return ints[0]

    gl.glGetBooleanv(DEPTH_WRITEMASK, bools)
    depth_write = bool(bools[0])
    gl.glGetBooleanv(COLOR_WRITEMASK, bools)
    color_write = tuple(bool(b) for b in bools)
    gl.glGetFloatv(POLYGON_OFFSET_FACTOR, floats)
    return {"blend": bool(gl.glIsEnabled(BLEND)), "cull": bool(gl.glIsEnabled(CULL_FACE)),
            "stencil": bool(gl.glIsEnabled(STENCIL_TEST)), "depth_test": bool(gl.glIsEnabled(DEPTH_TEST)),
            "clip": bool(gl.glIsEnabled(CLIP_DISTANCE0)), "offset": bool(gl.glIsEnabled(POLYGON_OFFSET_FILL)),
            "offset_factor": floats[0], "depth_write": depth_write, "color_write": color_write,
            "front_face": i(FRONT_FACE), "blend_src": i(BLEND_SRC_RGB), "blend_dst": i(BLEND_DST_RGB),
            "stencil_func": i(STENCIL_FUNC), "stencil_ref": i(STENCIL_REF), "polygon_mode": i(POLYGON_MODE)}


@pytest.fixture
def target(ctx):
    t = RenderTarget(ctx, 8, 8)
    yield t
    t.release()


def test_an_inner_block_restores_the_outer_blocks_state(ctx, target):
    state = state_of(ctx)
    outside = read()
    with state(framebuffer=target.fbo, depth_write=False, blend="alpha", cull=True, front_face="cw",
               stencil=Stencil("equal", 3), clip_distance=True, polygon_offset=(2.0, 1.0), color_write=False):
        outer = read()
        assert outer["depth_write"] is False and outer["color_write"] == (False,) * 4
        assert outer["blend"] and (outer["blend_src"], outer["blend_dst"]) == (SRC_ALPHA, ONE_MINUS_SRC_ALPHA)
        assert outer["cull"] and outer["front_face"] == CW and outer["clip"] and outer["offset_factor"] == 2.0
        assert outer["stencil"] and (outer["stencil_func"], outer["stencil_ref"]) == (EQUAL, 3)
        with state(depth_write=True, blend="additive", cull=False, front_face="ccw", stencil=None,
                   clip_distance=False, polygon_offset=None, color_write=True, wireframe=True):
            inner = read()
            assert inner["depth_write"] is True and inner["color_write"] == (True,) * 4
            assert (inner["blend_src"], inner["blend_dst"]) == (SRC_ALPHA, ONE)
            assert not inner["cull"] and inner["front_face"] == CCW and not inner["stencil"] and not inner["clip"]
            assert inner["polygon_mode"] == LINE and inner["offset_factor"] == 0.0
            with state(depth_test=False):  # a third level changes one thing, keeps the rest
                third = read()
                assert not third["depth_test"]
                assert {k: v for k, v in third.items() if k != "depth_test"} == \
                    {k: v for k, v in inner.items() if k != "depth_test"}
            assert read() == inner
        assert read() == outer  # the outer block's values, not fixed defaults
    assert read() == outside


def test_a_block_restores_even_when_the_draw_fails(ctx, target):
    state = state_of(ctx)
    outside = read()
    with pytest.raises(RuntimeError):
        with state(framebuffer=target.fbo, blend="additive", cull=True):
            raise RuntimeError("a draw failed")
    assert read() == outside


def test_unknown_settings_and_blend_modes_are_refused(ctx):
    from sintesis.errors import ParameterError
    state = state_of(ctx)
    with pytest.raises(ParameterError, match="depth_tset"):
        with state(depth_tset=False):
            pass
    with pytest.raises(ParameterError, match="blend 'glow'"):
        with state(blend="glow"):
            pass
    assert state.current == DEFAULTS

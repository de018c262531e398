"""The GL layer's own helpers: depth blits, clip distances, the full-screen triangle, the shared
vertex stage, data targets with integer attachments and sampling that leaves draw units alone."""

import ctypes

import numpy as np
import pytest

from sintesis.errors import ParameterError, ShaderError
from sintesis.gl import _glcalls as glc
from sintesis.gl.context import CLIP_DISTANCE0, is_enabled, set_clip_distance
from sintesis.gl.fullscreen import VERTEX, Fullscreen
from sintesis.gl.sampling import set_sampling
from sintesis.gl.shaders import SHADER_DIR, SHARED_VERTEX, ShaderLibrary, stage_paths
from sintesis.gl.state import gl_state
from sintesis.gl.target import MultiTarget, RenderTarget, blit_depth

FRAMEBUFFER_BINDING = 0x8CA6
TEXTURE_BINDING_2D = 0x8069
ACTIVE_TEXTURE, TEXTURE0 = 0x84E0, 0x84C0


def _get_int(pname: int) -> int:
    v = ctypes.c_int(0)
    glc.lib().glGetIntegerv(pname, ctypes.byref(v))
    return v.value


# --------------------------------------------------------------------------- blit_depth

@pytest.mark.parametrize("samples", [0, 4])
def test_blit_depth_copies_the_depth_inside_the_viewport_only(ctx, samples):
    w, h = 16, 12
    with RenderTarget(ctx, w, h, samples=samples) as src, RenderTarget(ctx, w, h) as dst:
        src.clear(depth=0.25)
        src.fbo.clear(0.0, 0.0, 0.0, 1.0, depth=0.75, viewport=(3, 2, 6, 4))  # a second depth in a block
        dst.clear(depth=1.0)
        viewport = (2, 1, 10, 8)
        blit_depth(src.fbo, dst.fbo, viewport)
        assert _get_int(FRAMEBUFFER_BINDING) == 0
        got = dst.read_depth()[::-1]  # GL rows: first row = bottom, as the viewport counts
    expected = np.full((h, w), 1.0, np.float32)
    x, y, vw, vh = viewport
    expected[y:y + vh, x:x + vw] = 0.25
    expected[2:6, 3:9] = 0.75
    np.testing.assert_allclose(got, expected, atol=1e-6)  # DEPTH24: 2^-24 steps


# --------------------------------------------------------------------------- clip distances

@pytest.mark.parametrize("index", [0, 3])
def test_set_clip_distance_switches_the_gl_capability(ctx, index):
    assert not is_enabled(CLIP_DISTANCE0 + index)
    set_clip_distance(index, True)
    try:
        assert is_enabled(CLIP_DISTANCE0 + index)
        assert not is_enabled(CLIP_DISTANCE0 + (index + 1) % 8)
    finally:
        set_clip_distance(index, False)
    assert not is_enabled(CLIP_DISTANCE0 + index)


def test_set_clip_distance_refuses_an_index_gl_does_not_guarantee(ctx):
    with pytest.raises(ParameterError, match="0..7"):
        set_clip_distance(8, True)


# --------------------------------------------------------------------------- the full-screen triangle

@pytest.fixture
def texcoord_lib(ctx, tmp_path):
    """A library with one fragment-only program that writes its texture coordinate and pixel centre."""
    (tmp_path / "probe.frag.glsl").write_text(
        "in vec2 v_texcoord;\nout vec4 frag_color;\n"
        "void main() { frag_color = vec4(v_texcoord, gl_FragCoord.xy); }\n")
    lib = ShaderLibrary(ctx, search=[tmp_path])
    yield lib
    lib.release()


@pytest.mark.parametrize("size", [(37, 23), (64, 64), (5, 1)])
def test_fullscreen_covers_every_pixel_with_pixel_centre_texcoords(ctx, texcoord_lib, size):
    w, h = size
    prog = texcoord_lib.get("probe")
    tri = Fullscreen(ctx)
    try:
        with RenderTarget(ctx, w, h, dtype="f4") as rt:
            rt.clear((-1.0, -1.0, -1.0, -1.0))  # a pixel left out keeps -1
            with gl_state(ctx, depth_test=False, framebuffer=rt.fbo):
                ctx.viewport = (0, 0, w, h)
                tri.draw(prog)
            out = rt.read()[::-1]  # GL rows: first row = bottom, as gl_FragCoord counts
    finally:
        tri.release()
    xs, ys = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    np.testing.assert_array_equal(out[..., 2], xs)
    np.testing.assert_array_equal(out[..., 3], ys)
    np.testing.assert_allclose(out[..., 0], xs / w, atol=2e-7)  # (x + 0.5) / width, to float rounding
    np.testing.assert_allclose(out[..., 1], ys / h, atol=2e-7)


def test_fullscreen_keeps_one_vertex_array_per_program_until_released(ctx, texcoord_lib):
    a = texcoord_lib.get("probe")
    b = texcoord_lib.get("probe", {"UNUSED": 1})
    tri = Fullscreen(ctx)
    with RenderTarget(ctx, 4, 4) as rt:
        rt.use()
        tri.draw(a)
        tri.draw(a)
        assert len(tri) == 1
        tri.draw(b)
        assert len(tri) == 2
    vaos = [vao for _, vao in tri._vaos.values()]
    tri.release()
    assert len(tri) == 0
    assert all(not glc.lib().glIsVertexArray(v.glo) for v in vaos)


# --------------------------------------------------------------------------- the shared vertex stage

def test_a_program_without_a_vertex_file_gets_the_shared_one(tmp_path):
    (tmp_path / "only.frag.glsl").write_text("void main() {}\n")
    (tmp_path / "own.vert.glsl").write_text("void main() { gl_Position = vec4(0.0); }\n")
    (tmp_path / "own.frag.glsl").write_text("void main() {}\n")
    search = [SHADER_DIR, tmp_path]
    assert VERTEX == SHARED_VERTEX
    assert stage_paths("only", search)["vertex_shader"] == SHADER_DIR / f"{SHARED_VERTEX}.vert.glsl"
    assert stage_paths("own", search)["vertex_shader"] == tmp_path / "own.vert.glsl"
    with pytest.raises(ShaderError, match="only.vert.glsl and only.frag.glsl"):
        stage_paths("only", search, vertex=None)
    with pytest.raises(ShaderError, match=r"missing.vert.glsl \(or common/fullscreen.vert.glsl\)"):
        stage_paths("missing", search)


def test_every_shipped_fragment_only_program_compiles(ctx):
    lib = ShaderLibrary(ctx)
    names = sorted(str(p.relative_to(SHADER_DIR)).rsplit(".", 2)[0] for p in SHADER_DIR.rglob("*.frag.glsl"))
    alone = [n for n in names if not (SHADER_DIR / f"{n}.vert.glsl").is_file()]
    assert {"image/negative", "image/convolution", "textures/sample3d"} <= set(alone)
    try:
        for n in alone:
            lib.get(n)
    finally:
        lib.release()


# --------------------------------------------------------------------------- data targets

def test_multi_target_clears_integers_and_reads_each_attachment(ctx):
    with_depth = MultiTarget(ctx, (6, 4), [(4, "f1"), (2, "i4")])
    try:
        with_depth.clear((0.0, 0.0, 1.0, 0.0), depth=0.5, integers={1: (-7, 42)})
        colour, ints, depth = with_depth.read(0), with_depth.read(1), with_depth.read_depth()
        assert colour.shape == (4, 6, 4) and colour.dtype == np.uint8
        assert (colour == [0, 0, 255, 0]).all()
        assert ints.dtype == np.int32 and (ints == [-7, 42]).all()
        np.testing.assert_allclose(depth, 0.5, atol=1e-6)
        one = with_depth.read(1, viewport=(5, 3, 1, 1))
        assert one.shape == (1, 1, 2) and one[0, 0].tolist() == [-7, 42]
    finally:
        with_depth.release()


# --------------------------------------------------------------------------- sampling

def test_set_sampling_leaves_the_units_a_draw_uses_alone(ctx):
    a = ctx.texture((2, 2), 4)
    b = ctx.texture((2, 2), 4)
    try:
        a.use(0)
        set_sampling(b, "linear", "mirror")
        glc.lib().glActiveTexture(TEXTURE0)
        assert _get_int(TEXTURE_BINDING_2D) == a.glo
        with pytest.raises(ParameterError, match="clamp, repeat, mirror"):
            set_sampling(b, "nearest", "border")
        with pytest.raises(ParameterError, match="filter"):
            set_sampling(b, "cubic")
    finally:
        a.release()
        b.release()

"""2D and 3D textures on the GPU land where the OpenGL rules say (Listings 6.2, 6.3, 8.4).

Reads back tiny framebuffers and compares them with the numpy implementation
of the specification's wrap and filter rules (``sintesis.textures.sampling``,
itself checked against scipy in the unit tests).
"""

import ctypes

import moderngl
import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.gl import _glcalls as glc
from sintesis.gl.context import check_error
from sintesis.gl.resources_textures import TextureCache, upload_texture, upload_texture3d
from sintesis.gl.target import RenderTarget
from sintesis.textures import (CubeMap, Texture2D, Texture3D, checkerboard, sample_texture, sample_volume)

RED, BLUE = (230, 40, 20), (20, 90, 240)


def draw_quad(ctx, lib, gltex, size, st0, st1):
    """A full-viewport rectangle with texture coordinates st0 (bottom left) … st1 (top right)."""
    prog = lib.get("textures/sample2d")
    (u0, v0), (u1, v1) = st0, st1
    data = np.array([[-1, -1, u0, v0], [1, -1, u1, v0], [-1, 1, u0, v1], [1, 1, u1, v1]], "f4")
    vbo = ctx.buffer(data.tobytes())
    vao = ctx.vertex_array(prog.gl, [(vbo, "2f 2f", "in_position", "in_texcoord")])
    try:
        with RenderTarget(ctx, *size) as rt:
            rt.clear((0, 0, 0, 1))
            gltex.use(0)
            prog["image"] = 0
            vao.render(moderngl.TRIANGLE_STRIP)
            return rt.read()
    finally:
        vao.release()
        vbo.release()


def pixel_texcoords(size, st0, st1):
    """The interpolated texture coordinate at every pixel centre, rows top first as read back."""
    w, h = size
    s = st0[0] + (st1[0] - st0[0]) * (np.arange(w) + 0.5) / w
    t = st0[1] + (st1[1] - st0[1]) * (np.arange(h) + 0.5) / h
    S, T = np.meshgrid(s, t[::-1])
    return np.stack([S, T], axis=-1)


WRAPS = [("repeat", "repeat"), ("clamp", "clamp"), ("mirror", "mirror"), ("repeat", "mirror"), ("mirror", "clamp")]


@pytest.mark.parametrize("filter", ["nearest", "linear", "mipmap"])
@pytest.mark.parametrize("wrap_s, wrap_t", WRAPS)
def test_checkerboard_texels_land_where_the_coordinates_say(gl, wrap_s, wrap_t, filter):
    ctx, lib = gl
    img = checkerboard(8, 4, colors=(RED, BLUE))
    img[0, 0] = (250, 250, 250)                  # one marked texel: the top-left of the file
    tex = Texture2D(img, wrap_s=wrap_s, wrap_t=wrap_t, filter=filter)
    g = upload_texture(ctx, tex)
    size, st0, st1 = (48, 48), (-1.0, -1.0), (2.0, 2.0)   # three tiles each way: 2 pixels per texel
    try:
        out = draw_quad(ctx, lib, g, size, st0, st1)[..., :3].astype(int)
    finally:
        g.release()
    # magnified 2×, so "mipmap" samples level 0 with its linear magnification filter
    expected = np.round(sample_texture(tex, pixel_texcoords(size, st0, st1), lod=-1.0) * 255)
    diff = np.abs(out - expected)
    assert diff.max() <= (0 if filter == "nearest" else 2), f"max difference {diff.max()}"
    if filter == "nearest":
        # the file's top-left texel is at the top left of the middle tile (s, t in [0, 1]): rows were flipped
        assert (out[16:18, 16:18] == 250).all()


def test_wrap_modes_differ_outside_the_unit_square(gl):
    ctx, lib = gl
    img = checkerboard(8, 4, colors=(RED, BLUE))
    reads = {}
    for mode in ("repeat", "clamp", "mirror"):
        g = upload_texture(ctx, Texture2D(img, wrap_s=mode, wrap_t=mode, filter="nearest"))
        try:
            reads[mode] = draw_quad(ctx, lib, g, (48, 48), (-1, -1), (2, 2))
        finally:
            g.release()
    centre = slice(16, 32)
    for a, b in (("repeat", "clamp"), ("repeat", "mirror"), ("clamp", "mirror")):
        assert np.array_equal(reads[a][centre, centre], reads[b][centre, centre])   # same inside [0, 1]
        assert not np.array_equal(reads[a], reads[b])                               # different outside


def test_mirror_is_set_by_a_direct_gl_call(gl):
    ctx, _ = gl
    g = upload_texture(ctx, Texture2D(checkerboard(4, 2), wrap_s="mirror", wrap_t="clamp"))
    try:
        gl_ = glc.lib()
        gl_.glActiveTexture(0x84C0 + ctx.default_texture_unit)
        gl_.glBindTexture(0x0DE1, g.glo)
        v = ctypes.c_int()
        gl_.glGetTexParameteriv(0x0DE1, 0x2802, ctypes.byref(v))
        assert v.value == 0x8370                  # GL_MIRRORED_REPEAT
        gl_.glGetTexParameteriv(0x0DE1, 0x2803, ctypes.byref(v))
        assert v.value == 0x812F                  # GL_CLAMP_TO_EDGE
    finally:
        g.release()


@pytest.mark.parametrize("filter", ["nearest", "linear", "mipmap"])
def test_minification_uses_the_mipmap_chain(gl, filter):
    ctx, lib = gl
    img = checkerboard(16, 16, colors=(RED, BLUE))          # one texel per square
    tex = Texture2D(img, filter=filter)
    g = upload_texture(ctx, tex)
    size = (5, 5)                                             # 16/5 texels per pixel: lod = log2(3.2)
    st0, st1 = (0.01, 0.01), (1.01, 1.01)                     # keeps nearest sampling off texel edges
    try:
        out = draw_quad(ctx, lib, g, size, st0, st1)[..., :3].astype(int)
    finally:
        g.release()
    expected = np.round(sample_texture(tex, pixel_texcoords(size, st0, st1), lod=np.log2(16 / 5)) * 255)
    assert np.abs(out - expected).max() <= 2
    if filter == "mipmap":
        assert np.abs(out - np.array([125, 65, 130])).max() <= 2        # the checkerboard's mean colour
    else:
        assert out.std(axis=(0, 1)).max() > 20                          # aliasing without mipmaps


def test_anisotropy_and_float_textures(gl):
    ctx, lib = gl
    g = upload_texture(ctx, Texture2D(checkerboard(8, 2), filter="mipmap", anisotropy=8))
    assert g.anisotropy == pytest.approx(8.0)
    g.release()
    ramp = np.linspace(0, 1, 16, dtype=np.float32)[None, :, None].repeat(4, 0)
    tex = Texture2D(ramp, filter="linear", wrap_s="clamp", wrap_t="clamp")
    g = upload_texture(ctx, tex)
    try:
        with RenderTarget(ctx, 8, 4, dtype="f4") as rt:
            rt.clear()
            prog = lib.get("textures/sample2d")
            data = np.array([[-1, -1, 0, 0], [1, -1, 1, 0], [-1, 1, 0, 1], [1, 1, 1, 1]], "f4")
            vbo = ctx.buffer(data.tobytes())
            vao = ctx.vertex_array(prog.gl, [(vbo, "2f 2f", "in_position", "in_texcoord")])
            g.use(0)
            prog["image"] = 0
            vao.render(moderngl.TRIANGLE_STRIP)
            out = rt.read()[..., 0]
            vao.release()
            vbo.release()
    finally:
        g.release()
    expected = sample_texture(tex, pixel_texcoords((8, 4), (0, 0), (1, 1)))[..., 0]
    np.testing.assert_allclose(out, expected, atol=1e-5)


def _points_texture(ctx, points):
    return upload_texture(ctx, Texture2D(points.astype(np.float32), filter="nearest"))


@pytest.mark.parametrize("wraps, filter", [(("repeat", "repeat", "repeat"), "linear"),
                                           (("clamp", "mirror", "repeat"), "linear"),
                                           (("mirror", "clamp", "clamp"), "nearest")])
def test_volume_texels_land_where_the_coordinates_say(gl, wraps, filter):
    ctx, lib = gl
    rng = np.random.default_rng(5)
    vol = rng.random((4, 6, 5)).astype(np.float32)          # [r, t, s]
    tex = Texture3D(vol, wrap_s=wraps[0], wrap_t=wraps[1], wrap_r=wraps[2], filter=filter)
    pts = rng.uniform(-1.0, 2.0, (16, 16, 3))
    if filter == "nearest":   # keep clear of texel boundaries, where rounding may pick either texel
        u = pts * np.array([5, 6, 4])
        pts = np.where(np.abs(u - np.round(u)) < 0.02, pts + 0.05 / np.array([5, 6, 4]), pts)
    g3 = upload_texture3d(ctx, tex)
    gp = _points_texture(ctx, pts)
    prog = lib.get("textures/sample3d")
    vao = ctx.vertex_array(prog.gl, [])
    try:
        with RenderTarget(ctx, 16, 16, dtype="f4") as rt:
            rt.clear()
            gp.use(0)
            g3.use(1)
            prog["points"] = 0
            prog["volume"] = 1
            vao.render(moderngl.TRIANGLES, vertices=3)
            out = rt.read()[..., 0]
    finally:
        vao.release()
        g3.release()
        gp.release()
    expected = sample_volume(tex, pts.astype(np.float32))
    np.testing.assert_allclose(out, expected, atol=2e-4 if filter == "linear" else 0)


def test_sizes_over_the_gl_limits_are_refused_before_allocating(gl):
    ctx, _ = gl
    limit3 = ctx.info["GL_MAX_3D_TEXTURE_SIZE"]
    with pytest.raises(ParameterError) as e:
        upload_texture3d(ctx, np.zeros((limit3 + 1, 1, 1), np.float32))
    assert "GL_MAX_3D_TEXTURE_SIZE" in str(e.value) and str(limit3) in str(e.value)
    limit2 = ctx.info["GL_MAX_TEXTURE_SIZE"]
    with pytest.raises(ParameterError) as e:
        upload_texture(ctx, Texture2D(np.zeros((1, limit2 + 1), np.uint8)))
    assert "GL_MAX_TEXTURE_SIZE" in str(e.value)
    with pytest.raises(ParameterError):
        upload_texture(ctx, np.zeros((4, 4, 3), np.uint8))
    check_error(ctx)


def test_texture_cache_shares_by_content_and_releases_all(gl):
    ctx, _ = gl
    img = checkerboard(8, 2)
    a, b = Texture2D(img), Texture2D(img.copy())
    c = Texture2D(img, wrap_s="mirror")
    cube = CubeMap(np.zeros((6, 4, 4, 3), np.uint8))
    vol = Texture3D(np.zeros((2, 2, 2), np.float32))
    with TextureCache(ctx) as cache:
        ga = cache.get(a)
        assert cache.get(a) is ga and cache.get(b) is ga          # same object, then equal content
        gc = cache.get(c)
        assert gc is not ga                                         # other sampler state, other texture
        gcube, gvol = cache.get(cube), cache.get(vol)
        assert isinstance(gcube, moderngl.TextureCube) and isinstance(gvol, moderngl.Texture3D)
        assert len(cache) == 4
        cache.invalidate(c)
        assert type(gc.mglo).__name__ == "InvalidObject" and len(cache) == 3
        with pytest.raises(ParameterError):
            cache.get(img)
    for t in (ga, gcube, gvol):
        assert type(t.mglo).__name__ == "InvalidObject"
    check_error(ctx)

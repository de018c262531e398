"""What every image pass shares: textures, framebuffers, the full-screen rectangle, chains.

A *pass* is a program, its uniforms and its source texture(s), drawn into a
framebuffer (:class:`Surface`). :func:`run_chain` runs several passes with
one upload and one download, ping-ponging between two framebuffers of the
same size. Images larger than the GL limit are cut into tiles with a halo
(:func:`process`), so a filter sees the same neighbours as it would on the
whole image.

Orientation: numpy row 0 is stored as texture row 0 (t = 0) and read back as
row 0, so inside these passes y runs along the image's rows and nothing is
flipped on the way in or out.
"""

from __future__ import annotations

import weakref
from contextlib import contextmanager
from typing import Iterator, Sequence

import moderngl
import numpy as np

from ...errors import ImageError, ParameterError
from ...gl import _glcalls as glc
from ...gl.context import get_context
from ...gl.shaders import Program, ShaderLibrary
from ...gl.state import gl_state
from ...gl.target import unbind_before_delete

# GL enums moderngl has no name for (mirrored repeat is not in its API).
_TEXTURE_WRAP_S, _TEXTURE_WRAP_T = 0x2802, 0x2803
WRAP_MODES = {"clamp": 0x812F, "repeat": 0x2901, "mirror": 0x8370}  # CLAMP_TO_EDGE, REPEAT, MIRRORED_REPEAT
FILTERS = {"nearest": (moderngl.NEAREST, moderngl.NEAREST), "linear": (moderngl.LINEAR, moderngl.LINEAR)}
# How a texture with fewer than four channels is seen by the shaders.
SWIZZLE = {1: "RRR1", 2: "RRRG", 3: "RGB1", 4: "RGBA"}
GL_DTYPE = {np.dtype(np.uint8): "f1", np.dtype(np.float32): "f4"}
NP_DTYPE = {"f1": np.uint8, "f2": np.float16, "f4": np.float32}


class ImageGL:
    """Owns, for one context, the image programs, the full-screen rectangle and its vertex arrays."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self.shaders = ShaderLibrary(ctx)
        corners = np.array([-1, -1, 1, -1, -1, 1, 1, 1], dtype="f4")
        self._quad = ctx.buffer(corners.tobytes())
        self._vaos: dict[int, moderngl.VertexArray] = {}
        info = ctx.info
        self.limit = int(min(info["GL_MAX_TEXTURE_SIZE"], *info["GL_MAX_VIEWPORT_DIMS"]))
        self.max_uniform_vectors = int(info.get("GL_MAX_FRAGMENT_UNIFORM_VECTORS", 256))

    def program(self, name: str, defines: dict | None = None) -> Program:
        """``shaders/image/<name>.{vert,frag}.glsl``, compiled once per set of defines."""
        return self.shaders.get(f"image/{name}", defines)

    def draw_quad(self, program: Program) -> None:
        key = id(program.gl)
        vao = self._vaos.get(key)
        if vao is None:
            vao = self._vaos[key] = self.ctx.vertex_array(program.gl, [(self._quad, "2f", "in_position")])
        vao.render(moderngl.TRIANGLE_STRIP, vertices=4)

    def release(self) -> None:
        for v in self._vaos.values():
            v.release()
        self._vaos.clear()
        self._quad.release()
        self.shaders.release()


_owners: "weakref.WeakKeyDictionary[moderngl.Context, ImageGL]" = weakref.WeakKeyDictionary()


def image_gl(ctx: moderngl.Context | None = None) -> ImageGL:
    """The :class:`ImageGL` of ``ctx`` (the shared context by default)."""
    ctx = ctx or get_context()
    owner = _owners.get(ctx)
    if owner is None:
        owner = _owners[ctx] = ImageGL(ctx)
    return owner


# --------------------------------------------------------------------------- textures

def upload(ctx: moderngl.Context, image: np.ndarray) -> moderngl.Texture:
    """A texture holding ``image`` (H, W, C) uint8 or float32; fewer than 4 channels are swizzled to RGBA."""
    h, w, c = image.shape
    dtype = GL_DTYPE[image.dtype]
    tex = ctx.texture((w, h), c, np.ascontiguousarray(image), dtype=dtype, alignment=1)
    if c != 4:
        tex.swizzle = SWIZZLE[c]
    return tex


def set_sampling(texture: moderngl.Texture, filter: str = "nearest", wrap: str = "clamp") -> None:
    """Filter and wrap mode a pass reads ``texture`` with."""
    if wrap not in WRAP_MODES:
        raise ParameterError(f"wrap {wrap!r}: expected one of {', '.join(WRAP_MODES)}")
    texture.filter = FILTERS[filter]
    texture.use(0)  # glTexParameteri acts on the bound texture; moderngl has no mirrored repeat
    gl = glc.lib()
    gl.glTexParameteri(glc.TEXTURE_2D, _TEXTURE_WRAP_S, WRAP_MODES[wrap])
    gl.glTexParameteri(glc.TEXTURE_2D, _TEXTURE_WRAP_T, WRAP_MODES[wrap])


@contextmanager
def sampling_restored(texture: moderngl.Texture) -> Iterator[None]:
    """Give a caller's texture back with the filter and wrap it came with."""
    saved = texture.filter, texture.repeat_x, texture.repeat_y
    try:
        yield
    finally:
        texture.filter = saved[0]
        texture.repeat_x, texture.repeat_y = saved[1], saved[2]


class Surface:
    """A colour texture and the framebuffer that renders into it (no depth: passes need none)."""

    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], dtype: str = "f1"):
        self.ctx, self.size, self.dtype = ctx, (int(size[0]), int(size[1])), dtype
        self.texture = ctx.texture(self.size, 4, dtype=dtype)
        self.fbo = ctx.framebuffer(color_attachments=[self.texture])

    @property
    def width(self) -> int:
        return self.size[0]

    @property
    def height(self) -> int:
        return self.size[1]

    @contextmanager
    def drawing(self, clear: tuple[float, float, float, float] | None = None) -> Iterator[None]:
        """Bind for drawing with depth, blending and culling off (what a pass wants)."""
        with gl_state(self.ctx, depth_test=False, depth_write=False, framebuffer=self.fbo):
            self.ctx.viewport = (0, 0, *self.size)
            if clear is not None:
                self.fbo.clear(*clear)
            yield

    def read(self, components: int = 4) -> np.ndarray:
        """Download (H, W, components) in this surface's dtype; row 0 is texture row 0.

        Rows are packed with alignment 1 (Listing 9.4's ``glPixelStorei``), so
        widths that are not a multiple of 4 come back right.
        """
        w, h = self.size
        take = components if components in (1, 3, 4) else 4
        out = np.empty((h, w, take), dtype=NP_DTYPE[self.dtype])
        self.fbo.read_into(out, components=take, dtype=self.dtype, alignment=1)
        if components == 2:  # grey + alpha
            out = np.ascontiguousarray(out[..., [0, 3]])
        return out

    def _release_fbo(self) -> None:
        if self.fbo is None:
            return
        unbind_before_delete(self.ctx, (self.fbo.glo,))
        self.fbo.release()
        self.fbo = None

    def detach(self) -> moderngl.Texture:
        """Release the framebuffer and hand the texture to the caller."""
        self._release_fbo()
        tex, self.texture = self.texture, None
        return tex

    def release(self) -> None:
        self._release_fbo()
        if self.texture is not None:
            self.texture.release()
            self.texture = None

    def __enter__(self) -> "Surface":
        return self

    def __exit__(self, *exc) -> None:
        self.release()


class SurfacePool:
    """Framebuffers a chain draws into, reused by size and format.

    A pass writes into a surface taken from the pool and the surface it read
    from goes back, so a chain of same-size passes alternates between two
    framebuffers: ping-pong.
    """

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._free: list[Surface] = []
        self._all: list[Surface] = []

    def take(self, size: tuple[int, int], dtype: str) -> Surface:
        for s in self._free:
            if s.size == tuple(size) and s.dtype == dtype:
                self._free.remove(s)
                return s
        s = Surface(self.ctx, size, dtype)
        self._all.append(s)
        return s

    def give(self, surface: Surface) -> None:
        if surface in self._all and surface not in self._free:
            self._free.append(surface)

    def keep(self, surface: Surface) -> Surface:
        """Take ``surface`` out of the pool's care: the caller releases it."""
        self._all.remove(surface)
        if surface in self._free:
            self._free.remove(surface)
        return surface

    def release(self) -> None:
        for s in self._all:
            s.release()
        self._all.clear()
        self._free.clear()

    def __enter__(self) -> "SurfacePool":
        return self

    def __exit__(self, *exc) -> None:
        self.release()


# --------------------------------------------------------------------------- passes

class Pass:
    """One effect: reads ``inputs`` textures, draws into a surface.

    ``halo`` is how many pixels around a tile the effect reads (0 for
    per-pixel effects); ``None`` means the effect is not local and cannot be
    cut into tiles. ``wrap`` is what lies beyond the image's border.
    """

    name = "pass"
    inputs = 1
    halo: int | None = 0
    wrap = "clamp"

    def output_size(self, size: tuple[int, int]) -> tuple[int, int]:
        return size

    def apply(self, gl: ImageGL, sources: Sequence[moderngl.Texture], out: Surface, pool: SurfacePool) -> None:
        raise NotImplementedError

    def describe(self) -> str:
        return self.name


def fullscreen(gl: ImageGL, program: Program, textures: dict[str, moderngl.Texture], out: Surface,
               uniforms: dict | None = None) -> None:
    """Draw the full-screen rectangle with ``program`` into ``out``, textures bound to units 0, 1, …"""
    for unit, (name, tex) in enumerate(textures.items()):
        tex.use(unit)
        program[name] = unit
    for k, v in (uniforms or {}).items():
        program[k] = v
    with out.drawing():
        gl.draw_quad(program)


def work_dtype(source: moderngl.Texture) -> str:
    """Framebuffer format for results made from ``source``: RGBA8 for 8-bit sources, RGBA32F otherwise."""
    return "f1" if source.dtype == "f1" else "f4"


def run_chain(gl: ImageGL, sources: Sequence[moderngl.Texture], passes: Sequence[Pass],
              pool: SurfacePool) -> Surface:
    """Run ``passes`` in order; the first reads ``sources``, each later one the previous result.

    Intermediate results are kept in the sources' format (RGBA8 for uint8),
    so a chain gives the same pixels as the effects applied one by one.
    Returns the surface holding the result, still owned by ``pool``.
    """
    if not passes:
        raise ParameterError("an image chain needs at least one effect")
    from .fusion import fuse
    passes = fuse(passes)  # per-pixel effects merged with their neighbours: fewer passes, the same pixels
    dtype = work_dtype(sources[0])
    size = (sources[0].width, sources[0].height)
    current: Surface | None = None
    inputs = list(sources)
    for p in passes:
        if len(inputs) < p.inputs:
            raise ParameterError(f"effect {p.describe()} needs {p.inputs} images")
        size = p.output_size(size)
        if max(size) > gl.limit:
            raise ParameterError(f"effect {p.describe()}: result {size[0]}x{size[1]} exceeds this GL's "
                                 f"limit of {gl.limit} pixels a side")
        out = pool.take(size, dtype)
        p.apply(gl, inputs[:p.inputs], out, pool)
        if current is not None:
            pool.give(current)
        current = out
        inputs = [out.texture]
    return current


# --------------------------------------------------------------------------- tiles

def wrap_indices(start: int, stop: int, n: int, wrap: str) -> np.ndarray:
    """Indices ``start..stop-1`` folded into ``0..n-1`` the way the GL wrap mode reads them.

    clamp = scipy.ndimage's 'nearest', repeat = 'wrap', mirror (GL
    MIRRORED_REPEAT, which repeats the edge texel) = 'reflect'.
    """
    i = np.arange(start, stop)
    if wrap == "clamp":
        return np.clip(i, 0, n - 1)
    if wrap == "repeat":
        return np.mod(i, n)
    if wrap == "mirror":
        m = np.mod(i, 2 * n)
        return np.where(m < n, m, 2 * n - 1 - m)
    raise ParameterError(f"wrap {wrap!r}: expected one of {', '.join(WRAP_MODES)}")


def process(images: Sequence[np.ndarray], passes: Sequence[Pass], tile: int | None = None,
            gl: ImageGL | None = None) -> np.ndarray:
    """Run ``passes`` on numpy images: one upload, one download, tiles if they do not fit.

    ``tile`` forces a smaller tile side than the GL limit (tests use it).
    """
    gl = gl or image_gl()
    h, w = images[0].shape[:2]
    limit = min(gl.limit, tile) if tile else gl.limit
    components = max(i.shape[2] for i in images)
    if w <= limit and h <= limit:
        return _run_whole(gl, images, passes, components)
    blocked = [p for p in passes if p.halo is None]
    if blocked:
        raise ParameterError(f"image {w}x{h} exceeds the texture limit of {limit} pixels a side, and "
                             f"{blocked[0].describe()} cannot be processed in tiles")
    if len(passes) > 1:
        # Each effect meets the image's true border only if it runs on the whole intermediate image.
        out = process(images, passes[:1], tile, gl)
        for p in passes[1:]:
            out = process([out], [p], tile, gl)
        return out
    return _run_tiled(gl, images, passes[0], limit, components)


def _run_whole(gl: ImageGL, images: Sequence[np.ndarray], passes: Sequence[Pass], components: int) -> np.ndarray:
    textures = [upload(gl.ctx, im) for im in images]
    try:
        with SurfacePool(gl.ctx) as pool:
            result = run_chain(gl, textures, passes, pool)
            return result.read(components)
    finally:
        for t in textures:
            t.release()


def _run_tiled(gl: ImageGL, images: Sequence[np.ndarray], p: Pass, limit: int, components: int) -> np.ndarray:
    h, w = images[0].shape[:2]
    halo = int(p.halo or 0)
    step = limit - 2 * halo
    if step < 1:
        raise ParameterError(f"{p.describe()} reads {halo} pixels around each pixel: "
                             f"too many for tiles of {limit} pixels")
    out = np.empty((h, w, components), dtype=images[0].dtype)
    for y0 in range(0, h, step):
        y1 = min(h, y0 + step)
        rows = wrap_indices(y0 - halo, y1 + halo, h, p.wrap)
        for x0 in range(0, w, step):
            x1 = min(w, x0 + step)
            cols = wrap_indices(x0 - halo, x1 + halo, w, p.wrap)
            pieces = [np.ascontiguousarray(im[rows][:, cols]) for im in images]
            res = _run_whole(gl, pieces, [p], components)
            out[y0:y1, x0:x1] = res[halo:halo + (y1 - y0), halo:halo + (x1 - x0)]
    return out


def texture_chain(texture: moderngl.Texture, passes: Sequence[Pass], gl: ImageGL | None = None) -> moderngl.Texture:
    """Run ``passes`` on a GL texture (a rendered frame); return a new texture the caller releases."""
    gl = gl or image_gl()
    if texture.samples:
        raise ParameterError("post-processing needs a resolved texture, got a multisampled one "
                             "(use RenderTarget.texture())")
    with sampling_restored(texture), SurfacePool(gl.ctx) as pool:
        result = pool.keep(run_chain(gl, [texture], passes, pool))
    return result.detach()


def check_same_size(a: np.ndarray, b: np.ndarray, what: str = "the two images") -> None:
    if a.shape[:2] != b.shape[:2]:
        raise ImageError(f"{what} differ in size: {a.shape[1]}x{a.shape[0]} and {b.shape[1]}x{b.shape[0]}")



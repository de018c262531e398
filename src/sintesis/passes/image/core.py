"""What every image pass shares: textures, framebuffers, the full-screen triangle, wrap rules.

A *pass* is a program, its uniforms and its source texture(s), drawn into a
framebuffer (:class:`Surface`); :class:`SurfacePool` holds the framebuffers a
chain draws into. Running chains and tiles is :mod:`.chain`'s.

Orientation: numpy row 0 is stored as texture row 0 (t = 0) and read back as
row 0, so inside these passes y runs along the image's rows and nothing is
flipped on the way in or out.
"""

from __future__ import annotations

import weakref
from contextlib import contextmanager
from typing import Iterator, Sequence

import numpy as np

from ...errors import ImageError, ParameterError
from ...gl.context import Context, Texture, get_context
from ...gl.fullscreen import Fullscreen
from ...gl.sampling import WRAP_MODES
from ...gl.shaders import Program, ShaderLibrary
from ...gl.state import gl_state
from ...gl.target import unbind_before_delete

# How a texture with fewer than four channels is seen by the shaders.
SWIZZLE = {1: "RRR1", 2: "RRRG", 3: "RGB1", 4: "RGBA"}
GL_DTYPE = {np.dtype(np.uint8): "f1", np.dtype(np.float32): "f4"}
NP_DTYPE = {"f1": np.uint8, "f2": np.float16, "f4": np.float32}
USER_PROGRAMS = 32  # readers' programs kept compiled per context (a shader being edited makes many)


class ImageGL:
    """Owns, for one context, the image programs and the full-screen triangle's vertex arrays."""

    def __init__(self, ctx: Context):
        self.ctx = ctx
        self.shaders = ShaderLibrary(ctx)
        self.triangle = Fullscreen(ctx)
        info = ctx.info
        self.limit = int(min(info["GL_MAX_TEXTURE_SIZE"], *info["GL_MAX_VIEWPORT_DIMS"]))
        self.max_uniform_vectors = int(info.get("GL_MAX_FRAGMENT_UNIFORM_VECTORS", 256))
        # Readers' shaders (user_shader.py), by their text: an edited file compiles anew.
        self.user_programs: dict[tuple, Program] = {}

    def program(self, name: str, defines: dict | None = None) -> Program:
        """``shaders/image/<name>.frag.glsl`` with its own ``.vert.glsl`` or the shared full-screen
        one, compiled once per set of defines."""
        return self.shaders.get(f"image/{name}", defines)

    def keep_user_program(self, key: tuple, program: Program) -> None:
        """Cache a reader's program; the oldest goes when there are more than USER_PROGRAMS."""
        self.user_programs[key] = program
        while len(self.user_programs) > USER_PROGRAMS:
            self.user_programs.pop(next(iter(self.user_programs))).release()

    def release(self) -> None:
        self.triangle.release()
        for p in self.user_programs.values():
            p.release()
        self.user_programs.clear()
        self.shaders.release()


_owners: "weakref.WeakKeyDictionary[Context, ImageGL]" = weakref.WeakKeyDictionary()


def image_gl(ctx: Context | None = None) -> ImageGL:
    """The :class:`ImageGL` of ``ctx`` (the shared context by default)."""
    ctx = ctx or get_context()
    owner = _owners.get(ctx)
    if owner is None:
        owner = _owners[ctx] = ImageGL(ctx)
    return owner


# --------------------------------------------------------------------------- textures

def upload(ctx: Context, image: np.ndarray) -> Texture:
    """A texture holding ``image`` (H, W, C) uint8 or float32; fewer than 4 channels are swizzled to RGBA."""
    h, w, c = image.shape
    dtype = GL_DTYPE[image.dtype]
    tex = ctx.texture((w, h), c, np.ascontiguousarray(image), dtype=dtype, alignment=1)
    if c != 4:
        tex.swizzle = SWIZZLE[c]
    return tex


class Surface:
    """A colour texture and the framebuffer that renders into it (no depth: passes need none)."""

    def __init__(self, ctx: Context, size: tuple[int, int], dtype: str = "f1"):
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

    def detach(self) -> Texture:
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

    def __init__(self, ctx: Context):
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
        """The size of the pass's output for an input of ``size``."""
        return size

    def apply(self, gl: ImageGL, sources: Sequence[Texture], out: Surface, pool: SurfacePool) -> None:
        """Run the pass: draw ``sources`` into ``out`` (temporaries from ``pool``)."""
        raise NotImplementedError

    def describe(self) -> str:
        """One line naming the pass and its settings."""
        return self.name


def fullscreen(gl: ImageGL, program: Program, textures: dict[str, Texture], out: Surface,
               uniforms: dict | None = None) -> None:
    """Draw the full-screen triangle with ``program`` into ``out``, textures bound to units 0, 1, …"""
    for unit, (name, tex) in enumerate(textures.items()):
        tex.use(unit)
        program[name] = unit
    for k, v in (uniforms or {}).items():
        program[k] = v
    with out.drawing():
        gl.triangle.draw(program)


def work_dtype(source: Texture) -> str:
    """Framebuffer format for results made from ``source``: RGBA8 for 8-bit sources, RGBA32F otherwise."""
    return "f1" if source.dtype == "f1" else "f4"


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


def check_same_size(a: np.ndarray, b: np.ndarray, what: str = "the two images") -> None:
    if a.shape[:2] != b.shape[:2]:
        raise ImageError(f"{what} differ in size: {a.shape[1]}x{a.shape[0]} and {b.shape[1]}x{b.shape[0]}")



"""Render targets: colour + depth-stencil, optionally multisampled, and readback.

Every output path (PNG, numpy, video, window) draws into a :class:`RenderTarget`
and then resolves and reads back (or blits). The depth-stencil attachment is a
``DEPTH24_STENCIL8`` renderbuffer made by direct GL calls, because moderngl's
own depth attachments carry no stencil; the framebuffer object is assembled
with direct calls too and wrapped by moderngl (``detect_framebuffer``) so all
drawing still goes through moderngl.

:class:`MultiTarget` is a framebuffer of several nearest-filtered colour
textures (integer ones too) and a depth texture, for passes that write data
rather than colour (picking). :func:`blit_depth` copies depth between
framebuffers.
"""

from __future__ import annotations

import ctypes
from typing import Mapping, Sequence

import moderngl
import numpy as np

from . import _glcalls as glc
from .state import clear_stencil
from ..errors import ContextError, ParameterError
from ..limits import limit


_DEFAULT_FBO: dict[int, moderngl.Framebuffer] = {}
RENDERBUFFER_SAMPLES = 0x8CAB
READ_FRAMEBUFFER, DRAW_FRAMEBUFFER = 0x8CA8, 0x8CA9
DEPTH_BUFFER_BIT, COLOR_BUFFER_BIT, NEAREST = 0x00000100, 0x00004000, 0x2600
SAMPLE_BUFFERS, SAMPLES = 0x80A8, 0x80A9
COLOR = 0x1800  # glClearBuffer's buffer for a colour attachment
NP_DTYPES = {"f1": np.uint8, "f2": np.float16, "f4": np.float32, "i4": np.int32, "u4": np.uint32}


def _renderbuffer_samples(glo: int) -> int:
    """The sample count the driver really gave a renderbuffer (GL_RENDERBUFFER_SAMPLES)."""
    gl = glc.lib()
    value = ctypes.c_int(0)
    gl.glBindRenderbuffer(glc.RENDERBUFFER, glo)
    gl.glGetRenderbufferParameteriv(glc.RENDERBUFFER, RENDERBUFFER_SAMPLES, ctypes.byref(value))
    gl.glBindRenderbuffer(glc.RENDERBUFFER, 0)
    return int(value.value)


def default_framebuffer(ctx: moderngl.Context) -> moderngl.Framebuffer:
    """The context's default framebuffer (name 0), wrapped once."""
    key = id(ctx)
    if key not in _DEFAULT_FBO:
        _DEFAULT_FBO[key] = ctx.detect_framebuffer(0) if ctx.screen is None else ctx.screen
    return _DEFAULT_FBO[key]


def unbind_before_delete(ctx: moderngl.Context, glos) -> None:
    """Bind the default framebuffer if moderngl's current one is among ``glos``, about to be deleted.

    moderngl rebinds its "current" framebuffer after creating others; binding a deleted name
    later is GL_INVALID_OPERATION, so it must never be left pointing at one.
    """
    current = getattr(ctx, "fbo", None)
    if current is not None and current.glo in glos:
        default_framebuffer(ctx).use()


def blit_depth(src: moderngl.Framebuffer, dst: moderngl.Framebuffer, viewport: tuple[int, int, int, int]) -> None:
    """Copy ``src``'s depth into ``dst`` within ``viewport`` (resolving a multisampled source).

    Both must have the same depth format; framebuffer 0 is bound afterwards.
    """
    gl = glc.lib()
    x, y, w, h = viewport
    gl.glBindFramebuffer(READ_FRAMEBUFFER, src.glo)
    gl.glBindFramebuffer(DRAW_FRAMEBUFFER, dst.glo)
    gl.glBlitFramebuffer(x, y, x + w, y + h, x, y, x + w, y + h, DEPTH_BUFFER_BIT, NEAREST)
    gl.glBindFramebuffer(glc.FRAMEBUFFER, 0)


def clear_int_attachment(index: int, values: Sequence[int]) -> None:
    """Clear colour attachment ``index`` of the bound framebuffer to four integers.

    An integer attachment must be cleared with integers: glClear's float colour is undefined there.
    """
    v = tuple(int(x) for x in values) + (0,) * (4 - len(values))
    glc.lib().glClearBufferiv(COLOR, index, (ctypes.c_int * 4)(*v[:4]))


def bound_samples() -> tuple[int, int]:
    """(GL_SAMPLE_BUFFERS, GL_SAMPLES) of the bound draw framebuffer, as the driver reports them."""
    gl = glc.lib()
    buffers, samples = ctypes.c_int(0), ctypes.c_int(0)
    gl.glGetIntegerv(SAMPLE_BUFFERS, ctypes.byref(buffers))
    gl.glGetIntegerv(SAMPLES, ctypes.byref(samples))
    return buffers.value, samples.value


def read_texture(texture: moderngl.Texture) -> np.ndarray:
    """An 8-bit texture's texels as (height, width, components) uint8, in the texture's own row order."""
    w, h = texture.size
    return np.frombuffer(texture.read(alignment=1), dtype=np.uint8).reshape(h, w, texture.components).copy()


def samples_note(requested: int, obtained: int, max_samples: int | None = None) -> str | None:
    """One line saying the driver gave fewer multisamples than asked, or None when it gave enough.

    Asking for 0 or 1 sample means no multisampling: never a shortfall. The
    driver may give more than asked (moderngl rounds up to a power of two).
    """
    if requested <= 1 or obtained >= requested:
        return None
    limit_text = f" (GL_MAX_SAMPLES = {max_samples})" if max_samples is not None else ""
    got = f"with {obtained} samples" if obtained > 1 else "without multisampling"
    return f"{requested} samples asked for, this OpenGL driver gives {max(obtained, 1)}{limit_text}: rendering {got}"


class RenderTarget:
    """An offscreen framebuffer the size of the image, with its own resolve target.

    ``requested_samples`` is what was asked for, ``samples`` what the driver gave
    (0: single-sampled), ``max_samples`` the driver's GL_MAX_SAMPLES and
    ``samples_note`` a line saying so when it gave fewer than asked (else None).
    """

    def __init__(self, ctx: moderngl.Context, width: int, height: int, samples: int = 0,
                 dtype: str = "f1"):
        if width < 1 or height < 1:
            raise ParameterError(f"render target size must be positive, got {width}x{height}")
        side = min(ctx.info["GL_MAX_TEXTURE_SIZE"], *ctx.info["GL_MAX_VIEWPORT_DIMS"])
        if width > side or height > side:
            raise ParameterError(f"render target {width}x{height} exceeds this GL's limit of {side} pixels a side")
        if width * height > limit("RENDER_PIXELS"):
            raise ParameterError(f"render target {width}x{height} is over the limit of {limit('RENDER_PIXELS')} "
                                 f"pixels (SINTESIS_MAX_RENDER_PIXELS)")
        max_samples = ctx.info["GL_MAX_SAMPLES"]
        if samples < 0:
            raise ParameterError(f"samples must be ≥ 0, got {samples}")
        self.requested_samples, self.max_samples = samples, int(max_samples)
        # moderngl takes powers of two; the driver may give more than asked (read back below).
        self.samples = min(1 << (samples - 1).bit_length(), max_samples) if samples > 1 else 0
        self.ctx, self.size, self.dtype = ctx, (width, height), dtype
        self._rbos: list[int] = []
        self._fbos: list[int] = []
        try:
            self._allocate(width, height)
        except moderngl.Error as exc:
            self.release()
            raise ContextError(f"cannot allocate a {width}x{height} render target "
                               f"(samples={self.samples}): {' '.join(str(exc).split())}") from None

    @property
    def samples_note(self) -> str | None:
        """A line for the user when the driver gave fewer samples than asked (None otherwise)."""
        return samples_note(self.requested_samples, self.samples, self.max_samples)

    def _allocate(self, width: int, height: int) -> None:
        ctx = self.ctx
        self.color = self.resolve_texture = self.resolve_depth = self.resolve_fbo = None
        if self.samples:
            self.color = ctx.renderbuffer((width, height), 4, samples=self.samples, dtype=self.dtype)
            self.samples = _renderbuffer_samples(self.color.glo) or self.samples  # drivers may round up
            self.fbo = self._assemble(self.color.glo, glc.RENDERBUFFER, self.samples)
            self.resolve_texture = ctx.texture((width, height), 4, dtype=self.dtype)
            self.resolve_depth = ctx.depth_texture((width, height))
            self.resolve_fbo = ctx.framebuffer(self.resolve_texture, self.resolve_depth)
        else:
            self.color = ctx.texture((width, height), 4, dtype=self.dtype)
            self.fbo = self._assemble(self.color.glo, glc.TEXTURE_2D, 0)
            self.resolve_texture, self.resolve_fbo, self.resolve_depth = self.color, self.fbo, None

    def _assemble(self, color_glo: int, color_kind: int, samples: int) -> moderngl.Framebuffer:
        gl = glc.lib()
        w, h = self.size
        rb = glc.gen_renderbuffer()
        self._rbos.append(rb)
        gl.glBindRenderbuffer(glc.RENDERBUFFER, rb)
        if samples:
            gl.glRenderbufferStorageMultisample(glc.RENDERBUFFER, samples, glc.DEPTH24_STENCIL8, w, h)
        else:
            gl.glRenderbufferStorage(glc.RENDERBUFFER, glc.DEPTH24_STENCIL8, w, h)
        gl.glBindRenderbuffer(glc.RENDERBUFFER, 0)
        fb = glc.gen_framebuffer()
        self._fbos.append(fb)
        gl.glBindFramebuffer(glc.FRAMEBUFFER, fb)
        if color_kind == glc.TEXTURE_2D:
            gl.glFramebufferTexture2D(glc.FRAMEBUFFER, glc.COLOR_ATTACHMENT0, glc.TEXTURE_2D, color_glo, 0)
        else:
            gl.glFramebufferRenderbuffer(glc.FRAMEBUFFER, glc.COLOR_ATTACHMENT0, glc.RENDERBUFFER, color_glo)
        gl.glFramebufferRenderbuffer(glc.FRAMEBUFFER, glc.DEPTH_STENCIL_ATTACHMENT, glc.RENDERBUFFER, rb)
        status = gl.glCheckFramebufferStatus(glc.FRAMEBUFFER)
        if status != glc.FRAMEBUFFER_COMPLETE:
            raise ContextError(f"framebuffer incomplete (status 0x{status:X}) for {w}x{h}, samples={samples}")
        return self.ctx.detect_framebuffer(fb)

    @property
    def width(self) -> int:
        """Width in pixels."""
        return self.size[0]

    @property
    def height(self) -> int:
        """Height in pixels."""
        return self.size[1]

    def use(self) -> None:
        """Draw into this target from now on (its whole area)."""
        self._resolved = False  # drawing may follow
        self.fbo.use()
        self.ctx.viewport = (0, 0, *self.size)

    def clear(self, color=(0.0, 0.0, 0.0, 1.0), depth: float = 1.0, stencil: int = 0) -> None:
        """Clear colour, depth and stencil."""
        self.use()
        c = tuple(color) + (1.0,) * (4 - len(color))
        self.fbo.clear(*c, depth=depth)
        clear_stencil(stencil)

    def resolve(self) -> None:
        """Resolve the multisampled colour and depth into ``resolve_fbo`` (nothing to do single-sampled)."""
        if self.samples:
            self.ctx.copy_framebuffer(self.resolve_fbo, self.fbo)
            self._resolved = True

    def texture(self) -> moderngl.Texture:
        """The resolved colour as a texture (for post-processing passes)."""
        self.resolve()
        return self.resolve_texture

    def top_down_texture(self) -> moderngl.Texture:
        """The resolved colour with its first row at the top, as a numpy image has it; owned by the target.

        Image passes see an image the way :func:`sintesis.imaging.chain` sees an array
        (a swirl turns the same way on a file and on a rendered frame). One flipping
        blit, exact (nearest, 1:1).
        """
        self.resolve()
        flipped = self.__dict__.get("_top_down")
        if flipped is None:
            tex = self.ctx.texture(self.size, 4, dtype=self.dtype)
            flipped = self._top_down = (tex, self.ctx.framebuffer(color_attachments=[tex]))
        gl = glc.lib()
        w, h = self.size
        gl.glBindFramebuffer(READ_FRAMEBUFFER, self.resolve_fbo.glo)
        gl.glBindFramebuffer(DRAW_FRAMEBUFFER, flipped[1].glo)
        gl.glBlitFramebuffer(0, 0, w, h, 0, h, w, 0, COLOR_BUFFER_BIT, NEAREST)
        gl.glBindFramebuffer(glc.FRAMEBUFFER, 0)
        self.fbo.use()  # moderngl's notion of the bound framebuffer holds again
        return flipped[0]

    def read(self, copy: bool = True) -> np.ndarray:
        """Resolve and read back RGBA: (height, width, 4), first row = top of the image.

        ``copy=False`` returns a view of the target's own readback buffer instead of a
        fresh array: no copy of the image (a negative row stride), overwritten by the
        next read. For a consumer that uses each frame at once (a video encoder, a
        stream); ``np.ascontiguousarray`` makes it contiguous.
        """
        self.resolve()
        dtype = np.uint8 if self.dtype == "f1" else np.float32
        staging = self._staging("color", (self.size[1], self.size[0], 4), dtype)
        self.resolve_fbo.read_into(staging, components=4, dtype=self.dtype, alignment=1)
        return staging[::-1].copy() if copy else staging[::-1]  # GL's first row is the bottom

    def _staging(self, key: str, shape: tuple, dtype) -> np.ndarray:
        """A readback buffer kept between frames, so a frame costs one allocation, not two."""
        buf = self.__dict__.setdefault("_staging_buffers", {}).get(key)
        if buf is None or buf.shape != shape or buf.dtype != dtype:
            buf = self._staging_buffers[key] = np.empty(shape, dtype=dtype)
        return buf

    def read_depth(self, copy: bool = True) -> np.ndarray:
        """Window-space depth in [0, 1], (height, width), first row = top; ``copy`` as in :meth:`read`.

        A multisampled target's depth is read from its resolve (resolved again only if
        something was drawn since the last :meth:`read`).
        """
        if self.samples and not self.__dict__.get("_resolved", False):
            self.resolve()
        staging = self._staging("depth", (self.size[1], self.size[0]), np.float32)
        self.resolve_fbo.read_into(staging, components=1, attachment=-1, dtype="f4", alignment=1)
        return staging[::-1].copy() if copy else staging[::-1]

    def release(self) -> None:
        """Free the framebuffer and its attachments."""
        flipped = self.__dict__.pop("_top_down", None)
        if flipped is not None:
            flipped[1].release()
            flipped[0].release()
        for obj in (getattr(self, "color", None), getattr(self, "resolve_texture", None),
                    getattr(self, "resolve_depth", None), getattr(self, "resolve_fbo", None)):
            if obj is not None and obj is not getattr(self, "fbo", None):
                try:
                    obj.release()
                except Exception:
                    pass
        unbind_before_delete(self.ctx, self._fbos)
        for fb in self._fbos:
            glc.delete_framebuffer(fb)
        for rb in self._rbos:
            glc.delete_renderbuffer(rb)
        self._fbos.clear()
        self._rbos.clear()

    def __enter__(self) -> "RenderTarget":
        return self

    def __exit__(self, *exc) -> None:
        self.release()


class AllAttachments:
    """A framebuffer whose ``color_mask`` also takes one RGBA mask for every attachment.

    moderngl accepts a single 4-tuple only for a one-attachment framebuffer;
    code that sets one mask for all (:func:`~sintesis.gl.state.gl_state`)
    can be given this wrapper instead. Everything else goes to the framebuffer.
    """

    def __init__(self, fbo: moderngl.Framebuffer):
        object.__setattr__(self, "_fbo", fbo)

    @property
    def color_mask(self):
        """The framebuffer's colour write mask."""
        return self._fbo.color_mask

    @color_mask.setter
    def color_mask(self, mask) -> None:
        mask = tuple(mask)
        if len(mask) == 4 and all(isinstance(m, bool) for m in mask):
            mask = [mask] * len(self._fbo.color_attachments)
        self._fbo.color_mask = mask

    def __getattr__(self, name):
        return getattr(self._fbo, name)

    def __setattr__(self, name, value):
        if name == "color_mask":
            object.__setattr__(self, name, value)
        else:
            setattr(self._fbo, name, value)


class MultiTarget:
    """Colour textures of the given (components, dtype) and a depth texture, all nearest-filtered.

    For passes that write data, not colour: ``dtype`` ``"i4"``/``"u4"`` makes an
    integer attachment (a fragment shader output ``ivec``/``uvec``). ``fbo`` is
    what :func:`~sintesis.gl.state.gl_state` is given; reads come back in GL's
    row order (first row = bottom).
    """

    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], attachments: Sequence[tuple[int, str]]):
        self.ctx, self.size = ctx, (int(size[0]), int(size[1]))
        self.formats = [(int(c), str(d)) for c, d in attachments]
        self.textures = [ctx.texture(self.size, c, dtype=d) for c, d in self.formats]
        self.depth = ctx.depth_texture(self.size)
        for t in (*self.textures, self.depth):
            t.filter = (moderngl.NEAREST, moderngl.NEAREST)
        self.framebuffer = ctx.framebuffer(self.textures, self.depth)
        self.fbo = AllAttachments(self.framebuffer)

    def clear(self, color: Sequence[float] = (0.0, 0.0, 0.0, 0.0), depth: float = 1.0,
              integers: Mapping[int, Sequence[int]] | None = None) -> None:
        """Bind and clear: float attachments to ``color``, depth to ``depth``, ``integers[i]`` into attachment i."""
        self.framebuffer.use()
        self.framebuffer.clear(*color, depth=depth)
        for index, values in (integers or {}).items():
            clear_int_attachment(index, values)

    def read(self, attachment: int, viewport: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """Attachment ``attachment`` (within ``viewport``) as (h, w, components), first row = bottom."""
        comps, dtype = self.formats[attachment]
        w, h = (viewport[2], viewport[3]) if viewport is not None else self.size
        raw = self.framebuffer.read(viewport=viewport, components=comps, attachment=attachment, dtype=dtype,
                                    alignment=1)
        return np.frombuffer(raw, NP_DTYPES[dtype]).reshape(h, w, comps)

    def read_depth(self, viewport: tuple[int, int, int, int] | None = None) -> np.ndarray:
        """Window-space depth (within ``viewport``) as (h, w) float32, first row = bottom."""
        w, h = (viewport[2], viewport[3]) if viewport is not None else self.size
        raw = self.framebuffer.read(viewport=viewport, components=1, attachment=-1, dtype="f4", alignment=1)
        return np.frombuffer(raw, np.float32).reshape(h, w)

    def release(self) -> None:
        """Free the framebuffer and its textures."""
        unbind_before_delete(self.ctx, (self.framebuffer.glo,))
        for o in (self.framebuffer, *self.textures, self.depth):
            o.release()

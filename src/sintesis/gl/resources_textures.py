"""GPU textures from plain data (Listings 6.2, 8.2, 8.4): 2D, cube map, 3D, and a cache.

- :func:`upload_texture` makes a ``sampler2D`` texture from a
  :class:`~sintesis.textures.Texture2D`: rows flipped once so t = 0 is the
  image's bottom row, wrap and filter set, mipmaps built for ``"mipmap"``.
- :func:`upload_cubemap` makes a ``samplerCube`` from a
  :class:`~sintesis.textures.CubeMap`, faces as stored (no flip; see
  :mod:`sintesis.textures.cubemap`), clamp-to-edge, and turns on
  ``GL_TEXTURE_CUBE_MAP_SEAMLESS`` for the context (filtering across face
  edges, what a reflection needs; it is a context-wide switch).
- :func:`upload_texture3d` makes a ``sampler3D`` from a
  :class:`~sintesis.textures.Texture3D` or a volume array, refusing sizes
  above ``GL_MAX_3D_TEXTURE_SIZE`` before anything is allocated.

moderngl has no mirrored-repeat switch, so wrap modes are set by
``glTexParameteri`` (:func:`sintesis.gl.sampling.set_wraps`).
"""

from __future__ import annotations

import hashlib

import moderngl
import numpy as np

from . import _glcalls as glc
from .context import check_error
from .sampling import TEXTURE_WRAP_R, TEXTURE_WRAP_S, TEXTURE_WRAP_T, set_filter as _set_filter, set_wraps
from ..errors import ParameterError
from ..textures.cubemap import CubeMap
from ..textures.texture import Texture2D, Texture3D

TEXTURE_2D = 0x0DE1
TEXTURE_3D = 0x806F
TEXTURE_CUBE_MAP = 0x8513
TEXTURE_CUBE_MAP_SEAMLESS = 0x884F


def _dtype(a: np.ndarray) -> str:
    return "f1" if a.dtype == np.uint8 else "f4"


def _check_2d_size(ctx: moderngl.Context, w: int, h: int, what: str) -> None:
    limit = ctx.info["GL_MAX_TEXTURE_SIZE"]
    if w > limit or h > limit:
        raise ParameterError(f"{what}: {w}×{h} exceeds this GL's GL_MAX_TEXTURE_SIZE of {limit}")


def upload_texture(ctx: moderngl.Context, tex: Texture2D) -> moderngl.Texture:
    """A ``sampler2D`` texture for ``tex`` with its wrap, filter, mipmaps and anisotropy.

    The image's first row (the top) becomes t = 1: rows are flipped here,
    once, so texture coordinates have v up as in the book's Figure 6.3.
    """
    if not isinstance(tex, Texture2D):
        raise ParameterError(f"upload_texture: expected a Texture2D, got {type(tex).__name__}")
    _check_2d_size(ctx, tex.width, tex.height, tex.name or "texture")
    data = np.ascontiguousarray(tex.image[::-1])
    t = ctx.texture((tex.width, tex.height), tex.channels, data.tobytes(), dtype=_dtype(data), alignment=1)
    t.repeat_x = tex.wrap_s == "repeat"
    t.repeat_y = tex.wrap_t == "repeat"
    if "mirror" in (tex.wrap_s, tex.wrap_t):
        set_wraps(ctx, TEXTURE_2D, t.glo, {TEXTURE_WRAP_S: tex.wrap_s, TEXTURE_WRAP_T: tex.wrap_t})
    _set_filter(t, tex.filter)
    if tex.anisotropy > 1.0:
        t.anisotropy = tex.anisotropy   # moderngl clamps to GL_MAX_TEXTURE_MAX_ANISOTROPY
    check_error(ctx, f"uploading {tex.name or 'a texture'}")
    return t


def check_texture3d_size(ctx: moderngl.Context, size: tuple[int, int, int], what: str = "3D texture") -> None:
    """Raise :class:`ParameterError` if (width, height, depth) exceeds ``GL_MAX_3D_TEXTURE_SIZE``."""
    limit = ctx.info["GL_MAX_3D_TEXTURE_SIZE"]
    if max(size) > limit:
        raise ParameterError(f"{what}: {size[0]}×{size[1]}×{size[2]} exceeds this GL's "
                             f"GL_MAX_3D_TEXTURE_SIZE of {limit} texels a side")


def upload_texture3d(ctx: moderngl.Context, tex: Texture3D | np.ndarray, **sampler) -> moderngl.Texture3D:
    """A ``sampler3D`` texture (Listing 8.4) from a :class:`Texture3D` or a (D, H, W[, C]) volume.

    ``volume[k, j, i]`` lands at texel (i, j, k): no flip. ``sampler`` (for
    arrays) takes ``wrap_s``, ``wrap_t``, ``wrap_r``, ``filter``; the
    default is the book's repeat + linear.
    """
    if not isinstance(tex, Texture3D):
        shape = np.shape(tex)
        if len(shape) in (3, 4):
            check_texture3d_size(ctx, (shape[2], shape[1], shape[0]))
        tex = Texture3D(tex, **sampler)
    elif sampler:
        raise ParameterError("upload_texture3d: sampler options go in the Texture3D, not beside it")
    check_texture3d_size(ctx, tex.size, tex.name or "3D texture")
    data = tex.volume
    t = ctx.texture3d(tex.size, tex.channels, data.tobytes(), dtype=_dtype(data), alignment=1)
    t.repeat_x = tex.wrap_s == "repeat"
    t.repeat_y = tex.wrap_t == "repeat"
    t.repeat_z = tex.wrap_r == "repeat"
    if "mirror" in (tex.wrap_s, tex.wrap_t, tex.wrap_r):
        set_wraps(ctx, TEXTURE_3D, t.glo, {TEXTURE_WRAP_S: tex.wrap_s, TEXTURE_WRAP_T: tex.wrap_t,
                                            TEXTURE_WRAP_R: tex.wrap_r})
    _set_filter(t, tex.filter)
    check_error(ctx, f"uploading {tex.name or 'a 3D texture'}")
    return t


def upload_cubemap(ctx: moderngl.Context, cube: CubeMap) -> moderngl.TextureCube:
    """A ``samplerCube`` (Listing 8.2) from a :class:`CubeMap`: faces +X, −X, +Y, −Y, +Z, −Z as stored."""
    if not isinstance(cube, CubeMap):
        raise ParameterError(f"upload_cubemap: expected a CubeMap, got {type(cube).__name__}")
    n = cube.size
    _check_2d_size(ctx, n, n, cube.name or "cube map")
    limit = ctx.info.get("GL_MAX_CUBE_MAP_TEXTURE_SIZE", n)
    if n > limit:
        raise ParameterError(f"{cube.name or 'cube map'}: faces of {n}×{n} exceed GL_MAX_CUBE_MAP_TEXTURE_SIZE {limit}")
    data = cube.faces
    t = ctx.texture_cube((n, n), cube.channels, data.tobytes(), dtype=_dtype(data), alignment=1)
    set_wraps(ctx, TEXTURE_CUBE_MAP, t.glo,
               {TEXTURE_WRAP_S: "clamp", TEXTURE_WRAP_T: "clamp", TEXTURE_WRAP_R: "clamp"})
    _set_filter(t, cube.filter)
    glc.lib().glEnable(TEXTURE_CUBE_MAP_SEAMLESS)
    check_error(ctx, f"uploading {cube.name or 'a cube map'}")
    return t


def content_key(obj: Texture2D | Texture3D | CubeMap) -> tuple:
    """What identifies a texture's GPU object: its kind, sampler state and a hash of its texels."""
    if isinstance(obj, Texture2D):
        data, state = obj.image, (obj.wrap_s, obj.wrap_t, obj.filter, obj.anisotropy)
    elif isinstance(obj, Texture3D):
        data, state = obj.volume, (obj.wrap_s, obj.wrap_t, obj.wrap_r, obj.filter)
    elif isinstance(obj, CubeMap):
        data, state = obj.faces, (obj.filter,)
    else:
        raise ParameterError(f"TextureCache: cannot upload a {type(obj).__name__} "
                             "(expected Texture2D, Texture3D or CubeMap)")
    digest = hashlib.blake2b(np.ascontiguousarray(data).data, digest_size=16).hexdigest()
    return type(obj).__name__, data.shape, data.dtype.str, state, digest


_UPLOADERS = {Texture2D: upload_texture, Texture3D: upload_texture3d, CubeMap: upload_cubemap}


class TextureCache:
    """GPU textures for plain-data textures, made once, shared by equal content, released together.

    Looked up by object identity first (no hashing on the second ``get`` of
    the same object) and by content otherwise, so two equal images share
    one GPU texture. Texel arrays are taken as immutable once given here;
    after changing one in place call :meth:`invalidate`.
    """

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._by_key: dict[tuple, object] = {}
        self._by_id: dict[int, tuple[object, tuple]] = {}

    def get(self, obj: Texture2D | Texture3D | CubeMap):
        """The moderngl texture for ``obj``, uploading it the first time."""
        hit = self._by_id.get(id(obj))
        if hit is not None and hit[0] is obj:
            key = hit[1]
        else:
            key = content_key(obj)
            self._by_id[id(obj)] = (obj, key)   # holding obj keeps its id from being reused
        tex = self._by_key.get(key)
        if tex is None:
            tex = self._by_key[key] = _UPLOADERS[type(obj)](self.ctx, obj)
        return tex

    def invalidate(self, obj) -> None:
        """Forget ``obj`` (after its texels changed); its GPU texture is released if no one else shares it."""
        hit = self._by_id.pop(id(obj), None)
        if hit is None:
            return
        key = hit[1]
        if not any(k == key for _, k in self._by_id.values()):
            tex = self._by_key.pop(key, None)
            if tex is not None:
                tex.release()

    def __len__(self) -> int:
        return len(self._by_key)

    def release(self) -> None:
        """Release every GPU texture this cache made."""
        for tex in self._by_key.values():
            tex.release()
        self._by_key.clear()
        self._by_id.clear()

    def __enter__(self) -> "TextureCache":
        return self

    def __exit__(self, *exc) -> None:
        self.release()

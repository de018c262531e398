"""Plain-data textures (chapter 6, Listings 6.1–6.2): an image plus its sampler state.

A :class:`Texture2D` holds an (H, W, C) array whose first row is the top of the
image, as files store it; the GL layer flips it once at upload so that texture
coordinate t = 0 is the bottom row (OpenGL's v-up convention). A
:class:`Texture3D` holds a (D, H, W[, C]) volume in GL's memory order:
``volume[k, j, i]`` is the texel at (s, t, r) indices (i, j, k); nothing is
flipped. Wrap and filter names are checked here, so a misspelt name fails
before any GL object exists.

Wrap modes (``wrap_s``, ``wrap_t``, ``wrap_r``): ``"repeat"`` (GL_REPEAT, only
the fractional part of the coordinate is used), ``"clamp"`` (GL_CLAMP_TO_EDGE;
the book's GL_CLAMP no longer exists in core profiles and clamps to the edge
texels here), ``"mirror"`` (GL_MIRRORED_REPEAT). Filters: ``"nearest"``,
``"linear"`` (the 2×2 interpolation of Listing 6.2) and ``"mipmap"`` (linear
magnification, trilinear minification over a built mipmap chain).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ..errors import ImageError, ParameterError
from ..images import read_image

WRAPS = ("repeat", "clamp", "mirror")
FILTERS = ("nearest", "linear", "mipmap")

# The book's GL names and the other names users reach for, mapped to ours.
_WRAP_ALIASES = {
    "repeat": "repeat", "gl_repeat": "repeat", "wrap": "repeat", "tile": "repeat",
    "clamp": "clamp", "gl_clamp": "clamp", "clamp_to_edge": "clamp", "gl_clamp_to_edge": "clamp", "edge": "clamp",
    "mirror": "mirror", "mirrored": "mirror", "mirrored_repeat": "mirror", "gl_mirrored_repeat": "mirror",
}
_FILTER_ALIASES = {
    "nearest": "nearest", "gl_nearest": "nearest",
    "linear": "linear", "gl_linear": "linear", "bilinear": "linear",
    "mipmap": "mipmap", "mipmaps": "mipmap", "trilinear": "mipmap",
    "linear_mipmap_linear": "mipmap", "gl_linear_mipmap_linear": "mipmap",
}


def normalize_wrap(name: str, what: str = "wrap") -> str:
    """Map a wrap name (ours or the book's ``GL_REPEAT``/``GL_CLAMP``) to ``repeat|clamp|mirror``."""
    key = str(name).strip().lower().replace(" ", "_")
    if key not in _WRAP_ALIASES:
        raise ParameterError(f"{what} {name!r}: expected one of {', '.join(WRAPS)} "
                             "(or GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT)")
    return _WRAP_ALIASES[key]


def normalize_filter(name: str, what: str = "filter") -> str:
    """Map a filter name (ours or ``GL_NEAREST``/``GL_LINEAR``) to ``nearest|linear|mipmap``."""
    key = str(name).strip().lower().replace(" ", "_")
    if key not in _FILTER_ALIASES:
        raise ParameterError(f"{what} {name!r}: expected one of {', '.join(FILTERS)} "
                             "(or GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR)")
    return _FILTER_ALIASES[key]


def _anisotropy(value: float) -> float:
    try:
        a = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"anisotropy {value!r}: expected a number ≥ 1") from None
    if not np.isfinite(a) or a < 1.0:
        raise ParameterError(f"anisotropy {value!r}: expected a number ≥ 1 (1 = off)")
    return a


def as_texel_array(data, ndim: int, what: str) -> np.ndarray:
    """Check and normalise texel data to uint8 or float32 with a trailing channel axis."""
    a = np.asarray(data)
    if a.ndim == ndim:
        a = a[..., None]
    if a.ndim != ndim + 1 or not 1 <= a.shape[-1] <= 4:
        raise ImageError(f"{what}: expected shape {'(D, H, W[, C])' if ndim == 3 else '(H, W[, C])'} "
                         f"with 1–4 channels, got {a.shape}")
    if any(n < 1 for n in a.shape[:-1]):
        raise ImageError(f"{what}: empty texture of shape {a.shape}")
    if a.dtype == np.uint8 or a.dtype == np.float32:
        pass
    elif np.issubdtype(a.dtype, np.floating):
        a = a.astype(np.float32)
    elif a.dtype == np.bool_:
        a = a.astype(np.uint8) * 255
    else:
        raise ImageError(f"{what}: texel type must be uint8 or float32, got {a.dtype}")
    return np.ascontiguousarray(a)


@dataclass(frozen=True, eq=False)
class Texture2D:
    """A 2D image with its sampler state; plain data, no GL.

    Parameters
    ----------
    image : (H, W[, C]) uint8 or float32, first row = top of the image.
    wrap_s, wrap_t : ``"repeat" | "clamp" | "mirror"`` (book names accepted).
    filter : ``"nearest" | "linear" | "mipmap"``.
    anisotropy : maximum anisotropic filtering ratio, 1 = off.
    name : where the image came from, for messages.
    """

    image: np.ndarray
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"
    filter: str = "linear"
    anisotropy: float = 1.0
    name: str = field(default="")

    def __post_init__(self):
        label = self.name or "texture"
        object.__setattr__(self, "image", as_texel_array(self.image, 2, label))
        object.__setattr__(self, "wrap_s", normalize_wrap(self.wrap_s, f"{label}: wrap_s"))
        object.__setattr__(self, "wrap_t", normalize_wrap(self.wrap_t, f"{label}: wrap_t"))
        object.__setattr__(self, "filter", normalize_filter(self.filter, f"{label}: filter"))
        object.__setattr__(self, "anisotropy", _anisotropy(self.anisotropy))

    @property
    def width(self) -> int:
        """Width in texels."""
        return int(self.image.shape[1])

    @property
    def height(self) -> int:
        """Height in texels."""
        return int(self.image.shape[0])

    @property
    def channels(self) -> int:
        """Channels per texel (1–4)."""
        return int(self.image.shape[2])

    def with_sampler(self, **sampler) -> "Texture2D":
        """A copy with other wrap/filter/anisotropy settings (same pixels)."""
        return replace(self, **sampler)


@dataclass(frozen=True, eq=False)
class Texture3D:
    """A volume texture (Listing 8.4); ``volume[k, j, i]`` is texel (i, j, k), GL memory order."""

    volume: np.ndarray
    wrap_s: str = "repeat"
    wrap_t: str = "repeat"
    wrap_r: str = "repeat"
    filter: str = "linear"
    name: str = field(default="")

    def __post_init__(self):
        label = self.name or "3D texture"
        object.__setattr__(self, "volume", as_texel_array(self.volume, 3, label))
        for k in ("wrap_s", "wrap_t", "wrap_r"):
            object.__setattr__(self, k, normalize_wrap(getattr(self, k), f"{label}: {k}"))
        object.__setattr__(self, "filter", normalize_filter(self.filter, f"{label}: filter"))

    @property
    def size(self) -> tuple[int, int, int]:
        """(width, height, depth) in texels, GL's order."""
        d, h, w = self.volume.shape[:3]
        return int(w), int(h), int(d)

    @property
    def channels(self) -> int:
        """Channels per texel (1–4)."""
        return int(self.volume.shape[3])


SAMPLER_KEYS = ("wrap_s", "wrap_t", "filter", "anisotropy")


def load_texture(path: str | Path, width: int | None = None, height: int | None = None,
                 channels: int | None = None, **sampler) -> Texture2D:
    """Read an image file (PNG, JPEG, … or the raw ``.rgb`` of Listing 6.1) into a :class:`Texture2D`.

    ``width``/``height`` are needed for raw ``.rgb`` files only. ``sampler``
    takes ``wrap_s``, ``wrap_t``, ``wrap`` (both), ``filter``, ``anisotropy``.
    """
    if "wrap" in sampler:
        w = sampler.pop("wrap")
        sampler.setdefault("wrap_s", w)
        sampler.setdefault("wrap_t", w)
    unknown = set(sampler) - set(SAMPLER_KEYS)
    if unknown:
        raise ParameterError(f"{path}: unknown texture option(s) {', '.join(sorted(unknown))} "
                             f"(expected {', '.join(SAMPLER_KEYS)}, wrap)")
    from ..limits import texture_side
    image = read_image(path, width=width, height=height, channels=channels, max_side=texture_side())
    return Texture2D(image, name=str(path), **sampler)

"""The chapter 9 effects on the CPU with OpenCV, giving the pixels of the GLSL passes.

On a software rasteriser (llvmpipe, softpipe, SwiftShader) every GL pass is a
loop over pixels on the CPU anyway, and OpenCV's vectorised, threaded filters
are several times faster than the shaders compiled by the rasteriser. This
module runs the same effects on numpy arrays so that ``sintesis.imaging``
can choose (``backend="auto"``); the GLSL passes stay the reference and the
default on a hardware GPU.

How each effect matches its shader (``shaders/image/``):

- images are seen as the shaders see their textures: (H, W, 4) RGBA, one
  channel as ``RRR1``, two as ``RRRG``, three as ``RGB1`` (``core.SWIZZLE``),
  and given back with the channels a framebuffer read gives;
- uint8 results are rounded to the nearest level and clamped to [0, 255]
  after every effect (OpenCV's ``saturate_cast``, ties to even, as the
  RGBA8 framebuffer between two GL passes stores them); float32 images are
  neither rounded nor clamped;
- convolution is eq 9.1, a correlation: ``cv2.filter2D`` (or
  ``cv2.sepFilter2D`` with the two vectors of :func:`.convolution.separate`
  for a kernel of rank 1) with the anchor on tap (rows // 2, cols // 2),
  the centre of :func:`.convolution.centre`; the border is
  ``BORDER_REPLICATE`` for clamp, ``BORDER_REFLECT`` for mirror (GL's
  mirrored repeat repeats the edge texel) and, for repeat (which OpenCV's
  filters lack) or a kernel wider than the image, the image padded with
  :func:`.core.wrap_indices` first. The filter runs in float32 and rounds
  once at the end (the GL separable path rounds its 8-bit intermediate too,
  so the two agree within one level; on the book's presets they are equal).
  The opacity is the centre pixel's;
- brightness on uint8 is a 256-entry table holding what the shader computes
  in float32 and stores (``cv2.LUT``, :func:`levels`); negative is 255 − v
  (a byte xor); greyscale is ``cv2.transform`` with the weights; blend
  ``cv2.addWeighted`` (all four channels, as Listing 9.2 mixes them);
  difference ``cv2.absdiff`` with the larger opacity; flips ``cv2.flip``
  (texel centres map onto texel centres: exact);
- after greyscale a uint8 image is kept as one channel (r = g = b) while the
  effects that follow allow it (per-pixel effects as tables, convolution on
  the one channel, the opacity untouched): a quarter of the work.

Effects that sample between texel centres or walk the image (scale, swirl,
warp, morph, FXAA) and readers' shaders have no CPU path here: ``auto``
keeps them on GL (:func:`supports`).
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from typing import Sequence

import numpy as np

from ...errors import ParameterError
from .color import Blend, Brightness, Difference, Grayscale, Negative
from .convolution import Convolution, centre, separate
from .core import Pass, wrap_indices
from .geometric import Flip

EXTRA = "cpu"  # pip install 'sintesis[cpu]' installs OpenCV
INSTALL = f"pip install 'sintesis[{EXTRA}]'"
BORDERS = {"clamp": "BORDER_REPLICATE", "mirror": "BORDER_REFLECT"}  # repeat: padded first
ALPHA_SUM_TOL = 1e-4  # a kernel summing to 1 within this leaves an opacity of 255 at 255


@lru_cache(maxsize=1)
def _cv2():
    try:
        import cv2
    except ImportError:
        return None
    return cv2


def available() -> bool:
    """Whether OpenCV can be imported (the ``cpu`` extra is installed)."""
    return _cv2() is not None


def require():
    """The cv2 module, or a one-line error naming the extra to install."""
    cv2 = _cv2()
    if cv2 is None:
        raise ParameterError(f"the cpu image backend needs OpenCV, which is not installed: {INSTALL}")
    return cv2


CPU_EFFECTS = (Brightness, Negative, Grayscale, Blend, Difference, Convolution, Flip)


def supports(p: Pass) -> bool:
    """Whether pass ``p`` has a CPU path (its exact type: a subclass may draw something else)."""
    return type(p) in CPU_EFFECTS


# --------------------------------------------------------------------------- images as the shaders see them

class _Rgba:
    """An (H, W, 4) image as the shaders see it, and whether its opacity is known to be the maximum."""

    __slots__ = ("a", "opaque")

    def __init__(self, a: np.ndarray, opaque: bool | None):
        self.a, self.opaque = a, opaque

    @property
    def one(self) -> float:
        return 255.0 if self.a.dtype == np.uint8 else 1.0

    def is_opaque(self) -> bool:
        """Every opacity at the maximum (checked once, on uint8 images only: a float image says False)."""
        if self.opaque is None:
            self.opaque = self.a.dtype == np.uint8 and _alpha_is_max(self.a)
        return self.opaque


def _alpha_is_max(a: np.ndarray) -> bool:
    """All alpha bytes 255: each pixel read as one little-endian uint32 has alpha as its high byte, so
    the smallest word is at least 0xFF000000 (one pass of ``min``, a third of a channel copy's time)."""
    if np.little_endian and a.flags.c_contiguous:
        return int(a.view(np.uint32).min()) >= 0xFF000000
    return bool(np.all(a[..., 3] == 255))


class _Grey:
    """A uint8 image whose r, g and b are equal (after greyscale): one (H, W) channel, and the (H, W, 4)
    image whose alpha is its alpha. Per-pixel effects and convolution work on the one channel."""

    __slots__ = ("g", "alpha_of", "opaque")

    def __init__(self, g: np.ndarray, alpha_of: np.ndarray, opaque: bool | None):
        self.g, self.alpha_of, self.opaque = g, alpha_of, opaque

    def rgba(self) -> _Rgba:
        cv2 = require()
        out = cv2.cvtColor(self.g, cv2.COLOR_GRAY2RGBA)  # alpha 255
        if not _Rgba(self.alpha_of, self.opaque).is_opaque():
            _keep_alpha(out, self.alpha_of)
        return _Rgba(out, self.opaque)

    def read(self, components: int) -> np.ndarray:
        cv2 = require()
        if components == 1:
            return self.g[:, :, None]
        if components == 3:
            return cv2.cvtColor(self.g, cv2.COLOR_GRAY2RGB)
        if components == 2:
            return np.ascontiguousarray(np.stack([self.g, self.alpha_of[..., 3]], axis=-1))
        return self.rgba().a


def to_rgba(image: np.ndarray) -> _Rgba:
    """(H, W, C) → the (H, W, 4) image the shaders read (``core.SWIZZLE``)."""
    cv2 = require()
    c = image.shape[2]
    if c == 4:
        return _Rgba(image, None)
    if c == 3:
        return _Rgba(cv2.cvtColor(image, cv2.COLOR_RGB2RGBA), True)
    g = image[..., 0]
    if c == 1:
        return _Rgba(cv2.cvtColor(np.ascontiguousarray(g), cv2.COLOR_GRAY2RGBA), True)
    return _Rgba(cv2.merge([g, g, g, image[..., 1]]), None)


def read(image: np.ndarray, components: int) -> np.ndarray:
    """The channels a framebuffer read of ``components`` gives (``core.Surface.read``)."""
    if components == 4:
        return image
    if components == 2:
        return np.ascontiguousarray(image[..., [0, 3]])
    return np.ascontiguousarray(image[..., :components])


# --------------------------------------------------------------------------- effects

def _keep_alpha(out: np.ndarray, src: np.ndarray) -> np.ndarray:
    require().mixChannels([src], [out], [3, 3])
    return out


def levels(p: Pass) -> np.ndarray:
    """(256,) uint8: what per-pixel effect ``p`` stores for each level of r = g = b, computed in
    float32 as its shader computes it (``shaders/image/point.glsl``)."""
    v = np.arange(256, dtype=np.float32) / np.float32(255.0)
    if isinstance(p, Grayscale):
        w = np.asarray(p._w, np.float32)
        c = v * w[0] + v * w[1] + v * w[2]
    elif isinstance(p, Brightness):
        c = v * np.float32(p.factor)
    else:
        c = np.float32(1.0) - v
    return np.rint(np.clip(c, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)


def _rgba_table(p: Pass) -> np.ndarray:
    """(1, 256, 4) uint8 for ``cv2.LUT``: :func:`levels` on r, g and b; alpha unchanged."""
    stored = levels(p)
    return np.ascontiguousarray(np.stack([stored, stored, stored, np.arange(256, dtype=np.uint8)],
                                         axis=-1).reshape(1, 256, 4))


def _brightness(p: Brightness, im: _Rgba) -> _Rgba:
    cv2 = require()
    if im.a.dtype == np.uint8:
        return _Rgba(cv2.LUT(im.a, _rgba_table(p)), im.opaque)
    return _Rgba(cv2.multiply(im.a, (p.factor, p.factor, p.factor, 1.0)), im.opaque)


def _negative(p: Negative, im: _Rgba) -> _Rgba:
    cv2 = require()
    if im.a.dtype == np.uint8:  # 255 − v is v ^ 255 on bytes; the scalar's 0 leaves alpha alone
        return _Rgba(cv2.bitwise_xor(im.a, (255, 255, 255, 0)), im.opaque)
    m = np.array([[-1, 0, 0, 0, 1], [0, -1, 0, 0, 1], [0, 0, -1, 0, 1], [0, 0, 0, 1, 0]], np.float32)
    return _Rgba(cv2.transform(im.a, m), im.opaque)


def _weights_matrix(p: Grayscale, rows: int) -> np.ndarray:
    w = [float(x) for x in p._w]
    m = np.array([[*w, 0.0], [*w, 0.0], [*w, 0.0], [0.0, 0.0, 0.0, 1.0]], np.float32)
    return m[:rows]


def _grayscale(p: Grayscale, im: _Rgba):
    cv2 = require()
    if im.a.dtype == np.uint8:  # r = g = b from here on: one channel until something needs four
        return _Grey(cv2.transform(im.a, _weights_matrix(p, 1)).reshape(im.a.shape[:2]), im.a, im.opaque)
    return _Rgba(cv2.transform(im.a, _weights_matrix(p, 4)), im.opaque)


def _blend(p: Blend, a: _Rgba, b: _Rgba) -> _Rgba:
    cv2 = require()
    out = cv2.addWeighted(a.a, 1.0 - p.alpha, b.a, p.alpha, 0.0)
    return _Rgba(out, True if (a.is_opaque() and b.is_opaque()) else None)


def _difference(p: Difference, a: _Rgba, b: _Rgba) -> _Rgba:
    cv2 = require()
    out = cv2.absdiff(a.a, b.a)
    np.maximum(a.a[..., 3], b.a[..., 3], out=out[..., 3])
    return _Rgba(out, None)


def _flip(p: Flip, im: _Rgba) -> _Rgba:
    code = -1 if (p.horizontal and p.vertical) else (1 if p.horizontal else 0)
    return _Rgba(require().flip(im.a, code), im.opaque)


def _parts(p: Convolution) -> tuple[np.ndarray, np.ndarray] | None:
    """(column, row) float32 vectors for ``cv2.sepFilter2D`` when the kernel has rank 1 (and the pass does not
    forbid it), else None; worked out once per pass."""
    if p.separable is False:
        return None
    cached = p.__dict__.get("_cpu_parts", False)
    if cached is False:
        parts = p._parts if p._parts is not None else separate(p.kernel)
        cached = None if parts is None else (parts[0].astype(np.float32), parts[1].astype(np.float32))
        p.__dict__["_cpu_parts"] = cached
    return cached


def _filter(p: Convolution, src: np.ndarray) -> np.ndarray:
    """Eq 9.1 on every channel of ``src`` (H, W[, C]), GL's border and centre, rounded once."""
    cv2 = require()
    h, w = src.shape[:2]
    k = p.kernel
    rows, cols = k.shape
    cy, cx = centre(k.shape)
    parts = _parts(p)
    pad = (cy, rows - 1 - cy, cx, cols - 1 - cx)  # top, bottom, left, right
    padded = p.wrap not in BORDERS or max(pad[0], pad[1]) >= h or max(pad[2], pad[3]) >= w
    if padded:  # what GL's wrap mode reads beyond the border, as real pixels
        ri = wrap_indices(-pad[0], h + pad[1], h, p.wrap)
        ci = wrap_indices(-pad[2], w + pad[3], w, p.wrap)
        work = np.ascontiguousarray(src[ri][:, ci])
        border = cv2.BORDER_REPLICATE  # never read: the output is cropped to the image
    else:
        work, border = src, getattr(cv2, BORDERS[p.wrap])
    anchor = (cx, cy)
    if parts is not None:
        col, row = parts
        out = cv2.sepFilter2D(work, -1, row, col, anchor=anchor, borderType=border)
    else:
        out = cv2.filter2D(work, -1, k.astype(np.float32), anchor=anchor, borderType=border)
    if padded:
        out = np.ascontiguousarray(out[pad[0]:pad[0] + h, pad[2]:pad[2] + w])
    return out.reshape(src.shape)


@lru_cache(maxsize=1)
def _helper() -> ThreadPoolExecutor:
    """One thread that checks the opacity while OpenCV filters (both release the GIL)."""
    return ThreadPoolExecutor(1, thread_name_prefix="sintesis-opacity")


def _convolve(p: Convolution, im: _Rgba) -> _Rgba:
    # The opacity is the centre pixel's: a kernel summing to 1 leaves an opacity of 255 at 255, so the
    # copy back is needed only where some opacity is less (checked beside the filter, not before it).
    unit = im.a.dtype == np.uint8 and abs(float(p.kernel.sum()) - 1.0) < ALPHA_SUM_TOL
    check = _helper().submit(im.is_opaque) if unit and im.opaque is None else None
    out = _filter(p, im.a)
    if check is not None:
        check.result()
    if not (unit and im.is_opaque()):
        _keep_alpha(out, im.a)
    return _Rgba(out, im.opaque)


def _grey_point(p: Pass, im: _Grey) -> _Grey:
    cv2 = require()
    if isinstance(p, Negative):
        return _Grey(cv2.bitwise_not(im.g), im.alpha_of, im.opaque)
    return _Grey(cv2.LUT(im.g, levels(p)).reshape(im.g.shape), im.alpha_of, im.opaque)


def _grey_convolve(p: Convolution, im: _Grey) -> _Grey:
    return _Grey(_filter(p, im.g), im.alpha_of, im.opaque)  # the opacity is the centre's: unchanged


ONE_INPUT = {Brightness: _brightness, Negative: _negative, Grayscale: _grayscale, Flip: _flip,
             Convolution: _convolve}
ON_GREY = {Brightness: _grey_point, Negative: _grey_point, Grayscale: _grey_point, Convolution: _grey_convolve}
TWO_INPUTS = {Blend: _blend, Difference: _difference}


def process(images: Sequence[np.ndarray], passes: Sequence[Pass]) -> np.ndarray:
    """Run ``passes`` in order on (H, W, C) uint8 or float32 ``images``; the result has the channels
    the GL path gives (the most of any input)."""
    require()
    missing = [p for p in passes if not supports(p)]
    if missing:
        raise ParameterError(f"{missing[0].describe()} has no cpu path (use backend gl or auto)")
    components = max(i.shape[2] for i in images)
    current = [to_rgba(i) for i in images]
    for p in passes:
        if len(current) < p.inputs:
            raise ParameterError(f"effect {p.describe()} needs {p.inputs} images")
        kind = type(p)
        if isinstance(current[0], _Grey) and kind in ON_GREY:
            current = [ON_GREY[kind](p, current[0])]
            continue
        current = [c.rgba() if isinstance(c, _Grey) else c for c in current]
        if p.inputs == 2:
            current = [TWO_INPUTS[kind](p, current[0], current[1])]
        else:
            current = [ONE_INPUT[kind](p, current[0])]
    last = current[0]
    return last.read(components) if isinstance(last, _Grey) else read(last.a, components)

"""Image processing on the GPU (chapter 9), over numpy arrays.

Every effect is a fragment shader drawn over a triangle that covers the
output (or a mesh, for warping and morphing), in ``sintesis/shaders/image/``::

    from sintesis import imaging
    out = imaging.brightness(img, 1.6)
    out = imaging.convolve(img, "sharpen", wrap="mirror")
    out = imaging.chain(img, ["grayscale", ("convolve", "edges"), ("brightness", 1.6)])

Images are (H, W) or (H, W, 1|2|3|4) arrays, uint8 or float32 (other float
types are processed as float32 and returned in their own type); the result
has the input's dtype and channels. uint8 images are processed as RGBA8
(results rounded to the nearest level and clamped to [0, 255]); float32 as
RGBA32F (not clamped). Effects change the colour and keep the opacity,
except ``blend``, which mixes all channels as Listing 9.2 does. Row 0 is the
top of the image; y in effect parameters runs down the rows.

Any size up to the GL texture limit is processed in one go; larger images
are cut into tiles (with a halo for convolution). ``tile=N`` forces tiles of
at most N pixels a side (GL only: the CPU path has no size limit).

Backends: every effect takes ``backend="auto" | "gl" | "cpu"`` (see
:func:`choose_backend`). The GLSL passes are the reference and the default
on a hardware GPU; on a software rasteriser (llvmpipe, SwiftShader…) ``auto``
runs brightness, negative, grayscale, blend, difference, convolve, flip and
chains of them on the CPU with OpenCV (the ``cpu`` extra,
:mod:`sintesis.passes.image.cpu`), within one level of the GL path and equal
on the book's presets; scale, swirl, warp, morph, FXAA and readers' shaders
stay on GL. ``backend=None`` reads ``$SINTESIS_IMAGE_BACKEND`` (default auto).

Functions: :func:`brightness`, :func:`negative`, :func:`grayscale`,
:func:`blend`, :func:`difference`, :func:`convolve`, :func:`flip`,
:func:`scale`, :func:`swirl`, :func:`warp`, :func:`morph`,
:func:`morph_frames`, :func:`fxaa`, :func:`shader` (the reader's own fragment shader),
:func:`chain`, :func:`apply_post`,
:func:`draw_lines`, :func:`draw_triangles`, :func:`read_framebuffer`,
:func:`save_framebuffer` (Listing 9.4); kernels :data:`PRESETS`,
:func:`parse_kernel`; chain steps :func:`make_pass`, :func:`parse_step`.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Iterable, Iterator, Sequence

import numpy as np

from .errors import ContextError, ImageError, ParameterError
from .gl.context import Framebuffer, Texture, is_software_renderer
from .limits import limit as _limit
from .images import to_uint8
from .passes.image import core, cpu
from .passes.image.antialias import Fxaa, draw_lines, draw_triangles, query_samples
from .passes.image.chain import process, texture_chain
from .passes.image.color import GREY_WEIGHTS, Blend, Brightness, Difference, Grayscale, Negative
from .passes.image.convolution import PRESETS, Convolution, as_kernel, even_note, parse_kernel, separate
from .passes.image.core import Pass
from .passes.image.geometric import (Flip, Morph, Scale, Swirl, Warp, load_displacement, load_pairs, parse_grid,
                                     ripple)
from .passes.image.user_glsl import parse_assignment
from .passes.image.user_shader import UserShader

__all__ = [
    "brightness", "negative", "grayscale", "blend", "difference", "convolve", "flip", "scale", "swirl",
    "warp", "morph", "morph_frames", "fxaa", "shader", "UserShader", "chain", "apply_post", "draw_lines",
    "draw_triangles", "query_samples", "read_framebuffer", "save_framebuffer", "PRESETS", "GREY_WEIGHTS",
    "parse_kernel", "as_kernel", "even_note", "separate", "make_pass",
    "parse_step", "EFFECTS", "load_displacement", "load_pairs", "parse_grid", "ripple", "Pass",
    "BACKENDS", "choose_backend", "default_backend",
]


# --------------------------------------------------------------------------- arrays in and out

class _Image:
    """An input array made ready for upload, and how to give the result back."""

    def __init__(self, image, what: str = "image"):
        a = np.asarray(image)
        if a.dtype == np.uint8 or a.dtype == np.float32:
            self.dtype = a.dtype
        elif a.dtype.kind == "f":
            self.dtype = a.dtype
            a = a.astype(np.float32)
        else:
            raise ImageError(f"{what}: expected a uint8 or float array, got {a.dtype}")
        self.flat = a.ndim == 2
        if self.flat:
            a = a[:, :, None]
        if a.ndim != 3 or a.shape[2] not in (1, 2, 3, 4):
            raise ImageError(f"{what}: expected an (H, W) or (H, W, 1|2|3|4) image, got shape {np.shape(image)}")
        if a.shape[0] == 0 or a.shape[1] == 0:
            raise ImageError(f"{what}: the image is empty ({a.shape[1]}x{a.shape[0]})")
        self.array = np.ascontiguousarray(a)

    def like(self, other: "_Image") -> np.ndarray:
        """``other``'s pixels in this image's dtype (for effects that read two images)."""
        b = other.array
        if self.array.dtype == b.dtype:
            return b
        if self.array.dtype == np.uint8:
            return to_uint8(b)
        return b.astype(np.float32) / 255.0

    def give_back(self, out: np.ndarray) -> np.ndarray:
        if self.flat and out.shape[2] == 1:
            out = out[:, :, 0]
        return out.astype(self.dtype) if out.dtype != self.dtype else out


def _run(images: Sequence, passes: Sequence[Pass], tile: int | None = None,
         backend: str | None = None) -> np.ndarray:
    if tile is not None and (not isinstance(tile, (int, np.integer)) or tile < 1):
        raise ParameterError(f"tile must be a positive number of pixels, got {tile!r}")
    first = _Image(images[0], "image" if len(images) == 1 else "first image")
    arrays = [first.array]
    for n, other in enumerate(images[1:], start=2):
        o = _Image(other, f"image {n}")
        core.check_same_size(first.array, o.array)
        arrays.append(first.like(o))
    if choose_backend(passes, backend) == "cpu":
        return first.give_back(cpu.process(arrays, passes))
    return first.give_back(process(arrays, passes, tile))


# --------------------------------------------------------------------------- backends

BACKENDS = ("auto", "gl", "cpu")
BACKEND_VARIABLE = "SINTESIS_IMAGE_BACKEND"


def default_backend() -> str:
    """``$SINTESIS_IMAGE_BACKEND`` (auto, gl or cpu), else ``"auto"``: what ``backend=None`` means."""
    value = os.environ.get(BACKEND_VARIABLE, "").strip().lower() or "auto"
    if value not in BACKENDS:
        raise ParameterError(f"{BACKEND_VARIABLE}={value!r}: expected one of {', '.join(BACKENDS)}")
    return value


def choose_backend(steps: Sequence = (), backend: str | None = None) -> str:
    """Where effects ``steps`` (passes or chain steps) run: ``"gl"`` or ``"cpu"``.

    ``"gl"``: the GLSL passes. ``"cpu"``: OpenCV (:mod:`sintesis.passes.image.cpu`;
    an error naming the extra to install when OpenCV is missing, or naming the
    effect that has no CPU path). ``"auto"`` (the default): the CPU path when
    the GL renderer is a software rasteriser (llvmpipe, softpipe, swrast,
    SwiftShader: :func:`sintesis.gl.context.is_software_renderer`), OpenCV is
    installed and every effect has a CPU path; the GLSL passes otherwise.
    """
    chosen = default_backend() if backend is None else backend
    if chosen not in BACKENDS:
        raise ParameterError(f"backend {chosen!r}: expected one of {', '.join(BACKENDS)}")
    if chosen == "gl":
        return "gl"
    passes = [make_pass(s) for s in steps]
    missing = [p for p in passes if not cpu.supports(p)]
    if chosen == "cpu":
        cpu.require()
        if missing:
            raise ParameterError(f"{missing[0].describe()} has no cpu backend (it runs on GL only): "
                                 "use backend gl or auto")
        return "cpu"
    if missing or not cpu.available():
        return "gl"
    try:
        return "cpu" if is_software_renderer() else "gl"
    except ContextError:  # no GL at all: OpenCV can still do it
        return "cpu"


# --------------------------------------------------------------------------- effects

def brightness(image, factor: float = 1.6, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Listing 9.1: colour × ``factor`` (> 1 brighter, < 1 darker)."""
    return _run([image], [Brightness(factor)], tile, backend)


def negative(image, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Section 9.1.2: 1 − colour."""
    return _run([image], [Negative()], tile, backend)


def grayscale(image, weights: str | Sequence[float] = "average", *, tile: int | None = None,
              backend: str | None = None) -> np.ndarray:
    """Section 9.1.3: r = g = b = the mean of r, g, b: by default (``"average"``) the book's plain average,
    1/3 each; ``"rec709"`` or three numbers for a weighted mean."""
    return _run([image], [Grayscale(weights)], tile, backend)


def blend(a, b, alpha: float = 0.5, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Listing 9.2: a·(1 − alpha) + b·alpha; ``alpha`` in [0, 1], images of the same size."""
    return _run([a, b], [Blend(alpha)], tile, backend)


def difference(a, b, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Exercise 9.1: |a − b| per colour channel."""
    return _run([a, b], [Difference()], tile, backend)


def convolve(image, kernel, *, wrap: str = "clamp", normalize: bool = False, separable: bool | None = None,
             tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Eq 9.1 with any m×n ``kernel``: a preset (``"blur"``, ``"sharpen"``, ``"edges"``), a string
    ``"0,-1,0;-1,5,-1;0,-1,0"`` or a 2-D array.

    Equals ``scipy.ndimage.correlate`` (origin 0) on the colour channels with
    mode ``"nearest"`` (``wrap="clamp"``), ``"wrap"`` (``"repeat"``) or
    ``"reflect"`` (``"mirror"``, GL's mirrored repeat). ``normalize`` divides
    by the sum of the weights. A rank-1 kernel runs as two 1-D passes
    (``separable=None`` decides, True/False forces).
    """
    return _run([image], [Convolution(kernel, wrap, normalize, separable)], tile, backend)


def flip(image, direction: str = "horizontal", *, tile: int | None = None,
         backend: str | None = None) -> np.ndarray:
    """Exercise 9.4: ``"horizontal"`` (left–right), ``"vertical"`` (top–bottom) or ``"both"``."""
    return _run([image], [Flip(direction)], tile, backend)


def scale(image, factor: float, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Section 9.4: scale keeping the aspect ratio to round(factor · size), linear filtering."""
    return _run([image], [Scale(factor)], tile, backend)


def swirl(image, angle: float = 180.0, radius: float = 0.5, center: tuple[float, float] = (0.5, 0.5), *,
          tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Figure 9.1: inside a circle (``radius`` × the shorter side) turn by angle·(1 − r/R)², ``angle`` in degrees.

    ``center`` is a fraction of (width, height); the source of output pixel p
    is ``c + R(θ)(p − c)`` in image coordinates (x right, y down).
    """
    return _run([image], [Swirl(angle, radius, center)], tile, backend)


def warp(image, displacement="ripple", grid: tuple[int, int] | str | None = None, *,
         tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Figure 9.5: the image on a grid mesh whose vertices move by ``displacement``.

    ``displacement``: (rows + 1, cols + 1, 2) offsets in pixels (x right, y
    down), ``"ripple"``, or a file name (see
    :mod:`sintesis.passes.image.geometric` for the format). ``grid`` (cols,
    rows) defaults to 16 × 16, or to the displacement's own shape.
    """
    if isinstance(displacement, str) and displacement not in ("ripple",):
        displacement, grid = load_displacement(displacement, parse_grid(grid) if grid is not None else None)
    return _run([image], [Warp(displacement, grid)], tile, backend)


def morph(a, b, t: float = 0.5, grid: tuple[int, int] | str = (16, 16), displacement=None, pairs=None, *,
          tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Section 9.4: frame ``t`` (0 = a, 1 = b) of the morph from ``a`` to ``b``.

    ``pairs`` (N × [xa, ya, xb, yb], pixels) or ``displacement`` (offsets of
    the mesh on b) say where things of ``a`` are in ``b``; with neither the
    morph is a cross-dissolve.
    """
    return _run([a, b], [Morph(t, grid, displacement, pairs)], tile, backend)


def morph_frames(a, b, frames: int = 30, grid: tuple[int, int] | str = (16, 16), displacement=None,
                 pairs=None, *, tile: int | None = None, backend: str | None = None) -> Iterator[np.ndarray]:
    """The ``frames`` frames of the morph from ``a`` (first) to ``b`` (last), uploading each image once."""
    try:
        n = int(frames)
    except (TypeError, ValueError):
        raise ParameterError(f"frames must be a whole number, got {frames!r}") from None
    if n < 2:
        raise ParameterError(f"a morph needs at least 2 frames, got {frames!r}")
    if n > _limit("FRAMES"):
        raise ParameterError(f"a morph of {n} frames is over the limit of {_limit('FRAMES')} frames "
                             "(SINTESIS_MAX_FRAMES)")
    first = _Image(a, "first image")
    second = _Image(b, "second image")
    core.check_same_size(first.array, second.array)
    start = Morph(0.0, grid, displacement, pairs)  # checks grid, displacement and pairs once, now
    choose_backend([start], backend)  # GL only: says so for backend="cpu"
    # Each frame's pass is made when that frame is drawn: nothing grows with the number of frames.
    passes = (start if k == 0 else dataclasses.replace(start, t=k / (n - 1)) for k in range(n))
    h, w = first.array.shape[:2]
    gl = core.image_gl()
    limit = min(gl.limit, tile) if tile else gl.limit
    if max(w, h) > limit:
        raise ParameterError(f"image {w}x{h} exceeds the texture limit of {limit} pixels a side, and "
                             "morph cannot be processed in tiles")
    return _morph_iter(gl, first, second, passes)


def _morph_iter(gl: core.ImageGL, first: _Image, second: _Image, passes: Iterable[Morph]) -> Iterator[np.ndarray]:
    h, w = first.array.shape[:2]
    components = max(first.array.shape[2], second.array.shape[2])
    tex = [core.upload(gl.ctx, first.array), core.upload(gl.ctx, first.like(second))]
    try:
        with core.SurfacePool(gl.ctx) as pool:
            for p in passes:
                out = pool.take((w, h), core.work_dtype(tex[0]))
                p.apply(gl, tex, out, pool)
                frame = first.give_back(out.read(components))
                pool.give(out)
                yield frame
    finally:
        for t in tex:
            t.release()


def fxaa(image, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Fast approximate antialiasing (FXAA 3.11 quality) of a finished image."""
    return _run([image], [Fxaa()], tile, backend)


def shader(image, fragment, second=None, *, uniforms: dict | None = None, wrap: str = "clamp",
           filter: str = "nearest", tile: int | None = None, backend: str | None = None, **values) -> np.ndarray:
    """The reader's own fragment shader over ``image`` (and ``second``), e.g. Listing 9.1::

        imaging.shader(img, "book:listing-9.1", alfa=1.6)
        imaging.shader(a, "book:listing-9.2", b, alfa=0.33)
        imaging.shader(img, "mine.frag.glsl", tint=(1, 0.5, 0))

    ``fragment`` is a GLSL file, ``book:listing-9.N``, GLSL source text or a :class:`UserShader`; the
    keywords are its uniforms' values (``uniforms={...}`` for one named like
    a keyword here). sintesis gives the shader ``imagen``/``imagenA``,
    ``imagenB``, ``coordenadaTextura``, ``color`` and the other names of
    :mod:`sintesis.passes.image.user_glsl`. ``wrap`` is what is read beyond the
    border, ``filter`` how (nearest or linear). An image larger than the GL
    texture limit is refused: the shader may read anywhere, so it is not cut
    into tiles.
    """
    if isinstance(fragment, UserShader):  # made already (the command line checks it before reading images)
        if uniforms or values:
            raise ParameterError("shader: give the uniforms' values to the UserShader, not again here")
        p = fragment
    else:
        p = UserShader(fragment, {**(uniforms or {}), **values}, wrap, filter)
    images = [image] if second is None else [image, second]
    if p.inputs != len(images):
        raise ParameterError(_inputs_line(p, len(images)))
    return _run(images, [p], tile, backend)


def _inputs_line(p: UserShader, given: int) -> str:
    if p.inputs == 2:
        return (f"{p.label} reads two images ({', '.join(p.samplers)}): give a second image")
    return (f"{p.label} reads one image (a second one is read through imagenB or image_b, "
            f"which it does not declare): give one image")


# --------------------------------------------------------------------------- chains

def _as_bool(v) -> bool:
    if isinstance(v, str):
        if v.lower() in ("1", "true", "yes", "on", "normalize"):
            return True
        if v.lower() in ("0", "false", "no", "off"):
            return False
        raise ParameterError(f"expected true or false, got {v!r}")
    return bool(v)


def _as_float(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        raise ParameterError(f"expected a number, got {v!r}") from None


# Chain step name → (pass, its parameters in order with their converters for text).
EFFECTS: dict[str, tuple[type, list[tuple[str, object]]]] = {
    "brightness": (Brightness, [("factor", _as_float)]),
    "negative": (Negative, []),
    "grayscale": (Grayscale, [("weights", str)]),
    "convolve": (Convolution, [("kernel", str), ("wrap", str), ("normalize", _as_bool), ("separable", _as_bool)]),
    "flip": (Flip, [("horizontal", str)]),
    "scale": (Scale, [("factor", _as_float)]),
    "swirl": (Swirl, [("angle", _as_float), ("radius", _as_float)]),
    "warp": (Warp, [("displacement", str), ("grid", str)]),
    "fxaa": (Fxaa, []),
}
ALIASES = {"greyscale": "grayscale", "grey": "grayscale", "gray": "grayscale", "convolution": "convolve"}


def make_pass(step) -> Pass:
    """A chain step → a pass.

    A step is a :class:`Pass`, a name (``"negative"``), a text step
    (``"brightness:1.6"``, ``"convolve:edges:mirror"``, ``"swirl:3:radius=0.4"``),
    a tuple ``(name, *args[, {keyword: value}])`` or a dict
    ``{"effect": name, keyword: value, …}`` (a scene file's ``post`` entry).
    The reader's fragment shader: ``"shader:FILE[:NAME=VALUE…]"``,
    ``("shader", FILE, {NAME: value})`` or ``{"shader": FILE, "uniforms":
    {NAME: value}}`` (with optional ``"wrap"`` and ``"filter"``).
    """
    if isinstance(step, Pass):
        return step
    if isinstance(step, str):
        return parse_step(step)
    if isinstance(step, dict) and "shader" in step:  # post = [{ shader = "fx.frag", uniforms = { alfa = 0.5 } }]
        extra = sorted(set(step) - set(SHADER_KEYS))
        if extra:
            raise ParameterError(f"post-processing step {{shader = {step['shader']!r}}}: unknown key "
                                 f"{extra[0]!r} (expected {', '.join(SHADER_KEYS)})")
        return UserShader(step["shader"], step.get("uniforms") or {}, step.get("wrap", "clamp"),
                          step.get("filter", "nearest"))
    if isinstance(step, dict):  # a scene file's post list: {effect = "convolve", kernel = "edges"}
        params = dict(step)
        name = params.pop("effect", None) or params.pop("name", None)
        if not isinstance(name, str):
            raise ParameterError(f"post-processing step {step!r}: needs effect = \"name\" "
                                 f"(one of {', '.join(EFFECTS)})")
        return make_pass((name, params))
    if isinstance(step, (tuple, list)) and step and isinstance(step[0], str):
        name = ALIASES.get(step[0], step[0])
        args = list(step[1:])
        kwargs = args.pop() if args and isinstance(args[-1], dict) else {}
        if name == "shader":
            if len(args) != 1:
                raise ParameterError("chain step shader: expected (\"shader\", FILE[, {NAME: value}])")
            return UserShader(args[0], kwargs)
        if name not in EFFECTS:
            raise ParameterError(f"chain step {step[0]!r}: unknown effect (expected one of {', '.join(EFFECTS)}, "
                                 "or shader)")
        cls, params = EFFECTS[name]
        if name == "warp" and args and isinstance(args[0], str) and args[0] != "ripple":
            disp, grid = load_displacement(args[0], parse_grid(args[1]) if len(args) > 1 else kwargs.get("grid"))
            args, kwargs = [disp, grid], {}
        if len(args) > len(params):
            raise ParameterError(f"chain step {name}: takes at most {len(params)} values, got {len(args)}")
        try:
            return cls(*args, **kwargs)
        except TypeError as exc:
            raise ParameterError(f"chain step {name}: {exc}") from None
    raise ParameterError(f"chain step {step!r}: expected a name, 'name:value…' or (name, value, …)")


def parse_step(text: str) -> Pass:
    """``"name[:value[:value…]]"``, values positional or ``key=value`` (see :data:`EFFECTS`);
    ``"shader:FILE[:NAME=VALUE…]"`` for the reader's fragment shader (FILE may be ``book:listing-9.1``)."""
    name, *values = text.strip().split(":")
    if name == "shader":
        return _shader_step(text, values)
    name = ALIASES.get(name, name)
    if name not in EFFECTS:
        raise ParameterError(f"chain step {text!r}: unknown effect {name!r} (expected one of "
                             f"{', '.join(EFFECTS)}, or shader:FILE)")
    cls, params = EFFECTS[name]
    convert = dict(params)
    args, kwargs = [], {}
    for v in values:
        key, eq, val = v.partition("=")
        if eq and key in convert:
            target, raw = key, val
        elif not eq or not key.isidentifier():
            if kwargs:
                raise ParameterError(f"chain step {text!r}: a positional value after key=value")
            if len(args) >= len(params):
                raise ParameterError(f"chain step {text!r}: {name} takes at most {len(params)} values")
            target, raw = params[len(args)][0], v
        else:
            raise ParameterError(f"chain step {text!r}: {name} has no parameter {key!r} "
                                 f"(expected {', '.join(convert) or 'none'})")
        try:
            value = convert[target](raw)
        except ParameterError as exc:
            raise ParameterError(f"chain step {text!r}: {target}: {exc}") from None
        if eq and key in convert:
            kwargs[target] = value
        else:
            args.append(value)
    return make_pass((name, *args, kwargs))


SHADER_KEYS = ("shader", "uniforms", "wrap", "filter")


def _shader_step(text: str, values: list[str]) -> UserShader:
    if values[:1] == ["book"] and len(values) > 1:  # book:listing-9.1 is one name
        values = [f"book:{values[1]}", *values[2:]]
    if not values or not values[0].strip():
        raise ParameterError(f"chain step {text!r}: expected shader:FILE[:NAME=VALUE…]")
    uniforms = dict(parse_assignment(v, f"chain step {text!r}:") for v in values[1:])
    return UserShader(values[0], uniforms)


def chain(image, steps: Sequence, *, tile: int | None = None, backend: str | None = None) -> np.ndarray:
    """Several effects in one go: one upload, passes ping-ponging between two framebuffers, one download.

    ``steps`` as in :func:`make_pass`, e.g. ``["grayscale", ("convolve",
    "edges"), ("brightness", 1.6)]``. Intermediate results keep the input's
    format, so the result equals the effects applied one by one.
    """
    if isinstance(steps, (str, Pass)):
        steps = [steps]
    passes = [make_pass(s) for s in steps]
    if not passes:
        raise ParameterError("chain needs at least one effect")
    for p in passes:
        if p.inputs != 1:
            raise ParameterError(f"chain step {p.describe()}: needs two images; chains take one")
    return _run([image], passes, tile, backend)


# --------------------------------------------------------------------------- read back (Listing 9.4)

def read_framebuffer(framebuffer, components: int = 3) -> np.ndarray:
    """Listing 9.4, first step: a framebuffer's pixels in main memory, (H, W, components) uint8.

    ``framebuffer`` is a :class:`~sintesis.gl.target.RenderTarget` (resolved
    first) or a GL framebuffer. Rows are packed with alignment 1 (the
    listing's ``glPixelStorei(GL_PACK_ALIGNMENT, 1)``) and returned top row first.
    """
    from .gl.target import RenderTarget
    if components not in (1, 3, 4):
        raise ParameterError(f"components must be 1, 3 or 4, got {components}")
    if isinstance(framebuffer, RenderTarget):
        framebuffer.resolve()
        fbo = framebuffer.resolve_fbo
    elif isinstance(framebuffer, Framebuffer):
        fbo = framebuffer
    else:
        raise ParameterError(f"expected a RenderTarget or a GL Framebuffer, got {type(framebuffer).__name__}")
    w, h = fbo.size
    raw = fbo.read(components=components, alignment=1)
    return np.frombuffer(raw, dtype=np.uint8).reshape(h, w, components)[::-1].copy()


def save_framebuffer(framebuffer, path) -> Path:
    """Listing 9.4: read a framebuffer back and store it in a file, atomically.

    ``.rgb`` writes the raw RGB bytes as the listing does (top row first, as
    :func:`sintesis.images.read_image` reads them); other suffixes go through Pillow.
    """
    from .images import write_image
    return write_image(path, read_framebuffer(framebuffer, 3))


def _at_time(p: UserShader, time: float) -> UserShader:
    p.time = float(time)
    return p


def apply_post(image_or_texture, effects: Sequence, time: float = 0.0) -> np.ndarray | Texture:
    """Post-processing for a rendered frame: ``effects`` as in :func:`chain` (e.g. ``["fxaa"]``).

    ``time`` is the frame's: a reader's shader step that declares ``time`` (or ``tiempo``) gets it.

    A numpy image gives a numpy image. A GL texture (a renderer's
    resolved colour, ``RenderTarget.texture()``) is processed on the GPU
    with no download and gives a new texture the caller owns and releases;
    the source texture's filter and wrap are restored.
    """
    if isinstance(effects, (str, Pass)):
        effects = [effects]
    passes = [make_pass(s) for s in effects]
    if not passes:
        return image_or_texture
    if time:
        import copy
        passes = [_at_time(copy.copy(p), time) if isinstance(p, UserShader) else p for p in passes]
    if isinstance(image_or_texture, Texture):
        return texture_chain(image_or_texture, passes)
    return chain(image_or_texture, passes)

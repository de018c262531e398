"""A reader's fragment shader for an image chain, as text (no GL): where it is, what it declares, its values.

Everything that can be checked before a GPU is touched is checked here: the
file exists (``book:listing-9.1`` names a listing shipped under
``shaders/book/``), it assembles (``#version`` first, ``#include`` beside the
file or in sintesis's shader folder, ``GLSL_BYTES``, no include cycle), it
reads only images and inputs sintesis gives (:data:`SAMPLERS`,
:data:`INPUTS`), and every value given is for a uniform it declares, with that
uniform's type. :mod:`.user_shader` compiles and draws it.

The names sintesis gives a fragment shader (the book's beside its own):

=====================================  ===========  ==========================================================
name                                   type         value
=====================================  ===========  ==========================================================
``imagen``, ``imagenA``, ``image``,    sampler2D    the first input image
``image_a``
``imagenB``, ``image_b``               sampler2D    the second input image (declaring one makes the shader
                                                    read two images)
``coordenadaTextura``, ``v_texcoord``  in vec2      this pixel's centre in [0, 1]²: ((x + ½)/width, (y + ½)/height);
                                                    t = 0 is the first row, the top of the image
``color``                              in vec4      this pixel of the first image, as glDrawPixels hands a
                                                    fragment its colour (Listing 9.1)
``texel_size``, ``tallaTexel``         vec2         (1/width, 1/height): one texel in texture units
``image_size``, ``tallaImagen``        vec2         (width, height) in pixels
``anchoImagen``, ``altoImagen``        float        width, height in pixels
``time``, ``tiempo``                   float        seconds; 0 for a still image
``desplazamiento``, ``offsets``        vec2[k·k]    offsets of the k×k neighbourhood in texture units, row by row
                                                    from the top left: (dx/width, dy/height), dx, dy from
                                                    −k//2 (Listing 9.3)
=====================================  ===========  ==========================================================

A value given by the user (``--set``) replaces a built-in one. Any other
uniform is the user's: a number, ``true``/``false``, or comma-separated
numbers for vectors, matrices (row by row) and arrays; a number may be a
fraction (``1/9``); a ``float[9]`` also takes a filter of Table 9.1 by name
(``blur``, ``sharpen``, ``edges``, weights row by row, already divided).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ... import glsl
from ...errors import ParameterError, ShaderError
from ...scene.program import BOOK_DIR, BOOK_PREFIX  # the book's listings, shared with scene programs
from .convolution import PRESETS

FRAGMENT_SUFFIX = ".frag.glsl"

#: Sampler uniform name → the input image it is bound to (0: first, 1: second).
SAMPLERS: dict[str, int] = {"imagen": 0, "imagenA": 0, "image": 0, "image_a": 0, "imagenB": 1, "image_b": 1}
#: Fragment inputs sintesis's vertex stages give, by name → type.
INPUTS: dict[str, str] = {"coordenadaTextura": "vec2", "v_texcoord": "vec2", "color": "vec4"}
#: Uniforms sintesis fills when a shader declares them: name → (type, meaning).
BUILTINS: dict[str, tuple[str, str]] = {
    "texel_size": ("vec2", "(1/width, 1/height): one texel in texture units"),
    "tallaTexel": ("vec2", "texel_size under a Spanish name"),
    "image_size": ("vec2", "(width, height) in pixels"),
    "tallaImagen": ("vec2", "image_size under a Spanish name"),
    "anchoImagen": ("float", "the width in pixels (section 9.2)"),
    "altoImagen": ("float", "the height in pixels"),
    "time": ("float", "seconds; 0 for a still image"),
    "tiempo": ("float", "time under the book's name"),
}
#: vec2[k·k] uniforms filled with the k×k neighbourhood's offsets (Listing 9.3).
OFFSETS = ("desplazamiento", "offsets")

_KINDS = {"float": "f", "int": "i", "uint": "u", "bool": "b"}
_DTYPES = {"f": np.float32, "i": np.int32, "u": np.uint32, "b": np.int32}


class Uniform(glsl.Variable):
    """A declared uniform (:class:`sintesis.glsl.Variable`) and what values it takes."""

    @property
    def sampler(self) -> bool:
        return "sampler" in self.type

    def shape(self) -> tuple[str, int, int] | None:
        """(kind f/i/u/b, components of one element, matrix side or 0), None for types that take no value."""
        t = self.type
        if t in _KINDS:
            return _KINDS[t], 1, 0
        m = re.fullmatch(r"([ibu]?)vec([234])", t)
        if m:
            return {"": "f", "i": "i", "u": "u", "b": "b"}[m.group(1)], int(m.group(2)), 0
        m = re.fullmatch(r"mat([234])", t)
        if m:
            n = int(m.group(1))
            return "f", n * n, n
        return None

    def describe(self) -> str:
        return f"{self.type}[{self.length}]" if self.length else self.type


# --------------------------------------------------------------------------- finding and assembling

def is_source(spec: Any) -> bool:
    """GLSL text rather than a file name: a string with a new line or a ``;``."""
    return isinstance(spec, str) and ("\n" in spec or ";" in spec)


def book_fragments() -> list[str]:
    """The ``book:`` names of the fragment shaders shipped under ``shaders/book/`` with no vertex stage."""
    if not BOOK_DIR.is_dir():
        return []
    return sorted(BOOK_PREFIX + p.name[:-len(FRAGMENT_SUFFIX)] for p in BOOK_DIR.glob(f"*{FRAGMENT_SUFFIX}")
                  if not (BOOK_DIR / p.name.replace(FRAGMENT_SUFFIX, ".vert.glsl")).is_file())


def resolve(spec: str | Path) -> Path:
    """``book:listing-9.1`` → ``shaders/book/listing-9.1.frag.glsl``; any other name is a file that must exist."""
    if isinstance(spec, str) and spec.startswith(BOOK_PREFIX):
        path = BOOK_DIR / f"{spec[len(BOOK_PREFIX):]}{FRAGMENT_SUFFIX}"
        if not path.is_file():
            raise ShaderError(f"{spec}: no such book shader (there are {', '.join(book_fragments()) or 'none'})")
        return path
    if not isinstance(spec, (str, Path)) or not str(spec).strip():
        raise ShaderError(f"fragment shader: expected a GLSL file or book:NAME, got {spec!r}")
    path = Path(spec).expanduser()
    if not path.is_file():
        raise ShaderError(f"{spec}: no such fragment shader file" if not path.exists()
                          else f"{spec}: not a file")
    return path.resolve()


def assemble(spec: str | Path) -> tuple[glsl.Source, str]:
    """The fragment stage's text (``#version`` first, includes resolved) and the name its messages use."""
    if is_source(spec):
        label = "<fragment source>"
        return glsl.preprocess_text(spec, label, None, [glsl.SHADER_DIR]), label
    path = resolve(spec)
    src = glsl.preprocess(path, None, [path.parent, glsl.SHADER_DIR])
    return src, src.name(0)


# --------------------------------------------------------------------------- declarations

def uniforms(text: str) -> dict[str, Uniform]:
    """The uniforms ``text`` declares (:func:`sintesis.glsl.variables`), arrays sized by a number, a
    ``const int`` or a ``#define``: Listing 9.3 sizes its arrays with ``const int tallaFiltro = 9``."""
    return {name: Uniform(v.type, v.length, v.initialized) for name, v in glsl.variables(text, "uniform").items()}


def inputs(text: str) -> dict[str, tuple[str, int]]:
    """The fragment stage's ``in`` variables: name → (type, array length)."""
    return glsl.declarations(text, "in")


# --------------------------------------------------------------------------- values

_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")


def _number(token: str, what: str) -> float:
    if token.lower() in ("true", "false"):
        return 1.0 if token.lower() == "true" else 0.0
    num, slash, den = token.partition("/")
    if not _NUMBER.fullmatch(num) or (slash and not _NUMBER.fullmatch(den)):
        raise ParameterError(f"{what}: {token!r} is not a number")
    v = float(num) / float(den) if slash and float(den) != 0 else float(num) if not slash else np.inf
    if not np.isfinite(v):
        raise ParameterError(f"{what}: {token!r} is not a finite number")
    return v


def numbers(value: Any, what: str) -> list[float] | str:
    """A text value (``1.6``, ``1,0.5,0``, ``1/9``, ``true``), a number, a sequence or an array → numbers.

    A word that is not a number (a preset name) is returned as it is.
    """
    if isinstance(value, str):
        tokens = [t for t in re.split(r"[,;\s]+", value.strip()) if t]
        if not tokens:
            raise ParameterError(f"{what}: empty value")
        if len(tokens) == 1 and re.fullmatch(r"[A-Za-z_]\w*", tokens[0]) and tokens[0].lower() not in ("true", "false"):
            return tokens[0]
        return [_number(t, what) for t in tokens]
    if isinstance(value, (bool, np.bool_)):
        return [1.0 if value else 0.0]
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: expected a number or numbers, got {value!r}") from None
    if a.size == 0 or not np.all(np.isfinite(a)):
        raise ParameterError(f"{what}: expected finite numbers, got {value!r}")
    return [float(x) for x in a.ravel()]


def _count(n: int) -> str:
    return f"{n} number" + ("s" if n != 1 else "")


def convert(label: str, name: str, u: Uniform, value: Any) -> np.ndarray:
    """``value`` for uniform ``name`` as the flat array its GL storage holds (matrices column-major).

    Raises :class:`ParameterError` naming the uniform, its type and what was given.
    """
    what = f"{label}: uniform {name} ({u.describe()})"
    if u.sampler:
        raise ParameterError(f"{what}: a sampler takes no value; sintesis binds the input images to "
                             f"{', '.join(SAMPLERS)}")
    shape = u.shape()
    if shape is None:
        raise ParameterError(f"{what}: a {u.type} takes no value from sintesis")
    if u.length < 0:
        raise ParameterError(f"{what}: the array's length is not a number, a const int or a #define sintesis "
                             "can read, so the value cannot be checked")
    kind, comps, side = shape
    want = comps * max(1, u.length)
    flat = numbers(value, what)
    if isinstance(flat, str):
        preset = PRESETS.get(flat)
        if preset is None:
            takes_filter = kind == "f" and comps == 1 and u.length > 1
            raise ParameterError(f"{what}: {flat!r} is not a number" +
                                 (f" nor a filter of Table 9.1 ({', '.join(PRESETS)})" if takes_filter else ""))
        if kind != "f" or comps != 1 or u.length != preset.size:
            raise ParameterError(f"{what}: filter {flat!r} is {preset.shape[0]}x{preset.shape[1]}, "
                                 f"{preset.size} weights: it fits a float[{preset.size}]")
        flat = [float(x) for x in preset.ravel()]
    if len(flat) != want:
        raise ParameterError(f"{what}: expected {_count(want)}, got {len(flat)} ({_show(value)})")
    a = np.array(flat, dtype=np.float64)
    if kind in "iub" and not np.all(a == np.round(a)):
        raise ParameterError(f"{what}: expected whole numbers, got {_show(value)}")
    if kind == "u" and np.any(a < 0):
        raise ParameterError(f"{what}: expected numbers ≥ 0, got {_show(value)}")
    if kind == "b":
        a = (a != 0).astype(np.float64)
    if side:  # given row by row, as the book writes matrices; GL stores them by columns
        a = a.reshape(-1, side, side).transpose(0, 2, 1).ravel()
    return a.astype(_DTYPES[kind])


def _show(value: Any) -> str:
    s = value if isinstance(value, str) else repr(value)
    return s if len(s) <= 60 else s[:57] + "…"


def neighbourhood(length: int, size: tuple[int, int]) -> np.ndarray | None:
    """The k×k offsets (k² = ``length``) in texture units, row by row from the top left; None if not a square.

    Tap ``r·k + c`` reads the pixel ``(x + c − k//2, y + r − k//2)``: the order of
    a kernel's weights row by row, and the centre of sintesis's convolution.
    """
    k = int(round(np.sqrt(length)))
    if k * k != length or k < 1:
        return None
    w, h = size
    r, c = np.mgrid[0:k, 0:k]
    return np.stack([(c - k // 2) / w, (r - k // 2) / h], axis=-1).astype(np.float32).ravel()


def parse_assignment(text: str, what: str = "--set") -> tuple[str, str]:
    """``"alfa=0.33"`` → ``("alfa", "0.33")``."""
    name, eq, value = str(text).partition("=")
    name = name.strip()
    if not eq or not re.fullmatch(r"[A-Za-z_]\w*", name):
        raise ParameterError(f"{what} {text!r}: expected NAME=VALUE (e.g. alfa=0.33, or tint=1,0.5,0)")
    return name, value.strip()


def check(label: str, declared: Mapping[str, Uniform], ins: Mapping[str, tuple[str, int]],
          values: Mapping[str, Any]) -> tuple[dict[str, np.ndarray], list[str]]:
    """The given values converted, and one line per problem in the declarations or the values."""
    problems: list[str] = []
    for name, u in declared.items():
        if u.sampler and (name not in SAMPLERS or u.type != "sampler2D"):
            problems.append(f"{label}: uniform {u.type} {name}: sintesis binds only the input images, as "
                            f"sampler2D {', '.join(SAMPLERS)}")
        elif name in BUILTINS and name not in values and u.describe() != BUILTINS[name][0]:
            problems.append(f"{label}: uniform {name} is {u.describe()}; sintesis gives it as {BUILTINS[name][0]} "
                            f"({BUILTINS[name][1]})")
        elif name in OFFSETS and name not in values and (u.type != "vec2" or u.length <= 0 or
                                                         neighbourhood(u.length, (1, 1)) is None):
            problems.append(f"{label}: uniform {name} is {u.describe()}; sintesis fills it as vec2[k*k] "
                            "(9, 25, …) with the k×k neighbourhood's offsets, or give it with --set")
    for name, (gtype, length) in ins.items():
        if name not in INPUTS:
            problems.append(f"{label}: in {gtype} {name}: sintesis gives only "
                            f"{', '.join(f'{t} {n}' for n, t in INPUTS.items())}")
        elif gtype != INPUTS[name] or length:
            problems.append(f"{label}: in {gtype} {name}: sintesis gives it as {INPUTS[name]}")
    converted: dict[str, np.ndarray] = {}
    own = sorted(n for n, u in declared.items() if not u.sampler and n not in BUILTINS and n not in OFFSETS)
    for name, value in values.items():
        if name not in declared:
            problems.append(f"{label}: declares no uniform {name!r} to give a value to "
                            f"(its own uniforms: {', '.join(own) or 'none'})")
            continue
        try:
            converted[name] = convert(label, name, declared[name], value)
        except ParameterError as exc:
            problems.append(str(exc))
    return converted, problems

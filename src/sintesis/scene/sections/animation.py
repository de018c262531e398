"""Scene-file sections of chapter 12, validated with pydantic (no GL).

- ``[animation]``: ``fps``, ``[[animation.tracks]]`` (keyframes, see
  :mod:`sintesis.animation.keyframes`), ``[[animation.paths]]`` and
  ``[animation.camera]`` (motion along curves, see :mod:`sintesis.animation.paths`).
- ``animate = { … }`` on an object: values that change with time (``alpha``,
  ``color``, ``kd``, ``ka``, ``ks``, ``shininess`` as expressions) and the
  shader animations of section 12.1 (``displace_noise``, ``wobble``,
  ``noise3d``), drawn by :mod:`sintesis.passes.animate`.
- ``[[particles]]``: GPU particle systems (section 12.3), see
  :mod:`sintesis.animation.particles`; ``vertex``/``fragment``/``uniforms``
  give a system a reader's own program, read and checked here at load time
  (:func:`particle_program`; the attributes and uniforms it is fed are
  :data:`PARTICLE_ATTRIBUTES` and :data:`PARTICLE_UNIFORMS`).

A reader's particle program: ``vertex = "file"`` and/or ``fragment =
"file"`` (files beside the scene, kept in its folder unless
``--allow-outside``; or ``"book:particles"``, the program of section 12.3
shipped in ``shaders/book/``) replace that stage of sintesis's own program
``particles/particles``. A stage left out stays
sintesis's own, so:

- only ``vertex``: sintesis's fragment stage draws the sprite (``sprite``,
  ``texture``); the vertex shader must write what it reads: ``out vec4
  v_color`` always, ``out vec2 v_uv`` (the corner in [0, 1]²) for
  billboards and quads, ``out float v_shade`` with ``wave``;
- only ``fragment``: sintesis's vertex stage (birth, death, motion, colour
  and size over life) feeds it ``v_color``, ``v_uv`` (not for points) and
  ``v_shade`` (``wave`` only); it may read any of them.

Both stages are compiled with the section's ``#define`` (``POINTS``,
``BILLBOARD`` or ``QUAD``; ``WAVE``, ``TEXTURED``, ``SIMULATED``) and may
``#include`` files beside them or sintesis's (``particles/common.glsl``:
``particle_age``, ``life_color``, ``life_size``). At load time, with those
defines applied, every vertex input must be one of
:data:`PARTICLE_ATTRIBUTES` with its type, every uniform sintesis sets
(:data:`PARTICLE_UNIFORMS`) must have its type, every fragment input must be
a vertex output, and ``uniforms`` gives values only to the program's own
uniforms (numbers, lists, expressions over ``[params]`` and ``time``,
evaluated every frame). Each problem is one line naming the scene file and
the key; compile errors come at the first draw as ``file:line`` lines.

Unknown keys are errors, as everywhere in scene files.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, field_validator, model_validator

from ...errors import SceneError, ShaderError, SintesisError
from ...limits import limit
from .section import Resolve, Section, cwd_resolve

Number = Union[float, str]  # a number or an expression
MAX_PARTICLES = 10_000_000
MAX_STOPS = 8
_NAME = re.compile(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


def _vec(n: int, what: str):
    def check(v):
        if v is not None and len(v) != n:
            raise ValueError(f"{what} needs {n} numbers, got {len(v)}")
        return v
    return check


def _name(v: str) -> str:
    if not _NAME.fullmatch(v):
        raise ValueError(f"name {v!r}: expected letters, digits and _ (dotted for groups, e.g. crane.turn)")
    return v


# --- [animation] --------------------------------------------------------------------------

class TrackSection(_Strict):
    name: str
    keys: list[list[Any]]
    interpolation: Literal["linear", "step", "smooth", "cubic"] = "linear"
    extrapolate: Literal["hold", "loop", "pingpong"] = "hold"

    _n = field_validator("name")(_name)

    @model_validator(mode="after")
    def _track(self):
        from ...animation.keyframes import Track
        try:
            Track.from_keys(self.keys, self.interpolation, self.extrapolate, self.name)
        except SintesisError as exc:
            raise ValueError(str(exc)) from None
        return self

    def build(self):
        from ...animation.keyframes import Track
        return Track.from_keys(self.keys, self.interpolation, self.extrapolate, self.name)


class PathSection(_Strict):
    name: str
    points: list[list[float]]
    curve: Literal["catmull-rom", "bspline"] = "catmull-rom"
    closed: bool = False
    duration: float = Field(1.0, gt=0)
    start: float = 0.0
    extrapolate: Literal["hold", "loop", "pingpong"] = "hold"

    _n = field_validator("name")(_name)

    @model_validator(mode="after")
    def _path(self):
        try:
            self.build()
        except SintesisError as exc:
            raise ValueError(str(exc)) from None
        return self

    def build(self):
        from ...animation.paths import MotionPath
        return MotionPath(self.points, self.curve, self.closed, self.duration, self.start, self.extrapolate,
                          self.name)


class CameraPathSection(_Strict):
    path: str
    target: Optional[list[float]] = None
    target_path: Optional[str] = None
    look: Literal["target", "ahead"] = "target"

    _t = field_validator("target")(_vec(3, "target"))


class AnimationSection(_Strict):
    fps: Optional[float] = Field(None, gt=0, le=1000)
    tracks: list[TrackSection] = []
    paths: list[PathSection] = []
    camera: Optional[CameraPathSection] = None

    @model_validator(mode="after")
    def _refs(self):
        names = [p.name for p in self.paths]
        if len(set(names)) != len(names):
            raise ValueError("two paths have the same name")
        tn = [t.name for t in self.tracks]
        if len(set(tn)) != len(tn):
            raise ValueError("two tracks have the same name")
        c = self.camera
        if c is not None:
            for key in ("path", "target_path"):
                ref = getattr(c, key)
                if ref is not None and ref not in names:
                    raise ValueError(f"camera.{key}: no path named {ref!r} (paths: {', '.join(names) or 'none'})")
        return self


# --- animate = { … } on an object -----------------------------------------------------------

class DisplaceNoiseSection(_Strict):
    """Listing 12.1: ``P + N · texture(noise, uv·S1 + velocity·time) · S2``."""

    s1: float = 1.0
    s2: float = 0.1
    velocity: list[float] = [1.0, 1.0]  # the book adds ``tiempo`` to both coordinates
    signed: bool = False  # (noise − ½)·2 instead of the book's noise in [0, 1]
    seed: int = Field(0, ge=0)

    _v = field_validator("velocity")(_vec(2, "velocity"))


class WobbleSection(_Strict):
    """Texture coordinates moved by sines: ``uv + A·(sin(2πf·v + ωt), sin(2πf·u + ωt))``."""

    amplitude: float = 0.02
    frequency: float = 4.0
    speed: float = 3.0


class Noise3DSection(_Strict):
    """A 3D noise texture sampled at ``P_object·S1 + velocity·time``, mixing two colours (times S2)."""

    s1: float = 1.0
    s2: float = 1.0
    velocity: list[float] = [0.2, 0.0, 0.0]
    colors: list[list[float]] = [[0.2, 0.1, 0.05], [0.9, 0.8, 0.6]]
    seed: int = Field(0, ge=0)

    _v = field_validator("velocity")(_vec(3, "velocity"))

    @field_validator("colors")
    @classmethod
    def _colors(cls, v):
        if len(v) != 2 or any(len(c) != 3 for c in v):
            raise ValueError("colors needs two RGB colours")
        return v


class AnimateSection(_Strict):
    alpha: Optional[Number] = None
    color: Optional[list[Number]] = None
    ka: Optional[list[Number]] = None
    kd: Optional[list[Number]] = None
    ks: Optional[list[Number]] = None
    shininess: Optional[Number] = None
    displace_noise: Optional[DisplaceNoiseSection] = None
    wobble: Optional[WobbleSection] = None
    noise3d: Optional[Noise3DSection] = None

    _c = field_validator("color", "ka", "kd", "ks")(_vec(3, "a colour"))

    @property
    def has_shader(self) -> bool:
        return any(x is not None for x in (self.displace_noise, self.wobble, self.noise3d))


# --- [[particles]] ------------------------------------------------------------------------

Distribution = Union[float, list[float], dict[str, Any]]


class EmitterSection(_Strict):
    shape: Literal["point", "disc", "box", "sphere", "grid"] = "point"
    center: list[float] = [0.0, 0.0, 0.0]
    radius: float = Field(1.0, ge=0)
    size: list[float] = [1.0, 1.0, 1.0]  # box sides; grid width and height (first two)
    normal: list[float] = [0.0, 1.0, 0.0]  # disc axis; grid plane normal
    surface: bool = False  # sphere: on the surface rather than inside
    cells: list[int] = [16, 16]  # grid: columns, rows (count must equal their product)

    _v = field_validator("center", "size", "normal")(_vec(3, "this key"))
    _c = field_validator("cells")(_vec(2, "cells [columns, rows]"))


class VelocitySection(_Strict):
    direction: list[float] = [0.0, 1.0, 0.0]
    speed: Distribution = 1.0
    spread: float = Field(0.0, ge=0, le=180)  # cone half-angle in degrees around direction
    radial: bool = False  # away from the emitter's centre instead of along direction

    _v = field_validator("direction")(_vec(3, "direction"))


class NoiseMotionSection(_Strict):
    """The noise texture that moves living particles (section 12.3)."""

    strength: float = 0.0
    scale: float = Field(1.0, gt=0)
    speed: float = 0.25
    seed: int = Field(0, ge=0)


class WaveSection(_Strict):
    """Flags (figure 12.2): quad vertices pushed along the quad's normal by noise, growing from the pole."""

    amplitude: float = 0.2
    frequency: float = 1.5
    speed: float = 1.0
    segments: int = Field(8, ge=1, le=64)


class SimulateSection(_Strict):
    dt: float = Field(1.0 / 120.0, gt=0, le=1.0)
    ground: Optional[float] = None  # y of a ground plane particles bounce on
    restitution: float = Field(0.5, ge=0, le=1)
    friction: float = Field(0.2, ge=0, le=1)
    drag: float = Field(0.0, ge=0)


class ParticleSection(_Strict):
    name: str = ""
    count: int = Field(1000, ge=1)
    seed: int = Field(0, ge=0)
    emitter: EmitterSection = EmitterSection()
    birth: Distribution = [0.0, 1.0]
    lifetime: Distribution = 2.0
    loop: bool = False
    velocity: VelocitySection = VelocitySection()
    gravity: list[float] = [0.0, 0.0, 0.0]
    color: list[list[float]] = [[1.0, 1.0, 1.0, 1.0]]
    size: list[float] = [0.1]
    palette: list[list[float]] = []
    color_image: Optional[str] = None
    render: Literal["billboard", "point", "quad"] = "billboard"
    facing: list[float] = [0.0, 0.0, 1.0]  # quads: their normal
    up: list[float] = [0.0, 1.0, 0.0]  # quads: their up
    sprite: Literal["square", "round", "soft"] = "soft"
    texture: Optional[str] = None
    blend: Literal["additive", "alpha"] = "additive"
    depth_write: bool = False
    noise: NoiseMotionSection = NoiseMotionSection()
    wave: Optional[WaveSection] = None
    mode: Literal["analytic", "simulate"] = "analytic"
    simulate: SimulateSection = SimulateSection()
    vertex: Optional[str] = None  # a reader's vertex shader (the other stage stays sintesis's own)
    fragment: Optional[str] = None  # a reader's fragment shader
    uniforms: dict[str, Any] = {}  # values for the reader's own uniforms: numbers, lists, expressions
    # The program read and checked at load time (particle_program); not a scene-file key.
    _program: Any = PrivateAttr(None)  # a ParticleProgram

    _v = field_validator("gravity", "facing", "up")(_vec(3, "this key"))

    @field_validator("vertex", "fragment")
    @classmethod
    def _file(cls, v):
        if v is not None and not v.strip():
            raise ValueError("expected a GLSL file name")
        return v

    @field_validator("uniforms")
    @classmethod
    def _uniforms(cls, v):
        for name, raw in v.items():
            if not _GLSL_NAME.fullmatch(name) or name.startswith("gl_"):
                raise ValueError(f"uniforms: {name!r} is not a GLSL name")
            try:
                _shape(raw)
            except ValueError as exc:
                raise ValueError(f"uniforms.{name}: {exc}") from None
        return v

    @field_validator("count")
    @classmethod
    def _count(cls, v):
        if v > limit("PARTICLES"):
            raise ValueError(f"{v:,} particles is more than the limit of {limit('PARTICLES'):,} (SINTESIS_MAX_PARTICLES)")
        return v

    @field_validator("color")
    @classmethod
    def _color(cls, v):
        if not 1 <= len(v) <= MAX_STOPS or any(len(c) not in (3, 4) for c in v):
            raise ValueError(f"color over life: 1..{MAX_STOPS} RGB or RGBA colours")
        return v

    @field_validator("size")
    @classmethod
    def _size(cls, v):
        if not 1 <= len(v) <= MAX_STOPS or any(s < 0 for s in v):
            raise ValueError(f"size over life: 1..{MAX_STOPS} sizes ≥ 0")
        return v

    @field_validator("palette")
    @classmethod
    def _palette(cls, v):
        if any(len(c) not in (3, 4) for c in v):
            raise ValueError("palette: RGB or RGBA colours")
        return v

    @model_validator(mode="after")
    def _check(self):
        from ...animation.distributions import check_distribution
        try:
            check_distribution(self.birth, "birth")
            check_distribution(self.lifetime, "lifetime")
            check_distribution(self.velocity.speed, "velocity.speed")
        except SintesisError as exc:
            raise ValueError(str(exc)) from None
        if self.emitter.shape == "grid":
            cols, rows = self.emitter.cells
            if cols < 1 or rows < 1 or cols * rows != self.count:
                raise ValueError(f"a grid emitter of {cols}x{rows} cells needs count = {cols * rows}, got {self.count}")
        if self.mode == "simulate" and self.wave is not None:
            raise ValueError("wave is for analytic quads; mode = 'simulate' does not support it")
        if self.uniforms and self.vertex is None and self.fragment is None:
            raise ValueError("uniforms are for a program of your own: give vertex = or fragment = too")
        return self


# --- [[particles]] with a reader's own program ----------------------------------------------
#
# The book stores every particle in a buffer object and lets the vertex shader decide whether it
# is unborn, alive or dead (section 12.3; it describes that program but does not print it:
# sintesis ships one as shaders/book/particles.*). A system may name its own vertex and/or
# fragment shader; everything that can be checked without GL is checked here, at load time, so
# the reader gets one line naming the scene file and the key.

_GLSL_NAME = re.compile(r"[A-Za-z_]\w*")
BUILTIN_PROGRAM = "particles/particles"

# name → (GLSL type, what it holds). "corner" attributes only reach instanced squares, "sim" ones
# only mode = "simulate".
PARTICLE_ATTRIBUTES: dict[str, tuple[str, str]] = {
    "in_start": ("vec3", "position at birth"),
    "in_velocity": ("vec3", "velocity at birth"),
    "in_birth": ("float", "birth time (s)"),
    "in_life": ("float", "lifetime (s)"),
    "in_tint": ("vec4", "the particle's colour factor (palette, color_image; else 1)"),
    "in_random": ("vec4", "four random numbers in [0, 1), fixed per particle"),
    "in_corner": ("vec2", "render = billboard or quad: the square's corner in [-0.5, 0.5]², per vertex"),
    "in_sim_position": ("vec3", "mode = simulate: the simulated position at this time"),
    "in_sim_velocity": ("vec3", "mode = simulate: the simulated velocity at this time"),
}

# name → (GLSL type, array length or 0, what it holds): what sintesis sets on every particle program.
PARTICLE_UNIFORMS: dict[str, tuple[str, int, str]] = {
    "time": ("float", 0, "scene time (s)"),
    "tiempo": ("float", 0, "the same, under the book's name (listing 12.1)"),
    "view": ("mat4", 0, "world → eye"),
    "camera": ("mat4", 0, "the view matrix under Listing 5.2's name"),
    "projection": ("mat4", 0, "eye → clip"),
    "camera_right": ("vec3", 0, "the camera's right axis in world space (billboards in world space)"),
    "camera_up": ("vec3", 0, "the camera's up axis in world space"),
    "gravity": ("vec3", 0, "the section's gravity"),
    "loop_life": ("bool", 0, "loop = true: born again every lifetime"),
    "noise": ("sampler3D", 0, "tileable noise, three channels in [0, 1] (unit 0)"),
    "noise_motion": ("vec3", 0, "noise.strength, noise.scale, noise.speed"),
    "color_stops": ("vec4", MAX_STOPS, "color over life (particles/common.glsl: life_color(f))"),
    "color_count": ("int", 0, "how many color stops"),
    "size_stops": ("float", MAX_STOPS, "size over life (particles/common.glsl: life_size(f))"),
    "size_count": ("int", 0, "how many size stops"),
    "sprite": ("int", 0, "0 square, 1 round, 2 soft"),
    "sprite_texture": ("sampler2D", 0, "texture = …: the sprite image (unit 1)"),
    "viewport_height": ("float", 0, "viewport height in pixels (point sizes)"),
    "srgb_output": ("bool", 0, "[render] output = 'srgb' (common/output.glsl: encode_output)"),
    "quad_right": ("vec3", 0, "render = quad: the square's right axis"),
    "quad_up": ("vec3", 0, "render = quad: its up axis"),
    "quad_normal": ("vec3", 0, "render = quad: its normal"),
    "wave": ("vec3", 0, "wave = …: amplitude, frequency, speed"),
}

_SCALARS = {"float": "f", "int": "i", "uint": "u", "bool": "b"}
_MAX_VALUES = 4096  # numbers in one uniform value: a mat4[256] at most


@dataclass(frozen=True)
class ParticleProgram:
    """A particle program as preprocessed text, checked against what sintesis feeds it (no GL).

    ``sources``: stage (``vertex_shader``, ``fragment_shader``) → :class:`~sintesis.glsl.Source`,
    the reader's files and sintesis's own for a stage they left out; ``uniforms``: the declared
    ``(type, array length)`` of every uniform the section gives a value; ``files``: the reader's
    GLSL files and their includes; ``digest`` identifies the text (a program cache key).
    """

    sources: dict
    uniforms: dict[str, tuple[str, int]]
    files: tuple[Path, ...]
    digest: str
    name: str


def particle_defines(render: str, wave: bool = False, textured: bool = False,
                     simulated: bool = False) -> dict[str, bool]:
    """The ``#define``s of a particle program: POINTS, BILLBOARD or QUAD, and WAVE, TEXTURED, SIMULATED."""
    d = {{"point": "POINTS", "quad": "QUAD"}.get(render, "BILLBOARD"): True}
    if wave and render == "quad":
        d["WAVE"] = True
    if textured:
        d["TEXTURED"] = True
    if simulated:
        d["SIMULATED"] = True
    return d


def _shape(raw: Any, depth: int = 0) -> tuple[int, ...]:
    """The nesting of a uniform value (``()`` a number, ``(3,)`` three numbers, …); leaves are checked."""
    if isinstance(raw, bool):
        return ()
    if isinstance(raw, (int, float)):
        if raw != raw or raw in (float("inf"), float("-inf")):
            raise ValueError(f"{raw!r} is not a finite number")
        return ()
    if isinstance(raw, str):
        from ..expressions import parse
        try:
            parse(raw)
        except SceneError as exc:
            raise ValueError(str(exc)) from None
        return ()
    if isinstance(raw, list):
        if not raw or depth >= 3:
            raise ValueError("expected a number, a list of numbers, or a list of lists of them")
        shapes = {_shape(x, depth + 1) for x in raw}
        if len(shapes) != 1:
            raise ValueError("the lists have different lengths")
        shape = (len(raw), *shapes.pop())
        if _count(shape) > _MAX_VALUES:
            raise ValueError(f"more than {_MAX_VALUES} numbers")
        return shape
    raise ValueError(f"expected a number, an expression or a list, got {type(raw).__name__}")


def _count(shape: tuple[int, ...]) -> int:
    n = 1
    for k in shape:
        n *= k
    return n


def _element(glsl: str) -> tuple[str, tuple[int, ...]] | None:
    """``(kind, shape)`` of one value of a GLSL type: ``("f", (3,))`` for vec3; None if not settable."""
    if glsl in _SCALARS:
        return _SCALARS[glsl], ()
    m = re.fullmatch(r"([iub]?)vec([234])", glsl)
    if m:
        return m.group(1) or "f", (int(m.group(2)),)
    m = re.fullmatch(r"mat([234])", glsl)
    if m:
        return "f", (int(m.group(1)), int(m.group(1)))
    return None


def _describe(shape: tuple[int, ...]) -> str:
    if not shape:
        return "a number"
    if len(shape) == 1:
        return f"{shape[0]} number{'s' if shape[0] != 1 else ''}"
    return f"{shape[0]} lists of " + _describe(shape[1:]).removeprefix("a ")


def _decl(glsl: str, name: str, length: int) -> str:
    return f"`uniform {glsl} {name}{f'[{length}]' if length else ''}`"


def _leaves(raw):
    if isinstance(raw, list):
        for x in raw:
            yield from _leaves(x)
    else:
        yield raw


def _check_value(raw: Any, glsl: str, length: int, name: str, where: str) -> None:
    el = _element(glsl)
    if el is None:
        what = "a sampler is bound by sintesis" if glsl.startswith(("sampler", "isampler", "usampler")) \
            else f"type {glsl} cannot be given a value here"
        raise SceneError(f"{where}: {_decl(glsl, name, length)}: {what} (values: float, int, uint, bool, "
                         f"vecN, ivecN, uvecN, bvecN, matN and arrays of them)")
    kind, shape = el
    want = ((length,) if length else ()) + shape
    got = _shape(raw)
    if got != want:
        raise SceneError(f"{where}: {_decl(glsl, name, length)} needs {_describe(want)}, got {_describe(got)}")
    for x in _leaves(raw):
        if isinstance(x, bool) and kind != "b":
            raise SceneError(f"{where}: {_decl(glsl, name, length)} needs numbers, got {str(x).lower()}")
        if kind in "iu" and isinstance(x, (int, float)) and not isinstance(x, bool) and x != int(x):
            raise SceneError(f"{where}: {_decl(glsl, name, length)} needs whole numbers, got {x!r}")
        if kind == "u" and isinstance(x, (int, float)) and x < 0:
            raise SceneError(f"{where}: {_decl(glsl, name, length)} needs numbers ≥ 0, got {x!r}")


def _confined(resolve: Resolve, ref: str, where: str) -> Path:
    """``resolve(ref)`` with the loader's refusal re-worded under this key (it names the scene file itself)."""
    try:
        return resolve(ref)
    except SceneError as exc:
        msg = str(exc)
        i = msg.find(repr(ref))
        raise SceneError(f"{where}: {msg[i:] if i >= 0 else msg}") from None


def _book_stage(ref: str, key: str, where: str) -> Path:
    """The file of ``book:NAME``'s ``key`` stage in sintesis's book folder (as ``[programs]`` finds it)."""
    from ..program import BOOK_DIR, BOOK_PREFIX, SUFFIXES
    name = ref[len(BOOK_PREFIX):]
    path = BOOK_DIR / f"{name}.{SUFFIXES[key]}.glsl"
    if not name or "/" in name or not path.is_file():
        known = ", ".join(BOOK_PREFIX + n for n in book_particle_programs()) or "none"
        raise SceneError(f"{where}: no book particle program {ref!r} (book particle programs: {known})")
    return path


def book_particle_programs() -> list[str]:
    """The ``book:`` programs that are particle programs: their vertex stage reads ``in_birth``."""
    from ...glsl import declarations
    from ..program import BOOK_DIR, book_program_names
    out = []
    for name in book_program_names():
        text = (BOOK_DIR / f"{name}.vert.glsl").read_text(encoding="utf-8")
        if "in_birth" in declarations(text, "in"):
            out.append(name)
    return out


def _read_stage(path: Path, ref: str, defines: dict, where: str):
    from ...glsl import SHADER_DIR, preprocess
    if not path.is_file():
        raise SceneError(f"{where}: no such GLSL file {ref!r}")
    try:
        return preprocess(path, defines, search=[path.parent, SHADER_DIR])
    except ShaderError as exc:
        raise SceneError(f"{where}: {exc}") from None


def particle_program(s: ParticleSection, resolve: Resolve = cwd_resolve,
                     where: str = "particles") -> ParticleSection:
    """``s`` with its ``vertex``/``fragment`` files resolved (absolute), read and checked.

    A file name resolves with ``resolve`` (the loader's keeps it in the scene's folder and records
    it, and every file it includes, in ``Scene.files``); ``book:NAME`` is sintesis's
    ``shaders/book/NAME.vert.glsl`` / ``.frag.glsl`` (:func:`book_particle_programs`). A stage
    left out is sintesis's own (see the module docstring for what each side must write).

    Raises :class:`SceneError` (one line naming ``where`` and the key) for a missing file, a file
    over ``GLSL_BYTES``, an ``#include`` cycle, an attribute sintesis does not feed, a fed uniform
    declared with another type, a stage reading what the other does not write, an unknown
    uniform given a value or a value of the wrong shape. The program itself is compiled by the
    particle pass (driver errors are ``file:line`` lines then).
    """
    if s.vertex is None and s.fragment is None:
        return s
    if s._program is not None:
        return s
    from ...glsl import SHADER_DIR, active_text, declarations, preprocess
    from ..program import BOOK_PREFIX
    defines = particle_defines(s.render, s.wave is not None, s.texture is not None, s.mode == "simulate")
    sources, paths, files, labels = {}, {}, [], {}
    for key, stage, suffix in (("vertex", "vertex_shader", "vert"), ("fragment", "fragment_shader", "frag")):
        ref = getattr(s, key)
        if ref is None:
            sources[stage] = preprocess(SHADER_DIR / f"{BUILTIN_PROGRAM}.{suffix}.glsl", defines)
            labels[stage] = f"sintesis's own {key} shader"
            continue
        if ref.startswith(BOOK_PREFIX):  # sintesis's copy of a book program: no folder to stay in
            path = _book_stage(ref, key, f"{where}.{key}")
        else:
            path = _confined(resolve, ref, f"{where}.{key}")
            paths[key] = path
        src = _read_stage(path, ref, defines, f"{where}.{key}")
        for f in src.files[1:]:
            if not f.is_relative_to(SHADER_DIR):
                _confined(resolve, str(f), f"{where}.{key}")  # recorded, so a file watcher sees includes too
        sources[stage], labels[stage] = src, repr(ref)
        files += [f for f in src.files if not f.is_relative_to(SHADER_DIR)]
    # What the compiler sees: the branches of #ifdef POINTS … that the section's defines leave in.
    active = {stage: active_text(src.text) for stage, src in sources.items()}
    vs, fs = active["vertex_shader"], active["fragment_shader"]

    if s.vertex is not None:
        simulated, points = s.mode == "simulate", s.render == "point"
        for name, (glsl, _n) in declarations(vs, "in").items():
            fed = PARTICLE_ATTRIBUTES.get(name)
            decl = f"`in {glsl} {name}`"
            if fed is None:
                raise SceneError(f"{where}.vertex: {labels['vertex_shader']} reads {decl}, which sintesis does not "
                                 f"feed (attributes: {', '.join(PARTICLE_ATTRIBUTES)})")
            if glsl != fed[0]:
                raise SceneError(f"{where}.vertex: {labels['vertex_shader']} reads {decl}; sintesis feeds "
                                 f"{name} as {fed[0]}")
            if name == "in_corner" and points:
                raise SceneError(f"{where}.vertex: {labels['vertex_shader']} reads {decl}, which only "
                                 f"billboards and quads have (render = 'point' draws one point per particle)")
            if name.startswith("in_sim_") and not simulated:
                raise SceneError(f"{where}.vertex: {labels['vertex_shader']} reads {decl}, which only "
                                 f"mode = 'simulate' feeds")

    outs = declarations(vs, "out")
    for name, (glsl, n) in declarations(fs, "in").items():
        if outs.get(name) != (glsl, n):
            have = f" (it writes `out {outs[name][0]} {name}`)" if name in outs else ""
            raise SceneError(f"{where}: the fragment shader ({labels['fragment_shader']}) reads `in {glsl} {name}`, "
                             f"which the vertex shader ({labels['vertex_shader']}) does not write{have}")

    declared: dict[str, tuple[str, int]] = {}
    for stage in ("vertex_shader", "fragment_shader"):
        for name, (glsl, n) in declarations(active[stage], "uniform").items():
            fed = PARTICLE_UNIFORMS.get(name)
            if fed is not None and (glsl, n) != fed[:2]:
                key = "vertex" if stage == "vertex_shader" else "fragment"
                raise SceneError(f"{where}.{key}: {labels[stage]} declares {_decl(glsl, name, n)}; sintesis sets "
                                 f"it as {_decl(fed[0], name, fed[1])}")
            prev = declared.setdefault(name, (glsl, n))
            if prev != (glsl, n):
                raise SceneError(f"{where}: uniform {name!r} is {_decl(prev[0], name, prev[1])} in one stage "
                                 f"and {_decl(glsl, name, n)} in the other")
    types = {}
    for name, raw in s.uniforms.items():
        at = f"{where}.uniforms.{name}"
        if name in PARTICLE_UNIFORMS:
            raise SceneError(f"{at}: {name} is set by sintesis ({PARTICLE_UNIFORMS[name][2]}); give your "
                             f"uniform another name")
        if name not in declared:
            mine = sorted(k for k in declared if k not in PARTICLE_UNIFORMS)
            raise SceneError(f"{at}: the program declares no uniform {name!r} "
                             f"(its own uniforms: {', '.join(mine) or 'none'})")
        _check_value(raw, *declared[name], name, at)
        types[name] = declared[name]

    digest = hashlib.sha256("\0".join(sources[k].text for k in sorted(sources)).encode()).hexdigest()[:16]
    program = ParticleProgram(sources, types, tuple(dict.fromkeys(files)), digest,
                              f"particles {s.name!r}" if s.name else "particles")
    out = s.model_copy(update={k: str(p) for k, p in paths.items()})
    out._program = program
    return out


def uniform_values(s: ParticleSection, env: dict, where: str = "particles") -> dict[str, Any]:
    """The section's ``uniforms`` evaluated in ``env``, shaped for their declared GLSL types."""
    import numpy as np
    from ..expressions import value
    prog = s._program
    out = {}
    for name, raw in s.uniforms.items():
        glsl, length = prog.uniforms[name]
        kind, shape = _element(glsl)

        def ev(x):
            if isinstance(x, list):
                return [ev(y) for y in x]
            return float(x) if isinstance(x, bool) else value(x, env)
        try:
            v = ev(raw)
        except SintesisError as exc:
            raise SceneError(f"{where}.uniforms.{name}: {exc}") from None
        if len(shape) == 2:  # matrices as the book writes them, row by row (the GL side transposes)
            out[name] = np.asarray(v, np.float32)
            continue
        cast = {"f": float, "i": lambda x: int(round(x)), "u": lambda x: max(0, int(round(x))), "b": bool}[kind]

        def shaped(x):
            return tuple(cast(y) for y in x) if isinstance(x, list) else cast(x)
        out[name] = [shaped(x) for x in v] if length else shaped(v)
    return out


def convert_particles(value: Any, resolve: Resolve = cwd_resolve) -> list:
    """``[[particles]]`` as validated sections, each with its own program (if any) read and checked."""
    out = []
    for i, s in enumerate(value or []):
        if isinstance(s, dict):
            from .realism import _validated
            s = _validated(ParticleSection, s, f"particles[{i}]")
        if isinstance(s, ParticleSection):
            s = particle_program(s, resolve, f"particles[{i}]")
        out.append(s)
    return out


def check_particles(scene) -> None:
    """Every uniform expression evaluates at time 0, so a bad name fails at load, not mid-render."""
    env = None
    for i, s in enumerate(scene.extras.get("particles") or []):
        if isinstance(s, ParticleSection) and s._program is not None and s.uniforms:
            env = scene.env(0.0) if env is None else env
            uniform_values(s, env, f"particles[{i}]")


# --- values of an animated material at a time (plain data) ----------------------------------

def _rgb(v, env) -> tuple[float, float, float]:
    from ..expressions import value
    return tuple(max(0.0, value(x, env)) for x in v)


def convert_animate(v: Any, resolve=None) -> "AnimateSection":
    """An ``animate`` table (or a dict from Python) as the validated section."""
    if isinstance(v, AnimateSection):
        return v
    from .realism import _validated
    return _validated(AnimateSection, v, "animate")


def material_at(material, env):
    """``material`` with its ``animate`` expression-valued fields evaluated in ``env``."""
    from ..expressions import value
    anim = material.features.get("animate")
    changes: dict[str, Any] = {}
    if anim is not None:
        if anim.alpha is not None:
            changes["alpha"] = _in_range("alpha", anim.alpha, env, 0.0, 1.0)
        for k in ("ka", "kd", "ks"):
            if getattr(anim, k) is not None:
                changes[k] = _rgb(getattr(anim, k), env)
        if anim.color is not None:
            c = _rgb(anim.color, env)
            changes["color"] = c
            changes.setdefault("kd", c)
        if anim.shininess is not None:
            changes["shininess"] = _in_range("shininess", anim.shininess, env, 0.0, 1e4)
    return material.with_(**changes) if changes else material


def _in_range(key: str, v, env, lo: float, hi: float) -> float:
    """An expression's value checked against the range a literal of the same key must be in (alpha: 0 … 1)."""
    from ...errors import SceneError
    from ..expressions import value
    x = value(v, env)
    eps = 1e-9 * max(1.0, abs(hi))  # rounding: 0.5 + 0.5 * cos(t) may come out a hair above 1
    if not lo - eps <= x <= hi + eps:
        raise SceneError(f"animate.{key}: {v!r} gives {x:g}; expected {lo:g} … {hi:g}, as for a literal {key}")
    return min(hi, max(lo, x))


def _env_values(section, env):
    from ...animation.timeline import env_values
    return env_values(section, env)


def _camera_at(section, env, camera):
    from ...animation.timeline import camera_at
    return camera_at(section, env, camera)


# --- the sections -------------------------------------------------------------------------

ANIMATION = Section("animation", "scene", Optional[AnimationSection], env=_env_values, camera=_camera_at,
                    doc="keyframes, paths, camera path (chapter 12)")
PARTICLES = Section("particles", "scene", list[ParticleSection], default=[], convert=convert_particles,
                    check=check_particles, doc="GPU particle systems (section 12.3)")
ANIMATE = Section("animate", "object", Optional[AnimateSection], convert=convert_animate, material=material_at,
                  doc="shader animation (section 12.1)")

__all__ = ["AnimationSection", "AnimateSection", "ParticleSection", "MAX_PARTICLES", "material_at",
           "ParticleProgram", "PARTICLE_ATTRIBUTES", "PARTICLE_UNIFORMS", "particle_program", "particle_defines",
           "uniform_values", "book_particle_programs"]

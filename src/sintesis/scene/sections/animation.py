"""Scene-file sections of chapter 12, validated with pydantic (no GL).

- ``[animation]``: ``fps``, ``[[animation.tracks]]`` (keyframes, see
  :mod:`sintesis.animation.keyframes`), ``[[animation.paths]]`` and
  ``[animation.camera]`` (motion along curves, see :mod:`sintesis.animation.paths`).
- ``animate = { … }`` on an object: values that change with time (``alpha``,
  ``color``, ``kd``, ``ka``, ``ks``, ``shininess`` as expressions) and the
  shader animations of section 12.1 (``displace_noise``, ``wobble``,
  ``noise3d``), drawn by :mod:`sintesis.passes.animate`.
- ``[[particles]]``: GPU particle systems (section 12.3), see
  :mod:`sintesis.animation.particles`.

Unknown keys are errors, as everywhere in scene files.
"""

from __future__ import annotations

import re
from typing import Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ...errors import SintesisError
from ...limits import limit
from .section import Section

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

    _v = field_validator("gravity", "facing", "up")(_vec(3, "this key"))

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
        return self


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
            changes["alpha"] = min(1.0, max(0.0, value(anim.alpha, env)))
        for k in ("ka", "kd", "ks"):
            if getattr(anim, k) is not None:
                changes[k] = _rgb(getattr(anim, k), env)
        if anim.color is not None:
            c = _rgb(anim.color, env)
            changes["color"] = c
            changes.setdefault("kd", c)
        if anim.shininess is not None:
            changes["shininess"] = min(1e4, max(0.0, value(anim.shininess, env)))
    return material.with_(**changes) if changes else material


def _env_values(section, env):
    from ...animation.timeline import env_values
    return env_values(section, env)


def _camera_at(section, env, camera):
    from ...animation.timeline import camera_at
    return camera_at(section, env, camera)


# --- the sections -------------------------------------------------------------------------

ANIMATION = Section("animation", "scene", Optional[AnimationSection], env=_env_values, camera=_camera_at,
                    doc="keyframes, paths, camera path (chapter 12)")
PARTICLES = Section("particles", "scene", list[ParticleSection], default=[],
                    doc="GPU particle systems (section 12.3)")
ANIMATE = Section("animate", "object", Optional[AnimateSection], convert=convert_animate, material=material_at,
                  doc="shader animation (section 12.1)")

__all__ = ["AnimationSection", "AnimateSection", "ParticleSection", "MAX_PARTICLES", "material_at"]

"""Scene-file keys of chapters 7 and 8, validated with pydantic, and what they load (no GL).

Scene sections (``Scene.extras``):

- ``[[mirrors]]``: ``object`` (a planar object's name), ``alpha`` (how much of
  the mirror's own colour is drawn over the reflection, 0 = a perfect
  mirror), ``stencil`` (keep the reflection inside the mirror, Listing 7.2).
- ``[shadows]``: ``method = "planar"`` (eq 7.4: ``receiver``, ``light``,
  ``casters``, ``color``, ``alpha``, ``polygon_offset``, ``stencil``) or
  ``"map"`` (shadow mapping: ``light``, ``size``, ``pcf``, ``bias``).
- ``[skybox]``: ``map = "cubemap/"`` (a folder of six faces, Listing 8.2).

Object keys (``Material.features``):

- ``environment = "cubemap/"`` or ``{ map, space = "world" | "eye", amount }``
  or ``true`` (the skybox's map): a reflective surface (Listing 8.1).
- ``lattice = { repeat = [8, 8], size = [0.3, 0.3] }`` (Listing 8.3).
- ``solid_texture = { kind = "wood" | "marble" | "noise", s1, s2, seed, size, colors }`` (Listing 8.4).
- ``bump = { kind = "noise" | "normal_map" | "bumps", map, repeat, strength, scale, seed, radius }`` (section 8.4).
- ``displacement = { map = "height.png" | "noise", amount, repeat, scale, seed }`` (section 8.5).

Files (cube maps, normal and height maps) are read when the scene is
loaded, so a missing face or a bad image is one error line naming the
file before anything is drawn. Python scenes may put the plain-data classes
below (or the same tables as dicts) in ``extras`` / ``features``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal, Optional, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from ...errors import ImageError, ParameterError, SceneError
from .section import Resolve, Section, cwd_resolve as _cwd_resolve

Color = list[float]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


def _pair(name: str):
    def check(v):
        if len(v) != 2:
            raise ValueError(f"{name} needs 2 numbers [s, t], got {len(v)}")
        return v
    return check


def _rgb(v):
    if v is not None and len(v) != 3:
        raise ValueError(f"a colour needs 3 numbers, got {len(v)}")
    return v


# --- chapter 7 ---------------------------------------------------------------------------------

class MirrorSection(_Strict):
    object: str
    alpha: float = Field(0.25, ge=0, le=1)
    stencil: bool = True
    tolerance: float = Field(1e-4, gt=0, le=0.1)


class ShadowSection(_Strict):
    method: Literal["planar", "map"] = "planar"
    light: Union[int, str] = 0
    # planar (eq 7.4)
    receiver: Optional[str] = None
    plane: Optional[list[float]] = None  # (a, b, c, d) in world space; default: the receiver's own plane
    casters: Optional[list[str]] = None
    color: Color = [0.0, 0.0, 0.0]
    alpha: float = Field(0.5, ge=0, le=1)
    polygon_offset: Union[bool, list[float]] = True
    stencil: bool = True
    tolerance: float = Field(1e-4, gt=0, le=0.1)
    # shadow map
    size: int = Field(1024, ge=16, le=8192)
    pcf: int = Field(1, ge=0, le=4)
    bias: float = Field(0.002, ge=0, le=0.1)

    _c = field_validator("color")(_rgb)

    @field_validator("plane")
    @classmethod
    def _plane(cls, v):
        if v is not None and (len(v) != 4 or not any(v[:3])):
            raise ValueError("plane needs 4 numbers (a, b, c, d) of a·x + b·y + c·z + d = 0, (a, b, c) not zero")
        return v

    @field_validator("polygon_offset")
    @classmethod
    def _offset(cls, v):
        if isinstance(v, list) and len(v) != 2:
            raise ValueError("polygon_offset is true/false or [factor, units]")
        return v


# --- chapter 8 ---------------------------------------------------------------------------------

class SkyboxSection(_Strict):
    map: str


class EnvironmentSection(_Strict):
    map: Optional[str] = None
    space: Literal["world", "eye"] = "world"
    amount: float = Field(1.0, ge=0, le=1)


class LatticeSection(_Strict):
    repeat: list[float] = [8.0, 8.0]
    size: list[float] = [0.3, 0.3]

    _r = field_validator("repeat", "size")(_pair("this key"))


class SolidTextureSection(_Strict):
    kind: Literal["wood", "marble", "noise"] = "wood"
    s1: Optional[float] = Field(None, gt=0)
    s2: Optional[float] = Field(None, ge=0)
    seed: int = Field(0, ge=0)
    size: int = Field(64, ge=4)  # the upper bound is the GL's and TEXTURE3D_SIZE, checked at upload
    colors: Optional[list[Color]] = None

    @field_validator("colors")
    @classmethod
    def _colors(cls, v):
        if v is not None and (len(v) != 2 or any(len(c) != 3 for c in v)):
            raise ValueError("colors needs two RGB colours [[r, g, b], [r, g, b]]")
        return v


class BumpSection(_Strict):
    kind: Literal["noise", "normal_map", "bumps"] = "noise"
    map: Optional[str] = None
    repeat: list[float] = [1.0, 1.0]
    strength: float = Field(1.0, ge=0, le=100)
    scale: float = Field(8.0, gt=0, le=256)
    seed: int = Field(0, ge=0)
    radius: float = Field(0.4, gt=0, le=0.5)
    size: int = Field(128, ge=8, le=2048)

    _r = field_validator("repeat")(_pair("repeat"))


class DisplacementSection(_Strict):
    map: str = "noise"
    amount: float = Field(0.1, ge=-100, le=100)
    repeat: list[float] = [1.0, 1.0]
    scale: float = Field(4.0, gt=0, le=256)
    seed: int = Field(0, ge=0)
    size: int = Field(128, ge=8, le=4096)

    _r = field_validator("repeat")(_pair("repeat"))


# --- plain data the passes use ------------------------------------------------------------------

@dataclass
class Mirror:
    object: str
    alpha: float = 0.25
    stencil: bool = True
    tolerance: float = 1e-4


@dataclass
class Shadows:
    method: str = "planar"
    light: int | str = 0
    receiver: str | None = None
    plane: tuple[float, float, float, float] | None = None
    casters: list[str] | None = None
    color: tuple[float, float, float] = (0.0, 0.0, 0.0)
    alpha: float = 0.5
    polygon_offset: bool | tuple[float, float] = True
    stencil: bool = True
    tolerance: float = 1e-4
    size: int = 1024
    pcf: int = 1
    bias: float = 0.002


@dataclass
class Environment:
    cube: Any = None  # a CubeMap, or None for the skybox's
    space: str = "world"
    amount: float = 1.0


@dataclass
class Skybox:
    cube: Any


@dataclass
class Lattice:
    repeat: tuple[float, float] = (8.0, 8.0)
    size: tuple[float, float] = (0.3, 0.3)


# S1/S2 defaults per kind: the textures module's own defaults for wood and marble.
SOLID_DEFAULTS = {"wood": (1.0, 1.0), "marble": (0.35, 2.5), "noise": (1.0, 1.0)}


@dataclass
class SolidTexture:
    kind: str = "wood"
    s1: float | None = None
    s2: float | None = None
    seed: int = 0
    size: int = 64
    colors: tuple | None = None

    def __post_init__(self):
        d1, d2 = SOLID_DEFAULTS[self.kind]
        self.s1 = d1 if self.s1 is None else float(self.s1)
        self.s2 = d2 if self.s2 is None else float(self.s2)


@dataclass
class Bump:
    kind: str = "noise"
    texture: Any = None  # Texture2D: the normal map (normal_map) or the height field (noise)
    repeat: tuple[float, float] = (1.0, 1.0)
    strength: float = 1.0
    radius: float = 0.4
    scale: float = 8.0  # noise: lattice cells across the height field (slopes are per cell)


@dataclass
class Displacement:
    texture: Any  # Texture2D, height in the first channel, [0, 1]
    amount: float = 0.1
    repeat: tuple[float, float] = (1.0, 1.0)


# --- converting (and loading files) --------------------------------------------------------------

def _validated(model: type[BaseModel], value: Any, what: str) -> BaseModel:
    if isinstance(value, model):
        return value
    if isinstance(value, str) and model in (SkyboxSection, EnvironmentSection, DisplacementSection):
        value = {"map": value}
    if not isinstance(value, dict):
        raise SceneError(f"{what}: expected a table, got {type(value).__name__}")
    try:
        return model.model_validate(value)
    except ValidationError as exc:
        e = exc.errors()[0]
        loc = ".".join(str(p) for p in e["loc"])
        raise SceneError(f"{what}{'.' + loc if loc else ''}: {e['msg'].removeprefix('Value error, ')}") from None


def _cube(ref: Any, resolve: Resolve, what: str):
    from ...textures.cubemap import CubeMap, load_cubemap
    if isinstance(ref, CubeMap):
        return ref
    try:
        return load_cubemap(resolve(str(ref)))
    except ImageError as exc:
        raise ImageError(f"{what}: {exc}") from None


def _image_texture(ref: Any, resolve: Resolve, what: str):
    from ...textures.texture import Texture2D, load_texture
    if isinstance(ref, Texture2D):
        return ref
    if isinstance(ref, np.ndarray):
        return Texture2D(ref, filter="linear")
    path = resolve(str(ref))
    if not path.is_file():
        raise SceneError(f"{what}: no such image file {str(ref)!r}")
    try:
        return load_texture(path, filter="linear")
    except ImageError as exc:
        raise ImageError(f"{what}: {exc}") from None


def mirrors(value: Any, resolve: Resolve = _cwd_resolve) -> list[Mirror]:
    items = value if isinstance(value, list) else [value]
    out = []
    for i, v in enumerate(items):
        if isinstance(v, Mirror):
            out.append(v)
            continue
        s = _validated(MirrorSection, v, f"mirrors[{i}]")
        out.append(Mirror(s.object, s.alpha, s.stencil, s.tolerance))
    return out


def shadows(value: Any, resolve: Resolve = _cwd_resolve) -> Shadows:
    if isinstance(value, Shadows):
        return value
    s = _validated(ShadowSection, value, "shadows")
    if s.method == "planar" and not s.receiver:
        raise SceneError("shadows: method = \"planar\" needs receiver = the name of the plane the shadows fall on")
    offset = tuple(s.polygon_offset) if isinstance(s.polygon_offset, list) else s.polygon_offset
    return Shadows(s.method, s.light, s.receiver, tuple(s.plane) if s.plane else None, s.casters, tuple(s.color),
                   s.alpha, offset, s.stencil, s.tolerance, s.size, s.pcf, s.bias)


def skybox(value: Any, resolve: Resolve = _cwd_resolve) -> Skybox:
    if isinstance(value, Skybox):
        return value
    from ...textures.cubemap import CubeMap
    if isinstance(value, CubeMap):
        return Skybox(value)
    s = _validated(SkyboxSection, value, "skybox")
    return Skybox(_cube(s.map, resolve, "skybox.map"))


def environment(value: Any, resolve: Resolve = _cwd_resolve) -> Environment:
    if isinstance(value, Environment):
        return value
    from ...textures.cubemap import CubeMap
    if value is True:
        return Environment()
    if value is False or value is None:
        raise ParameterError("environment: false means no environment; leave the key out")
    if isinstance(value, CubeMap):
        return Environment(value)
    s = _validated(EnvironmentSection, value, "environment")
    return Environment(_cube(s.map, resolve, "environment.map") if s.map else None, s.space, s.amount)


def lattice(value: Any, resolve: Resolve = _cwd_resolve) -> Lattice:
    if isinstance(value, Lattice):
        return value
    s = _validated(LatticeSection, value, "lattice")
    return Lattice(tuple(s.repeat), tuple(s.size))


def solid_texture(value: Any, resolve: Resolve = _cwd_resolve) -> SolidTexture:
    if isinstance(value, SolidTexture):
        return value
    s = _validated(SolidTextureSection, value, "solid_texture")
    colors = tuple(tuple(c) for c in s.colors) if s.colors else None
    return SolidTexture(s.kind, s.s1, s.s2, s.seed, s.size, colors)


def bump(value: Any, resolve: Resolve = _cwd_resolve) -> Bump:
    if isinstance(value, Bump):
        return value
    from ...textures import Texture2D, noise_normal_map, noise_texture2d
    s = _validated(BumpSection, value, "bump")
    tex = None
    if s.map and s.kind != "normal_map":
        raise SceneError("bump.map: only kind = \"normal_map\" reads a map")
    if s.kind == "normal_map":
        if s.map:
            tex = _image_texture(s.map, resolve, "bump.map")
        else:  # Figure 8.6's rippled plane: a normal map of noise bumps
            tex = Texture2D(noise_normal_map(s.size, seed=s.seed, scale=s.scale, octaves=3,
                                             strength=max(s.strength, 1e-6) * s.size / s.scale / 4),
                            filter="mipmap", name="noise normal map")
    elif s.kind == "noise":
        tex = Texture2D(noise_texture2d(s.size, seed=s.seed, scale=s.scale, octaves=3, tileable=True),
                        filter="linear", name="bump noise")
    return Bump(s.kind, tex, tuple(s.repeat), s.strength, s.radius, s.scale)


def displacement(value: Any, resolve: Resolve = _cwd_resolve) -> Displacement:
    if isinstance(value, Displacement):
        return value
    from ...textures import Texture2D, noise_texture2d
    s = _validated(DisplacementSection, value, "displacement")
    if s.map == "noise":
        tex = Texture2D(noise_texture2d(s.size, seed=s.seed, scale=s.scale, octaves=3, tileable=True),
                        filter="linear", name="displacement noise")
    else:
        tex = _image_texture(s.map, resolve, "displacement.map")
    return Displacement(tex, s.amount, tuple(s.repeat))


def _named_meshes(scene) -> dict:
    named = {}
    for path, node in scene.walk():
        if node.mesh is not None:
            named.setdefault(node.name, node)
            named.setdefault(path, node)
    return named


def _find(named: dict, name: str, what: str):
    if name not in named:
        known = ", ".join(sorted(n for n in named if n)) or "none"
        raise SceneError(f"{what}: no object named {name!r} (objects: {known})")
    return named[name]


def check_mirrors(scene) -> None:
    """Each mirror names an object, and that object is planar."""
    from ...geometry.planes import object_plane
    named = _named_meshes(scene)
    for i, m in enumerate(scene.extras.get("mirrors", [])):
        node = _find(named, m.object, f"mirrors[{i}].object")
        try:
            object_plane(node.mesh, m.object, m.tolerance, "mirror")
        except SceneError as exc:
            raise SceneError(f"mirrors[{i}]: {exc}") from None


def check_shadows(scene) -> None:
    """The receiver and casters exist (a planar receiver is flat) and the light does."""
    from ...geometry.planes import object_plane
    sh = scene.extras.get("shadows")
    if sh is None:
        return
    named = _named_meshes(scene)
    if sh.method == "planar":
        node = _find(named, sh.receiver, "shadows.receiver")
        if sh.plane is None:  # the shadows are projected onto the receiver's own plane: it must be flat
            try:
                object_plane(node.mesh, sh.receiver, sh.tolerance, "shadow receiver")
            except SceneError as exc:
                raise SceneError(f"shadows.receiver: {exc}") from None
    for c in sh.casters or []:
        _find(named, c, "shadows.casters")
    if isinstance(sh.light, int) and not 0 <= sh.light < max(1, len(scene.lights)):
        raise SceneError(f"shadows.light: light {sh.light} does not exist (the scene has {len(scene.lights)})")
    if isinstance(sh.light, str) and sh.light not in [l.name for l in scene.lights]:
        raise SceneError(f"shadows.light: no light named {sh.light!r}")
    if not scene.lights:
        raise SceneError("shadows: the scene has no light to cast them")


def check_environment(scene) -> None:
    """``environment = true`` needs the scene's skybox."""
    env_needed = any(isinstance(n.material.features.get("environment"), Environment)
                     and n.material.features["environment"].cube is None for _, n in scene.walk())
    if env_needed and "skybox" not in scene.extras:
        raise SceneError("environment = true needs a [skybox] map (or give environment its own map)")


# --- the sections, as the scene file and the techniques know them ------------------------------

SKYBOX = Section("skybox", "scene", Union[str, SkyboxSection, None], convert=skybox,
                 doc="a cube map around the scene (section 8.1)")
SHADOWS = Section("shadows", "scene", Optional[ShadowSection], convert=shadows, check=check_shadows,
                  doc="projective shadows or a shadow map (section 7.3)")
MIRRORS = Section("mirrors", "scene", list[MirrorSection], default=[], convert=mirrors, check=check_mirrors,
                  doc="planar reflections (section 7.2)")
ENVIRONMENT = Section("environment", "object", Union[bool, str, EnvironmentSection, None], convert=environment,
                      check=check_environment, doc="a reflective surface (Listing 8.1)")
LATTICE = Section("lattice", "object", Optional[LatticeSection], convert=lattice, doc="Listing 8.3")
SOLID_TEXTURE = Section("solid_texture", "object", Optional[SolidTextureSection], convert=solid_texture,
                        doc="Listing 8.4")
BUMP = Section("bump", "object", Optional[BumpSection], convert=bump, needs_tangents=True, doc="section 8.4")
DISPLACEMENT = Section("displacement", "object", Optional[DisplacementSection], convert=displacement,
                       doc="section 8.5")


def resolve_light(scene_lights: list, which: int | str):
    """The light a shadow section names, by index or name."""
    if isinstance(which, str):
        for l in scene_lights:
            if l.name == which:
                return l
        raise ParameterError(f"shadows.light: no light named {which!r}")
    if not scene_lights:
        raise ParameterError("shadows: the scene has no light to cast them")
    if not 0 <= which < len(scene_lights):
        raise ParameterError(f"shadows.light: light {which} does not exist (the scene has {len(scene_lights)})")
    return scene_lights[which]

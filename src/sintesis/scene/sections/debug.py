"""``[debug]``: the teaching overlays (C13.7), as plain data; drawn by :mod:`sintesis.passes.debug`.

Any scene file may have one ``[debug]`` table; every key is optional and off by default:

- ``axes = true`` or a length: the world axes from the origin, X red, Y green, Z blue, labelled.
- ``frames = ["jib", "hook"]`` (object names or paths, ``true`` for every object) or
  ``{ objects = [...], length = 1.0, labels = false }``: each object's local frame — its
  origin and its X, Y, Z axes in world space, scale removed (unit axes × ``length``).
- ``normals = { objects = [...] | true, kind = "vertex" | "face", length = 0.2, color }``
  (or ``true``): normals as lines from each vertex (or face centre).
- ``view_volume = { view = "NAME" | "camera", eye, target, up, projection, fovy, near, far,
  height, left, right, bottom, top, aspect, color, fill, camera = true, labels = false }``
  (or a list of them): a camera's view volume — a frustum, or a box for ``ortho`` — drawn in
  the scene, seen from the scene's camera. ``view`` starts from a ``[[views]]`` entry of that
  name (``"camera"``: the scene's ``[camera]``); the other keys set or replace that camera's.
  ``aspect`` is the width/height of its base (default: that view's viewport, else the image's).
  ``camera`` also draws the eye, the line of sight to the target and the up vector;
  ``labels`` names them (eye, target, up, near, far, fovy or left/right/bottom/top).
  ``fill`` (0–1) shades the volume's faces with that opacity.
- ``lights = true`` or a size: a star at each point and spot light, the spot's direction and
  cone, an arrow along each directional light's rays.
- ``vectors = { object = "ball", point = [x, y, z], light = 0, eye, length = 1.0,
  show = ["N", "L", "R", "V"], labels = true }`` (or a list): the vectors of the Phong model
  (figure 5.2) at the object's vertex nearest ``point`` (in world space): N its normal, L to
  the light (−direction for a directional light), R = 2(N·L)N − L, V to ``eye`` (default: the
  scene camera's eye, or the first view's when the scene has ``[[views]]``).
- ``labels = [{ text = "N", at = [x, y, z], object, color = [0, 0, 0], size = 2, offset = [4, 4],
  halo = true }]``: text at a point (in world coordinates, or in the local coordinates of
  ``object``, so the label moves with it), in the built-in 5×7 font (:mod:`sintesis.textures.font`)
  scaled by ``size``, its lower-left corner ``offset`` pixels right of and above the point's
  pixel; ``halo`` outlines it (true: white or black, whichever contrasts; or a colour).
- ``views = ["outside"]``: draw the overlays only in these ``[[views]]`` (default: in every view).
- ``auto_labels = true``: label the axes X, Y, Z and the vectors N, L, R, V at their tips.
- ``label_size = 2``, ``width = 2.0`` (line width in pixels), ``on_top = true`` (drawn over the
  scene; false: hidden behind objects by the depth test).

Colours: axes and frames X (1, 0, 0), Y (0, 0.8, 0), Z (0, 0, 1); N magenta (0.85, 0, 0.85),
L gold (0.9, 0.7, 0), R cyan (0, 0.65, 0.9), V orange (1, 0.4, 0); normals magenta; lights
gold; view volumes dark grey (0.15, 0.15, 0.15). Colours are written as given (no sRGB encoding).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, StrictBool, ValidationError, field_validator

from ...errors import ParameterError, SceneError
from ...textures.font import missing
from .section import Resolve, Section, cwd_resolve

Color = list[float]
Vec3 = list[float]

AXIS_COLORS = ((1.0, 0.0, 0.0), (0.0, 0.8, 0.0), (0.0, 0.0, 1.0))
VECTOR_COLORS = {"N": (0.85, 0.0, 0.85), "L": (0.9, 0.7, 0.0), "R": (0.0, 0.65, 0.9), "V": (1.0, 0.4, 0.0)}
NORMAL_COLOR = VECTOR_COLORS["N"]
LIGHT_COLOR = (0.9, 0.7, 0.0)
VOLUME_COLOR = (0.15, 0.15, 0.15)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


def _n(n: int, what: str):
    def check(v):
        if v is not None and len(v) != n:
            raise ValueError(f"{what} needs {n} numbers, got {len(v)}")
        return v
    return check


def _colour(v):
    if v is not None and (len(v) != 3 or not all(0.0 <= x <= 1.0 for x in v)):
        raise ValueError("a colour needs 3 numbers in [0, 1]")
    return v


class FramesSection(_Strict):
    objects: Union[StrictBool, list[str]] = True  # object names or paths; true: every object
    length: float = Field(1.0, gt=0)  # length of each axis (the object's scale is removed)
    labels: StrictBool = False  # label the axes x, y, z


class NormalsSection(_Strict):
    objects: Union[StrictBool, list[str]] = True  # object names or paths; true: every object
    kind: Literal["vertex", "face"] = "vertex"  # from each vertex, or from each triangle's centre
    length: float = Field(0.2, gt=0)  # in world units
    color: Color = list(NORMAL_COLOR)  # RGB

    _c = field_validator("color")(_colour)


class ViewVolumeSection(_Strict):
    view: Optional[str] = None  # start from this [[views]] entry's camera ("camera": the scene's [camera])
    projection: Optional[Literal["perspective", "ortho"]] = None  # as [camera]; the keys below set or replace its
    eye: Optional[Vec3] = None
    target: Optional[Vec3] = None
    up: Optional[Vec3] = None
    fovy: Optional[float] = None  # full vertical angle, degrees
    near: Optional[float] = None
    far: Optional[float] = None
    height: Optional[float] = Field(None, gt=0)  # half-height of an ortho volume without left/right/bottom/top
    left: Optional[float] = None
    right: Optional[float] = None
    bottom: Optional[float] = None
    top: Optional[float] = None
    aspect: Optional[float] = Field(None, gt=0)  # width/height of its base; default: its view's, else the image's
    color: Color = list(VOLUME_COLOR)  # RGB of the edges (and of the faces, with fill)
    fill: float = Field(0.0, ge=0, le=1)  # opacity of the volume's faces; 0: edges only
    camera: StrictBool = True  # also the line of sight eye → target and the up vector
    labels: StrictBool = False  # name eye, target, up, near, far, fovy (or left, right, bottom, top)

    _v = field_validator("eye", "target", "up")(_n(3, "a point or vector"))
    _c = field_validator("color")(_colour)


class VectorsSection(_Strict):
    object: str  # the object's name or path
    point: Vec3  # world point: the vectors start at the object's vertex nearest it
    light: Union[int, str] = 0  # L points to this light (index or name)
    eye: Optional[Vec3] = None  # V points here; default: the scene camera's eye (the first view's)
    length: float = Field(1.0, gt=0)  # of each arrow, world units
    show: list[Literal["N", "L", "R", "V"]] = ["N", "L", "R", "V"]  # which vectors to draw
    labels: StrictBool = True  # label the tips N, L, R, V (with auto_labels)

    _v = field_validator("point", "eye")(_n(3, "a point"))


class LabelSection(_Strict):
    text: str = Field(min_length=1, max_length=80)  # printable ASCII and θ ° · × →
    at: Vec3  # the point it labels: world coordinates, or the object's own with ``object``
    object: Optional[str] = None  # ``at`` is in this object's local coordinates (it moves with the object)
    color: Color = [0.0, 0.0, 0.0]  # RGB
    size: int = Field(2, ge=1, le=8)  # each pixel of the 5×7 font becomes size × size pixels
    offset: list[float] = [4.0, 4.0]  # [right, up] pixels from the point to the text's lower-left corner
    halo: Union[StrictBool, Color] = True  # an outline: true (white or black, whichever contrasts) or a colour

    _v = field_validator("at")(_n(3, "a point"))
    _o = field_validator("offset")(_n(2, "offset [right, up] in pixels"))
    _c = field_validator("color")(_colour)

    @field_validator("text")
    @classmethod
    def _text(cls, v):
        bad = missing(v)
        if bad:
            raise ValueError(f"the built-in font has no {bad!r} (it has printable ASCII and θ ° · × →)")
        return v

    @field_validator("halo")
    @classmethod
    def _halo(cls, v):
        return v if isinstance(v, bool) else _colour(v)


class DebugSection(_Strict):
    axes: Union[StrictBool, float] = False  # the world axes: true (length 1) or a length; X red, Y green, Z blue
    frames: Union[StrictBool, list[str], FramesSection] = False  # local frames of these objects (true: all)
    normals: Union[StrictBool, NormalsSection] = False  # normals as lines (true: every object's vertex normals)
    view_volume: Union[ViewVolumeSection, list[ViewVolumeSection]] = []  # a camera's frustum or box, seen from outside
    lights: Union[StrictBool, float] = False  # light positions and directions: true or a gizmo size
    vectors: Union[VectorsSection, list[VectorsSection]] = []  # N, L, R, V at a surface point (figure 5.2)
    labels: list[LabelSection] = []  # text at 3D points
    auto_labels: StrictBool = True  # label the axes X, Y, Z and the vectors N, L, R, V
    label_size: int = Field(2, ge=1, le=8)  # the automatic labels' size
    width: float = Field(2.0, gt=0, le=16)  # line width, pixels
    on_top: StrictBool = True  # drawn over the scene; false: hidden behind objects
    views: Optional[list[str]] = None  # draw only in these [[views]] (by name); default: in every view

    @field_validator("axes", "lights", mode="before")
    @classmethod
    def _size_type(cls, v):
        if not isinstance(v, (bool, int, float)):
            raise ValueError("expected true, false or a length > 0")
        return v

    @field_validator("axes", "lights")
    @classmethod
    def _size(cls, v):
        if not isinstance(v, bool) and not v > 0:
            raise ValueError("expected true, false or a length > 0")
        return v


# --- the typed values the pass reads ----------------------------------------------------------

@dataclass
class Frames:
    objects: tuple[str, ...] | None = None  # None: every object
    length: float = 1.0
    labels: bool = False


@dataclass
class Normals:
    objects: tuple[str, ...] | None = None
    kind: str = "vertex"
    length: float = 0.2
    color: tuple[float, float, float] = NORMAL_COLOR


@dataclass
class ViewVolume:
    view: str | None = None
    camera_keys: dict[str, Any] = field(default_factory=dict)  # Camera fields set here (eye, fovy, …)
    aspect: float | None = None
    color: tuple[float, float, float] = VOLUME_COLOR
    fill: float = 0.0
    camera: bool = True
    labels: bool = False


@dataclass
class Vectors:
    object: str
    point: tuple[float, float, float]
    light: int | str = 0
    eye: tuple[float, float, float] | None = None
    length: float = 1.0
    show: tuple[str, ...] = ("N", "L", "R", "V")
    labels: bool = True


@dataclass
class Label:
    text: str
    at: tuple[float, float, float]
    color: tuple[float, float, float] = (0.0, 0.0, 0.0)
    size: int = 2
    offset: tuple[float, float] = (4.0, 4.0)
    halo: bool | tuple[float, float, float] = True
    object: str | None = None


@dataclass
class Debug:
    axes: float = 0.0  # 0: no axes
    frames: Frames | None = None
    normals: Normals | None = None
    view_volumes: list[ViewVolume] = field(default_factory=list)
    lights: float | bool = False  # True: a size from the scene's extent
    vectors: list[Vectors] = field(default_factory=list)
    labels: list[Label] = field(default_factory=list)
    auto_labels: bool = True
    label_size: int = 2
    width: float = 2.0
    on_top: bool = True
    views: tuple[str, ...] | None = None  # None: every view


_CAMERA_KEYS = ("projection", "eye", "target", "up", "fovy", "near", "far", "left", "right", "bottom", "top")


def _objects(v) -> tuple[str, ...] | None:
    return None if v is True else tuple(v or ())


def debug(value: Any, resolve: Resolve = cwd_resolve) -> Debug:
    """The ``[debug]`` table (or a dict from Python, or a :class:`Debug`) as a :class:`Debug`."""
    if isinstance(value, Debug):
        return value
    if isinstance(value, DebugSection):
        s = value
    elif isinstance(value, dict):
        try:
            s = DebugSection.model_validate(value)
        except ValidationError as exc:
            e = max(exc.errors(), key=lambda x: len(x["loc"]))
            loc = ".".join(str(p) for p in e["loc"] if not str(p).startswith(("list[", "bool", "float", "int",
                                                                               "str", "literal")) and
                           not str(p)[:1].isupper())
            msg = "unknown key" if e["type"] == "extra_forbidden" else e["msg"].removeprefix("Value error, ")
            raise SceneError(f"debug{'.' + loc if loc else ''}: {msg}") from None
    else:
        raise SceneError(f"debug: expected a table, got {type(value).__name__}")
    frames = None
    if s.frames is not False:
        if isinstance(s.frames, FramesSection):
            frames = Frames(_objects(s.frames.objects), s.frames.length, s.frames.labels)
        elif s.frames is True:
            frames = Frames()
        elif s.frames:
            frames = Frames(tuple(s.frames))
    normals = None
    if s.normals is True:
        normals = Normals()
    elif isinstance(s.normals, NormalsSection):
        n = s.normals
        normals = Normals(_objects(n.objects), n.kind, n.length, tuple(n.color))
    volumes = []
    for v in (s.view_volume if isinstance(s.view_volume, list) else [s.view_volume]):
        keys = {k: getattr(v, k) for k in _CAMERA_KEYS if getattr(v, k) is not None}
        for k in ("eye", "target", "up"):
            if k in keys:
                keys[k] = tuple(keys[k])
        if v.height is not None:
            keys["ortho_height"] = v.height
        volumes.append(ViewVolume(v.view, keys, v.aspect, tuple(v.color), v.fill, v.camera, v.labels))
    vectors = [Vectors(v.object, tuple(v.point), v.light, tuple(v.eye) if v.eye else None, v.length,
                       tuple(dict.fromkeys(v.show)), v.labels)
               for v in (s.vectors if isinstance(s.vectors, list) else [s.vectors])]
    labels = [Label(l.text, tuple(l.at), tuple(l.color), l.size, tuple(l.offset),
                    l.halo if isinstance(l.halo, bool) else tuple(l.halo), l.object) for l in s.labels]
    axes = (1.0 if s.axes else 0.0) if isinstance(s.axes, bool) else float(s.axes)
    lights = s.lights if isinstance(s.lights, bool) else float(s.lights)
    return Debug(axes, frames, normals, volumes, lights, vectors, labels, s.auto_labels, s.label_size, s.width,
                 s.on_top, tuple(s.views) if s.views is not None else None)


# --- checks that need the whole scene ----------------------------------------------------------

def _names(scene, meshes_only: bool) -> dict:
    named = {}
    for path, node in scene.walk():
        if node.mesh is not None or not meshes_only:
            if node.name:
                named.setdefault(node.name, node)
            named.setdefault(path, node)
    return named


def _find(named: dict, name: str, what: str) -> None:
    if name not in named:
        known = ", ".join(sorted(n for n in named if n and "/" not in n)) or "none"
        raise SceneError(f"{what}: no object named {name!r} (objects: {known})")


def view_camera(scene, name: str):
    """The camera of the ``[[views]]`` entry ``name`` (``"camera"``: the scene's own) and that view."""
    for v in scene.views:
        if v.name == name:
            return v.camera, v
    if name == "camera":
        return scene.camera, None
    views = ", ".join(repr(v.name) for v in scene.views if v.name) or "none"
    raise SceneError(f"debug.view_volume.view: no view named {name!r} (views: {views}; \"camera\" is the "
                     f"scene's [camera])")


def check_debug(scene) -> None:
    """Every object, view and light the section names exists; a view volume's camera is a valid one."""
    d = scene.extras.get("debug")
    if d is None:
        return
    d = debug(d)
    scene.extras["debug"] = d
    for name in d.views or ():
        if name not in [v.name for v in scene.views]:
            views = ", ".join(repr(v.name) for v in scene.views if v.name) or "none"
            raise SceneError(f"debug.views: no view named {name!r} (views: {views})")
    if d.frames is not None:
        named = _names(scene, meshes_only=False)
        for name in d.frames.objects or ():
            _find(named, name, "debug.frames")
    named = _names(scene, meshes_only=False)
    for i, l in enumerate(d.labels):
        if l.object is not None:
            _find(named, l.object, f"debug.labels[{i}].object")
    meshes = _names(scene, meshes_only=True)
    if d.normals is not None:
        for name in d.normals.objects or ():
            _find(meshes, name, "debug.normals.objects")
    for i, v in enumerate(d.vectors):
        where = "debug.vectors" if len(d.vectors) == 1 else f"debug.vectors[{i}]"
        _find(meshes, v.object, f"{where}.object")
        if isinstance(v.light, str) and v.light not in [l.name for l in scene.lights]:
            raise SceneError(f"{where}.light: no light named {v.light!r}")
        if isinstance(v.light, int) and not 0 <= v.light < len(scene.lights):
            raise SceneError(f"{where}.light: light {v.light} does not exist (the scene has {len(scene.lights)})")
    for i, v in enumerate(d.view_volumes):
        try:
            volume_camera(scene, v)
        except ParameterError as exc:
            where = "debug.view_volume" if len(d.view_volumes) == 1 else f"debug.view_volume[{i}]"
            raise SceneError(f"{where}: {exc}") from None


def volume_camera(scene, v: ViewVolume):
    """The camera whose view volume ``v`` draws (its view's camera with ``v``'s keys set), and its view."""
    from ..camera import Camera
    base, view = view_camera(scene, v.view) if v.view is not None else (Camera(), None)
    if v.view is None and not any(k in v.camera_keys for k in ("eye", "target")):
        base = scene.camera
    return base.with_(**v.camera_keys), view


DEBUG = Section("debug", "scene", Optional[DebugSection], convert=debug, check=check_debug,
                doc="teaching overlays: axes, frames, normals, view volumes, lights, N/L/R/V, labels (C13.7)")

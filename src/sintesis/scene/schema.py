"""The scene-file schema (TOML), validated with pydantic.

Unknown keys are errors (a misspelt key is never silently ignored). Numbers
that may change at render time accept an expression string instead
(``rotate = ["crane.turn", 0, 1, 0]``). Angles are degrees.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, create_model, field_validator

from .sections import SECTIONS

Number = Union[float, str]  # a number or an expression
Vec3 = list[float]
Color = list[float]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


def _fixed(n: int | tuple[int, ...], name: str):
    sizes = (n,) if isinstance(n, int) else n

    def check(v):
        if v is not None and len(v) not in sizes:
            raise ValueError(f"{name} needs {' or '.join(map(str, sizes))} numbers, got {len(v)}")
        return v
    return check


class RenderSection(_Strict):
    size: list[int] = [800, 600]
    background: Color = [1.0, 1.0, 1.0]
    depth_test: bool = True
    samples: int = Field(0, ge=0, le=32)
    post: list[Union[str, dict[str, Any]]] = []
    output: Literal["linear", "srgb"] = "linear"
    transparency: Literal["sorted", "weighted"] = "sorted"  # weighted: order-independent (passes/oit.py)
    default_light: bool = Field(True, description="a scene with no [[lights]] is drawn with one white directional "
                                                  "light from above, left of and behind the camera; false: no light "
                                                  "at all (lit materials draw black)")

    @field_validator("size")
    @classmethod
    def _size(cls, v):
        if len(v) != 2 or not all(1 <= x <= 16384 for x in v):
            raise ValueError("size must be [width, height], each 1..16384")
        return v

    _bg = field_validator("background")(_fixed((3, 4), "background"))


class CameraSection(_Strict):
    projection: Literal["perspective", "ortho"] = "perspective"
    eye: Vec3 = [4.0, 3.0, 5.0]
    target: Vec3 = [0.0, 0.0, 0.0]
    up: Vec3 = [0.0, 1.0, 0.0]
    fovy: float = 45.0
    near: float = 0.1
    far: float = 100.0
    left: Optional[float] = None
    right: Optional[float] = None
    bottom: Optional[float] = None
    top: Optional[float] = None
    height: float = Field(1.0, gt=0, description="half-height of an ortho view without explicit bounds")
    fit: bool = False

    _v = field_validator("eye", "target", "up")(_fixed(3, "a point or vector"))


class ViewSection(_Strict):
    name: str = ""
    viewport: list[float] = [0.0, 0.0, 1.0, 1.0]
    camera: CameraSection = CameraSection()
    _vp = field_validator("viewport")(_fixed(4, "viewport [x, y, width, height] in fractions of the image"))


class LightSection(_Strict):
    name: str = ""
    type: Literal["directional", "point", "spot"] = "directional"  # "positional" (the book's word) is read as "point"
    position: list[Number] = [0.0, 10.0, 10.0]  # numbers or expressions (animated lights, C12.1)
    direction: list[Number] = [0.0, -1.0, -1.0]
    La: Color = [0.2, 0.2, 0.2]
    Ld: Color = [1.0, 1.0, 1.0]
    Ls: Color = [1.0, 1.0, 1.0]
    attenuation: list[float] = [1.0, 0.0, 0.0]
    cutoff: float = 30.0
    exponent: float = 0.0

    _v = field_validator("position", "direction", "La", "Ld", "Ls", "attenuation")(_fixed(3, "this key"))

    @field_validator("type", mode="before")
    @classmethod
    def _type(cls, v):
        from .light import LIGHT_ALIASES
        return LIGHT_ALIASES.get(v, v) if isinstance(v, str) else v

    @field_validator("attenuation")
    @classmethod
    def _att(cls, v):
        if any(x < 0 for x in v):
            raise ValueError("attenuation (a, b, c) must not be negative")
        return v

    @field_validator("cutoff")
    @classmethod
    def _cut(cls, v):
        if not 0 <= v <= 90:
            raise ValueError("cutoff must be in [0, 90] degrees")
        return v


class MaterialSection(_Strict):
    base: Optional[str] = None  # start from a Table 5.1 material
    color: Optional[Color] = None
    ka: Optional[Color] = None
    kd: Optional[Color] = None
    ks: Optional[Color] = None
    shininess: Optional[float] = Field(None, ge=0, le=10000)
    alpha: Optional[float] = Field(None, ge=0, le=1)
    shading: Optional[Literal["unlit", "flat", "gouraud", "phong"]] = None

    _c = field_validator("color", "ka", "kd", "ks")(_fixed(3, "a colour"))


class TextureSection(_Strict):
    file: str
    unit: Optional[int] = Field(None, ge=0, le=31)
    wrap: Union[Literal["repeat", "clamp", "mirror"], list[Literal["repeat", "clamp", "mirror"]]] = "repeat"
    filter: Literal["nearest", "linear", "mipmap"] = "mipmap"
    width: Optional[int] = Field(None, ge=1)
    height: Optional[int] = Field(None, ge=1)
    scale: list[float] = [1.0, 1.0]
    mode: Literal["modulate", "replace", "decal"] = "modulate"


class _ObjectBase(_Strict):
    name: str = ""
    mesh: Union[str, dict[str, Any], None] = None
    color: Color = Field(default_factory=lambda: [1.0, 1.0, 1.0])  # a factory: no deep copy per object
    material: Union[str, MaterialSection, None] = None
    shading: Optional[Literal["unlit", "flat", "gouraud", "phong"]] = None
    alpha: Optional[Union[Annotated[float, Field(ge=0, le=1)], str]] = None  # or an expression (fades, C12.1)
    blend: Literal["alpha", "additive"] = "alpha"
    double_sided: bool = False
    vertex_colors: bool = True
    normals: Literal["auto", "smooth", "flat", "file"] = "auto"
    crease_angle: float = Field(60.0, ge=0, le=180)  # normals = "smooth": edges sharper than this stay sharp
    wireframe: Union[bool, Color] = False
    texture: Union[str, TextureSection, list[Union[str, TextureSection]], None] = None
    texcoords: Optional[Literal["mesh", "planar", "spherical", "cylindrical"]] = None
    transform: list[dict[str, Any]] = Field(default_factory=list)
    children: list["ObjectSection"] = Field(default_factory=list)  # ObjectSection: this class with the technique keys added below
    visible: Union[bool, str] = True
    pickable: bool = True
    program: Optional[str] = None  # a [programs.NAME] of the scene, or "book:listing-5.2"

    _c = field_validator("color")(_fixed(3, "color"))

    @field_validator("wireframe")
    @classmethod
    def _wire(cls, v):
        if isinstance(v, list) and len(v) != 3:
            raise ValueError("wireframe is true/false or an RGB colour")
        return v

    @field_validator("transform")
    @classmethod
    def _ops(cls, v):
        global _OPS
        if _OPS is None:
            from .node import OPS as _OPS  # imported once, not once an object
        OPS = _OPS
        for i, op in enumerate(v):
            if len(op) != 1:
                raise ValueError(f"transform[{i}] must be a table with exactly one of {', '.join(OPS)}")
            (k,) = op
            if k not in OPS:
                raise ValueError(f"transform[{i}]: unknown operation {k!r} (expected one of {', '.join(OPS)})")
        return v


_OPS: tuple[str, ...] | None = None


def _section_fields(place: str) -> dict[str, Any]:
    """One schema field per technique section (:data:`sintesis.scene.sections.SECTIONS`)."""
    fields = {}
    for sec in SECTIONS:
        if sec.place == place:
            default = sec.default
            fields[sec.key] = (sec.schema, Field(default=default) if not isinstance(default, list)
                               else Field(default_factory=list))
    return fields


# Object keys that belong to techniques (``lattice``, ``bump``, ``animate``, …) come from their sections.
ObjectSection = create_model("ObjectSection", __base__=_ObjectBase, **_section_fields("object"))
ObjectSection.model_rebuild(_types_namespace={"ObjectSection": ObjectSection})

# Top-level sections that belong to techniques (``mirrors``, ``shadows``, ``particles``, …): the
# loader converts each non-empty one into ``Scene.extras``.
EXTRA_SECTIONS: tuple[str, ...] = tuple(sec.key for sec in SECTIONS if sec.place == "scene")
OBJECT_FEATURES: tuple[str, ...] = tuple(sec.key for sec in SECTIONS if sec.place == "object")


class ProgramSection(_Strict):
    """``[programs.NAME]``: a reader's GLSL program (files relative to the scene) and its uniforms."""

    vertex: Optional[str] = None
    fragment: Optional[str] = None
    geometry: Optional[str] = None
    uniforms: dict[str, Any] = {}


class _SceneFileBase(_Strict):
    render: RenderSection = RenderSection()
    camera: CameraSection = CameraSection()
    params: dict[str, Any] = {}
    views: list[ViewSection] = []
    lights: list[LightSection] = []
    materials: dict[str, MaterialSection] = {}
    objects: list[ObjectSection] = []
    menu: list[dict[str, Any]] = []
    programs: dict[str, ProgramSection] = {}  # the reader's own shaders; objects name them (program = "NAME")


SceneFile = create_model("SceneFile", __base__=_SceneFileBase, **_section_fields("scene"))

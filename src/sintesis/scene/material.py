"""Materials (chapter 5): the Phong coefficients, alpha, and how the surface is shaded.

``shading`` picks the program: ``"unlit"`` (flat colour, chapters 1–4),
``"flat"`` (face normals), ``"gouraud"`` (Listing 5.2, lighting per vertex) or
``"phong"`` (Listing 5.3, per fragment).

A ``Material(...)`` means what a scene file's ``material = { ... }`` table
means: Phong shading unless ``shading`` says otherwise, ``kd`` defaulting to
``color`` and ``ka`` to 0.2·``color``. (A scene-file object with only a
``color`` and no ``material`` is drawn unlit: in Python that is
``Material(color=..., shading="unlit")``.) ``Material()`` is a light grey
(:data:`DEFAULT_COLOR`), lit, so it shows against the white background.
Colours are 3 numbers in [0, 1], one number (a grey), or a CSS/Matplotlib
colour name (``"red"``, ``"#ff8000"``, ``"tab:blue"`` when Matplotlib is
installed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any

import numpy as np

from ..errors import ParameterError
from .arguments import checked_init
from .revision import Tracked, TrackedDict, TrackedList, advance
from .sections import OBJECT_SECTIONS, convert_features

SHADINGS = ("unlit", "flat", "gouraud", "phong")

# Table 5.1 as the book prints it. Its shininess column is a fraction of 128
# (the classic OpenGL material table, see Errata): the exponent is α·128.
_TABLE_5_1 = {
    #             ka                  kd                  ks                  α
    "emerald":   ((0.022, 0.17, 0.02), (0.08, 0.61, 0.08), (0.63, 0.73, 0.63), 0.6),
    "jade":      ((0.14, 0.22, 0.16), (0.54, 0.89, 0.63), (0.32, 0.32, 0.32), 0.10),
    "obsidian":  ((0.05, 0.05, 0.07), (0.18, 0.17, 0.23), (0.33, 0.33, 0.35), 0.30),
    "pearl":     ((0.25, 0.21, 0.21), (1.0, 0.83, 0.83), (0.30, 0.30, 0.30), 0.09),
    "ruby":      ((0.18, 0.01, 0.01), (0.61, 0.04, 0.04), (0.73, 0.63, 0.63), 0.60),
    "turquoise": ((0.10, 0.19, 0.17), (0.39, 0.74, 0.69), (0.29, 0.31, 0.31), 0.10),
    "bronze":    ((0.21, 0.13, 0.05), (0.71, 0.43, 0.18), (0.39, 0.27, 0.17), 0.20),
    "copper":    ((0.19, 0.07, 0.02), (0.71, 0.27, 0.08), (0.26, 0.14, 0.09), 0.10),
    "gold":      ((0.25, 0.20, 0.07), (0.75, 0.61, 0.23), (0.63, 0.56, 0.37), 0.40),
    "silver":    ((0.20, 0.20, 0.20), (0.51, 0.51, 0.51), (0.51, 0.51, 0.51), 0.40),
    "plastic":   ((0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.70, 0.70, 0.70), 0.25),
    "rubber":    ((0.05, 0.05, 0.05), (0.50, 0.50, 0.50), (0.70, 0.70, 0.70), 0.08),
}
# The book's Spanish names are accepted too.
_ALIASES = {"esmeralda": "emerald", "obsidiana": "obsidian", "perla": "pearl", "rubi": "ruby", "rubí": "ruby",
            "turquesa": "turquoise", "bronce": "bronze", "cobre": "copper", "oro": "gold", "plata": "silver",
            "plastico": "plastic", "plástico": "plastic", "goma": "rubber"}


DEFAULT_COLOR = (0.8, 0.8, 0.8)  # Material()'s colour: a light grey, lit (not the white background)


def color_name(text: str, what: str = "color") -> tuple[float, float, float]:
    """A CSS colour name or ``#rrggbb`` as RGB in [0, 1] (Matplotlib's names too when it is installed)."""
    try:
        import matplotlib.colors as mcolors
    except ImportError:
        mcolors = None
    if mcolors is not None:
        try:
            return tuple(float(c) for c in mcolors.to_rgb(text))
        except ValueError:
            pass
    from PIL import ImageColor
    try:
        rgb = ImageColor.getrgb(text)
    except ValueError:
        raise ParameterError(f"{what}: unknown colour name {text!r}; expected a CSS colour name such as 'red', "
                             f"'#ff8000' or 3 numbers in [0, 1]") from None
    return tuple(c / 255.0 for c in rgb[:3])


_finite = math.isfinite


def _rgb(v, name: str) -> tuple[float, float, float]:
    if type(v) is tuple and len(v) == 3:  # already checked (a material's own values): kept as it is
        x, y, z = v
        if type(x) is float and type(y) is float and type(z) is float and _finite(x) and _finite(y) and _finite(z):
            return v
    if isinstance(v, str):
        return color_name(v, name)
    t = type(v)
    if (t is tuple or t is list) and 3 <= len(v) <= 4:  # the common case, without numpy
        for c in v:
            tc = type(c)
            if tc is not float and tc is not int or not math.isfinite(c):
                break
        else:
            return (float(v[0]), float(v[1]), float(v[2]))
    try:
        a = np.asarray(v, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        a = np.empty(0)
    if a.size == 1:
        a = np.repeat(a, 3)
    if a.size not in (3, 4) or not np.all(np.isfinite(a)):
        raise ParameterError(f"{name}: expected an RGB colour of 3 numbers (or a colour name), got {v!r}")
    return tuple(float(x) for x in a[:3])


@checked_init
@dataclass
class Material(Tracked):
    """How a surface is shaded: the same keys, and the same meaning, as a scene file's ``material`` table.

    Phong terms follow eq 5.1–5.7: ambient ka·La, diffuse kd·Ld·(N·L),
    specular ks·Ls·(R·V)^shininess. ``shading`` is ``"phong"`` by default, as in
    a scene file's material table; ``"unlit"`` draws ``color`` as it is.

    Parameters
    ----------
    color : the surface colour: the unlit colour, and the default ``kd`` (and 0.2× it the default ``ka``).
        3 numbers in [0, 1], one number (a grey) or a colour name (``"red"``, ``"#ff8000"``).
    shading : ``"unlit"``, ``"flat"``, ``"gouraud"`` or ``"phong"`` (the default).
    ka, kd, ks : the ambient, diffuse and specular coefficients (RGB).
    shininess : the specular exponent α.
    alpha : opacity in [0, 1] (chapter 7).
    textures : :class:`~sintesis.textures.Texture2D` objects, numpy arrays, Pillow images or image paths
        (chapter 6).
    features : technique options by scene-file key (``{"lattice": {"repeat": [8, 8]}}``).
    """

    color: tuple[float, float, float] = DEFAULT_COLOR
    shading: str = "phong"
    ka: tuple[float, float, float] | None = None
    kd: tuple[float, float, float] | None = None
    ks: tuple[float, float, float] = (0.0, 0.0, 0.0)
    shininess: float = 32.0
    alpha: float = 1.0
    blend: str = "alpha"
    double_sided: bool = False
    vertex_colors: bool = True
    wireframe: tuple[float, float, float] | None = None  # overlay colour (figure 2.2)
    textures: list[Any] = field(default_factory=list)  # texture bindings (chapter 6)
    features: dict[str, Any] = field(default_factory=dict)  # technique options (chapters 7, 8, 12)
    name: str = ""

    def __post_init__(self):
        # The checked values are written straight into the instance, with one revision step for them all
        # (assigning each would advance it once a field: thousands of materials in a scene file).
        d = self.__dict__
        if d["shading"] not in SHADINGS:
            raise ParameterError(f"shading {d['shading']!r}: expected one of {', '.join(SHADINGS)}")
        for k in ("alpha", "shininess"):
            v = d[k]
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise ParameterError(f"material {k}: expected a number, got {v!r}")
        d["color"] = color = _rgb(d["color"], "color")
        d["ka"] = _rgb(d["ka"], "ka") if d["ka"] is not None else tuple([0.2 * c for c in color])
        d["kd"] = _rgb(d["kd"], "kd") if d["kd"] is not None else color
        d["ks"] = _rgb(d["ks"], "ks")
        advance()
        if not 0.0 <= d["alpha"] <= 1.0:
            raise ParameterError(f"alpha must be in [0, 1], got {d['alpha']}")
        if not 0.0 <= d["shininess"] <= 1e4:
            raise ParameterError(f"shininess must be in [0, 10000], got {d['shininess']}")
        if d["wireframe"] is not None:
            d["wireframe"] = _rgb(d["wireframe"], "wireframe")

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "textures":
            value = as_textures(value)
        elif name == "features":
            # A technique's value is converted once, here (a dict from Python becomes the typed value a
            # scene file gives): a draw never converts, and a noise map is made once, not every frame.
            value = Features(convert_features(value))
        super().__setattr__(name, value)

    @property
    def transparent(self) -> bool:
        """Whether ``alpha`` < 1 (drawn after the opaque objects, chapter 7)."""
        return self.alpha < 1.0

    @property
    def lit(self) -> bool:
        """Whether the lights shade it (every shading but ``"unlit"``)."""
        return self.shading != "unlit"

    def with_(self, **changes: Any) -> "Material":
        """A copy with some fields changed: ``ruby.with_(alpha=0.5)`` (the copy is checked as a new one).

        As in a scene file's material table, a new ``color`` also sets ``kd`` and ``ka``
        (0.2·``color``) unless they are given too.
        """
        if not _FIELDS.issuperset(changes):
            unknown = set(changes) - _FIELDS
            raise ParameterError(f"Material.with_: unknown field {sorted(unknown)[0]!r}; expected one of "
                                 f"{', '.join(f for f in self.__dataclass_fields__)}")
        if "color" in changes:
            c = _rgb(changes["color"], "color")
            changes.setdefault("kd", c)
            if "ka" not in changes:
                changes["ka"] = tuple([0.2 * x for x in c])
        if type(self) is not Material:
            return replace(self, **changes)
        new = self._copy()
        d = new.__dict__
        for k, v in changes.items():
            if k in _CONVERTED:
                setattr(new, k, v)  # converted on assignment (Material.__setattr__)
            else:
                d[k] = v  # checked by __post_init__, which advances the revision
        new.__post_init__()
        return new

    def _copy(self) -> "Material":
        """An equal material with its own ``textures`` list and ``features`` dict, made without checking
        the values again (they were checked when this one was made): what the scene loader gives each of
        the objects that share a material description."""
        new = object.__new__(type(self))
        d = new.__dict__
        d.update(self.__dict__)
        d["textures"] = TrackedList(self.textures)
        d["features"] = Features(self.features)
        advance()  # a new material, as creating one always advances the revision
        return new

    @classmethod
    def named(cls, name: str, **overrides) -> "Material":
        """One of the 12 materials of Table 5.1, shininess = α·128 (Errata)."""
        key = _ALIASES.get(name.lower(), name.lower())
        if key not in _TABLE_5_1:
            raise ParameterError(f"unknown material {name!r}: expected one of {', '.join(MATERIAL_NAMES)}")
        if not overrides and cls is Material:  # made and checked once; each call gets its own copy
            if key not in _NAMED:
                _NAMED[key] = cls(**_table_values(key))
            return _NAMED[key]._copy()
        values = _table_values(key)
        values.update(overrides)
        return cls(**values)


def _table_values(key: str) -> dict[str, Any]:
    ka, kd, ks, frac = _TABLE_5_1[key]
    return dict(color=kd, ka=ka, kd=kd, ks=ks, shininess=frac * 128.0, shading="phong", name=key)


_NAMED: dict[str, Material] = {}
_FIELDS = frozenset(f.name for f in fields(Material))
_CONVERTED = frozenset({"textures", "features"})  # fields Material.__setattr__ converts


MATERIAL_NAMES = tuple(_TABLE_5_1)


def as_textures(value: Any) -> list[Any]:
    """``Material.textures`` as stored: a list of :class:`~sintesis.textures.Texture2D` or binding specs.

    One texture or a list; each a Texture2D, a scene file's binding spec (a dict), a numpy image
    array ((H, W[, C]) uint8 or float in [0, 1], first row at the top), a Pillow image, or an image
    file's path (read once, here).
    """
    from pathlib import Path
    from ..textures.texture import Texture2D, load_texture
    if value is None:
        return []
    items = [value] if not isinstance(value, (list, tuple)) else list(value)
    out = []
    for i, t in enumerate(items):
        if isinstance(t, (Texture2D, dict)):
            out.append(t)
        elif isinstance(t, (str, Path)):
            out.append(load_texture(t))
        elif isinstance(t, np.ndarray) or hasattr(t, "__array_interface__") or hasattr(t, "__array__"):
            out.append(Texture2D(np.asarray(t), name=f"textures[{i}]"))
        else:
            raise ParameterError(f"material textures[{i}]: expected a Texture2D, a numpy image, a Pillow image or "
                                 f"an image path, got a {type(t).__name__}")
    return out


class Features(TrackedDict):
    """``Material.features``: a technique's value set by key is converted like the whole dict."""

    __slots__ = ()

    def __setitem__(self, key: str, value: Any) -> None:
        if key in OBJECT_SECTIONS:
            value = convert_features({key: value})[key]
        super().__setitem__(key, value)

    def update(self, *args, **kwargs) -> None:
        super().update(convert_features(dict(*args, **kwargs)))


def is_material_name(name: str) -> bool:
    """Whether ``name`` is one of Table 5.1's materials (English or the book's Spanish names)."""
    return _ALIASES.get(name.lower(), name.lower()) in _TABLE_5_1

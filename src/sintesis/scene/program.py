"""The reader's own GLSL programs (plain data, no GL): files or strings, their uniforms, the built-in names.

A :class:`Program` is what ``[programs.NAME]`` in a scene file, or
``sintesis.Program(vertex=..., fragment=...)`` in Python, describes: the
stages' GLSL (files, or source strings), and values for the program's own
uniforms — numbers, lists, expressions over ``[params]`` and ``time`` (like
transforms), images for samplers. An object drawn with it (``program =
"NAME"``, or ``Node(program=...)``) is drawn through the renderer's one
program-composition path; sintesis fills every uniform and attribute whose
name it knows (:data:`BUILTIN_UNIFORMS`, :data:`ATTRIBUTES`) — the book's
names among them, so the listings run as printed.

Everything that can be checked without a GPU is checked here, when the
program is made: files exist, includes resolve (beside the file or in
sintesis's shader folder), sizes are within ``GLSL_BYTES``, a value is given
only to a uniform the program declares and has that uniform's type, a
vertex input is one sintesis feeds. Compile and link errors come at the first
draw, one ``file:line`` line each.
"""

from __future__ import annotations

from dataclasses import InitVar, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Mapping

import numpy as np

from ..errors import SceneError, ShaderError, SintesisError
from ..glsl import SHADER_DIR, Source, declarations, preprocess, preprocess_text
from .revision import Tracked

if TYPE_CHECKING:
    from ..geometry.mesh import Mesh

BOOK_DIR = SHADER_DIR / "book"
BOOK_PREFIX = "book:"
STAGE_KEYS = ("vertex", "fragment", "geometry")
SUFFIXES = {"vertex": "vert", "fragment": "frag", "geometry": "geom"}

#: Vertex inputs sintesis feeds, by name → the mesh attribute (the book's names beside sintesis's).
ATTRIBUTES: dict[str, str] = {
    "in_position": "position", "posicion": "position", "position": "position",
    "in_normal": "normal", "vNormal": "normal",
    "in_texcoord": "texcoord", "coordTextura": "texcoord", "texcoord": "texcoord",
    "in_color": "color", "color": "color", "in_tangent": "tangent",
}

#: Uniforms sintesis fills every draw when a program declares them: name → (GLSL types, meaning).
BUILTIN_UNIFORMS: dict[str, tuple[tuple[str, ...], str]] = {
    "model": (("mat4",), "model matrix: object → world"),
    "transf": (("mat4",), "the model matrix under Listing 5.2's name"),
    "M": (("mat4",), "the model matrix under Listing 3.1's name"),
    "view": (("mat4",), "view matrix: world → eye (the camera looks down −Z)"),
    "camera": (("mat4",), "the view matrix under Listing 5.2's name"),
    "projection": (("mat4",), "projection matrix: eye → clip (NDC depth −1..1)"),
    "model_view": (("mat4",), "view · model"),
    "normal_matrix": (("mat3",), "normal matrix of view · model (eye-space normals, Listing 3.1's rule)"),
    "normal": (("mat3",), "the eye-space normal matrix under Listing 5.2's name"),
    "N": (("mat3",), "normal matrix of the model matrix alone (world-space normals, Listing 3.1)"),
    "ka": (("vec3", "vec4"), "the material's ambient reflectance (vec4: w = 1)"),
    "kd": (("vec3", "vec4"), "diffuse reflectance (vec4: w = 1)"),
    "ks": (("vec3", "vec4"), "specular reflectance (vec4: w = 1)"),
    "Ka": (("vec3", "vec4"), "ka under the book's name"),
    "Kd": (("vec3", "vec4"), "kd under the book's name"),
    "Ks": (("vec3", "vec4"), "ks under the book's name"),
    "shininess": (("float",), "the specular exponent (Table 5.1's value × 128)"),
    "alfa": (("float",), "the specular exponent under Listing 5.1's name"),
    "alpha": (("float",), "the material's opacity"),
    "color": (("vec3", "vec4"), "the material's colour (vec4: a = alpha)"),
    "Lp": (("vec3", "vec4"), "the first light's position in eye space, w = 1 (a directional light: "
                             "the direction towards it, w = 0)"),
    "La": (("vec3", "vec4"), "the first light's ambient colour (vec4: w = 1)"),
    "Ld": (("vec3", "vec4"), "its diffuse colour"),
    "Ls": (("vec3", "vec4"), "its specular colour"),
    "material": (("Material",), "the material as the struct of common/phong.glsl (ka, kd, ks, shininess), "
                                "which its phong() function reads"),
    "orthographic": (("bool",), "the camera is parallel (common/phong.glsl's view_vector)"),
    "light_count": (("int",), "the number of lights (all of them: the Lights block of common/lights.glsl)"),
    "time": (("float",), "the frame's time in seconds"),
    "tiempo": (("float",), "the time under the book's name"),
    "resolution": (("vec2",), "the viewport's size in pixels"),
}

_SCALARS = {"float": 1, "int": 1, "uint": 1, "bool": 1, "double": 1}
_VECTORS = {f"{p}vec{n}": n for p in ("", "i", "u", "b", "d") for n in (2, 3, 4)}
_MATRICES = {f"mat{n}": n * n for n in (2, 3, 4)}


def _components(glsl_type: str) -> int | None:
    return _SCALARS.get(glsl_type) or _VECTORS.get(glsl_type) or _MATRICES.get(glsl_type)


def book_program_names() -> list[str]:
    """``book:`` programs shipped under ``shaders/book/``: those with a vertex and a fragment stage."""
    if not BOOK_DIR.is_dir():
        return []
    return sorted(p.name[:-len(".vert.glsl")] for p in BOOK_DIR.glob("*.vert.glsl")
                  if (BOOK_DIR / p.name.replace(".vert.glsl", ".frag.glsl")).is_file())


@dataclass(eq=False)
class Program(Tracked):
    """A reader's GLSL program.

    Parameters
    ----------
    vertex, fragment, geometry : a file (``str`` path or :class:`~pathlib.Path`), or GLSL source
        text (a string with a newline or a ``;``). ``#version`` may be left out; ``#include``
        finds files beside the file (or in ``folder`` for strings) and sintesis's shared GLSL.
    uniforms : values for the program's own uniforms: numbers, lists, expression strings over the
        scene's ``[params]`` and ``time``, images (a file, an array or a
        :class:`~sintesis.textures.Texture2D`) for samplers.
    name : for messages. ``folder`` : where includes and files named by strings resolve.
    resolve : how a file name becomes a path (the scene loader's keeps files in the scene's folder).
    """

    vertex: Any = None
    fragment: Any = None
    geometry: Any = None
    uniforms: dict[str, Any] = field(default_factory=dict)
    name: str = ""
    folder: Path | None = None
    resolve: InitVar[Callable[[str], Path] | None] = None

    def __post_init__(self, resolve=None):
        resolve = resolve or _default_resolve(self.folder)
        self.sources: dict[str, Source] = {}
        self.paths: dict[str, Path | None] = {}
        for stage in STAGE_KEYS:
            spec = getattr(self, stage)
            if spec is None:
                continue
            self.sources[stage], self.paths[stage] = _stage_source(spec, stage, self.label, resolve, self.folder)
        self._resolve = resolve
        for stage in ("vertex", "fragment"):
            if stage not in self.sources:
                raise SceneError(f"{self.label}: needs a {stage} shader ({stage} = \"file.{SUFFIXES[stage]}\")")
        self.declared: dict[str, tuple[str, int]] = {}
        for src in self.sources.values():
            self.declared.update(declarations(src.text, "uniform"))
        self.inputs = declarations(self.sources["vertex"].text, "in")
        for name in self.inputs:
            if name not in ATTRIBUTES:
                known = ", ".join(ATTRIBUTES)
                raise SceneError(f"{self.label}: vertex input {name!r} is not one sintesis feeds (it feeds {known})")
        self.values = {k: _uniform_value(self, k, v, resolve) for k, v in (self.uniforms or {}).items()}
        # The images, cube-map folders and volumes named by file (watched like the GLSL files).
        self.texture_files = [resolve(str(v["file"] if isinstance(v, Mapping) else v))
                              for k, v in (self.uniforms or {}).items()
                              if self.values[k][0] == "texture" and isinstance(v, (str, Path, Mapping))]

    @property
    def writes_clip_distance(self) -> bool:
        """Whether the vertex (or geometry) stage writes ``gl_ClipDistance`` (a mirror's plane clips it)."""
        return any("gl_ClipDistance" in self.sources[s].text for s in ("vertex", "geometry") if s in self.sources)

    @property
    def label(self) -> str:
        """How messages name the program."""
        return f"program {self.name!r}" if self.name else "program"

    @property
    def files(self) -> list[Path]:
        """Every file the program reads: GLSL files with their includes, and its textures' files
        (what a file watcher watches)."""
        out: list[Path] = []
        for src in self.sources.values():
            out.extend(f for f in src.files if f.is_file())
        return list(dict.fromkeys(out + self.texture_files))

    def attributes_needed(self) -> dict[str, str]:
        """Vertex input name → the mesh attribute it reads."""
        return {name: ATTRIBUTES[name] for name in self.inputs}

    def check_mesh(self, mesh: "Mesh", what: str = "") -> None:
        """Refuse a mesh that lacks an attribute the vertex shader reads (position always exists)."""
        for name, attr in self.attributes_needed().items():
            if attr != "position" and not mesh.has(attr):
                raise SceneError(f"{what}{self.label}: vertex input {name!r} needs the mesh's {attr} attribute, "
                                 f"and mesh {mesh.name or 'of the object'!r} has none")

    def check_expressions(self, env: Mapping[str, float]) -> None:
        """Evaluate every expression value once (a bad name fails at load, not mid-render)."""
        self.evaluate(env)

    def evaluate(self, env: Mapping[str, float]) -> dict[str, Any]:
        """The uniform values at ``env``: expressions evaluated, textures as they are."""
        from .expressions import value
        out = {}
        for k, (kind, v) in self.values.items():
            if kind == "expr":
                out[k] = tuple(value(x, env) for x in v) if isinstance(v, list) else value(v, env)
            else:
                out[k] = v
        return out

    def source_key(self) -> tuple:
        """What identifies the compiled program's text (files are read again when they change)."""
        return tuple((stage, src.text) for stage, src in sorted(self.sources.items()))

    def reload(self) -> "Program":
        """A new Program from the same files (after an edit)."""
        return Program(self.vertex, self.fragment, self.geometry, dict(self.uniforms), self.name, self.folder,
                       self._resolve)


def _default_resolve(folder: Path | None) -> Callable[[str], Path]:
    base = Path(folder).resolve() if folder is not None else Path.cwd()
    return lambda ref: (base / ref).expanduser().resolve()


def _is_source(spec: Any) -> bool:
    return isinstance(spec, str) and ("\n" in spec or ";" in spec)


def _stage_source(spec: Any, stage: str, label: str, resolve, folder) -> tuple[Source, Path | None]:
    search = [SHADER_DIR]
    if _is_source(spec):
        if folder is not None:
            search.insert(0, Path(folder).resolve())
        try:
            return preprocess_text(spec, f"<{stage} source>", None, search), None
        except ShaderError as exc:
            raise ShaderError(f"{label}: {exc}") from None
    if isinstance(spec, Path):
        path = spec.expanduser().resolve()
    elif isinstance(spec, str):
        if spec.startswith(BOOK_PREFIX):
            path = BOOK_DIR / f"{spec[len(BOOK_PREFIX):]}.{SUFFIXES[stage]}.glsl"
        else:
            path = resolve(spec)
    else:
        raise SceneError(f"{label}: {stage}: expected a GLSL file or source text, got {type(spec).__name__}")
    if not path.is_file():
        raise SceneError(f"{label}: {stage}: no such GLSL file {str(spec)!r}")
    try:
        return preprocess(path, None, [path.parent, SHADER_DIR]), path
    except ShaderError as exc:
        raise ShaderError(f"{label}: {exc}") from None


def _uniform_value(program: Program, name: str, v: Any, resolve) -> tuple[str, Any]:
    """("expr", number | expression | list of them) or ("texture", Texture2D), checked against the declaration."""
    label = f"{program.label}: uniforms.{name}"
    if name not in program.declared:
        declared = ", ".join(sorted(k for k in program.declared if k not in BUILTIN_UNIFORMS)) or "none"
        raise SceneError(f"{label}: the program declares no uniform {name!r} (its own uniforms: {declared})")
    if name in BUILTIN_UNIFORMS:
        raise SceneError(f"{label}: {name!r} is filled by sintesis every draw ({BUILTIN_UNIFORMS[name][1]}); "
                         "give your own uniform another name")
    glsl_type, length = program.declared[name]
    if length < 0:
        raise SceneError(f"{label}: the array's length is not a number, a const int or a #define sintesis can "
                         "read, so the value cannot be checked")
    if glsl_type.startswith(("sampler", "isampler", "usampler")):
        kind = glsl_type.lstrip("iu")
        if kind not in TEXTURE_KINDS:
            raise SceneError(f"{label}: a {glsl_type} takes no value; sampler2D, samplerCube and sampler3D do")
        return "texture", TEXTURE_KINDS[kind][1](v, label, resolve)
    size = _components(glsl_type)
    if size is None:
        raise SceneError(f"{label}: uniforms of type {glsl_type} take no value from a scene file")
    want = size * (length or 1)
    flat = _flatten(v)
    if flat is None or any(not isinstance(x, (int, float, str)) or isinstance(x, bool) and glsl_type != "bool"
                           for x in flat):
        raise SceneError(f"{label}: expected {_expected(glsl_type, length)}, got {v!r}")
    if len(flat) != want:
        raise SceneError(f"{label}: the program declares {glsl_type}{f'[{length}]' if length else ''}, which takes "
                         f"{_expected(glsl_type, length)}; got {len(flat)} value{'s' if len(flat) != 1 else ''}")
    if want == 1:
        return "expr", flat[0]
    return "expr", flat


def _flatten(v: Any) -> list | None:
    if isinstance(v, (int, float, str)):
        return [v]
    if isinstance(v, np.ndarray):
        return [float(x) for x in v.ravel()]
    if isinstance(v, (list, tuple)):
        out = []
        for x in v:
            f = _flatten(x)
            if f is None:
                return None
            out.extend(f)
        return out
    return None


def _expected(glsl_type: str, length: int) -> str:
    n = _components(glsl_type) or 1
    what = "a number (or an expression)" if n == 1 else f"{n} numbers (or expressions)"
    return f"{length} × {what}" if length else what


def _texture(v: Any, label: str, resolve):
    from ..textures.texture import Texture2D, load_texture
    if isinstance(v, Texture2D):
        return v
    if isinstance(v, np.ndarray) and v.ndim in (2, 3):
        return Texture2D(v, filter="linear")
    if isinstance(v, (str, Path)):
        path = resolve(str(v))
        if not path.is_file():
            raise SceneError(f"{label}: no such image file {str(v)!r}")
        return load_texture(path, filter="linear")
    if isinstance(v, Mapping):  # a texture table: { file = "brick.jpg", wrap = "clamp", filter = "mipmap" }
        extra = sorted(set(v) - set(TEXTURE_TABLE_KEYS))
        if "file" not in v or extra:
            raise SceneError(f"{label}: a texture table takes {', '.join(TEXTURE_TABLE_KEYS)} (file required)"
                             + (f"; unknown key {extra[0]!r}" if extra else ""))
        path = resolve(str(v["file"]))
        if not path.is_file():
            raise SceneError(f"{label}: no such image file {str(v['file'])!r}")
        wrap = v.get("wrap", "repeat")
        ws, wt = (wrap, wrap) if isinstance(wrap, str) else tuple(wrap) if len(wrap) == 2 else (None, None)
        try:
            return load_texture(path, wrap_s=ws, wrap_t=wt, filter=v.get("filter", "mipmap"))
        except (SintesisError, ValueError, TypeError) as exc:
            raise SceneError(f"{label}: {exc}") from None
    raise SceneError(f"{label}: a sampler2D takes an image file or a texture table, got {_short(v)}")


#: The keys of a texture table given to a sampler2D (as an object's ``texture`` table).
TEXTURE_TABLE_KEYS = ("file", "wrap", "filter")


def _cube_map(v: Any, label: str, resolve):
    from ..errors import SintesisError
    from ..textures.cubemap import CubeMap, load_cubemap
    if isinstance(v, CubeMap):
        return v
    if isinstance(v, (str, Path)):
        path = resolve(str(v))
        if not path.is_dir():
            raise SceneError(f"{label}: a samplerCube takes a folder of six face images; no such folder {str(v)!r}")
        try:
            return load_cubemap(path)
        except SintesisError as exc:
            raise SceneError(f"{label}: {exc}") from None
    raise SceneError(f"{label}: a samplerCube takes a folder of six face images, got {_short(v)}")


def _volume(v: Any, label: str, resolve):
    from ..textures.texture import Texture3D
    if isinstance(v, Texture3D):
        return v
    if isinstance(v, (str, Path)):
        path = resolve(str(v))
        if path.suffix.lower() != ".npy" or not path.is_file():
            raise SceneError(f"{label}: a sampler3D takes a .npy file of shape (depth, height, width[, channels]); "
                             f"no such file {str(v)!r}")
        from .arrays import read_npy
        v = read_npy(path, f"{label}: {path.name}", SceneError)  # its header checked before it is read
    if isinstance(v, np.ndarray) and v.ndim in (3, 4):
        try:
            return Texture3D(v, filter="linear", name=label)
        except (ValueError, TypeError) as exc:
            raise SceneError(f"{label}: {exc}") from None
    raise SceneError(f"{label}: a sampler3D takes a .npy file or an array of shape (depth, height, width[, "
                     f"channels]), got {_short(v)}")


def _short(v: Any) -> str:
    if isinstance(v, np.ndarray):
        return f"an array of shape {v.shape}"
    text = repr(v)
    return text if len(text) <= 60 else text[:57] + "..."


#: What each sampler type takes: GLSL type → (what, loader).
TEXTURE_KINDS: dict[str, tuple[str, Callable]] = {
    "sampler2D": ("an image file or a texture table (or, in Python, an array or Texture2D)", _texture),
    "samplerCube": ("a folder of six face images (or a CubeMap)", _cube_map),
    "sampler3D": ("a .npy file of shape (depth, height, width[, channels]) (or an array or Texture3D)", _volume),
}


__all__ = ["Program", "ATTRIBUTES", "BUILTIN_UNIFORMS", "book_program_names"]

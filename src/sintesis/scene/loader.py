"""Loading scene files: TOML → validated schema → :class:`Scene`.

Every problem is one :class:`SceneError` line naming the file, the key and
what was expected. File references (meshes, textures) resolve relative to the
scene file and may not leave its folder unless ``allow_outside`` is given.
"""

from __future__ import annotations

import json
import re
import sys
from itertools import chain
from pathlib import Path
from typing import Any, Iterable, Mapping

from pydantic import ValidationError

from ..errors import SceneError, SintesisError
from ..limits import limit
from ..geometry.io import load_mesh_file
from ..geometry.mesh import Mesh
from ..geometry.primitives import PRIMITIVES, make_primitive
from . import tomltext
from .camera import Camera
from .gcpause import collector_paused
from .light import Light
from .material import MATERIAL_NAMES, Material, is_material_name
from .nesting import check_document, check_nesting
from .node import Node
from .paths import is_file, resolve_reference
from .scene import Param, Scene, View
from .transform_batch import fill_static
from .schema import CameraSection, MaterialSection, ObjectSection, SceneFile
from .sections import OBJECT_SECTIONS, SCENE_SECTIONS, SECTIONS

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib



def _loc(loc: Iterable[Any]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part in ("str", "float", "int", "bool", "list[float]") or re.fullmatch(r"[A-Z]\w*Section", str(part)) or \
                str(part).startswith(("list[", "dict[", "function-", "literal[", "constrained-")) or "[" in str(part):
            continue  # pydantic's union-branch labels say nothing to a user
        else:
            name = str(part) if re.fullmatch(r"[\w\-]+", str(part)) else repr(str(part))
            out += f".{name}" if out else name
    return out or "(top level)"


def _models(annotation) -> list:
    """The pydantic model classes an annotation can hold (through Optional, Union, list and dict)."""
    import typing
    from pydantic import BaseModel
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for a in typing.get_args(annotation) for m in _models(a)]


def _keys_at(loc: Iterable[Any]) -> list[str]:
    """The keys the schema accepts in the table at ``loc`` (a pydantic error location), for a suggestion."""
    models = [SceneFile]
    for part in loc:
        if isinstance(part, int):
            continue
        named = [m for m in models if m.__name__ == part]
        if named:  # a union branch's label: that branch
            models = named
            continue
        inner = [m for model in models if part in model.model_fields
                 for m in _models(model.model_fields[part].annotation)]
        if not inner:
            return []
        models = inner
    return sorted({k for m in models for k in m.model_fields})


def _user_loc(loc) -> tuple:
    """``loc`` without pydantic's union-branch labels: the keys a user wrote."""
    return tuple(p for p in loc if _loc([p]) != "(top level)")


def format_validation(err: ValidationError, file: Path | str) -> str:
    """One line for a pydantic error: file, key, what was expected, and the closest known key or value.

    With unions pydantic reports one error per branch: the deepest one says the most (a wrong value
    before a wrong type), and the other branches at the same key are the same problem, not more of them.
    """
    from ..errors import did_you_mean
    errors = err.errors()
    rank = {"extra_forbidden": 2, "literal_error": 2, "value_error": 2}
    e = max(errors, key=lambda x: (len(_user_loc(x["loc"])), rank.get(x["type"], 0)))
    msg = e["msg"].removeprefix("Value error, ")
    if e["type"] == "extra_forbidden":
        key = str(e["loc"][-1])
        msg = f"unknown key {key!r}{did_you_mean(key, _keys_at(e['loc'][:-1]))}"
    where = _loc(e["loc"])
    if e["type"] == "literal_error":
        expected = e.get("ctx", {}).get("expected", "one of the listed values")
        got = e.get("input")
        values = re.findall(r"'([^']*)'", str(expected))
        msg = f"expected {expected}, got {got!r}{did_you_mean(got, values)}"
    chosen = _user_loc(e["loc"])
    others = {_user_loc(x["loc"]) for x in errors} - {chosen[:k] for k in range(len(chosen) + 1)}
    extra = f" (and {len(others)} more problem{'s' if len(others) > 1 else ''})" if others else ""
    return " ".join(f"{file}: {where}: {msg}{extra}".splitlines())


def parse_value(text: str) -> Any:
    """A ``--set`` value: a TOML value (number, array, boolean, quoted string) or a bare string."""
    what = f"--set value {text[:20]!r}…" if len(text) > 20 else f"--set value {text!r}"
    dotted = check_nesting(text, what)
    try:
        value = tomllib.loads(f"v = {text}")["v"]
        if dotted:
            check_document(value, what)
        return value
    except tomllib.TOMLDecodeError:
        return text
    except RecursionError:
        raise SceneError(f"--set value: nested too deeply for the TOML parser (lower SINTESIS_MAX_NESTING)") from None


def _flatten_params(raw: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out = {}
    for k, v in raw.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict) and "value" not in v:
            out.update(_flatten_params(v, name + "."))
        else:
            out[name] = v
    return out


def apply_overrides(raw: dict, sets: Iterable[str], file: Path | str) -> dict:
    """Apply ``NAME=VALUE`` overrides: a parameter name, or a dotted key path into the file."""
    params = _flatten_params(raw.get("params", {}))
    for item in sets:
        if "=" not in item:
            raise SceneError(f"--set {item!r}: expected NAME=VALUE")
        key, text = item.split("=", 1)
        key, val = key.strip(), parse_value(text.strip())
        if key in params:
            _check_param_value(key, val, params[key], file)
            node = raw["params"]
            parts = key.split(".")
            for p in parts[:-1]:
                node = node[p]
            if isinstance(node[parts[-1]], dict):
                node[parts[-1]]["value"] = val
            else:
                node[parts[-1]] = val
            continue
        if "." not in key or key.split(".", 1)[0] not in SceneFile.model_fields:
            _unknown_parameter(key, params, file)
        parts = key.split(".")
        node: Any = raw
        for i, p in enumerate(parts[:-1]):
            nxt = parts[i + 1]
            if not isinstance(node, (list, dict)):  # a string or number: it has no keys to set
                raise SceneError(f"{file}: --set {key}: {'.'.join(parts[:i])} is not a table")
            if isinstance(node, list):
                try:
                    node = node[int(p)]
                except (ValueError, IndexError):
                    raise SceneError(f"{file}: --set {key}: no element {p!r}") from None
                continue
            if p not in node:
                node[p] = [] if nxt.isdigit() else {}
            node = node[p]
        last = parts[-1]
        if isinstance(node, list):
            try:
                node[int(last)] = val
            except (ValueError, IndexError):
                raise SceneError(f"{file}: --set {key}: no element {last!r}") from None
        elif isinstance(node, dict):
            node[last] = val
        else:
            raise SceneError(f"{file}: --set {key}: {'.'.join(parts[:-1])} is not a table")
    return raw


def _unknown_parameter(key: str, params: Mapping[str, Any], file: Path | str) -> None:
    """``--set KEY=…`` where KEY is neither a parameter nor a key path into the file: say so, with the closest."""
    from ..errors import did_you_mean
    known = ", ".join(sorted(params)) or "none"
    groups = {k.rsplit(".", 1)[0] for k in params if "." in k}
    hint = did_you_mean(key, params) or did_you_mean(key, groups) or \
        did_you_mean(key.split(".", 1)[0], SceneFile.model_fields)
    raise SceneError(f"{file}: --set {key}: the scene has no parameter {key!r}{hint} (parameters: {known})")


def _param_range(spec: Any) -> tuple[Any, Any]:
    return (spec.get("min"), spec.get("max")) if isinstance(spec, dict) else (None, None)


def check_param_range(name: str, value: float, spec: Any, where: str) -> None:
    """Refuse a parameter value outside the ``min``/``max`` its scene declares (the viewer's keys and sliders
    stop at the ends instead); ``where`` starts the message (``"FILE: --set NAME"``)."""
    lo, hi = _param_range(spec)
    numbers = all(x is None or (isinstance(x, (int, float)) and not isinstance(x, bool)) for x in (lo, hi))
    if numbers and ((lo is not None and value < lo) or (hi is not None and value > hi)):
        span = f"[{'−∞' if lo is None else f'{lo:g}'}, {'∞' if hi is None else f'{hi:g}'}]"
        raise SceneError(f"{where}: {value:g} is outside the range {span} that the scene declares for {name}")


def _check_param_value(key: str, val: Any, spec: Any, file: Path | str) -> None:
    """A ``--set`` value for a parameter: a number within the parameter's declared range."""
    if isinstance(val, bool) or not isinstance(val, (int, float)):
        shown = val if isinstance(val, str) else str(val).lower() if isinstance(val, bool) else repr(val)
        raise SceneError(f"{file}: --set {key}={shown}: expected a number for the parameter {key}")
    check_param_range(key, float(val), spec, f"{file}: --set {key}")


def read_toml(path: Path) -> dict:
    if not is_file(path):
        raise SceneError(f"{path}: no such scene file")
    if path.stat().st_size > limit("SCENE_BYTES"):
        raise SceneError(f"{path}: scene file larger than {limit('SCENE_BYTES')} bytes (SINTESIS_MAX_SCENE_BYTES)")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise SceneError(f"{path}: not a UTF-8 text file") from None
    dotted = check_nesting(text, str(path))  # before any parser recurses into it
    try:
        doc = tomltext.loads(text)
    except tomltext.TOMLError as exc:
        raise SceneError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:  # SINTESIS_MAX_NESTING raised past what the parser's stack holds
        raise SceneError(f"{path}: nested too deeply for the TOML parser (lower SINTESIS_MAX_NESTING)") from None
    if dotted:  # dotted keys inside inline tables nest deeper than any bracket shows
        check_document(doc, str(path))
    return doc


MAX_BASE_DEPTH = 8


# Arrays a scene adds to its base's (``[[objects]]``, ``[[lights]]``, …) rather than replacing them;
# ``replace = ["objects"]`` at the top of the file replaces the named ones instead.
APPENDED = ("objects", "lights", "particles", "mirrors", "views")


def merge(base: dict, over: Mapping, replace: Iterable[str] = APPENDED) -> dict:
    """``over`` on top of ``base``: tables merge key by key, everything else (arrays too) replaces.

    ``replace`` (top level only) names the arrays that replace; the other arrays of :data:`APPENDED`
    are the base's followed by ``over``'s. With the default (every one of them replaces) this is a plain
    deep merge.
    """
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        elif k in APPENDED and k not in replace and isinstance(v, list) and isinstance(out.get(k), list):
            out[k] = [*out[k], *v]
        else:
            out[k] = v
    return out


def _replaced(raw: dict, path: Path) -> tuple[str, ...]:
    """The top-level ``replace = [...]`` of a scene with a base: the arrays it replaces instead of adding to."""
    from ..errors import did_you_mean
    names = raw.pop("replace", [])
    if isinstance(names, str):
        names = [names]
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise SceneError(f"{path}: replace: expected a list of array names such as [\"objects\"] "
                         f"(any of {', '.join(APPENDED)})")
    for n in names:
        if n not in APPENDED:
            raise SceneError(f"{path}: replace: {n!r} is not an array a base adds to{did_you_mean(n, APPENDED)} "
                             f"(expected any of {', '.join(APPENDED)})")
    return tuple(names)


def read_with_base(path: Path, allow_outside: bool = False, depth: int = 0, files: list | None = None) -> dict:
    """Read a scene file; a top-level ``base = "other.toml"`` is read first and this file merged over it.

    Tables (``[params]``, ``[camera]``, ``[render]``, …) merge key by key. The arrays ``objects``,
    ``lights``, ``particles``, ``mirrors`` and ``views`` are added to the base's: this file's come after
    them. A top-level ``replace = ["objects", …]`` makes the named ones replace the base's instead;
    any other array (``menu``, ``post``, …) replaces. ``files`` collects the scene files read.
    """
    raw = read_toml(path)
    if files is not None:
        files.append(Path(path).resolve())
    ref = raw.pop("base", None)
    replace = _replaced(raw, path)
    if ref is None:
        if replace:
            raise SceneError(f"{path}: replace: only a scene with a base = \"other.toml\" replaces its arrays")
        return raw
    if not isinstance(ref, str):
        raise SceneError(f"{path}: base: expected the path of another scene file")
    if depth >= MAX_BASE_DEPTH:
        raise SceneError(f"{path}: base: more than {MAX_BASE_DEPTH} levels of base scenes (a cycle?)")
    base_path = resolve_reference(path.parent.resolve(), ref, f"{path}: base", allow_outside)
    return merge(read_with_base(base_path, allow_outside, depth + 1, files), raw, replace)


def override_strings(overrides: Any) -> list[str]:
    """``load_scene``'s overrides as ``KEY=VALUE`` strings: a list of them, one string, or a mapping."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        overrides = [overrides]
    elif isinstance(overrides, Mapping):
        overrides = [f"{k}={json.dumps(v)}" for k, v in overrides.items()]  # TOML reads JSON's numbers, strings, lists
    try:
        items = list(overrides)
    except TypeError:
        raise SceneError(f"overrides: expected 'KEY=VALUE' strings or a mapping, got a {type(overrides).__name__}") from None
    for o in items:
        if not isinstance(o, str) or "=" not in o:
            raise SceneError(f"overrides: expected 'KEY=VALUE' strings (as --set takes them), got {o!r}")
    return items


@collector_paused
def load_scene(path: str | Path, overrides: Iterable[str] | Mapping[str, Any] | str = (),
               allow_outside: bool = False) -> Scene:
    """Read, validate and build a scene file.

    ``overrides`` are ``"KEY=VALUE"`` strings, as ``--set`` takes them (``["crane.turn=30"]``; one
    string alone is one override), or a mapping ``{"crane.turn": 30}``.
    """
    overrides = override_strings(overrides)
    if not isinstance(path, (str, Path)):
        raise SceneError(f"load_scene: expected the path of a scene file, got {type(path).__name__}")
    path = Path(path)
    files: list[Path] = []
    raw = read_with_base(path, allow_outside, files=files)
    raw = apply_overrides(raw, overrides, path)
    scene = build_scene(raw, path, allow_outside)
    scene.files = list(dict.fromkeys(files + scene.files))  # the scene files first
    return scene


@collector_paused
def build_scene(raw: dict, path: Path | str = "<scene>", allow_outside: bool = False) -> Scene:
    """A :class:`Scene` from an already parsed scene-file table (as ``tomllib`` returns it); ``path`` names it in errors."""
    path = Path(path)
    check_object_count(raw, path)  # on the parsed document, before anything is validated or built
    try:
        doc = SceneFile.model_validate(raw)
    except ValidationError as exc:
        raise SceneError(format_validation(exc, path)) from None
    builder = _Builder(doc, path, allow_outside)
    try:
        return builder.scene()
    except SceneError:
        raise
    except SintesisError as exc:
        where = "" if str(exc).startswith(builder.where) else builder.where  # "camera: camera: …" once
        raise SceneError(f"{path}: {where}{exc}") from None


def check_object_count(raw: Mapping, path: Path | str) -> None:
    """Refuse more than ``SINTESIS_MAX_OBJECTS`` objects (``children`` included), counted without recursion."""
    most = limit("OBJECTS")
    stack = [raw.get("objects")] if isinstance(raw, Mapping) else []
    count = 0
    while stack:
        objects = stack.pop()
        if not isinstance(objects, list):
            continue
        count += len(objects)
        if count > most:
            raise SceneError(f"{path}: more than {most} objects (SINTESIS_MAX_OBJECTS)")
        stack.extend(o.get("children") for o in objects if isinstance(o, Mapping))


def camera_from(section: CameraSection) -> Camera:
    return Camera(projection=section.projection, eye=tuple(section.eye), target=tuple(section.target),
                  up=tuple(section.up), fovy=section.fovy, near=section.near, far=section.far,
                  left=section.left, right=section.right, bottom=section.bottom, top=section.top,
                  ortho_height=section.height)


class _Builder:
    def __init__(self, doc: SceneFile, path: Path, allow_outside: bool):
        self.doc, self.path, self.allow_outside = doc, path, allow_outside
        self.base = path.parent.resolve() if path.name != "<scene>" else Path.cwd()
        self.meshes: dict[Any, Mesh] = {}
        self.materials: dict[tuple, Material] = {}  # by _material_key
        self.bases: dict[tuple, Material] = {}  # the materials descriptions start from (never given out: with_ copies)
        self.limits = {k: limit(k) for k in ("OBJECTS", "DEPTH")}  # read once, not once an object
        self.where = ""
        self.count = 0
        self.files: list[Path] = []  # every file the scene reads (meshes, images, GLSL): what a watcher watches

    def resolve(self, ref: str, key: str = "") -> Path:
        what = f"{self.path}: {self.where}{key}".removesuffix(": ")
        p = resolve_reference(self.base, ref, what, self.allow_outside)
        self.files.append(p)
        return p

    def scene(self) -> Scene:
        d = self.doc
        params = {}
        for name, v in _flatten_params(d.params).items():
            self.where = f"params.{name}: "
            if isinstance(v, bool) or not isinstance(v, (int, float, dict)):
                raise SceneError(f"{self.path}: params.{name}: expected a number or a table with 'value'")
            if isinstance(v, dict):
                extra = set(v) - {"value", "min", "max", "step", "keys", "label"}
                if extra:
                    raise SceneError(f"{self.path}: params.{name}: unknown key {sorted(extra)[0]!r}")
                keys = v.get("keys")
                if keys is not None and (not isinstance(keys, list) or len(keys) != 2 or
                                         not all(isinstance(k, str) and k for k in keys)):
                    raise SceneError(f"{self.path}: params.{name}.keys: expected two key names [decrease, increase]")
                try:
                    params[name] = Param(float(v["value"]), v.get("min"), v.get("max"), float(v.get("step", 1.0)),
                                         tuple(keys) if keys else None, str(v.get("label", "")))
                except (KeyError, TypeError, ValueError):
                    raise SceneError(f"{self.path}: params.{name}: expected numbers for value/min/max/step") from None
                check_param_range(name, params[name].value, v, f"{self.path}: params.{name}.value")
            else:
                params[name] = Param(float(v))
        self.where = "camera: "
        camera = camera_from(d.camera)
        views = []
        for i, v in enumerate(d.views):
            self.where = f"views[{i}].camera: "
            views.append(View(camera_from(v.camera), tuple(v.viewport), v.name, v.camera.fit))
        lights = []
        for i, l in enumerate(d.lights):
            self.where = f"lights[{i}]: "
            # Expression components (animated lights, chapter 12) are kept and evaluated per frame.
            expr = {k: list(getattr(l, k)) for k in ("position", "direction")
                    if any(isinstance(x, str) for x in getattr(l, k))}
            fixed = {k: tuple(1.0 if isinstance(x, str) else x for x in getattr(l, k)) for k in ("position", "direction")}
            lights.append(Light(type=l.type, position=fixed["position"], direction=fixed["direction"],
                                La=tuple(l.La), Ld=tuple(l.Ld), Ls=tuple(l.Ls), attenuation=tuple(l.attenuation),
                                cutoff=l.cutoff, exponent=l.exponent, name=l.name, expressions=expr))
        self.programs = {}
        for name, ps in d.programs.items():
            self.where = ""  # the program's messages name it
            self.programs[name] = self._technique(lambda p, _r, n=name: self.program(n, p), ps)
        nodes = [self.node(o, f"objects[{i}]") for i, o in enumerate(d.objects)]
        fill_static(nodes)  # every fixed transform at once (the same matrices local_matrix would make)
        scene = Scene(nodes=nodes, camera=camera, lights=lights, background=tuple(d.render.background[:3]),
                      size=tuple(d.render.size), params=params, views=views, depth_test=d.render.depth_test,
                      samples=d.render.samples, fit=d.camera.fit, post=list(d.render.post),
                      output=d.render.output, source=self.path, menu=list(d.menu),
                      transparency=d.render.transparency, files=self.files, default_light=d.render.default_light,
                      extras={k: getattr(d, k) for k in SCENE_SECTIONS if getattr(d, k, None)})
        # The techniques' sections as plain data (cube maps read now), then the checks that need the
        # whole scene (a mirror names a planar object).
        for k, sec in SCENE_SECTIONS.items():
            if k in scene.extras and sec.convert is not None:
                self.where = ""  # the messages name their key
                scene.extras[k] = self._technique(sec.convert, scene.extras[k])
        self.where = ""
        for sec in SECTIONS:
            if sec.check is not None:
                self._technique(lambda sc, _resolve, check=sec.check: check(sc), scene)
        self.where = ""
        self._resolve_post(scene)
        # Check every expression once now, so a bad name fails at load, not mid-render.
        try:
            scene.collect(0.0)
            env0 = scene.env(0.0)
            scene.lights_at(env0)
            scene.camera_at(env0)
            for program in self.programs.values():
                self.where = f"{program.label}: "
                program.check_expressions(env0)
        except SceneError as exc:
            raise SceneError(f"{self.path}: {self.where}{exc}") from None
        scene.files = list(dict.fromkeys(self.files))
        return scene

    def program(self, name: str, section):
        """A ``[programs.NAME]`` table as a :class:`~sintesis.scene.program.Program` (files read and checked now)."""
        from .program import BOOK_PREFIX, Program
        stages = {}
        for stage in ("vertex", "fragment", "geometry"):
            ref = getattr(section, stage)
            if ref is not None:
                stages[stage] = ref if ref.startswith(BOOK_PREFIX) else self.resolve(ref)
        program = Program(**stages, uniforms=dict(section.uniforms), name=name, folder=self.base,
                          resolve=self.resolve)
        self.files.extend(program.files)
        return program

    def object_program(self, ref: str):
        """The program an object names: one of the scene's ``[programs]`` or a ``book:`` program."""
        from .program import BOOK_PREFIX, Program, book_program_names
        if ref in self.programs:
            return self.programs[ref]
        if ref.startswith(BOOK_PREFIX):
            key = ("program", ref)
            if key not in self.meshes:
                from .sections.animation import book_particle_programs
                name = ref[len(BOOK_PREFIX):]
                particles = book_particle_programs()
                if name in particles:
                    raise SceneError(f"{self.path}: {self.where}program: {ref!r} is a particle program: give it to "
                                     f"a [[particles]] section (vertex = {ref!r}, fragment = {ref!r})")
                objects = [n for n in book_program_names() if n not in particles]
                if name not in objects:
                    raise SceneError(f"{self.path}: {self.where}program: no book program {ref!r} "
                                     f"(book programs: {', '.join(objects) or 'none'})")
                self.meshes[key] = self._technique(lambda r, _r: Program(vertex=r, fragment=r, name=r), ref)
            return self.meshes[key]
        own = ", ".join(self.programs) or "none"
        raise SceneError(f"{self.path}: {self.where}program: unknown program {ref!r} (the scene's programs: {own}; "
                         f"or book:NAME)")

    def _resolve_post(self, scene) -> None:
        """A reader's image shader in ``[render] post`` is a file of the scene's folder: resolve it now."""
        for i, step in enumerate(scene.post):
            self.where = f"render.post[{i}]: "
            if isinstance(step, dict) and isinstance(step.get("shader"), str) and \
                    not step["shader"].startswith("book:"):
                path = self.resolve(step["shader"])
                if not path.is_file():
                    raise SceneError(f"{self.path}: {self.where}shader: no such GLSL file {step['shader']!r}")
                scene.post[i] = {**step, "shader": str(path)}
                self.files.append(path)
            elif isinstance(step, str) and step.startswith("shader:"):
                ref, sep, rest = step[len("shader:"):].partition(":")
                if ref and not ref.startswith("book"):
                    path = self.resolve(ref)
                    if not path.is_file():
                        raise SceneError(f"{self.path}: {self.where}no such GLSL file {ref!r}")
                    scene.post[i] = f"shader:{path}{sep}{rest}"
                    self.files.append(path)
        self.where = ""

    def material(self, o: ObjectSection, file_material: Material | None = None) -> Material:
        """The object's material; objects that describe it alike get copies of one material made once
        (an object drawn with its mesh file's own material is made on its own)."""
        key = None if file_material is not None else _material_key(o)
        if key is None:
            return self._material(o, file_material)
        made = self.materials.get(key)
        if made is None:
            made = self.materials[key] = self._material(o, plain=True)
        return made._copy()

    def _material(self, o: ObjectSection, file_material: Material | None = None, plain: bool = False) -> Material:
        # plain: the object has a material key (_material_key), so no textures, texture coordinates,
        # techniques' sections or alpha expression; with a base without features there is nothing more to add.
        ref = o.material
        section: MaterialSection | None = None
        if isinstance(ref, str):
            if ref in self.doc.materials:
                section = self.doc.materials[ref]
                base = self._base(section.base, o.color, "phong")
            elif is_material_name(ref):
                base = self._base(ref)
            else:
                own = ", ".join(self.doc.materials)
                raise SceneError(f"{self.path}: {self.where}material: unknown material {ref!r}; expected one of "
                                 f"{', '.join(MATERIAL_NAMES)}{', ' + own if own else ''}")
        elif isinstance(ref, MaterialSection):
            section = ref
            base = self._base(ref.base, o.color, "phong")
        elif file_material is not None:  # the mesh file's own material (scene/mesh_file_nodes.py)
            base = file_material
        else:
            base = self._base(None, o.color, "unlit")
        changes: dict[str, Any] = {}
        if section is not None:
            sd = section.__dict__  # the validated fields
            for k in ("color", "ka", "kd", "ks", "shininess", "alpha", "shading"):
                v = sd[k]
                if v is not None:
                    changes[k] = tuple(v) if isinstance(v, list) else v
            color = sd["color"]
            if color is not None and sd["kd"] is None:
                changes["kd"] = tuple(color)
            if color is not None and sd["ka"] is None:
                changes["ka"] = tuple([0.2 * c for c in color])
        if o.shading is not None:
            changes["shading"] = o.shading
        if o.alpha is not None and not isinstance(o.alpha, str):  # an expression goes to animate.alpha below
            changes["alpha"] = o.alpha
        changes.update(blend=o.blend, double_sided=o.double_sided or base.double_sided, vertex_colors=o.vertex_colors)
        if o.wireframe is not False:
            changes["wireframe"] = (0.0, 0.0, 0.0) if o.wireframe is True else tuple(o.wireframe)
        if plain and not base.features:
            return base.with_(**changes)
        if o.texture is not None:
            texs = o.texture if isinstance(o.texture, list) else [o.texture]
            bound = []
            for k, t in enumerate(texs):
                spec = {"file": t} if isinstance(t, str) else t.model_dump()
                spec["path"] = self.resolve(spec["file"], "texture")
                if not spec["path"].is_file():
                    raise SceneError(f"{self.path}: {self.where}texture: no such image file {spec['file']!r}")
                spec["unit"] = k if spec.get("unit") is None else spec["unit"]
                spec["texture"] = self.texture(spec)  # read now: a bad image fails at load, not mid-render
                bound.append(spec)
            changes["textures"] = bound
        features = dict(base.features)
        if o.texcoords is not None:
            features["texcoords"] = o.texcoords
        for k in OBJECT_SECTIONS:
            if getattr(o, k, None) is not None:
                features[k] = getattr(o, k)
        if isinstance(o.alpha, str):  # alpha = "expression": a fade (chapter 12), same as animate.alpha
            from .sections.animation import AnimateSection
            anim = features.get("animate") or AnimateSection()
            features["animate"] = anim if anim.alpha is not None else anim.model_copy(update={"alpha": o.alpha})
        for k, sec in OBJECT_SECTIONS.items():  # read cube maps, normal and height maps now
            if k in features and sec.convert is not None:
                if features[k] is False:
                    del features[k]
                    continue
                features[k] = self._technique(sec.convert, features[k])
        if features:
            changes["features"] = features
        return base.with_(**changes)

    def _base(self, name: str | None, color: Any = None, shading: str = "phong") -> Material:
        """``Material.named(name)``, or ``Material(color=color, shading=shading)`` without a name: made once per
        scene and shared, as what a description starts from is only read (``with_`` makes the object's own)."""
        key = (name,) if name else (None, tuple(color), shading)
        made = self.bases.get(key)
        if made is None:
            made = self.bases[key] = Material.named(name) if name else Material(color=tuple(color), shading=shading)
        return made

    def texture(self, spec: dict):
        from ..textures import load_texture
        wrap = spec.get("wrap", "repeat")
        ws, wt = (wrap, wrap) if isinstance(wrap, str) else tuple(wrap)
        key = ("texture", str(spec["path"]), ws, wt, spec.get("filter"), spec.get("width"), spec.get("height"))
        if key not in self.meshes:
            self.meshes[key] = load_texture(spec["path"], width=spec.get("width"), height=spec.get("height"),
                                            wrap_s=ws, wrap_t=wt, filter=spec.get("filter", "mipmap"))
        return self.meshes[key]

    def mesh(self, spec: Any) -> Mesh | None:
        if spec is None:
            return None
        key = repr(spec)
        if key in self.meshes:
            return self.meshes[key]
        if isinstance(spec, str):
            if spec in PRIMITIVES or "." not in spec and "/" not in spec:
                m = make_primitive(spec)
            else:
                m = self.mesh_file(key, spec)
        elif isinstance(spec, dict):
            spec = dict(spec)
            if "primitive" in spec:
                m = make_primitive(spec.pop("primitive"), **spec)
            elif "file" in spec:
                m = self.mesh_file(key, spec["file"], "mesh.file")
            elif "patch" in spec:
                from ..curves import surfaces  # chapter 11
                m = surfaces.from_spec(spec)
            elif "positions" in spec:
                m = inline_mesh(spec)
            else:
                raise SceneError(f"{self.path}: {self.where}mesh: a table needs 'primitive', 'file', 'patch' or 'positions'")
        else:
            raise SceneError(f"{self.path}: {self.where}mesh: expected a primitive name, a file or a table")
        self.meshes[key] = m
        return m

    def mesh_file(self, key: str, ref: str, what: str = "mesh") -> Mesh | None:
        """A mesh file read whole (kept as ``("file", key)``); its mesh when it is one part, else None."""
        from ..geometry.meshfile import warn
        mf = self.meshes[("file", key)] = load_mesh_file(self.resolve(ref, what),
                                                         warn=lambda m: warn(f"{self.path}: {m}"))
        from .mesh_file_nodes import confine
        confine(self, mf, ref)  # the file's own companions (.mtl, glTF buffers and images) stay in the folder too
        self.files.extend(mf.files)  # a change to one reloads the scene
        return mf.parts[0].mesh if mf.single else None

    def node(self, o: ObjectSection, where: str) -> Node:
        self.count += 1
        if self.count > self.limits["OBJECTS"]:
            raise SceneError(f"{self.path}: more than {limit('OBJECTS')} objects (SINTESIS_MAX_OBJECTS)")
        if where.count("children") >= self.limits["DEPTH"]:
            raise SceneError(f"{self.path}: {where[:60]}…: children nested deeper than {limit('DEPTH')}")
        self.where = here = f"{where}: "
        spec = o.mesh
        if spec is None:
            mesh = mf = None
        else:
            key = repr(spec)  # what self.mesh keys it by: made once, a mesh shared by thousands of objects
            mesh = self.meshes[key] if key in self.meshes else self.mesh(spec)
            mf = self.meshes.get(("file", key))
        file_mat = None
        if mf is not None and mf.single and o.material is None:
            from .mesh_file_nodes import file_material  # the file's own material (and textures)
            file_mat = file_material(self, mf.parts[0].material)
        material = self.material(o, file_mat)
        mesh = self._surface(mesh, material, o)
        program = None
        if o.program is not None:
            program = self.object_program(o.program)
            if mesh is not None:
                self._technique(lambda m, _r: program.check_mesh(m, "program: "), mesh)
        ops = list(chain.from_iterable(map(dict.items, o.transform)))  # [(op, args), …]: one key a table (validated)
        children = [self.node(c, f"{where}.children[{i}]") for i, c in enumerate(o.children)] if o.children else []
        self.where = here
        if mf is not None and not mf.single:  # a file of several parts: child nodes named as in the file
            from .mesh_file_nodes import part_nodes

            def prepare(part_mesh: Mesh, fm: Material | None):
                # the scene's material overrides the file's; the object's keys apply on top of either
                mat = material if o.material is not None else self.material(o, fm)
                return self._surface(part_mesh, mat, o), mat
            children = part_nodes(self, o, mf, prepare, program) + children
        return Node._create(name=o.name, mesh=mesh, material=material, transform=ops or None, children=children,
                            visible=o.visible, pickable=o.pickable, program=program)

    def _surface(self, mesh: Mesh | None, material: Material, o: ObjectSection) -> Mesh | None:
        """The mesh as drawn: flat or smooth normals as the object asks, tangents for bump mapping."""
        if mesh is not None and mesh.is_surface:
            if o.normals == "flat" or (material.shading == "flat"):
                # Scene.collect gives every flat material face normals (Mesh.flat_shaded); made here
                # already so that tangents for bump mapping are made on them.
                mesh = mesh.flat_shaded()
            elif o.normals == "smooth":
                # welded positions, creases sharper than crease_angle kept (geometry.weld)
                mesh = self._cached(("smooth", id(mesh), o.crease_angle),
                                    lambda: mesh.with_smooth_normals(crease_angle=o.crease_angle))
            elif o.normals == "auto" and not mesh.has("normal"):
                mesh = self._cached(("smooth", id(mesh)), lambda: mesh.with_smooth_normals())
            if material.features and any(OBJECT_SECTIONS[k].needs_tangents for k in material.features if k in OBJECT_SECTIONS) and not mesh.has("tangent"):
                base = mesh  # bump mapping (section 8.4) needs tangents from the texture coordinates
                mesh = self._cached(("tangents", id(base)), lambda: self._technique(lambda m, _r: m.with_tangents(), base))
        return mesh

    def _technique(self, load, value):
        """Run a section's converter or check; its errors become one line naming the file and the key."""
        try:
            return load(value, self.resolve)
        except SintesisError as exc:
            raise SceneError(f"{self.path}: {self.where}{exc}") from None

    def _cached(self, key, make):
        if key not in self.meshes:
            self.meshes[key] = make()
        return self.meshes[key]


_MATERIAL_FIELDS = ("base", "color", "ka", "kd", "ks", "shininess", "alpha", "shading")


def _tuples(v):
    return tuple(v) if isinstance(v, list) else v


def _material_key(o: ObjectSection) -> tuple | None:
    """Everything :meth:`_Builder.material` reads from an object, as a key; None when it reads files
    (textures) or techniques' sections, whose values are the object's own."""
    f = o.__dict__  # the validated fields (read as a dict: a key per object, thousands of objects)
    if f["texture"] is not None or f["texcoords"] is not None or isinstance(f["alpha"], str):
        return None
    for v in map(f.get, OBJECT_SECTIONS):
        if v is not None:
            return None
    ref = f["material"]
    if isinstance(ref, MaterialSection):
        m = ref.__dict__
        c, ka, kd, ks = m["color"], m["ka"], m["kd"], m["ks"]  # _MATERIAL_FIELDS, written out
        ref = (m["base"], tuple(c) if type(c) is list else c, tuple(ka) if type(ka) is list else ka,
               tuple(kd) if type(kd) is list else kd, tuple(ks) if type(ks) is list else ks,
               m["shininess"], m["alpha"], m["shading"])
    return (ref, tuple(f["color"]), f["shading"], f["alpha"], f["blend"], f["double_sided"], f["vertex_colors"],
            _tuples(f["wireframe"]))


def inline_mesh(spec: Mapping[str, Any]) -> Mesh:
    """A mesh written in the scene file: positions, optional colors/normals/texcoords/indices, a mode."""
    known = {"positions", "colors", "normals", "texcoords", "indices", "mode"}
    extra = set(spec) - known
    if extra:
        raise SceneError(f"mesh: unknown key {sorted(extra)[0]!r} (expected {', '.join(sorted(known))})")
    attrs = {"position": spec["positions"]}
    for k, name in (("colors", "color"), ("normals", "normal"), ("texcoords", "texcoord")):
        if k in spec:
            attrs[name] = spec[k]
    try:
        import numpy as np
        attrs = {k: np.asarray(v, dtype=np.float64) for k, v in attrs.items()}  # Mesh checks the float32 range
        idx = np.asarray(spec["indices"], dtype=np.int64) if "indices" in spec else None
    except (ValueError, TypeError):
        raise SceneError("mesh: positions/colors/normals/texcoords must be lists of equal-length number lists") from None
    return Mesh(attrs, idx, spec.get("mode", "triangles"))

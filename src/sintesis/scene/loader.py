"""Loading scene files: TOML → validated schema → :class:`Scene`.

Every problem is one :class:`SceneError` line naming the file, the key and
what was expected. File references (meshes, textures) resolve relative to the
scene file and may not leave its folder unless ``allow_outside`` is given.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any, Iterable, Mapping

from pydantic import ValidationError

from ..errors import SceneError, SintesisError
from ..limits import limit
from ..geometry.io import load_mesh
from ..geometry.mesh import Mesh
from ..geometry.primitives import PRIMITIVES, make_primitive
from . import tomltext
from .camera import Camera
from .gcpause import collector_paused
from .light import Light
from .material import MATERIAL_NAMES, Material, is_material_name
from .node import Node
from .scene import Param, Scene, View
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
                str(part).startswith(("list[", "dict[", "function-", "literal[")) or "[" in str(part):
            continue  # pydantic's union-branch labels say nothing to a user
        else:
            name = str(part) if re.fullmatch(r"[\w\-]+", str(part)) else repr(str(part))
            out += f".{name}" if out else name
    return out or "(top level)"


def format_validation(err: ValidationError, file: Path | str) -> str:
    # With unions pydantic reports one error per branch; the deepest one says the most.
    e = max(err.errors(), key=lambda x: len([p for p in x["loc"] if _loc([p]) != "(top level)"]))
    msg = e["msg"].removeprefix("Value error, ")
    if e["type"] == "extra_forbidden":
        msg = "unknown key"
    elif e["type"] == "literal_error":
        msg = f"expected {e.get('ctx', {}).get('expected', 'one of the listed values')}, got {e.get('input')!r}"
    extra = f" (and {len(err.errors()) - 1} more problems)" if len(err.errors()) > 1 else ""
    return " ".join(f"{file}: {_loc(e['loc'])}: {msg}{extra}".splitlines())


def parse_value(text: str) -> Any:
    """A ``--set`` value: a TOML value (number, array, boolean, quoted string) or a bare string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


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
            node = raw["params"]
            parts = key.split(".")
            for p in parts[:-1]:
                node = node[p]
            if isinstance(node[parts[-1]], dict):
                node[parts[-1]]["value"] = val
            else:
                node[parts[-1]] = val
            continue
        if "." not in key:
            known = ", ".join(sorted(params)) or "none"
            raise SceneError(f"{file}: --set {key}: the scene has no parameter {key!r} (parameters: {known})")
        parts = key.split(".")
        node: Any = raw
        for i, p in enumerate(parts[:-1]):
            nxt = parts[i + 1]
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


def read_toml(path: Path) -> dict:
    if not path.is_file():
        raise SceneError(f"{path}: no such scene file")
    if path.stat().st_size > limit("SCENE_BYTES"):
        raise SceneError(f"{path}: scene file larger than {limit('SCENE_BYTES')} bytes (SINTESIS_MAX_SCENE_BYTES)")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise SceneError(f"{path}: not a UTF-8 text file") from None
    try:
        return tomltext.loads(text)
    except tomltext.TOMLError as exc:
        raise SceneError(f"{path}: not valid TOML: {exc}") from None


MAX_BASE_DEPTH = 8


def merge(base: dict, over: Mapping) -> dict:
    """``over`` on top of ``base``: tables merge key by key, everything else (arrays too) replaces."""
    out = dict(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def read_with_base(path: Path, allow_outside: bool = False, depth: int = 0, files: list | None = None) -> dict:
    """Read a scene file; a top-level ``base = "other.toml"`` is read first and this file merged over it.

    Objects and other arrays of the base are kept unless this file gives the
    same array; parameters and other tables merge key by key. ``files`` collects
    the scene files read.
    """
    raw = read_toml(path)
    if files is not None:
        files.append(Path(path).resolve())
    ref = raw.pop("base", None)
    if ref is None:
        return raw
    if not isinstance(ref, str):
        raise SceneError(f"{path}: base: expected the path of another scene file")
    if depth >= MAX_BASE_DEPTH:
        raise SceneError(f"{path}: base: more than {MAX_BASE_DEPTH} levels of base scenes (a cycle?)")
    folder = path.parent.resolve()
    base_path = (folder / ref).resolve()
    if not allow_outside and not base_path.is_relative_to(folder):
        raise SceneError(f"{path}: base: {ref!r} is outside the scene's folder (use --allow-outside to permit it)")
    return merge(read_with_base(base_path, allow_outside, depth + 1, files), raw)


@collector_paused
def load_scene(path: str | Path, overrides: Iterable[str] = (), allow_outside: bool = False) -> Scene:
    """Read, validate and build a scene file; ``overrides`` are ``NAME=VALUE`` strings."""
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
        raise SceneError(f"{path}: {builder.where}{exc}") from None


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
        self.limits = {k: limit(k) for k in ("OBJECTS", "DEPTH")}  # read once, not once an object
        self.where = ""
        self.count = 0
        self.files: list[Path] = []  # every file the scene reads (meshes, images, GLSL): what a watcher watches

    def resolve(self, ref: str) -> Path:
        p = (self.base / ref).resolve()
        if not self.allow_outside and not p.is_relative_to(self.base):
            raise SceneError(f"{self.path}: {self.where}{ref!r} is outside the scene's folder "
                             f"(use --allow-outside to permit it)")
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
        scene = Scene(nodes=nodes, camera=camera, lights=lights, background=tuple(d.render.background[:3]),
                      size=tuple(d.render.size), params=params, views=views, depth_test=d.render.depth_test,
                      samples=d.render.samples, fit=d.camera.fit, post=list(d.render.post),
                      output=d.render.output, source=self.path, menu=list(d.menu),
                      transparency=d.render.transparency, files=self.files,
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

    def material(self, o: ObjectSection) -> Material:
        """The object's material; objects that describe it alike get copies of one material made once."""
        key = _material_key(o)
        if key is None:
            return self._material(o)
        made = self.materials.get(key)
        if made is None:
            made = self.materials[key] = self._material(o)
        return made._copy()

    def _material(self, o: ObjectSection) -> Material:
        ref = o.material
        section: MaterialSection | None = None
        if isinstance(ref, str):
            if ref in self.doc.materials:
                section = self.doc.materials[ref]
                base = Material.named(section.base) if section.base else Material(color=tuple(o.color), shading="phong")
            elif is_material_name(ref):
                base = Material.named(ref)
            else:
                own = ", ".join(self.doc.materials)
                raise SceneError(f"{self.path}: {self.where}material: unknown material {ref!r}; expected one of "
                                 f"{', '.join(MATERIAL_NAMES)}{', ' + own if own else ''}")
        elif isinstance(ref, MaterialSection):
            section = ref
            base = Material.named(ref.base) if ref.base else Material(color=tuple(o.color), shading="phong")
        else:
            base = Material(color=tuple(o.color), shading="unlit")
        changes: dict[str, Any] = {}
        if section is not None:
            for k in ("color", "ka", "kd", "ks", "shininess", "alpha", "shading"):
                v = getattr(section, k)
                if v is not None:
                    changes[k] = tuple(v) if isinstance(v, list) else v
            if section.color is not None and section.kd is None:
                changes["kd"] = tuple(section.color)
            if section.color is not None and section.ka is None:
                changes["ka"] = tuple(0.2 * c for c in section.color)
        if o.shading is not None:
            changes["shading"] = o.shading
        if o.alpha is not None and not isinstance(o.alpha, str):  # an expression goes to animate.alpha below
            changes["alpha"] = o.alpha
        changes.update(blend=o.blend, double_sided=o.double_sided, vertex_colors=o.vertex_colors)
        if o.wireframe is not False:
            changes["wireframe"] = (0.0, 0.0, 0.0) if o.wireframe is True else tuple(o.wireframe)
        if o.texture is not None:
            texs = o.texture if isinstance(o.texture, list) else [o.texture]
            bound = []
            for k, t in enumerate(texs):
                spec = {"file": t} if isinstance(t, str) else t.model_dump()
                spec["path"] = self.resolve(spec["file"])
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
                m = load_mesh(self.resolve(spec))
        elif isinstance(spec, dict):
            spec = dict(spec)
            if "primitive" in spec:
                m = make_primitive(spec.pop("primitive"), **spec)
            elif "file" in spec:
                m = load_mesh(self.resolve(spec["file"]))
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

    def node(self, o: ObjectSection, where: str) -> Node:
        self.count += 1
        if self.count > self.limits["OBJECTS"]:
            raise SceneError(f"{self.path}: more than {limit('OBJECTS')} objects (SINTESIS_MAX_OBJECTS)")
        if where.count("children") >= self.limits["DEPTH"]:
            raise SceneError(f"{self.path}: {where[:60]}…: children nested deeper than {limit('DEPTH')}")
        self.where = f"{where}: "
        mesh = self.mesh(o.mesh)
        material = self.material(o)
        if mesh is not None and mesh.is_surface:
            if o.normals == "flat" or (material.shading == "flat"):
                # Scene.collect gives every flat material face normals (Mesh.flat_shaded); made here
                # already so that tangents for bump mapping are made on them.
                mesh = mesh.flat_shaded()
            elif o.normals == "smooth" or (o.normals == "auto" and not mesh.has("normal")):
                mesh = self._cached(("smooth", id(mesh)), lambda: mesh.with_smooth_normals())
            if any(OBJECT_SECTIONS[k].needs_tangents for k in material.features if k in OBJECT_SECTIONS) and not mesh.has("tangent"):
                base = mesh  # bump mapping (section 8.4) needs tangents from the texture coordinates
                mesh = self._cached(("tangents", id(base)), lambda: self._technique(lambda m, _r: m.with_tangents(), base))
        program = None
        if o.program is not None:
            program = self.object_program(o.program)
            if mesh is not None:
                self._technique(lambda m, _r: program.check_mesh(m, "program: "), mesh)
        ops = [(k, v) for op in o.transform for k, v in op.items()]
        children = [self.node(c, f"{where}.children[{i}]") for i, c in enumerate(o.children)]
        self.where = f"{where}: "
        return Node._create(name=o.name, mesh=mesh, material=material, transform=ops or None, children=children,
                            visible=o.visible, pickable=o.pickable, program=program)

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
    for k in OBJECT_SECTIONS:
        if f.get(k) is not None:
            return None
    ref = f["material"]
    if isinstance(ref, MaterialSection):
        m = ref.__dict__
        ref = tuple(_tuples(m[k]) for k in _MATERIAL_FIELDS)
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
        attrs = {k: np.asarray(v, dtype=np.float32) for k, v in attrs.items()}
        idx = np.asarray(spec["indices"], dtype=np.int64) if "indices" in spec else None
    except (ValueError, TypeError):
        raise SceneError("mesh: positions/colors/normals/texcoords must be lists of equal-length number lists") from None
    return Mesh(attrs, idx, spec.get("mode", "triangles"))

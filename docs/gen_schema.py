"""Generate the scene-file reference (Markdown) from the pydantic models of :mod:`sintesis.scene.schema`.

Every section and key, with its type, default, limits and description (a
field's ``description`` or the comment on its line in the source), and an
example: the section as an example scene uses it, or its defaults. Run by
``docs/hooks.py`` at every docs build; ``python docs/gen_schema.py`` prints it.
"""

from __future__ import annotations

import inspect
import io
import json
import re
import sys
import tokenize
import tomllib
import types
import typing
from pathlib import Path
from typing import Literal, Union

ROOT = Path(__file__).resolve().parent.parent

# What a key means, for keys whose model has neither a ``description`` nor a comment.
# ``stale_descriptions()`` lists entries that no longer name a key (the docs build fails on them).
DESCRIPTIONS = {
    "SceneFile.render": "image size, background, depth test, multisampling, post-processing",
    "SceneFile.camera": "the camera (eq 4.1) and its projection (eqs 4.2, 4.3)",
    "SceneFile.params": "named parameters for expressions (`crane.turn = 30` or `{ value, min, max, step }`)",
    "SceneFile.views": "several viewports, each with its own camera (Exercise 4.2)",
    "SceneFile.lights": ("light sources (section 5.2); none: lit materials get a default white directional light "
                         "from above, left of and behind the camera (`[render] default_light = false` turns it off)"),
    "SceneFile.materials": "named materials that objects can refer to",
    "SceneFile.objects": "the scene graph: objects with meshes, materials and transforms",
    "SceneFile.menu": "extra entries for the viewer's pop-up menu (section 10.2)",
    "RenderSection.size": "[width, height] in pixels, each 1..16384",
    "RenderSection.background": "clear colour, RGB or RGBA in 0..1",
    "RenderSection.depth_test": "hidden-surface removal with the depth buffer (Listing 4.1)",
    "RenderSection.samples": "multisample antialiasing samples (section 9.3); 0 is off",
    "RenderSection.post": "image effects applied to the frame (chapter 9), e.g. `\"grayscale\"`",
    "RenderSection.output": "`srgb` encodes the frame for display; `linear` writes the shader's values",
    "CameraSection.projection": "perspective (eq 4.3) or parallel (eq 4.2)",
    "CameraSection.eye": "camera position",
    "CameraSection.target": "the point looked at",
    "CameraSection.up": "the up vector (not parallel to target − eye)",
    "CameraSection.fovy": "full vertical field of view, degrees",
    "CameraSection.near": "near clipping plane distance (> 0 for perspective)",
    "CameraSection.far": "far clipping plane distance (> near)",
    "CameraSection.left": "parallel view bounds in eye coordinates (all four, or none)",
    "CameraSection.right": "see `left`",
    "CameraSection.bottom": "see `left`",
    "CameraSection.top": "see `left`",
    "CameraSection.fit": "move the near/far planes and bounds so the whole scene is seen (Exercises 4.2, 4.3)",
    "ViewSection.name": "a label for the view",
    "ViewSection.viewport": "[x, y, width, height] as fractions of the image, origin bottom left",
    "ViewSection.camera": "this view's camera",
    "LightSection.name": "a label (animation tracks and menus refer to it)",
    "LightSection.type": "directional, positional (`point`) or spot (section 5.2)",
    "LightSection.direction": "where the rays travel (directional, spot); L = −direction",
    "LightSection.La": "ambient intensity (eq 5.1)",
    "LightSection.Ld": "diffuse intensity (eq 5.2)",
    "LightSection.Ls": "specular intensity (eq 5.4)",
    "LightSection.attenuation": "[a, b, c] of 1 / (a + b·d + c·d²) (eq 5.6)",
    "LightSection.cutoff": "spot cut-off angle δ, degrees (figure 5.5)",
    "LightSection.exponent": "spot exponent: fall-off towards the cone's edge",
    "MaterialSection.color": "kd and ka together (ka = 0.2·color unless given)",
    "MaterialSection.ka": "ambient reflectance",
    "MaterialSection.kd": "diffuse reflectance",
    "MaterialSection.ks": "specular reflectance",
    "MaterialSection.shininess": "the specular exponent α (eq 5.4)",
    "MaterialSection.alpha": "opacity for transparency (section 7.1)",
    "MaterialSection.shading": "unlit, flat, Gouraud (Listing 5.2) or Phong (Listing 5.3)",
    "ObjectSection.name": "a label; `--set`, picking and animation tracks refer to it",
    "ObjectSection.mesh": "a primitive (`cube`, `sphere`, … `teapot`), a mesh file relative to the scene "
                          "(with its materials, textures and parts: see [Mesh files](#mesh-files)), "
                          "or a table `{ primitive = \"torus\", … }`",
    "ObjectSection.color": "colour of an unlit object (and default kd)",
    "ObjectSection.material": "a Table 5.1 name, a `[materials]` name, or a table",
    "ObjectSection.shading": "overrides the material's shading",
    "ObjectSection.blend": "`alpha` (eq 7.1) or `additive` (eq 7.2) for transparent objects",
    "ObjectSection.double_sided": "draw back faces too (no culling)",
    "ObjectSection.vertex_colors": "use the mesh's per-vertex colours when it has them (Exercise 2.3)",
    "ObjectSection.normals": "where normals come from: the file, smooth (positions welded, creases above "
                             "`crease_angle` kept), flat, or `auto` (the file's, else smooth over shared vertices)",
    "ObjectSection.crease_angle": "with `normals = \"smooth\"`: edges between faces more than this many degrees "
                                  "apart stay sharp (see [Mesh files](#mesh-files))",
    "ObjectSection.wireframe": "draw the edges over the fill (figure 2.2), optionally in a colour",
    "ObjectSection.texture": "image file(s) relative to the scene, or tables with sampler settings (chapter 6)",
    "ObjectSection.texcoords": "texture coordinates from the mesh or generated from the position (figure 6.3)",
    "ObjectSection.transform": "operations multiplied left to right (see [Transform operations](#transform-operations))",
    "ObjectSection.children": "objects whose transforms are relative to this one (a hierarchy, Exercise 3.5)",
    "ObjectSection.visible": "a boolean or an expression",
    "ObjectSection.pickable": "whether picking (section 10.3) can select it",
    "TextureSection.file": "image file relative to the scene (PNG, JPEG, … or raw `.rgb` with width/height)",
    "TextureSection.unit": "texture unit (default: the next free one)",
    "TextureSection.wrap": "wrap mode in s and t, or one for both (figure 6.2)",
    "TextureSection.filter": "minification filter; `mipmap` builds mipmaps",
    "TextureSection.width": "width of a raw `.rgb` file (Listing 6.1)",
    "TextureSection.height": "height of a raw `.rgb` file",
    "TextureSection.scale": "texture coordinates multiplied by [s, t] (repeats)",
    "TextureSection.mode": "how the texel combines with the lit colour",
}


# What a ``mesh = "file"`` brings with it (sintesis.geometry.io, sintesis.scene.mesh_file_nodes).
MESH_FILES = [
    "", "## Mesh files { #mesh-files }", "",
    "`mesh = \"model.obj\"` (or `{ file = \"…\" }`) reads OBJ (with its `.mtl`), glTF/GLB, STL, PLY, OFF and the "
    "other formats trimesh reads, relative to the scene file. The file brings:", "",
    "- **Vertices as the file's corners.** An OBJ face corner `v/vt/vn` is one vertex per distinct triple: a "
    "position used with two texture coordinates (a seam) or two normals (a crease, per-face `vn`) is two "
    "vertices. Negative (relative) indices are read; polygons become triangle fans. A PLY stored as triangle "
    "strips (`element tristrips`) is converted to triangles.",
    "- **Its materials,** used when the object gives no `material`: an OBJ's `.mtl` as written (`Kd` → kd and "
    "colour, `Ka` → ka, `Ks` → ks, `Ns` → shininess, `d` (or 1 − `Tr`) → alpha), a glTF material mapped to the "
    "Phong model by this rule: kd = base·(1 − metallic), ks = 0.04·(1 − metallic) + base·metallic, "
    "shininess = 2/α² − 2 with α = roughness² (clamped to 1…1000), ka = 0.2·base; `alphaMode = \"BLEND\"` "
    "gives alpha = the base colour's alpha (`MASK` is drawn opaque), `doubleSided` draws back faces. "
    "Shading is Phong. The object's own `material` (and `texture`) override the file's; `shading`, `alpha`, "
    "`double_sided` and the technique keys apply on top of either.",
    "- **Its textures:** `map_Kd` / `baseColorTexture` modulate the lit colour (as `texture =` does); `map_Bump`, "
    "`bump`, `norm` / `normalTexture` become a normal map (`bump = { kind = \"normal_map\" }`, tangents made "
    "from the texture coordinates). Files are resolved against the mesh file's folder and must lie inside "
    "the scene's folder (`--allow-outside` lifts that); images embedded in a GLB are used as they are. A "
    "missing `.mtl` or texture, or one outside the folder, is a one-line warning and the object is drawn "
    "without it.",
    "- **Its parts and hierarchy.** A glTF's nodes, or an OBJ's `o`/`g` groups and `usemtl` materials when "
    "there are several, become child nodes of the object, named as in the file (a repeated name gets `.1`, "
    "`.2`, …), with the file's node transforms; picking names the part (`car/body/wheel`: the object, then the file's node names). The object's "
    "`transform` applies to all of them; a file of one part stays one node.",
    "- **Normals:** `normals = \"auto\"` keeps the file's (`vn`, glTF `NORMAL`) and makes smooth ones over "
    "shared vertices where it has none. `normals = \"smooth\"` first welds positions equal to 10⁻⁶ (in the "
    "file's units), then averages, at each corner, the area-weighted normals of the faces around it that lie "
    "within `crease_angle` degrees (default 60) of its own face: an STL becomes smooth and its sharp edges "
    "stay sharp, as trimesh's `smooth_shaded` and Blender's auto-smooth do.",
    "",
    "Sizes are checked before the large reads: `SINTESIS_MAX_MESH_FILE_BYTES`, `SINTESIS_MAX_MESH_FACES` (from "
    "the OBJ's `f` lines, the STL's and PLY's headers, the glTF's accessors) and `SINTESIS_MAX_MESH_VERTICES`. "
    "A binary STL shorter than its header's triangle count says *truncated*. `sintesis mesh info FILE` lists "
    "the parts, materials and textures (found or missing) a file brings.",
]


def _models():
    sys.path.insert(0, str(ROOT / "src"))
    from pydantic import BaseModel
    from sintesis.scene import schema
    return BaseModel, schema

# The value each transform operation takes (``sintesis.scene.node.op_matrix``).
OP_SHAPES = {"translate": "[x, y, z]", "rotate": "[degrees, x, y, z]: an angle about an axis (section 3.4)",
             "rotate_x": "degrees", "rotate_y": "degrees", "rotate_z": "degrees",
             "scale": "a number or [sx, sy, sz]", "matrix": "16 numbers, row by row"}


def field_comments(cls) -> dict[str, str]:
    """``{field: comment}`` from ``name: type = default  # comment`` lines of a class's source."""
    try:
        src = inspect.getsource(cls)
    except (OSError, TypeError):
        return {}
    out: dict[str, str] = {}
    line_field: dict[int, str] = {}
    for i, line in enumerate(src.splitlines(), 1):
        m = re.match(r"^    ([A-Za-z_]\w*)\s*:", line)
        if m:
            line_field[i] = m.group(1)
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type == tokenize.COMMENT and tok.start[0] in line_field:
            out[line_field[tok.start[0]]] = tok.string.lstrip("# ").strip()
    return out


def _is_model(tp) -> bool:
    BaseModel, _ = _models()
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def _args(tp):
    return [a for a in typing.get_args(tp) if a is not type(None)]


def _is_union(tp) -> bool:
    return typing.get_origin(tp) in (Union, types.UnionType)


def type_text(tp, anchors: dict) -> str:
    """A reader's name for a type: ``number or expression``, ``[3 numbers]``, a link to a section."""
    _, schema = _models()
    if tp is typing.Any:
        return "any"
    if tp is getattr(schema, "Number", None) or (_is_union(tp) and set(_args(tp)) == {float, str}):
        return "number or expression"
    if _is_model(tp):
        return f"[{tp.__name__}](#{anchors[tp]})" if tp in anchors else tp.__name__
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        return type_text(typing.get_args(tp)[0], anchors)
    if origin is Literal:
        return " \\| ".join(f'`{json.dumps(a)}`' for a in typing.get_args(tp))
    if _is_union(tp):
        parts = [type_text(a, anchors) for a in _args(tp)]
        return " or ".join(dict.fromkeys(parts))
    if origin is list:
        (inner,) = typing.get_args(tp) or (typing.Any,)
        return f"array of {type_text(inner, anchors)}"
    if origin is dict:
        args = typing.get_args(tp)
        return f"table of {type_text(args[1], anchors)}" if args else "table"
    return {bool: "boolean", int: "integer", float: "number", str: "string"}.get(tp, getattr(tp, "__name__", str(tp)))


def _limits(field) -> str:
    parts = []
    for m in field.metadata:
        for attr, sym in (("ge", "≥"), ("gt", ">"), ("le", "≤"), ("lt", "<")):
            v = getattr(m, attr, None)
            if v is not None:
                parts.append(f"{sym} {v:g}" if isinstance(v, (int, float)) else f"{sym} {v}")
    return ", ".join(parts)


def toml_value(v) -> str:
    """One TOML value (inline)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {toml_value(x)}" for k, x in v.items()) + " }" if v else "{}"
    if v is None:
        return '""'
    return json.dumps(str(v))


def _key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k)


def walk(root) -> list[tuple[str, type]]:
    """``(path, model)`` for every section reachable from ``root``, first path first (``objects[].texture``)."""
    seen: dict[type, str] = {}
    order: list[tuple[str, type]] = []

    def models_in(tp):
        if _is_model(tp):
            yield tp, ""
            return
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            yield from models_in(typing.get_args(tp)[0])
        elif _is_union(tp):
            for a in _args(tp):
                yield from models_in(a)
        elif origin is list:
            for m, suffix in models_in(typing.get_args(tp)[0]):
                yield m, "[]" + suffix
        elif origin is dict:
            for m, suffix in models_in(typing.get_args(tp)[1]):
                yield m, ".NAME" + suffix

    def visit(model, path):
        if model in seen:
            return
        seen[model] = path
        order.append((path, model))
        for name, f in model.model_fields.items():
            for sub, suffix in models_in(f.annotation):
                visit(sub, f"{path}.{name}{suffix}" if path else f"{name}{suffix}")
    visit(root, "")
    return order


def _example_scenes() -> list[tuple[str, dict]]:
    out = []
    for p in sorted((ROOT / "examples" / "scenes").rglob("*.toml")):
        try:
            with open(p, "rb") as f:
                out.append((p.relative_to(ROOT).as_posix(), tomllib.load(f)))
        except (OSError, tomllib.TOMLDecodeError):
            continue
    return out


def _resolve(data, path: str) -> list:
    """Every value at a section path (``objects[].material``) in a parsed scene, dicts only."""
    values = [data]
    for part in [p for p in re.split(r"\.(?![^\[]*\])", path) if p]:
        name, is_list = (part[:-2], True) if part.endswith("[]") else (part, False)
        nxt = []
        for v in values:
            if not isinstance(v, dict):
                continue
            if name == "NAME":
                items = list(v.values())
            elif name.endswith(".NAME"):
                items = list(v.get(name[:-5], {}).values()) if isinstance(v.get(name[:-5]), dict) else []
            elif name in v:
                items = [v[name]]
            else:
                items = []
            for it in items:
                nxt += [x for x in it if isinstance(x, dict)] if (is_list and isinstance(it, list)) else [it]
        values = nxt
        if path.endswith("children[]") and not values:
            break
    return [v for v in values if isinstance(v, dict)]


def _header(path: str) -> list[str]:
    """TOML table headers that open the section at ``path``."""
    if not path:
        return []
    parts = path.replace(".NAME", ".example").split(".")
    lines, prefix = [], []
    for i, part in enumerate(parts):
        is_list = part.endswith("[]")
        name = part[:-2] if is_list else part
        prefix.append(name)
        last = i == len(parts) - 1
        if is_list:
            lines.append(f"[[{'.'.join(prefix)}]]")
        elif last:
            lines.append(f"[{'.'.join(prefix)}]")
        if not last and is_list:
            lines.append("# …")
    return lines


def example(path: str, model, scenes) -> tuple[str, str]:
    """(TOML text, where it comes from) for a section: the richest use in an example scene, else its defaults."""
    best, where = None, ""
    keys = set(model.model_fields)
    for name, data in scenes:
        for v in _resolve(data, path):
            if set(v) <= keys and v and (best is None or len(v) > len(best)):
                best, where = v, name
    if best is None:
        best = {}
        for k, f in model.model_fields.items():
            if f.is_required():
                best[k] = "…"
            elif f.default is not None and not _is_model(type(f.default)) and f.default not in ([], {}):
                best[k] = f.default
        where = ""
    lines = _header(path)
    for k, v in best.items():
        lines.append(f"{_key(k)} = {toml_value(v)}")
    return "\n".join(lines), where


def _default(f) -> str:
    if f.is_required():
        return "**required**"
    d = f.get_default(call_default_factory=True)
    if d is None:
        return "—"
    if _is_model(type(d)):
        return "(the section's defaults)"
    text = toml_value(d)
    return f"`{text}`" if len(text) <= 60 else f"`{text[:57]}…`"


def stale_descriptions() -> list[str]:
    """Entries of :data:`DESCRIPTIONS` that name no key of the schema, and transform operations without a shape."""
    _, schema = _models()
    from sintesis.scene import node
    fields = {f"{m.__name__}.{k}" for _, m in walk(schema.SceneFile) for k in m.model_fields}
    return sorted(set(DESCRIPTIONS) - fields) + [f"OP_SHAPES[{op!r}] (missing)" for op in node.OPS
                                                 if op not in OP_SHAPES]


def _title(path: str) -> str:
    if not path:
        return "The top level"
    return path.replace(".NAME", ".‹name›")


def _anchor(model) -> str:
    return model.__name__.lower()


def generate() -> str:
    """The whole scene-file reference page (Markdown)."""
    _, schema = _models()
    from sintesis.scene import node, expressions
    sections = walk(schema.SceneFile)
    anchors = {m: _anchor(m) for _, m in sections}
    scenes = _example_scenes()
    uses: dict[type, set[str]] = {}
    for path, model in sections:
        for name, data in scenes:
            if _resolve(data, path) if path else True:
                if path:
                    uses.setdefault(model, set()).add(name)
    out = [
        "# Scene files",
        "",
        "Generated from the pydantic models in `src/sintesis/scene/schema.py` (and the chapter modules",
        "they include) at every docs build, so it lists exactly what the loader accepts. Scene files are",
        "TOML; **unknown keys are errors**, so a misspelt key never passes silently. Angles are degrees.",
        "A number that may change at render time also accepts an *expression* string over `[params]`",
        'and `time` (`rotate = ["crane.turn", 0, 1, 0]`, `alpha = "0.5 + 0.5 * sin(time)"`).',
        "",
        "`base = \"other.toml\"` at the top starts from another scene and merges this one over it: tables",
        "merge key by key, and `objects`, `lights`, `particles`, `mirrors` and `views` are added to the base's",
        "(`replace = [\"objects\"]` at the top replaces the named arrays instead; other arrays replace);",
        "`sintesis render scene.toml --set name=value` overrides a parameter or key from the command line.",
        "",
        "## Sections",
        "",
        "| Section | Model | Used in |",
        "|---|---|---|",
    ]
    for path, model in sections:
        used = ", ".join(f"`{Path(u).name}`" for u in sorted(uses.get(model, ()))[:4])
        more = len(uses.get(model, ())) - 4
        used += f" and {more} more" if more > 0 else ""
        out.append(f"| [`{_title(path)}`](#{anchors[model]}) | `{model.__name__}` | {used or '—'} |")
    out.append("")
    for path, model in sections:
        out += [f"## `{_title(path)}` {{ #{anchors[model]} }}", ""]
        doc = inspect.getdoc(model)
        if doc and doc != inspect.getdoc(model.__mro__[1]) and not doc.startswith("Usage docs"):
            out += [doc, ""]
        comments = field_comments(model)
        out += ["| Key | Type | Default | Limits | Description |", "|---|---|---|---|---|"]
        for name, f in model.model_fields.items():
            desc = f.description or comments.get(name) or DESCRIPTIONS.get(f"{model.__name__}.{name}", "")
            desc = desc.replace("|", r"\|")
            out.append(f"| `{name}` | {type_text(f.annotation, anchors)} | {_default(f)} | "
                       f"{_limits(f) or ''} | {desc} |")
        if not path:  # the top level: a whole (small) example scene, verbatim
            smallest = min((ROOT / "examples" / "scenes").glob("*.toml"), key=lambda p: p.stat().st_size)
            text, where = smallest.read_text(encoding="utf-8").strip(), smallest.relative_to(ROOT).as_posix()
        else:
            text, where = example(path, model, scenes)
        if text.strip():
            out += ["", f"Example ({'from `' + where + '`' if where else 'the defaults'}):", "",
                    "```toml", text, "```"]
        out.append("")
    out += ["## Transform operations { #transform-operations }", "",
            "Each entry of an object's `transform` array is a table with exactly one of these keys; the",
            "array multiplies left to right (`[T, R, S]` is M = T·R·S, so S acts first).", "",
            "| Operation | Value |", "|---|---|"]
    for op in node.OPS:
        out.append(f"| `{op}` | {OP_SHAPES.get(op, '')} |")
    out += MESH_FILES
    out += ["", "## Expressions { #expressions }", "",
            "Strings where a number is expected are evaluated by a restricted parser (no code runs): "
            "numbers, `+ - * / // % **`, comparisons, the names in `[params]` (dotted, e.g. `crane.turn`), "
            "`time`, the constants " + ", ".join(f"`{c}`" for c in expressions.CONSTANTS)
            + " and the functions " + ", ".join(f"`{n}`" for n in expressions.FUNCTIONS) + ".", ""]
    return "\n".join(out)


if __name__ == "__main__":
    sys.stdout.write(generate())

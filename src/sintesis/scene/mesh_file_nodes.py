"""What a ``mesh = "file"`` object brings from its file: the file's materials, textures and node hierarchy.

- **Materials.** When the scene gives the object no ``material``, each part is
  drawn with the file's own (Phong shading): an OBJ's ``.mtl`` terms as written
  (``Kd`` → kd and colour, ``Ka`` → ka, ``Ks`` → ks, ``Ns`` → shininess, ``d`` →
  alpha), a glTF material by the rule of
  :func:`~sintesis.geometry.meshfile.phong_from_metallic_roughness`. The scene's
  ``material`` (and ``texture``) override the file's; ``shading``, ``alpha`` and
  the other object keys apply on top of either.
- **Textures.** ``map_Kd`` / ``baseColorTexture`` becomes the object's texture
  (modulating the lit colour, as ``texture =`` does); ``map_Bump``/``bump`` /
  ``normalTexture`` a normal map (``bump = { kind = "normal_map" }``). Files
  are resolved against the mesh file's folder and must stay inside the scene's
  folder (``--allow-outside`` lifts that); a missing or outside texture is a
  one-line warning and the part is drawn without it.
- **Hierarchy.** A file of several parts (a glTF's nodes, an OBJ's ``o``/``g``
  groups or materials) becomes child nodes of the object, named as in the file,
  with the file's node transforms, so picking names the part.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..geometry.meshfile import FileMaterial, MeshFile, MeshPart, warn
from .material import Material
from .node import Node

if TYPE_CHECKING:  # pragma: no cover
    from .loader import _Builder


def file_material(builder: "_Builder", fm: FileMaterial | None) -> Material | None:
    """The :class:`Material` a file's material gives (textures read now), or None when the file has none."""
    if fm is None:
        return None
    key = ("file material", id(fm))
    if key in builder.meshes:
        return builder.meshes[key]
    kd = fm.kd if fm.kd is not None else (0.8, 0.8, 0.8)
    values = dict(color=kd, kd=kd, shading="phong", name=fm.name, double_sided=fm.double_sided)
    if fm.ka is not None:
        values["ka"] = fm.ka
    if fm.ks is not None:
        values["ks"] = fm.ks
    if fm.shininess is not None:
        values["shininess"] = fm.shininess
    if fm.alpha is not None:
        values["alpha"] = fm.alpha
    textures = []
    tex = _texture(builder, fm.texture, fm.texture_image, f"{fm.name} texture", "mipmap")
    if tex is not None:
        textures.append(tex)
    values["textures"] = textures
    normal = _texture(builder, fm.normal_map, fm.normal_image, f"{fm.name} normal map", "linear")
    if normal is not None:
        from .sections.realism import Bump
        values["features"] = {"bump": Bump("normal_map", normal)}
    mat = builder.meshes[key] = Material(**values)
    return mat


def _texture(builder: "_Builder", path: Path | None, image: np.ndarray | None, label: str, filt: str):
    from ..textures import Texture2D
    if image is not None:
        return Texture2D(image, filter=filt, name=label)
    if path is None:
        return None
    p = Path(path).resolve()
    if not builder.allow_outside and not p.is_relative_to(builder.base):
        _warn(builder, f"{builder.path}: {builder.where}{path.name!r} ({label}) is outside the scene's folder; "
                       "not used (use --allow-outside to permit it)")
        return None
    if not p.is_file():
        _warn(builder, f"{builder.path}: {builder.where}texture {path.name!r} of the mesh file is missing; "
                       "drawn without it")
        return None
    builder.files.append(p)
    if filt == "mipmap":
        spec = {"file": p.name, "path": p, "unit": 0}
        spec["texture"] = builder.texture(spec)
        return spec
    from ..textures import load_texture
    return load_texture(p, filter=filt)


def confine(builder: "_Builder", mf: MeshFile, ref: str) -> None:
    """A mesh file's companions outside the scene's folder: a glTF buffer is an error (the geometry would
    come from outside), an image a warning (the file's textures are not used)."""
    if builder.allow_outside:
        return
    from ..errors import SceneError
    outside = [f for f in mf.files if not f.is_relative_to(builder.base)]
    for f in outside:
        if f.suffix.lower() in (".bin", ".glbin", ".buffer"):
            raise SceneError(f"{builder.path}: {builder.where}{ref!r} reads {f.name!r} from outside the scene's "
                             "folder (use --allow-outside to permit it)")
    if outside:
        _warn(builder, f"{builder.path}: {builder.where}{ref!r} names {outside[0].name!r}, outside the scene's "
                       "folder; the file's textures are not used (use --allow-outside to permit it)")
        for m in mf.materials():
            m.texture_image = m.normal_image = None
            m.texture = m.normal_map = None
        mf.files = [f for f in mf.files if f not in outside]


def _warn(builder: "_Builder", message: str) -> None:
    seen = builder.meshes.setdefault(("warned",), set())
    if message not in seen:
        seen.add(message)
        warn(message)


def part_nodes(builder: "_Builder", o, mf: MeshFile, prepare, program=None) -> list[Node]:
    """Child nodes for a file of several parts. ``prepare(mesh, file_material)`` → (mesh, material)."""
    def node(part: MeshPart) -> Node:
        mesh, material = None, None
        if part.mesh is not None:
            mesh, material = prepare(part.mesh, file_material(builder, part.material))
        else:
            material = Material()
        matrix = None if part.matrix is None else np.asarray(part.matrix, dtype=np.float32)
        return Node(name=part.name, mesh=mesh, material=material, transform=matrix,
                    children=[node(c) for c in part.children], pickable=o.pickable, program=program)
    return [node(p) for p in mf.parts]

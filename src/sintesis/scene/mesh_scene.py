"""A quick look at a mesh file: the scene ``sintesis render model.obj`` and ``sintesis view model.obj`` draw.

The mesh is lit by a key light and a softer fill from the other side, with a neutral Phong material
(both faces lit, so a mesh wound either way shows) and a camera that frames it from above and in front
(``camera.fit``). Normals are the file's, or smooth ones where it has none; a faceted mesh (a box, a
low-poly model: its corners' normals more than 30° off their faces') is drawn flat instead. It is built as a scene file would be, so
``--set`` overrides work on it as on any scene (``--set render.background=[0,0,0]``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable

SCENE_SUFFIXES = (".toml",)


def is_mesh_file(path: str | Path) -> bool:
    """Whether a command's file argument is a mesh file (anything but a ``.toml`` scene file)."""
    return Path(path).suffix.lower() not in SCENE_SUFFIXES


def mesh_table(path: str | Path) -> dict:
    """The scene-file table of the quick look at the mesh file ``path`` (named relative to its folder)."""
    return {
        "render": {"size": [800, 600], "background": [0.92, 0.93, 0.95], "samples": 4},
        "camera": {"eye": [3.0, 2.0, 4.0], "target": [0.0, 0.0, 0.0], "fit": True},
        "lights": [
            {"name": "key", "type": "directional", "direction": [-0.3, -1.0, -0.6],
             "La": [0.5, 0.5, 0.5], "Ld": [0.9, 0.9, 0.9], "Ls": [0.6, 0.6, 0.6]},
            {"name": "fill", "type": "directional", "direction": [0.6, -0.2, 0.5],
             "La": [0.0, 0.0, 0.0], "Ld": [0.3, 0.3, 0.32], "Ls": [0.0, 0.0, 0.0]},
        ],
        "objects": [{"name": Path(path).stem, "mesh": {"file": Path(path).name}, "double_sided": True,
                     "material": {"color": [0.72, 0.70, 0.66], "ks": [0.25, 0.25, 0.25], "shininess": 32.0,
                                  "shading": "phong"}}],
    }


def load_mesh_scene(path: str | Path, overrides: Iterable[str] = (), allow_outside: bool = False):
    """The quick-look :class:`~sintesis.scene.Scene` of a mesh file (``overrides`` as ``--set`` gives them)."""
    from .loader import apply_overrides, build_scene
    path = Path(path)
    raw = apply_overrides(mesh_table(path), overrides, path)
    scene = build_scene(raw, path, allow_outside)
    for node in scene.nodes:
        if node.mesh is not None and node.mesh.is_surface and faceted(node.mesh):
            node.mesh = node.mesh.flat_shaded()
    return scene


def faceted(mesh, degrees: float = 30.0) -> bool:
    """Whether most corners' normals are more than ``degrees`` off their triangle's (a box, a low-poly model)."""
    import numpy as np
    t = mesh.triangles()
    if len(t) == 0 or not mesh.has("normal"):
        return False
    fn = mesh.face_normals()
    vn = np.asarray(mesh.attributes["normal"], dtype=np.float64)[t]  # (T, 3 corners, 3)
    vn /= np.maximum(np.linalg.norm(vn, axis=2, keepdims=True), 1e-12)
    cos = np.abs(np.einsum("tk,tck->tc", fn, vn))  # either winding
    return bool(np.median(cos) < np.cos(np.radians(degrees)))


def load_any(path: str | Path, overrides: Iterable[str] = (), allow_outside: bool = False):
    """A scene file, or the quick look at a mesh file: what ``sintesis render`` and ``view`` open."""
    from .loader import load_scene
    if is_mesh_file(path):
        scene = load_mesh_scene(path, overrides, allow_outside)
    else:
        scene = load_scene(path, overrides, allow_outside=allow_outside)
    return scene

"""What a mesh file brings with it: its parts (meshes), their materials and textures, their node hierarchy.

Plain data, read by :func:`sintesis.geometry.io.load_mesh_file`; the scene loader turns
it into child nodes and :class:`~sintesis.scene.Material` values
(:mod:`sintesis.scene.mesh_file_nodes`).

A :class:`FileMaterial` keeps the file's own terms: an OBJ's ``.mtl`` (``Kd``,
``Ka``, ``Ks``, ``Ns``, ``d``, ``map_Kd``, ``map_Bump``/``bump``) as written; a
glTF material's metallic-roughness terms are already mapped to the book's Phong
model by :func:`phong_from_metallic_roughness`.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .mesh import Mesh


@dataclass
class FileMaterial:
    """A material as the mesh file gives it. Colours are linear RGB in [0, 1]; None where the file is silent."""

    name: str = ""
    kd: tuple[float, float, float] | None = None
    ka: tuple[float, float, float] | None = None
    ks: tuple[float, float, float] | None = None
    shininess: float | None = None
    alpha: float | None = None
    texture: Path | None = None  # map_Kd / baseColorTexture as a file (resolved against the mesh file)
    texture_image: np.ndarray | None = None  # an image embedded in the file (GLB), (H, W, C) uint8, top row first
    normal_map: Path | None = None  # map_Bump / bump / normalTexture as a file
    normal_image: np.ndarray | None = None
    double_sided: bool = False
    source: str = ""  # "mtl" or "gltf"

    def describe(self) -> str:
        """One line for ``sintesis mesh info``."""
        out = []
        for k in ("kd", "ka", "ks"):
            v = getattr(self, k)
            if v is not None:
                out.append(f"{k.capitalize()} {' '.join(f'{x:.3g}' for x in v)}")
        if self.shininess is not None:
            out.append(f"Ns {self.shininess:.3g}")
        if self.alpha is not None and self.alpha < 1:
            out.append(f"d {self.alpha:.3g}")
        if self.texture is not None or self.texture_image is not None:
            out.append("texture " + (self.texture.name if self.texture is not None else
                                     "embedded {}×{}".format(self.texture_image.shape[1], self.texture_image.shape[0])))
        if self.normal_map is not None or self.normal_image is not None:
            out.append("normal map " + (self.normal_map.name if self.normal_map is not None else "embedded"))
        if self.double_sided:
            out.append("double-sided")
        return f"{self.name or '(unnamed)'}: " + (", ".join(out) or "no terms")


@dataclass
class MeshPart:
    """One node of the file: a name, a mesh (or None for a pure transform), its material, its children."""

    name: str
    mesh: Mesh | None = None
    material: FileMaterial | None = None
    matrix: np.ndarray | None = None  # (4, 4) relative to the parent; None for the identity
    children: list["MeshPart"] = field(default_factory=list)

    def walk(self, parent: np.ndarray | None = None):
        """(part, world matrix) for this part and every part below it."""
        m = parent if self.matrix is None else (self.matrix if parent is None else parent @ self.matrix)
        yield self, m
        for c in self.children:
            yield from c.walk(m)


@dataclass
class MeshFile:
    """A mesh file read whole: its top-level parts and the warnings met (a missing ``.mtl`` or texture)."""

    path: Path
    parts: list[MeshPart]
    warnings: list[str] = field(default_factory=list)
    whole: Mesh | None = None  # the file's mesh as stored, vertices numbered as in the file (OBJ)
    files: list[Path] = field(default_factory=list)  # companion files read (an OBJ's .mtl): what a watcher watches

    def walk(self):
        for p in self.parts:
            yield from p.walk()

    @property
    def single(self) -> bool:
        """One mesh, no transform, no children: the file is one object."""
        return len(self.parts) == 1 and not self.parts[0].children and self.parts[0].matrix is None \
            and self.parts[0].mesh is not None

    def materials(self) -> list[FileMaterial]:
        seen: dict[int, FileMaterial] = {}
        for p, _ in self.walk():
            if p.material is not None:
                seen.setdefault(id(p.material), p.material)
        return list(seen.values())

    def merged(self) -> Mesh:
        """Every part's mesh in file coordinates (node transforms applied), as one mesh."""
        if self.whole is not None:
            return self.whole
        meshes = []
        for p, m in self.walk():
            if p.mesh is not None:
                meshes.append(p.mesh if m is None else p.mesh.transformed(m))
        if len(meshes) == 1:
            return meshes[0]
        out = Mesh.merge(meshes)
        out.name = self.path.stem
        return out


def phong_from_metallic_roughness(base: tuple[float, float, float], metallic: float, roughness: float) \
        -> tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float], float]:
    """(ka, kd, ks, shininess) for a glTF metallic-roughness material, by this rule:

    kd = base·(1 − metallic) (metals have no diffuse colour); ks = 0.04·(1 − metallic) + base·metallic
    (the 4 % reflectance of dielectrics, the base colour of metals); shininess = 2/α² − 2 with
    α = roughness², the Blinn-Phong exponent whose lobe matches the GGX lobe's width (Walter et al.
    2007), clamped to [1, 1000]; ka = 0.2·base, the book's default ambient, so that metals are not black.
    """
    b = np.clip(np.asarray(base, dtype=np.float64)[:3], 0.0, 1.0)
    m = float(np.clip(metallic, 0.0, 1.0))
    r = float(np.clip(roughness, 0.0, 1.0))
    kd = b * (1.0 - m)
    ks = 0.04 * (1.0 - m) + b * m
    a = max(r * r, 1e-3)
    shininess = float(np.clip(2.0 / (a * a) - 2.0, 1.0, 1000.0))
    t = lambda v: tuple(float(x) for x in v)  # noqa: E731
    return t(0.2 * b), t(kd), t(ks), shininess


def warn(message: str) -> None:
    """One line on stderr: a mesh file's missing companion (``.mtl``, texture) is not an error."""
    print(f"sintesis: warning: {message}", file=sys.stderr)

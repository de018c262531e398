"""Mesh files: OBJ, STL, PLY, OFF, glTF … through trimesh (a maintained library)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .mesh import Mesh
from ..errors import MeshError
from ..limits import limit



def load_mesh(path: str | Path) -> Mesh:
    """Read a mesh file as stored (no merging or re-winding): positions, and normals/uv where present."""
    p = Path(path)
    if not p.is_file():
        raise MeshError(f"{p}: no such mesh file")
    if p.stat().st_size > limit("MESH_FILE_BYTES"):
        raise MeshError(f"{p}: {p.stat().st_size} bytes is over the mesh file limit of {limit('MESH_FILE_BYTES')} "
                        f"(SINTESIS_MAX_MESH_FILE_BYTES)")
    try:
        import trimesh
        loaded = trimesh.load(p, force="mesh", process=False, maintain_order=True)
    except Exception as exc:  # trimesh raises many types for bad files
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise MeshError(f"{p}: cannot read mesh ({msg})") from None
    verts = getattr(loaded, "vertices", None)
    faces = getattr(loaded, "faces", None)
    if verts is None or faces is None or len(verts) == 0 or len(faces) == 0:
        raise MeshError(f"{p}: the file has no triangles")
    if len(verts) > limit("MESH_VERTICES"):
        raise MeshError(f"{p}: {len(verts)} vertices is over the limit of {limit('MESH_VERTICES')} "
                        f"(SINTESIS_MAX_MESH_VERTICES)")
    attrs = {"position": np.asarray(verts, dtype=np.float64)}  # Mesh casts it, checking the float32 range
    # trimesh keeps normals read from the file (OBJ "vn") in its cache; it never invents them here.
    vn = _obj_normals(p) if p.suffix.lower() == ".obj" else None
    uv = getattr(getattr(loaded, "visual", None), "uv", None)
    if uv is not None and len(uv) == len(verts):
        attrs["texcoord"] = np.asarray(uv, dtype=np.float64)
    if vn is not None and len(vn) == len(verts):
        attrs["normal"] = np.asarray(vn, dtype=np.float64)
    mesh = Mesh(attrs, np.asarray(faces, dtype=np.uint32).reshape(-1), "triangles", name=p.stem)
    return mesh


def _obj_normals(p: Path):
    """Normals written in an OBJ file ("vn"), which trimesh.load does not keep; None if absent."""
    import trimesh
    try:
        with open(p, encoding="utf-8", errors="replace") as f:
            d = trimesh.exchange.obj.load_obj(f, maintain_order=True)
    except Exception:
        return None
    geoms = list(d["geometry"].values()) if "geometry" in d else [d]
    if len(geoms) != 1:
        return None
    return geoms[0].get("vertex_normals")

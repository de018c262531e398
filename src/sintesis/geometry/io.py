"""Mesh files: OBJ (with its ``.mtl``) read by :mod:`.obj`; glTF/GLB, STL, PLY, OFF … through trimesh.

:func:`load_mesh_file` reads everything a file brings (parts, materials,
textures, glTF node hierarchy) as a :class:`~.meshfile.MeshFile`;
:func:`load_mesh` gives the file as one :class:`Mesh` (every part, node
transforms applied), as stored: no merging or re-winding.

Sizes are checked before the large reads: the file's bytes
(``SINTESIS_MAX_MESH_FILE_BYTES``), its faces (``SINTESIS_MAX_MESH_FACES``, from
the OBJ's ``f`` lines, the binary STL's and the PLY's headers, the glTF's
accessors) and its vertices (``SINTESIS_MAX_MESH_VERTICES``).
"""

from __future__ import annotations

import json
import struct
from pathlib import Path

import numpy as np

from .mesh import RESTART, Mesh
from .meshfile import FileMaterial, MeshFile, MeshPart, phong_from_metallic_roughness
from ..errors import MeshError
from ..limits import limit


def load_mesh(path: str | Path) -> Mesh:
    """Read a mesh file as one mesh: positions, and normals/uv where present (every part, transforms applied)."""
    return load_mesh_file(path).merged()


def load_mesh_file(path: str | Path, warn=None) -> MeshFile:
    """Read a mesh file whole: its parts, their materials and textures, the glTF node hierarchy.

    ``warn(message)`` is called for a missing ``.mtl`` or texture (also kept in ``MeshFile.warnings``).
    """
    p = Path(path)
    if not p.is_file():
        raise MeshError(f"{p}: no such mesh file")
    size = p.stat().st_size
    if size > limit("MESH_FILE_BYTES"):
        raise MeshError(f"{p}: {size} bytes is over the mesh file limit of {limit('MESH_FILE_BYTES')} "
                        f"(SINTESIS_MAX_MESH_FILE_BYTES)")
    warnings: list[str] = []

    def note(msg: str) -> None:
        warnings.append(msg)
        if warn is not None:
            warn(msg)

    ext = p.suffix.lower()
    whole = None
    companions: list[Path] = []
    if ext == ".obj":
        parts, whole = _obj_parts(p, note, companions)
    elif ext in (".gltf", ".glb"):
        parts = _gltf_parts(p, note, companions)
    else:
        if ext == ".stl":
            _check_stl(p, size)
        elif ext == ".ply":
            strips = _check_ply(p)
            if strips:
                parts = [MeshPart(p.stem, _ply_strips(p))]
                return MeshFile(p, parts, warnings)
        parts = [MeshPart(p.stem, _trimesh_mesh(p))]
    for part, _ in MeshFile(p, parts).walk():
        if part.mesh is not None:
            _check_vertices(p, part.mesh.vertex_count)
    return MeshFile(p, parts, warnings, whole, companions)


def _check_vertices(p: Path, n: int) -> None:
    if n > limit("MESH_VERTICES"):
        raise MeshError(f"{p}: {n} vertices is over the limit of {limit('MESH_VERTICES')} "
                        f"(SINTESIS_MAX_MESH_VERTICES)")


def _check_faces(p: Path, n: int) -> None:
    if n > limit("MESH_FACES"):
        raise MeshError(f"{p}: {n} faces is over the mesh face limit of {limit('MESH_FACES')} "
                        f"(SINTESIS_MAX_MESH_FACES)")


# --- OBJ ----------------------------------------------------------------------------------
def _obj_parts(p: Path, note, companions: list[Path]) -> tuple[list[MeshPart], Mesh]:
    from .mtl import read_mtl
    from .obj import read_obj
    d = read_obj(p)
    materials: dict[str, FileMaterial] = {}
    for lib in d.mtllibs:
        mp = p.parent / lib.replace("\\", "/")
        if not mp.is_file():
            note(f"{p}: material library {lib!r} not found; the file's materials are not used")
            continue
        materials.update(read_mtl(mp))
        companions.append(mp.resolve())
    attrs = {"position": d.positions}
    if d.texcoords is not None:
        attrs["texcoord"] = d.texcoords
    if d.normals is not None:
        attrs["normal"] = d.normals
    if d.colors is not None:
        attrs["color"] = d.colors
    _check_vertices(p, len(d.positions))
    whole = Mesh(attrs, d.triangles.reshape(-1), "triangles", name=p.stem)
    whole._cache["position_index"] = d.position_index  # the file's v number of each vertex (topology reports)
    named = {m: materials.get(m) for p_ in d.parts for m in [p_.material] if m is not None}
    for m, mat in named.items():
        if mat is None and materials:
            note(f"{p}: material {m!r} is not in the material library")
    if len(d.parts) == 1:
        part = d.parts[0]
        return [MeshPart(p.stem, whole, named.get(part.material) if part.material else None)], whole
    out = []
    for i, part in enumerate(d.parts):
        used, local = np.unique(part.triangles.reshape(-1), return_inverse=True)
        sub = Mesh({k: v[used] for k, v in whole.attributes.items()}, local.astype(np.uint32), "triangles",
                   name=part.name or part.material or f"{p.stem}.{i}")
        sub._cache["position_index"] = d.position_index[used]
        out.append(MeshPart(sub.name, sub, named.get(part.material) if part.material else None))
    _unique_names(out)
    return out, whole


def _unique_names(parts: list[MeshPart]) -> None:
    seen: dict[str, int] = {}
    for part in parts:
        n = seen.get(part.name, 0)
        seen[part.name] = n + 1
        if n:
            part.name = f"{part.name}.{n}"


# --- glTF / GLB ---------------------------------------------------------------------------
def _gltf_json(p: Path) -> dict | None:
    try:
        if p.suffix.lower() == ".glb":
            with open(p, "rb") as f:
                head = f.read(20)
                if len(head) < 20 or head[:4] != b"glTF":
                    return None
                n = struct.unpack("<I", head[12:16])[0]
                return json.loads(f.read(min(n, 1 << 26)))
        return json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        return None


def _gltf_parts(p: Path, note, companions: list[Path]) -> list[MeshPart]:
    doc = _gltf_json(p)
    if doc is not None:
        # the external buffers and images the file names (what a scene's folder confinement checks)
        for item in doc.get("buffers", []) + doc.get("images", []):
            uri = item.get("uri") if isinstance(item, dict) else None
            if isinstance(uri, str) and uri and not uri.startswith("data:"):
                from urllib.parse import unquote
                companions.append((p.parent / unquote(uri)).resolve())
    if doc is not None:  # count the faces from the accessors before trimesh reads the buffers
        acc = doc.get("accessors", [])
        faces = 0
        for mesh in doc.get("meshes", []):
            for prim in mesh.get("primitives", []):
                i = prim.get("indices")
                if isinstance(i, int) and 0 <= i < len(acc):
                    faces += int(acc[i].get("count", 0)) // 3
        _check_faces(p, faces)
    import trimesh
    try:
        scene = trimesh.load(p, force="scene", process=False)
    except Exception as exc:  # trimesh raises many types for bad files
        raise MeshError(f"{p}: cannot read mesh ({_first_line(exc)})") from None
    graph = scene.graph
    children = graph.transforms.children
    edges = graph.transforms.edge_data
    mats: dict[int, FileMaterial] = {}

    def part(parent: str, name: str) -> MeshPart:
        data = edges.get((parent, name), {})
        matrix = np.asarray(data.get("matrix", np.eye(4)), dtype=np.float64)
        geom = data.get("geometry")
        mesh = material = None
        if geom is not None and geom in scene.geometry:
            g = scene.geometry[geom]
            if len(getattr(g, "faces", [])):
                mesh = _from_trimesh(g, name)
                material = _gltf_material(getattr(g.visual, "material", None), mats, p, note)
        kids = [part(name, c) for c in children.get(name, [])]
        return MeshPart(name, mesh, material, None if np.allclose(matrix, np.eye(4)) else matrix, kids)

    roots = [part(graph.base_frame, c) for c in children.get(graph.base_frame, [])]
    if not any(pp.mesh is not None for r in roots for pp, _ in r.walk()):
        raise MeshError(f"{p}: the file has no triangles")
    return roots


def _gltf_material(m, cache: dict, p: Path, note) -> FileMaterial | None:
    if m is None:
        return None
    if id(m) in cache:
        return cache[id(m)]
    out = FileMaterial(name=str(getattr(m, "name", "") or ""), source="gltf")
    base = getattr(m, "baseColorFactor", None)  # glTF's default: white
    b = np.asarray(base if base is not None else [255, 255, 255, 255], dtype=np.float64).reshape(-1)
    if b.max(initial=0) > 1.0:
        b = b / 255.0
    b = np.concatenate([b, np.ones(4)])[:4]
    metallic = getattr(m, "metallicFactor", None)
    roughness = getattr(m, "roughnessFactor", None)
    out.ka, out.kd, out.ks, out.shininess = phong_from_metallic_roughness(
        tuple(b[:3]), 1.0 if metallic is None else metallic, 1.0 if roughness is None else roughness)
    mode = str(getattr(m, "alphaMode", None) or "OPAQUE").upper()
    out.alpha = float(b[3]) if mode == "BLEND" else 1.0
    out.double_sided = bool(getattr(m, "doubleSided", False))
    for attr, key in (("baseColorTexture", "texture_image"), ("normalTexture", "normal_image")):
        img = getattr(m, attr, None)
        if img is not None:
            try:
                arr = np.asarray(img.convert("RGBA" if key == "texture_image" and mode == "BLEND" else "RGB"))
                setattr(out, key, np.ascontiguousarray(arr, dtype=np.uint8))
            except Exception:
                note(f"{p}: material {out.name!r}: its {attr} cannot be read; not used")
    cache[id(m)] = out
    return out


# --- STL, PLY and the rest ----------------------------------------------------------------
def _check_stl(p: Path, size: int) -> None:
    with open(p, "rb") as f:
        head = f.read(84)
    if len(head) < 84:
        if not head.lstrip().lower().startswith(b"solid"):
            raise MeshError(f"{p}: truncated STL file ({size} bytes, shorter than the 84-byte binary header)")
        return
    n = struct.unpack("<I", head[80:84])[0]
    expected = 84 + 50 * n
    if size == expected:
        _check_faces(p, n)
        return
    if head.lstrip().lower().startswith(b"solid"):
        return  # ASCII STL
    if size < expected:
        raise MeshError(f"{p}: truncated STL file: the header says {n} triangles ({expected} bytes), "
                        f"the file has {size} bytes")
    _check_faces(p, n)


def _ply_header(p: Path) -> list[tuple[str, int]]:
    with open(p, "rb") as f:
        head = f.read(1 << 16)
    end = head.find(b"end_header")
    if not head.startswith(b"ply") or end < 0:
        return []
    out = []
    for line in head[:end].decode("ascii", "replace").splitlines():
        w = line.split()
        if len(w) == 3 and w[0] == "element":
            try:
                out.append((w[1], int(w[2])))
            except ValueError:
                pass
    return out


def _check_ply(p: Path) -> bool:
    """Check the face count from the header; True when the faces are stored as triangle strips."""
    elements = dict(_ply_header(p))
    _check_faces(p, elements.get("face", 0))
    _check_vertices(p, elements.get("vertex", 0))
    if elements.get("face", 0) == 0 and elements.get("tristrips", 0) > 0:
        # a strip of k indices is k − 2 triangles; the header gives the strip count only
        return True
    return False


def _ply_strips(p: Path) -> Mesh:
    """A PLY whose faces are ``tristrips`` (-1 separates strips): the strips as triangles."""
    try:
        from trimesh.exchange import ply as tply
        with open(p, "rb") as f:
            elements, is_ascii, _ = tply._parse_header(f)
            (tply._ply_ascii if is_ascii else tply._ply_binary)(elements, f)
        vert = elements["vertex"]["data"]
        pos = np.stack([np.asarray(vert[k], dtype=np.float64).reshape(-1) for k in ("x", "y", "z")], axis=1)
        raw = elements["tristrips"]["data"]
        if isinstance(raw, dict):
            raw = raw.get("vertex_indices", next(iter(raw.values())))
        while getattr(getattr(raw, "dtype", None), "names", None):  # (count, indices) records: the indices
            raw = raw[raw.dtype.names[-1]]
        raw = np.asarray(raw)
        idx = np.concatenate([np.asarray(r, dtype=np.int64).reshape(-1) for r in raw]) if raw.dtype == object \
            else raw.astype(np.int64).reshape(-1)
    except Exception as exc:
        raise MeshError(f"{p}: the faces are triangle strips, which could not be read ({_first_line(exc)})") from None
    _check_faces(p, max(len(idx) - 2, 0))
    idx = np.where(idx < 0, RESTART, idx).astype(np.uint32)
    strip = Mesh({"position": pos}, idx, "triangle_strip", name=p.stem, restart=True)
    tris = strip.triangles()
    if len(tris) == 0:
        raise MeshError(f"{p}: the file has no triangles (its strips are empty)")
    return Mesh({"position": pos}, tris.reshape(-1), "triangles", name=p.stem)


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _trimesh_mesh(p: Path) -> Mesh:
    try:
        import trimesh
        loaded = trimesh.load(p, force="mesh", process=False, maintain_order=True)
    except ModuleNotFoundError as exc:  # an optional helper of trimesh's text detection: the file is not what it says
        raise MeshError(f"{p}: cannot read mesh (the file looks damaged or truncated; {_first_line(exc)})") from None
    except Exception as exc:  # trimesh raises many types for bad files
        raise MeshError(f"{p}: cannot read mesh ({_first_line(exc)})") from None
    verts = getattr(loaded, "vertices", None)
    faces = getattr(loaded, "faces", None)
    if verts is None or faces is None or len(verts) == 0 or len(faces) == 0:
        raise MeshError(f"{p}: the file has no triangles")
    _check_vertices(p, len(verts))
    return _from_trimesh(loaded, p.stem)


def _from_trimesh(loaded, name: str) -> Mesh:
    verts = np.asarray(loaded.vertices)
    attrs = {"position": np.asarray(verts, dtype=np.float64)}  # Mesh casts it, checking the float32 range
    uv = getattr(getattr(loaded, "visual", None), "uv", None)
    if uv is not None and len(uv) == len(verts):
        attrs["texcoord"] = np.asarray(uv, dtype=np.float64)[:, :2]
    # normals stored in the file (glTF NORMAL, PLY nx/ny/nz) are in trimesh's cache; it never invents them here
    vn = loaded._cache.cache.get("vertex_normals") if hasattr(loaded, "_cache") else None
    if vn is not None and len(vn) == len(verts):
        attrs["normal"] = np.asarray(vn, dtype=np.float64)
    return Mesh(attrs, np.asarray(loaded.faces, dtype=np.uint32).reshape(-1), "triangles", name=name)

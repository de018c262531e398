"""Wavefront OBJ files, read once with numpy: unique (position, texcoord, normal) corners, groups, materials.

A vertex of the mesh is a unique ``(v, vt, vn)`` triple of the file's indices, as
every renderer builds it: a position used with two texture coordinates (a seam)
or two normals (a crease, per-face ``vn``) becomes two vertices. Negative
(relative) indices count back from the last ``v``/``vt``/``vn`` line read before
the face, as the format says. Polygons are split into fans. Faces are grouped by
``usemtl`` material and ``o``/``g`` name: each group is one :class:`ObjPart`.

When a file uses positions only (no ``vt``/``vn`` in its faces), the vertices are
the file's ``v`` lines in order, so vertex numbers are the file's. Otherwise the
vertices are ordered by first use and :attr:`ObjData.position_index` gives each
one's ``v`` number (from 0).

The face count is bounded (``SINTESIS_MAX_MESH_FACES``) from a count of the
``f`` lines, before any face is parsed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import MeshError
from ..limits import limit


@dataclass
class ObjPart:
    """Faces of one (object/group name, material) pair: triangles as indices into the shared vertices."""

    name: str
    material: str | None
    triangles: np.ndarray  # (T, 3) int64


@dataclass
class ObjData:
    positions: np.ndarray  # (N, 3) float32, one per mesh vertex
    texcoords: np.ndarray | None
    normals: np.ndarray | None
    colors: np.ndarray | None  # "v x y z r g b" vertex colours
    position_index: np.ndarray  # (N,) the file's v number (from 0) of each mesh vertex
    parts: list[ObjPart]
    mtllibs: list[str] = field(default_factory=list)

    @property
    def triangles(self) -> np.ndarray:
        return np.concatenate([p.triangles for p in self.parts]) if self.parts else np.zeros((0, 3), np.int64)


def _floats(lines: list[bytes], path: Path, what: str) -> np.ndarray:
    """The numbers after the keyword of ``what`` lines, as a (N, k) array (k the count of the first line)."""
    if not lines:
        return np.zeros((0, 3), np.float64)
    text = b" ".join(lines)
    counts = {len(l.split()) for l in (lines[0], lines[-1])}
    try:
        flat = np.fromstring(text, dtype=np.float64, sep=" ")  # noqa: NPY201 (text mode: not deprecated)
    except ValueError:
        flat = np.zeros(0)
    k = counts.pop() if len(counts) == 1 else 0
    if k <= 0 or flat.size != k * len(lines):
        rows = []
        for i, l in enumerate(lines):
            parts = l.split()
            try:
                rows.append([float(x) for x in parts])
            except ValueError:
                raise MeshError(f"{path}: {what} line {i + 1}: expected numbers, got {l[:60].decode('utf-8', 'replace')!r}") from None
        k = min(len(r) for r in rows)
        if k == 0:
            raise MeshError(f"{path}: a {what} line has no numbers")
        flat = np.array([r[:k] for r in rows], dtype=np.float64).reshape(-1)
    return flat.reshape(len(lines), k)


def _faces(bodies: list[bytes], path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(corner table (C, 3) of v/vt/vn numbers as written, 0 where absent; corners per face (F,))."""
    blob = b"\n".join(bodies)
    a = np.frombuffer(blob, dtype=np.uint8)
    tok = (a != 32) & (a != 9) & (a != 10) & (a != 13)
    starts = tok.copy()
    starts[1:] &= ~tok[:-1]
    line = np.cumsum(a == 10)
    per_face = np.bincount(line[starts], minlength=len(bodies))
    ncorners = int(starts.sum())
    slash = a == 47
    token = np.cumsum(starts) - 1
    per_corner = np.bincount(token[slash], minlength=ncorners) if ncorners else np.zeros(0, np.int64)
    if ncorners and per_corner.min() != per_corner.max():
        # mixed "1/2/3" and "1" corners in one file: normalise every corner to v/vt/vn
        bodies = [b" ".join(_full_corner(c) for c in b.split()) for b in bodies]
        return _faces(bodies, path)
    s = int(per_corner[0]) if ncorners else 0
    if s > 2:
        raise MeshError(f"{path}: a face corner has {s} '/' (expected v, v/vt, v//vn or v/vt/vn)")
    text = blob.replace(b"//", b"/0/").replace(b"/", b" ")
    try:
        nums = np.fromstring(text, dtype=np.int64, sep=" ") if ncorners else np.zeros(0, np.int64)  # noqa: NPY201
    except ValueError:
        nums = None
    if nums is None or nums.size != ncorners * (s + 1):
        raise MeshError(f"{path}: a face line is not made of vertex numbers (v, v/vt, v//vn or v/vt/vn)")
    table = np.zeros((ncorners, 3), np.int64)
    table[:, : s + 1] = nums.reshape(ncorners, s + 1)
    return table, per_face


def _full_corner(c: bytes) -> bytes:
    p = c.split(b"/")
    p += [b"0"] * (3 - len(p))
    return b"/".join(x or b"0" for x in p[:3])


def read_obj(path: Path) -> ObjData:
    """Parse an OBJ file (one read of its bytes)."""
    data = path.read_bytes()
    nfaces = data.count(b"\nf ") + data.count(b"\nf\t") + (1 if data[:2] in (b"f ", b"f\t") else 0)
    if nfaces > limit("MESH_FACES"):
        raise MeshError(f"{path}: {nfaces} faces is over the mesh face limit of {limit('MESH_FACES')} "
                        f"(SINTESIS_MAX_MESH_FACES)")
    lines = data.split(b"\n")
    a = np.frombuffer(data, dtype=np.uint8)
    starts = np.r_[0, np.flatnonzero(a == 10) + 1]
    padded = np.r_[a, np.zeros(2, np.uint8)]
    c0, c1 = padded[starts], padded[starts + 1]
    blank = (c1 == 32) | (c1 == 9)
    is_v = (c0 == 118) & blank
    is_vt = (c0 == 118) & (c1 == 116)
    is_vn = (c0 == 118) & (c1 == 110)
    is_f = (c0 == 102) & blank
    v = [lines[i][2:] for i in np.flatnonzero(is_v).tolist()]
    vt = [lines[i][3:] for i in np.flatnonzero(is_vt).tolist()]
    vn = [lines[i][3:] for i in np.flatnonzero(is_vn).tolist()]
    face_lines = np.flatnonzero(is_f)
    faces = [lines[i][2:] for i in face_lines.tolist()]
    faces_before = np.cumsum(is_f) - is_f  # face lines before each line
    # o, g, usemtl, mtllib: few lines, read one by one
    groups: list[tuple[int, str, str | None]] = []  # (first face, name, material) at every change
    mtllibs: list[str] = []
    name, material = "", None
    for i in np.flatnonzero((c0 == 111) | (c0 == 103) | (c0 == 117) | (c0 == 109)).tolist():
        words = lines[i].split(None, 1)
        key = words[0] if words else b""
        arg = words[1].decode("utf-8", "replace").strip() if len(words) > 1 else ""
        if key in (b"o", b"g"):
            name = arg
            groups.append((int(faces_before[i]), name, material))
        elif key == b"usemtl":
            material = arg or None
            groups.append((int(faces_before[i]), name, material))
        elif key == b"mtllib" and arg:
            mtllibs.append(arg)
    negative = any(b"-" in f for f in faces)
    if not faces:
        raise MeshError(f"{path}: the file has no faces (no 'f' lines)")
    pos = _floats(v, path, "v")
    if pos.shape[1] < 3:
        raise MeshError(f"{path}: a 'v' line has fewer than 3 coordinates")
    if pos.size and not (np.isfinite(pos).all() and np.abs(pos).max() <= np.finfo(np.float32).max):
        raise MeshError(f"{path}: a 'v' coordinate is not a finite number within the float32 range")
    colors = pos[:, 3:6] if pos.shape[1] >= 6 else None
    pos = pos[:, :3]
    tex = _floats(vt, path, "vt")[:, :2] if vt else None
    nor = _floats(vn, path, "vn")[:, :3] if vn else None
    table, per_face = _faces(faces, path)
    if negative:
        # the v, vt, vn lines read before each corner's face
        before = np.stack([np.cumsum(k)[face_lines] for k in (is_v, is_vt, is_vn)], axis=1)
        corner_counts = np.repeat(before, per_face, axis=0)
        neg = table < 0
        table[neg] = corner_counts[neg] + table[neg] + 1
    table -= 1  # from 1-based; absent (0) becomes -1
    nv = len(pos)
    for col, n, what in ((0, nv, "v"), (1, len(vt), "vt"), (2, len(vn), "vn")):
        t = table[:, col]
        if col == 0 and t.min(initial=0) < 0:
            raise MeshError(f"{path}: a face corner has no vertex number")
        if t.max(initial=-1) >= n or t.min(initial=-1) < -1:
            raise MeshError(f"{path}: a face uses {what} number {int(t.max()) + 1 if t.max() >= n else int(t.min()) + 1}, "
                            f"but the file has {n} '{what}' lines")
    if per_face.min() < 3:
        raise MeshError(f"{path}: a face has fewer than 3 corners")
    # Fans: face with corners c0..c(n-1) → (c0, ci, ci+1).
    first = np.cumsum(per_face) - per_face
    ntri = per_face - 2
    tri_face = np.repeat(np.arange(len(per_face)), ntri)
    k = np.arange(int(ntri.sum())) - np.repeat(np.cumsum(ntri) - ntri, ntri)
    c0 = first[tri_face]
    corners = np.stack([c0, c0 + k + 1, c0 + k + 2], axis=1)
    uses_vt = tex is not None and bool((table[:, 1] >= 0).any())
    uses_vn = nor is not None and bool((table[:, 2] >= 0).any())
    if not uses_vt and not uses_vn:
        tris = table[corners, 0]
        position_index = np.arange(nv)
        out_pos, out_tex, out_nor, out_col = pos, None, None, colors
    else:
        cols = [table[:, 0]] + ([table[:, 1] + 1] if uses_vt else []) + ([table[:, 2] + 1] if uses_vn else [])
        sizes = [nv] + ([len(vt) + 1] if uses_vt else []) + ([len(vn) + 1] if uses_vn else [])
        if float(np.prod(sizes, dtype=np.float64)) < 2.0 ** 62:
            key = cols[0].copy()
            for c, n in zip(cols[1:], sizes[1:]):
                key = key * n + c
            _, first_use, inverse = np.unique(key, return_index=True, return_inverse=True)
        else:  # too many for one integer key: unique rows
            _, first_use, inverse = np.unique(np.stack(cols, axis=1), axis=0, return_index=True, return_inverse=True)
        order = np.argsort(first_use, kind="stable")  # vertices in order of first use
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        corner_vertex = rank[inverse.reshape(-1)]
        src = first_use[order]
        position_index = table[src, 0]
        tris = corner_vertex[corners]
        out_pos = pos[position_index]
        out_col = colors[position_index] if colors is not None else None
        out_tex = out_nor = None
        if uses_vt:
            t = table[src, 1]
            out_tex = np.where((t >= 0)[:, None], tex[np.maximum(t, 0)], 0.0)
        if uses_vn:
            t = table[src, 2]
            if (t < 0).any():  # some corners without a normal: the mesh gets none (smooth ones are made)
                out_nor = None
            else:
                out_nor = nor[t]
    # Groups: faces [start, next start) carry (name, material).
    bounds = [(0, "", None)] + groups
    parts: dict[tuple[str, str | None], list[np.ndarray]] = {}
    face_start_tri = np.cumsum(ntri) - ntri
    total = len(faces)
    for i, (start, gname, gmat) in enumerate(bounds):
        end = bounds[i + 1][0] if i + 1 < len(bounds) else total
        if end <= start:
            continue
        t0 = face_start_tri[start]
        t1 = face_start_tri[end] if end < total else len(tris)
        parts.setdefault((gname, gmat), []).append(tris[t0:t1])
    obj_parts = [ObjPart(n, m, np.concatenate(ts)) for (n, m), ts in parts.items()]
    return ObjData(out_pos.astype(np.float32), None if out_tex is None else out_tex.astype(np.float32),
                   None if out_nor is None else out_nor.astype(np.float32),
                   None if out_col is None else out_col.astype(np.float32), position_index, obj_parts, mtllibs)

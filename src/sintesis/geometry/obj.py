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

import re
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


def _floats(blob: bytes, n: int, k: int, path: Path, what: str) -> np.ndarray:
    """The numbers of ``n`` ``what`` lines (keyword blanked out, one line each in ``blob``) as (n, k)."""
    if n == 0:
        return np.zeros((0, 3), np.float64)
    try:
        flat = np.fromstring(blob, dtype=np.float64, sep=" ")  # noqa: NPY201 (text mode: not deprecated)
    except ValueError:
        flat = np.zeros(0)
    if k <= 0 or flat.size != k * n:  # lines of different lengths, or junk: line by line
        rows = []
        for i, l in enumerate(x for x in blob.split(b"\n") if x.strip()):
            try:
                rows.append([float(x) for x in l.split()])
            except ValueError:
                raise MeshError(f"{path}: {what} line {i + 1}: expected numbers, got "
                                f"{l.strip()[:60].decode('utf-8', 'replace')!r}") from None
        k = min(len(r) for r in rows)
        if k == 0:
            raise MeshError(f"{path}: a {what} line has no numbers")
        flat = np.array([r[:k] for r in rows], dtype=np.float64).reshape(-1)
        n = len(rows)
    return flat.reshape(n, k)


def _faces(blob: bytes, nfaces: int, path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(corner table (C, 3) of v/vt/vn numbers as written, 0 where absent; corners per face (F,)).

    ``blob`` holds the face lines, keyword blanked out, one per line.
    """
    a = np.frombuffer(blob, dtype=np.uint8)
    tok = a > 32  # not a space, tab, CR or LF
    starts = tok.copy()
    starts[1:] &= ~tok[:-1]
    st = np.flatnonzero(starts)
    del tok, starts
    ncorners = len(st)
    # corners per face: tokens between newlines
    before_nl = np.searchsorted(st, np.flatnonzero(a == 10))
    per_face = np.diff(np.r_[0, before_nl, ncorners])[:nfaces]
    if ncorners == 0:
        raise MeshError(f"{path}: a face has fewer than 3 corners")
    s = blob[st[0]:st[0] + 80].split()[0].count(b"/")
    if blob.count(b"/") != s * ncorners:
        # mixed "1/2/3" and "1" corners in one file: normalise every corner to v/vt/vn
        lines = [l for l in blob.split(b"\n")][:nfaces]
        return _faces(b"\n".join(b" ".join(_full_corner(c) for c in l.split()) for l in lines), nfaces, path)
    if s > 2:
        raise MeshError(f"{path}: a face corner has {s} '/' (expected v, v/vt, v//vn or v/vt/vn)")
    text = blob.replace(b"//", b"/0/").replace(b"/", b" ") if s else blob
    try:
        nums = np.fromstring(text, dtype=np.int64, sep=" ")  # noqa: NPY201
    except ValueError:
        nums = None
    if nums is None or nums.size != ncorners * (s + 1):
        raise MeshError(f"{path}: a face line is not made of vertex numbers (v, v/vt, v//vn or v/vt/vn)")
    big = nums.size and int(np.abs(nums).max()) >= 2 ** 31 - 1
    table = np.zeros((ncorners, 3), np.int64 if big else np.int32)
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
    a = np.frombuffer(data, dtype=np.uint8)
    nl = np.flatnonzero(a == 10)
    starts = np.r_[0, nl + 1]
    ends = np.r_[nl, len(a)]
    seg = np.diff(np.r_[starts, len(a)])  # each line's bytes with its newline
    c0 = a[np.minimum(starts, len(a) - 1)] if len(a) else np.zeros(1, np.uint8)
    c1 = a[np.minimum(starts + 1, len(a) - 1)] if len(a) else np.zeros(1, np.uint8)
    c0 = np.where(starts < len(a), c0, 0)
    c1 = np.where(starts + 1 < len(a), c1, 0)
    blank = (c1 == 32) | (c1 == 9)
    is_v = (c0 == 118) & blank
    is_vt = (c0 == 118) & (c1 == 116)
    is_vn = (c0 == 118) & (c1 == 110)
    is_f = (c0 == 102) & blank

    def blob(kind: np.ndarray, keyword: bytes) -> bytes:
        """The lines of one kind, keyword blanked out (no other line of the kind has its letters)."""
        text = a[np.repeat(kind, seg)].tobytes()
        if b"#" in text:  # a comment after the numbers
            text = re.sub(rb"#[^\n]*", b"", text)
        return text.replace(keyword, b" " * len(keyword))

    def width(kind: np.ndarray) -> int:
        """Numbers on the first and the last line of a kind (0 when they differ)."""
        idx = np.flatnonzero(kind)
        if len(idx) == 0:
            return 0
        w = {len(data[starts[i]:ends[i]].split()) - 1 for i in (idx[0], idx[-1])}
        return w.pop() if len(w) == 1 else 0

    face_lines = np.flatnonzero(is_f)
    faces_before = np.cumsum(is_f) - is_f  # face lines before each line
    # o, g, usemtl, mtllib: few lines, read one by one
    groups: list[tuple[int, str, str | None]] = []  # (first face, name, material) at every change
    mtllibs: list[str] = []
    name, material = "", None
    for i in np.flatnonzero((c0 == 111) | (c0 == 103) | (c0 == 117) | (c0 == 109)).tolist():
        words = data[starts[i]:ends[i]].split(None, 1)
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
    if len(face_lines) == 0:
        raise MeshError(f"{path}: the file has no faces (no 'f' lines)")
    fblob = blob(is_f, b"f")
    negative = b"-" in fblob
    nv_lines, nvt_lines, nvn_lines = int(is_v.sum()), int(is_vt.sum()), int(is_vn.sum())
    v = blob(is_v, b"v")
    vt = blob(is_vt, b"vt") if nvt_lines else b""
    vn = blob(is_vn, b"vn") if nvn_lines else b""
    pos = _floats(v, nv_lines, width(is_v), path, "v")
    del v
    if pos.shape[1] < 3:
        raise MeshError(f"{path}: a 'v' line has fewer than 3 coordinates")
    if pos.size and not (np.isfinite(pos).all() and np.abs(pos).max() <= np.finfo(np.float32).max):
        raise MeshError(f"{path}: a 'v' coordinate is not a finite number within the float32 range")
    colors = pos[:, 3:6] if pos.shape[1] >= 6 else None
    pos = pos[:, :3]
    tex = _floats(vt, nvt_lines, width(is_vt), path, "vt")[:, :2] if nvt_lines else None
    nor = _floats(vn, nvn_lines, width(is_vn), path, "vn")[:, :3] if nvn_lines else None
    table, per_face = _faces(fblob, len(face_lines), path)
    del fblob
    if negative:
        # the v, vt, vn lines read before each corner's face
        before = np.stack([np.cumsum(k)[face_lines] for k in (is_v, is_vt, is_vn)], axis=1)
        corner_counts = np.repeat(before, per_face, axis=0)
        neg = table < 0
        table[neg] = corner_counts[neg] + table[neg] + 1
    table -= 1  # from 1-based; absent (0) becomes -1
    nv = len(pos)
    for col, n, what in ((0, nv, "v"), (1, 0 if tex is None else len(tex), "vt"), (2, 0 if nor is None else len(nor), "vn")):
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
        sizes = [nv] + ([len(tex) + 1] if uses_vt else []) + ([len(nor) + 1] if uses_vn else [])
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
    total = len(face_lines)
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

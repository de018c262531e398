"""Mesh data: vertices with any attributes, optional indices, a primitive mode.

Plain numpy data (no GL). Attribute names are the shader's without ``in_``:
``position`` (required), ``normal``, ``color``, ``texcoord`` or any user name;
:mod:`sintesis.gl.resources` uploads them as ``in_<name>``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import MeshError

FLOAT32_MAX = float(np.finfo(np.float32).max)  # the largest coordinate a vertex can hold

MODES = ("points", "lines", "line_strip", "line_loop", "triangles", "triangle_strip", "triangle_fan")
TRIANGLE_MODES = ("triangles", "triangle_strip", "triangle_fan")  # modes that draw surfaces (lit, culled)
RESTART = 0xFFFFFFFF  # primitive-restart index for strips (C2.5)


@dataclass
class Mesh:
    """A mesh: ``attributes["position"]`` (N, 3) and friends, ``indices`` (M,) or None."""

    attributes: dict[str, np.ndarray]
    indices: np.ndarray | None = None
    mode: str = "triangles"
    name: str = ""
    restart: bool = False  # indices contain RESTART separators (strips)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if "position" not in self.attributes:
            raise MeshError(f"mesh {self.name!r}: a 'position' attribute is required")
        if self.mode not in MODES:
            raise MeshError(f"mesh {self.name!r}: mode {self.mode!r} is not one of {', '.join(MODES)}")
        attrs = {}
        n = None
        for k, v in self.attributes.items():
            a = np.asarray(v)
            if a.dtype != np.float32 and a.dtype.kind in "fiu" and a.size:
                # Checked before the cast: a value beyond float32 (1e300) would become inf with a warning.
                with np.errstate(invalid="ignore"):
                    big = float(np.nanmax(np.abs(a), initial=0.0)) if a.dtype.kind == "f" else float(np.abs(a).max())
                if big > FLOAT32_MAX:
                    raise MeshError(f"mesh {self.name!r}: attribute {k!r} has a value beyond the float32 range "
                                    f"(|{big:.3g}| > {FLOAT32_MAX:.3g})")
            a = np.asarray(a, dtype=np.float32)
            if a.ndim == 1:
                a = a[:, None]
            if a.ndim != 2 or a.shape[1] > 4:
                raise MeshError(f"mesh {self.name!r}: attribute {k!r} must be (N, 1..4), got shape {a.shape}")
            if not np.all(np.isfinite(a)):
                raise MeshError(f"mesh {self.name!r}: attribute {k!r} has NaN or infinite values")
            if n is None:
                n = len(a)
            elif len(a) != n:
                raise MeshError(f"mesh {self.name!r}: attribute {k!r} has {len(a)} rows, position has {n}")
            attrs[k] = np.ascontiguousarray(a)
        self.attributes = attrs
        if self.attributes["position"].shape[1] != 3:
            raise MeshError(f"mesh {self.name!r}: position must be (N, 3)")
        if self.indices is not None:
            idx = np.asarray(self.indices).reshape(-1)
            if idx.size and (idx.min() < 0 or (idx[idx != RESTART].max(initial=0) >= n)):
                raise MeshError(f"mesh {self.name!r}: an index is outside 0..{n - 1}")
            self.indices = np.ascontiguousarray(idx, dtype=np.uint32)

    # --- basic facts -------------------------------------------------------
    @property
    def positions(self) -> np.ndarray:
        """The (N, 3) vertex positions."""
        return self.attributes["position"]

    @property
    def vertex_count(self) -> int:
        """The number of vertices."""
        return len(self.positions)

    @property
    def is_surface(self) -> bool:
        """Whether the mesh draws triangles (a surface that is lit and culled), not points or lines."""
        return self.mode in TRIANGLE_MODES

    def has(self, name: str) -> bool:
        """Whether the mesh has attribute ``name`` (``"normal"``, ``"texcoord"`` …)."""
        return name in self.attributes

    def triangles(self) -> np.ndarray:
        """(T, 3) vertex indices of the triangles, whatever the mode (strips and fans expanded)."""
        key = "triangles"
        if key in self._cache:
            return self._cache[key]
        idx = self.indices if self.indices is not None else np.arange(self.vertex_count, dtype=np.uint32)
        if self.mode == "triangles":
            tris = idx[: len(idx) // 3 * 3].reshape(-1, 3)
        elif self.mode in ("triangle_strip", "triangle_fan"):
            runs = np.split(idx, np.nonzero(idx == RESTART)[0]) if self.restart else [idx]
            out = []
            for run in runs:
                run = run[run != RESTART]
                if len(run) < 3:
                    continue
                k = np.arange(len(run) - 2)
                if self.mode == "triangle_strip":
                    a, b, c = run[k], run[k + 1], run[k + 2]
                    odd = (k % 2) == 1  # odd triangles are wound the other way: swap to keep CCW
                    a2 = np.where(odd, b, a)
                    b2 = np.where(odd, a, b)
                    out.append(np.stack([a2, b2, c], axis=1))
                else:
                    out.append(np.stack([np.full_like(k, run[0]), run[k + 1], run[k + 2]], axis=1))
            tris = np.concatenate(out) if out else np.zeros((0, 3), np.uint32)
            tris = tris[(tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])]
        else:
            tris = np.zeros((0, 3), np.uint32)
        self._cache[key] = tris.astype(np.uint32)
        return self._cache[key]

    @property
    def triangle_count(self) -> int:
        """The number of triangles drawn (strips and fans counted as triangles)."""
        return len(self.triangles())

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The axis-aligned box (lo, hi) of the positions."""
        p = self.positions
        return p.min(axis=0), p.max(axis=0)

    # --- normals (C2.3) ----------------------------------------------------
    def face_normals(self, normalize: bool = True) -> np.ndarray:
        """Face normals by the cross product (v1 − v0) × (v2 − v0): CCW faces point out."""
        t = self.triangles()
        p = self.positions.astype(np.float64)
        n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
        if normalize:
            length = np.linalg.norm(n, axis=1, keepdims=True)
            n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
        return n

    def with_smooth_normals(self, crease_angle: float | None = None) -> "Mesh":
        """Vertex normals as the area-weighted sum of the adjacent faces' normals.

        With ``crease_angle`` (degrees), coincident positions are welded first (a mesh whose
        triangles do not share vertices, as STL stores them, becomes smooth) and only faces within
        the angle of each other are averaged: sharper edges stay sharp (:func:`.weld.smooth_normals`).
        The result then has one vertex per distinct (vertex, normal) pair.
        """
        t = self.triangles()
        if crease_angle is not None:
            from .weld import smooth_normals
            normals, welded = smooth_normals(self.positions, t, crease_angle)
            corner = t.reshape(-1).astype(np.int64)
            # one vertex per distinct (welded position, normal, other attributes) at the corners
            others = [np.round(v[corner].astype(np.float64), 6) for k, v in self.attributes.items()
                      if k not in ("position", "normal")]
            rows = np.concatenate([welded[:, None].astype(np.float64), np.round(normals, 6), *others], axis=1)
            _, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
            attrs = {k: v[corner[first]] for k, v in self.attributes.items() if k != "normal"}
            attrs["normal"] = normals[first]
            return Mesh(attrs, inverse.reshape(-1).astype(np.uint32), "triangles", self.name)
        fn = self.face_normals(normalize=False)  # length = 2·area: area weighting for free
        vn = np.zeros((self.vertex_count, 3))
        for k in range(3):
            np.add.at(vn, t[:, k], fn)
        length = np.linalg.norm(vn, axis=1, keepdims=True)
        vn = np.divide(vn, length, out=np.tile([0.0, 0.0, 1.0], (len(vn), 1)), where=length > 0)
        attrs = dict(self.attributes, normal=vn)
        return Mesh(attrs, self.indices, self.mode, self.name, self.restart)

    def with_tangents(self) -> "Mesh":
        """A copy with per-vertex tangents (N, 4) from the texture coordinates (bump mapping, section 8.4).

        Needs triangles and texture coordinates; normals are made smooth first when missing.
        """
        from .tangents import compute_tangents
        if not self.is_surface:
            raise MeshError(f"mesh {self.name!r}: tangents need triangles, the mesh is {self.mode}")
        if not self.has("texcoord"):
            raise MeshError(f"mesh {self.name!r}: tangents need texture coordinates (a 'texcoord' attribute)")
        m = self if self.has("normal") else self.with_smooth_normals()
        tangents = compute_tangents(m.positions, m.attributes["normal"], m.attributes["texcoord"], m.triangles())
        out = Mesh(dict(m.attributes, tangent=tangents), m.indices, m.mode, m.name, m.restart)
        if m._cache.get("flat_normals"):
            out._cache["flat_normals"] = True  # the same face normals
        return out

    def with_flat_normals(self) -> "Mesh":
        """Unshared vertices, each carrying its face's normal (flat shading)."""
        t = self.triangles().reshape(-1)
        attrs = {k: v[t] for k, v in self.attributes.items()}
        attrs["normal"] = np.repeat(self.face_normals(), 3, axis=0)
        out = Mesh(attrs, None, "triangles", self.name)
        out._cache["flat_normals"] = True
        return out

    def flat_shaded(self) -> "Mesh":
        """The mesh flat shading draws: :meth:`with_flat_normals`, made once and kept with this mesh.

        One normal per polygon, as the book's flat shading has it, whether the object comes
        from a scene file or from Python (:meth:`Scene.collect <sintesis.scene.Scene.collect>`
        calls this for every flat material). A mesh that already has face normals is itself.
        Like :meth:`triangles`, it is kept: change a mesh's arrays in place after drawing it
        flat and the flat copy is stale (make a new :class:`Mesh` instead).
        """
        if self._cache.get("flat_normals"):
            return self
        flat = self._cache.get("flat_shaded")
        if flat is None:
            flat = self._cache["flat_shaded"] = self.with_flat_normals()
        return flat

    def smooth_shaded(self) -> "Mesh":
        """This mesh with :meth:`with_smooth_normals`, made once and kept with it (itself if it has normals).

        What :meth:`Scene.collect <sintesis.scene.Scene.collect>` draws a lit material's mesh without
        normals with (a mesh built from numpy arrays), as a scene file's ``normals = "auto"`` does.
        """
        if self.has("normal"):
            return self
        smooth = self._cache.get("smooth_shaded")
        if smooth is None:
            smooth = self._cache["smooth_shaded"] = self.with_smooth_normals()
        return smooth

    # --- topology checks (Exercise 2.1) ------------------------------------
    def _welded_triangles(self) -> np.ndarray:
        """Triangles on positions welded by value (attribute seams are not holes)."""
        from .weld import weld
        inverse, _ = weld(self.positions)
        t = inverse[self.triangles().astype(np.int64)]
        return t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]

    def edge_report(self) -> dict:
        """Winding consistency and closedness, computed on welded positions."""
        key = "edge_report"
        if key in self._cache:
            return dict(self._cache[key])
        t = self._welded_triangles()
        if len(t) == 0:
            return {"consistent": True, "closed": False, "boundary_edges": 0, "nonmanifold_edges": 0,
                    "inconsistent_edges": 0}
        n = int(t.max()) + 1
        a, b = t.reshape(-1), t[:, [1, 2, 0]].reshape(-1)
        _, und_counts = np.unique(np.minimum(a, b) * n + np.maximum(a, b), return_counts=True)
        _, dir_counts = np.unique(a * n + b, return_counts=True)
        # Two faces that share an edge are consistently wound iff they traverse it in opposite directions.
        inconsistent = int(np.sum(dir_counts > 1))
        report = {
            "consistent": inconsistent == 0,
            "closed": bool(np.all(und_counts == 2)),
            "boundary_edges": int(np.sum(und_counts == 1)),
            "nonmanifold_edges": int(np.sum(und_counts > 2)),
            "inconsistent_edges": inconsistent,
        }
        self._cache[key] = report
        return dict(report)

    def is_winding_consistent(self) -> bool:
        """Whether neighbouring faces are wound the same way (Exercise 2.1)."""
        return self.edge_report()["consistent"]

    def is_closed(self) -> bool:
        """Whether every edge is shared by exactly two faces (a closed surface)."""
        return self.edge_report()["closed"]

    def transformed(self, matrix: np.ndarray) -> "Mesh":
        """A copy with positions (and normals, by the normal matrix) transformed."""
        from ..transforms import normal_matrix, transform_points
        attrs = dict(self.attributes)
        attrs["position"] = transform_points(matrix, self.positions)
        if "normal" in attrs:
            n = attrs["normal"] @ normal_matrix(matrix).T
            attrs["normal"] = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        idx, mode = self.indices, self.mode
        if np.linalg.det(np.asarray(matrix, dtype=np.float64)[:3, :3]) < 0 and mode in TRIANGLE_MODES:
            # A mirroring matrix turns CCW faces CW: re-wind so front faces stay front (C3.5).
            idx, mode = self.triangles()[:, [0, 2, 1]].reshape(-1), "triangles"
        return Mesh(attrs, idx, mode, self.name, self.restart and mode == self.mode)

    @staticmethod
    def merge(meshes: list["Mesh"]) -> "Mesh":
        """One triangle mesh from several (same attribute names)."""
        names = set(meshes[0].attributes)
        for m in meshes:
            names &= set(m.attributes)
        attrs = {k: np.concatenate([m.attributes[k] for m in meshes]) for k in names}
        offs = np.cumsum([0] + [m.vertex_count for m in meshes[:-1]])
        idx = np.concatenate([m.triangles().reshape(-1) + o for m, o in zip(meshes, offs)])
        return Mesh(attrs, idx, "triangles")


def as_mesh(obj: object, name: str = "") -> Mesh:
    """A :class:`Mesh` from what the ecosystem calls a mesh; a Mesh is returned as it is.

    Accepted: a ``trimesh.Trimesh`` (its UV coordinates and vertex colours kept), a
    ``trimesh.Scene`` (its geometry placed by its graph and merged), or any object with
    ``vertices`` (N, 3) and ``faces`` (M, 3) arrays (Open3D, PyVista's ``faces`` excepted,
    meshio, a namespace). Normals are left out: a lit material gets smooth ones when drawn.
    Anything else is a :class:`~sintesis.errors.MeshError` that says what is expected.
    """
    if isinstance(obj, Mesh):
        return obj
    if obj is None:
        raise MeshError("expected a mesh (a sintesis Mesh, a trimesh.Trimesh or anything with vertices and faces), "
                        "got None")
    cls = type(obj)
    if cls.__module__.startswith("trimesh") and cls.__name__ == "Scene":
        obj = obj.to_geometry() if hasattr(obj, "to_geometry") else obj.dump(concatenate=True)
    verts = getattr(obj, "vertices", None)
    faces = getattr(obj, "faces", None)
    if verts is None or faces is None:
        raise MeshError(f"expected a mesh (a sintesis Mesh, a trimesh.Trimesh or anything with vertices and faces "
                        f"arrays), got a {cls.__name__}")
    try:
        v = np.asarray(verts, dtype=np.float32)
        f = np.asarray(faces)
    except (TypeError, ValueError):
        raise MeshError(f"{cls.__name__}: vertices and faces must be numeric arrays") from None
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or not np.issubdtype(f.dtype, np.integer):
        raise MeshError(f"{cls.__name__}: expected vertices (N, 3) and integer faces (M, 3), got {v.shape} and "
                        f"{f.shape} {f.dtype}")
    attrs = {"position": v}
    visual = getattr(obj, "visual", None)
    uv = getattr(visual, "uv", None) if visual is not None else None
    if uv is not None and len(uv) == len(v):
        attrs["texcoord"] = np.asarray(uv, dtype=np.float32)
    if visual is not None and getattr(visual, "kind", None) == "vertex":
        colors = np.asarray(visual.vertex_colors)
        if colors.shape[:1] == (len(v),):
            attrs["color"] = colors[:, :4].astype(np.float32) / 255.0
    label = getattr(obj, "name", None)
    return Mesh(attrs, f.astype(np.uint32).reshape(-1), "triangles", name or (label if isinstance(label, str) else ""))

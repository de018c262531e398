"""Which edges leave a mesh open and which faces are wound against the rest (Exercise 2.1's questions).

:meth:`Mesh.edge_report <sintesis.geometry.Mesh.edge_report>` counts the problems;
:func:`describe` names them, in the mesh's own vertex and triangle numbers, so that
``sintesis mesh info`` can answer the exercise: which edges are traversed twice the
same way, which triangles are wound against their neighbours, which way (clockwise
or counter-clockwise) each group of faces turns seen from outside, and where the
border of an open mesh runs. As in the edge report, positions are welded by value
first (a seam of duplicated vertices is not a hole); a welded vertex is named by
the lowest index of the vertices it merges.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .mesh import Mesh
from .weld import weld


@dataclass
class Topology:
    """Edges as sorted pairs of vertex indices (from 0), triangles as indices into ``mesh.triangles()``."""

    boundary_edges: list[tuple[int, int]] = field(default_factory=list)
    inconsistent_edges: list[tuple[int, int]] = field(default_factory=list)
    nonmanifold_edges: list[tuple[int, int]] = field(default_factory=list)
    boundary_loops: list[list[int]] = field(default_factory=list)  # each: the vertices in order around
    against: list[int] = field(default_factory=list)  # triangles wound against the majority of their piece
    ccw_outside: list[int] = field(default_factory=list)  # counter-clockwise seen from outside
    cw_outside: list[int] = field(default_factory=list)  # clockwise seen from outside
    flat: list[int] = field(default_factory=list)  # in a piece with no inside (a flat sheet): no answer


def components(n: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Connected components of a graph on ``n`` nodes with edges (u, v): each node's label, its component's lowest node.

    Vectorised union-find: every round hooks each root onto the lowest root it is joined to,
    then pointer jumping flattens the trees; a handful of rounds for a mesh.
    """
    parent = np.arange(n, dtype=np.int64)
    u = np.asarray(u, dtype=np.int64)
    v = np.asarray(v, dtype=np.int64)
    while len(u):
        pu, pv = parent[u], parent[v]
        ne = pu != pv
        if not ne.any():
            break
        u, v, pu, pv = u[ne], v[ne], pu[ne], pv[ne]
        np.minimum.at(parent, np.maximum(pu, pv), np.minimum(pu, pv))
        while True:
            pp = parent[parent]
            if np.array_equal(pp, parent):
                break
            parent = pp
    return parent


def _welded(mesh: Mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(welded triangles, their indices in mesh.triangles(), welded vertex → lowest original index)."""
    inverse, lowest = weld(mesh.positions)
    source = mesh._cache.get("position_index")  # a mesh file's own vertex numbers (OBJ v lines)
    if source is not None and len(source) == mesh.vertex_count:
        # name a weld by the lowest file number among the vertices it merges
        best = np.full(len(lowest), np.iinfo(np.int64).max, dtype=np.int64)
        np.minimum.at(best, inverse, np.asarray(source, dtype=np.int64))
        lowest = best
    t = inverse[mesh.triangles().astype(np.int64)] if mesh.triangle_count else np.zeros((0, 3), np.int64)
    keep = np.nonzero((t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2]))[0]
    return t[keep], keep, lowest


def _loops(edges: list[tuple[int, int]]) -> list[list[int]]:
    """Chain undirected edges into loops (or open chains where the border branches)."""
    adj: dict[int, list[int]] = {}
    for a, b in edges:
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    for v in adj:
        adj[v].sort()
    left = {tuple(sorted(e)) for e in edges}
    loops = []
    while left:
        a, b = min(left)
        left.discard((a, b))
        loop = [a, b]
        while True:
            nxt = next((w for w in adj[loop[-1]] if tuple(sorted((loop[-1], w))) in left), None)
            if nxt is None:
                break
            left.discard(tuple(sorted((loop[-1], nxt))))
            if nxt == loop[0]:
                break
            loop.append(nxt)
        loops.append(loop)
    return loops


def describe(mesh: Mesh) -> Topology:
    """Name the open, non-manifold and same-way edges, and sort the triangles by winding."""
    t, kept, lowest = _welded(mesh)
    top = Topology()
    if len(t) == 0:
        return top
    nt = len(t)
    n = int(t.max()) + 1
    a = t.reshape(-1)
    b = t[:, [1, 2, 0]].reshape(-1)
    face = np.repeat(np.arange(nt), 3)
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    forward = a < b  # the face traverses the edge from its lower vertex
    key = lo * n + hi
    order = np.argsort(key, kind="stable")
    ks = key[order]
    start = np.flatnonzero(np.r_[True, ks[1:] != ks[:-1]])
    count = np.diff(np.r_[start, len(ks)])
    first = order[start]
    fwd = forward[order]
    names = np.sort(np.stack([lowest[lo[first]], lowest[hi[first]]], axis=1), axis=1)

    def named(mask: np.ndarray) -> list[tuple[int, int]]:
        rows = names[mask]
        rows = rows[np.lexsort((rows[:, 1], rows[:, 0]))]
        return [(int(x), int(y)) for x, y in rows.tolist()]

    two = count == 2
    second = np.minimum(start + 1, len(ks) - 1)
    same_way = two & (fwd[start] == fwd[second])
    top.boundary_edges = named(count == 1)
    top.nonmanifold_edges = named(count > 2)
    top.inconsistent_edges = named(same_way)
    top.boundary_loops = _loops(top.boundary_edges)

    # Two triangles sharing an edge (and only they) are wound alike iff they traverse it in
    # opposite directions. Each triangle is two nodes, "as its piece's first triangle" (2f) and
    # "against" (2f + 1); a shared edge joins same sides (alike) or opposite sides (flipped).
    f = face[order[start[two]]]
    g = face[order[start[two] + 1]]
    flip = same_way[two].astype(np.int64)
    diff = f != g
    f, g, flip = f[diff], g[diff], flip[diff]
    piece_of = components(nt, f, g)  # each piece is named by its lowest triangle
    sides = components(2 * nt, np.r_[2 * f, 2 * f + 1], np.r_[2 * g + flip, 2 * g + 1 - flip])
    side = (sides[2 * np.arange(nt)] != sides[2 * piece_of]).astype(np.int64)
    _, piece = np.unique(piece_of, return_inverse=True)
    pieces = int(piece.max()) + 1

    # Which way each group turns, seen from outside: the sign of its signed volume about the
    # middle of the mesh's bounds (Σ p0·(p1×p2)/6), positive when its normals point outwards.
    p = np.round(mesh.positions.astype(np.float64), 6)
    w = p - (p.min(axis=0) + p.max(axis=0)) / 2
    tri = mesh.triangles().astype(np.int64)[kept]
    vol = np.einsum("ij,ij->i", w[tri[:, 0]], np.cross(w[tri[:, 1]], w[tri[:, 2]])) / 6
    size = float(np.max(w.max(axis=0) - w.min(axis=0))) or 1.0
    group = piece * 2 + side
    n_in = np.bincount(group, minlength=2 * pieces).reshape(pieces, 2)
    v_in = np.bincount(group, weights=vol, minlength=2 * pieces).reshape(pieces, 2)
    swap = (n_in[:, 1] > n_in[:, 0]) | ((n_in[:, 1] == n_in[:, 0]) & (v_in[:, 1] > v_in[:, 0]))
    minority = np.where(swap, 0, 1)
    top.against = sorted(kept[side == minority[piece]].tolist())
    total = v_in[piece, side]
    flat = np.abs(total) <= 1e-9 * size ** 3
    top.flat = sorted(kept[flat].tolist())
    top.ccw_outside = sorted(kept[~flat & (total > 0)].tolist())
    top.cw_outside = sorted(kept[~flat & (total <= 0)].tolist())
    return top


def _listed(items: list[str], most: int = 10) -> str:
    if len(items) <= most:
        return ", ".join(items)
    return ", ".join(items[:most]) + f", … ({len(items)} in all)"


def report_lines(mesh: Mesh) -> list[tuple[str, str]]:
    """``(label, text)`` lines naming what :func:`describe` found; numbers from 1, as in an OBJ file."""
    top = describe(mesh)
    tris = mesh.triangles()
    edge = lambda e: f"{e[0] + 1}-{e[1] + 1}"  # noqa: E731
    face = lambda i: f"{i + 1} ({' '.join(str(int(v) + 1) for v in tris[i])})"  # noqa: E731
    out = []
    if top.inconsistent_edges:
        out.append(("same-way edges", _listed([edge(e) for e in top.inconsistent_edges])
                    + " (vertex numbers from 1, as in the file)"))
    if top.against:
        out.append(("wound against", "triangles " + _listed([face(i) for i in top.against])
                    + ": the other way from their neighbours"))
    turns = []
    degenerate = len(tris) - len(top.ccw_outside) - len(top.cw_outside) - len(top.flat)
    if top.ccw_outside:
        every = "all " if not (top.cw_outside or top.flat or degenerate) else ""
        turns.append(f"{every}{len(top.ccw_outside)} triangles counter-clockwise")
    if top.cw_outside:
        turns.append(f"{len(top.cw_outside)} clockwise (triangles {_listed([str(i + 1) for i in top.cw_outside])})")
    if top.flat:
        turns.append(f"{len(top.flat)} in flat pieces (no outside to see them from)")
    if degenerate:
        turns.append(f"{degenerate} degenerate (no area, no winding)")
    if turns:
        out.append(("seen outside", "; ".join(turns)))
    if top.boundary_loops:
        shown = []
        for loop in top.boundary_loops[:3]:
            if len(loop) <= 12:
                shown.append("-".join(str(v + 1) for v in loop))
            else:
                shown.append("-".join(str(v + 1) for v in loop[:6]) + f"-… ({len(loop)} vertices)")
        more = len(top.boundary_loops) - len(shown)
        n = len(top.boundary_loops)
        out.append(("border", f"{n} loop{'s' if n != 1 else ''}: " + "; ".join(shown)
                    + (f"; … and {more} more" if more else "")))
    return out

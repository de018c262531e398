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

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from .mesh import Mesh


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


def _welded(mesh: Mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(welded triangles, their indices in mesh.triangles(), welded vertex → lowest original index)."""
    p = np.round(mesh.positions.astype(np.float64), 6)
    _, first, inverse = np.unique(p, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    lowest = np.full(len(first), np.iinfo(np.int64).max, dtype=np.int64)
    np.minimum.at(lowest, inverse, np.arange(len(inverse)))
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
    directed: dict[tuple[int, int], list[int]] = {}
    for i, (a, b, c) in enumerate(t.tolist()):
        for e in ((a, b), (b, c), (c, a)):
            directed.setdefault(e, []).append(i)
    undirected: dict[tuple[int, int], list[tuple[int, int]]] = {}
    for (a, b), faces in directed.items():
        key = (a, b) if a < b else (b, a)
        undirected.setdefault(key, []).extend((f, +1 if (a, b) == key else -1) for f in faces)
    name = lambda e: tuple(sorted((int(lowest[e[0]]), int(lowest[e[1]]))))  # noqa: E731
    for key, uses in undirected.items():
        if len(uses) == 1:
            top.boundary_edges.append(name(key))
        elif len(uses) > 2:
            top.nonmanifold_edges.append(name(key))
        elif uses[0][1] == uses[1][1]:
            top.inconsistent_edges.append(name(key))
    for lst in (top.boundary_edges, top.inconsistent_edges, top.nonmanifold_edges):
        lst.sort()
    top.boundary_loops = _loops(top.boundary_edges)

    # Two triangles sharing an edge (and only they) are wound alike iff they traverse it in
    # opposite directions: colour each connected piece with "as its first triangle" (0) or "against" (1).
    nbrs: list[list[tuple[int, bool]]] = [[] for _ in range(len(t))]
    for uses in undirected.values():
        if len(uses) == 2 and uses[0][0] != uses[1][0]:
            (f, s), (g, r) = uses
            nbrs[f].append((g, s == r))
            nbrs[g].append((f, s == r))
    side = np.full(len(t), -1)
    piece = np.full(len(t), -1)
    pieces = 0
    for seed in range(len(t)):
        if side[seed] >= 0:
            continue
        side[seed], piece[seed] = 0, pieces
        queue = deque([seed])
        while queue:
            f = queue.popleft()
            for g, flipped in nbrs[f]:
                if side[g] < 0:
                    side[g], piece[g] = side[f] ^ int(flipped), pieces
                    queue.append(g)
        pieces += 1

    # Which way each group turns, seen from outside: the sign of its signed volume about the
    # middle of the mesh's bounds (Σ p0·(p1×p2)/6), positive when its normals point outwards.
    p = np.round(mesh.positions.astype(np.float64), 6)
    _, first = np.unique(p, axis=0, return_index=True)
    w = p[first]
    w = w - (w.min(axis=0) + w.max(axis=0)) / 2
    vol = np.einsum("ij,ij->i", w[t[:, 0]], np.cross(w[t[:, 1]], w[t[:, 2]])) / 6
    size = float(np.max(w.max(axis=0) - w.min(axis=0))) or 1.0
    for k in range(pieces):
        in_piece = piece == k
        a = np.nonzero(in_piece & (side == 0))[0]
        b = np.nonzero(in_piece & (side == 1))[0]
        if len(b) > len(a) or (len(b) == len(a) and vol[b].sum() > vol[a].sum()):
            a, b = b, a
        top.against += [int(kept[i]) for i in b]
        for group in (a, b):
            if len(group) == 0:
                continue
            total = vol[group].sum()
            if abs(total) <= 1e-9 * size ** 3:
                top.flat += [int(kept[i]) for i in group]
            elif total > 0:
                top.ccw_outside += [int(kept[i]) for i in group]
            else:
                top.cw_outside += [int(kept[i]) for i in group]
    for lst in (top.against, top.ccw_outside, top.cw_outside, top.flat):
        lst.sort()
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

"""Triangle strips (Exercise 2.2): as few strips as can be found, joined by primitive restart.

A strip ``v0 v1 v2 v3 …`` draws the triangles ``(v0 v1 v2)``, ``(v2 v1 v3)``,
``(v2 v3 v4)`` …: each new vertex makes a triangle with the two before it, and
every other triangle is read backwards so that all keep the same winding (the
parity rule of GL_TRIANGLE_STRIP). So a strip walks from a triangle to a
neighbour across the edge made of its last two vertices, and only to a
neighbour wound the same way (one that traverses that edge the other way).

Small meshes (up to :data:`EXACT_TRIANGLES` triangles) get an exact search:
every strip the mesh contains is listed and the fewest that draw each triangle
once are chosen — this is how Exercise 2.2's question "can it be done with one
strip?" is answered. Larger meshes are stripified greedily, several times with
different start triangles, keeping the pass with the fewest strips. Strips are
joined with the primitive-restart index so the whole mesh is one draw call.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

import numpy as np

from .mesh import Mesh, RESTART

EXACT_TRIANGLES = 24  # meshes up to this many triangles get the exact search
_EXACT_STATES = 100_000  # give up the exact search (keep the greedy result) past this many steps


@dataclass
class StripResult:
    """The strips found for a mesh: vertex sequences, and whether their number is proven the fewest."""

    strips: list[list[int]]
    exact: bool

    @property
    def count(self) -> int:
        return len(self.strips)


def _edge_map(tris: list[tuple[int, int, int]]) -> dict[tuple[int, int], list[int]]:
    """Directed edge (u, v) → the triangles that traverse it from u to v."""
    edges: dict[tuple[int, int], list[int]] = {}
    for i, (a, b, c) in enumerate(tris):
        for e in ((a, b), (b, c), (c, a)):
            edges.setdefault(e, []).append(i)
    return edges


def _next_key(strip: list[int]) -> tuple[int, int]:
    """The directed edge the next triangle of ``strip`` must traverse.

    The next triangle is drawn from the strip's last two vertices ``u v`` and a new
    one; it is wound like the others when it traverses the shared edge the other way
    from the triangle before it: ``v → u`` after an even triangle, ``u → v`` after an odd one.
    """
    u, v = strip[-2], strip[-1]
    return (v, u) if len(strip) % 2 == 1 else (u, v)


def _third(tri: tuple[int, int, int], u: int, v: int) -> int | None:
    other = [x for x in tri if x != u and x != v]
    return other[0] if len(other) == 1 else None


def _rotations(t: tuple[int, int, int]):
    a, b, c = t
    return ((a, b, c), (b, c, a), (c, a, b))


# --- greedy (any size) -----------------------------------------------------------
def _walk(start: int, rot: tuple[int, int, int], tris, edges, used: np.ndarray) -> tuple[list[int], list[int]]:
    """Walk a strip from triangle ``start`` (first drawn as ``rot``) over unused triangles."""
    strip, taken = list(rot), [start]
    seen = {start}
    while True:
        u, v = strip[-2], strip[-1]
        nxt = next((t for t in edges.get(_next_key(strip), ()) if not used[t] and t not in seen), None)
        if nxt is None:
            break
        w = _third(tris[nxt], u, v)
        if w is None:
            break
        strip.append(w)
        taken.append(nxt)
        seen.add(nxt)
    return strip, taken


def _greedy(tris, edges, order: str) -> list[list[int]]:
    """One greedy pass: start each strip at the next unused triangle (``order``), longest of 3 rotations."""
    n = len(tris)
    used = np.zeros(n, dtype=bool)
    if order == "fewest-neighbours":
        # Start where the mesh is most constrained (the fewest unused neighbours), so that
        # corners and borders are not left behind as short strips.
        nbrs = [[t for a, b in ((x, y), (y, z), (z, x)) for t in edges.get((b, a), ()) if t != i]
                for i, (x, y, z) in enumerate(tris)]
        degree = [len(set(nb)) for nb in nbrs]
        heap = [(degree[i], i) for i in range(n)]
        heapq.heapify(heap)

        def starts():
            while heap:
                d, i = heapq.heappop(heap)
                if used[i]:
                    continue
                now = sum(1 for t in set(nbrs[i]) if not used[t])
                if now != d:
                    heapq.heappush(heap, (now, i))
                    continue
                yield i
    else:
        def starts():
            for i in range(n):
                if not used[i]:
                    yield i
    out = []
    for i in starts():
        best, best_taken = None, None
        for rot in _rotations(tris[i]):
            strip, taken = _walk(i, rot, tris, edges, used)
            if best is None or len(strip) > len(best):
                best, best_taken = strip, taken
        used[best_taken] = True
        out.append(best)
    return out


# --- exact (small meshes) --------------------------------------------------------
def _all_strips(tris, edges) -> dict[int, list[int]]:
    """Every strip in the mesh, as a bit mask of its triangles → one vertex sequence drawing them."""
    found: dict[int, list[int]] = {}
    steps = [0]

    def grow(strip: list[int], mask: int) -> None:
        steps[0] += 1
        if steps[0] > _EXACT_STATES:
            raise OverflowError  # a tangle of edges shared by many triangles: too many strips to list
        found.setdefault(mask, list(strip))
        u, v = strip[-2], strip[-1]
        for t in edges.get(_next_key(strip), ()):
            if mask >> t & 1:
                continue
            w = _third(tris[t], u, v)
            if w is not None:
                strip.append(w)
                grow(strip, mask | 1 << t)
                strip.pop()

    for i, t in enumerate(tris):
        for rot in _rotations(t):
            grow(list(rot), 1 << i)
    return found


def _exact(tris, edges, known: int) -> list[list[int]] | None:
    """The fewest strips drawing every triangle once when fewer than ``known`` do; [] when none do
    (``known`` is then the fewest); None when the search grows too big to finish."""
    try:
        strips = _all_strips(tris, edges)
    except OverflowError:
        return None
    longest = max(bin(m).count("1") for m in strips)
    by_triangle: list[list[int]] = [[] for _ in tris]
    for mask in sorted(strips, key=lambda m: -bin(m).count("1")):  # long strips first
        for t in range(len(tris)):
            if mask >> t & 1:
                by_triangle[t].append(mask)
    fails: dict[int, int] = {}  # remaining triangles → the most strips known not to be enough
    steps = [0]

    def cover(rest: int, k: int) -> list[int] | None:
        # The strip that draws the lowest remaining triangle is one of those through it.
        if rest == 0:
            return []
        if k == 0 or fails.get(rest, 0) >= k or bin(rest).count("1") > k * longest:
            return None
        steps[0] += 1
        if steps[0] > _EXACT_STATES:
            raise OverflowError
        low = (rest & -rest).bit_length() - 1
        for mask in by_triangle[low]:
            if mask & rest == mask:
                more = cover(rest & ~mask, k - 1)
                if more is not None:
                    return [mask, *more]
        fails[rest] = k
        return None

    full = (1 << len(tris)) - 1
    try:
        for k in range(1, known):  # iterative deepening: the first k that covers is the fewest
            masks = cover(full, k)
            if masks is not None:
                return [strips[m] for m in masks]
    except OverflowError:
        return None
    return []


def find_strips(mesh: Mesh, exact_limit: int = EXACT_TRIANGLES) -> StripResult:
    """Strips that draw every triangle of ``mesh`` once with its own winding, as few as can be found.

    Meshes of up to ``exact_limit`` triangles are searched exhaustively (``exact`` is then
    True: no fewer strips exist without degenerate triangles), unless the search grows past
    a fixed number of steps; other meshes keep the better of two greedy passes (starting
    strips in triangle order, and at the triangles with the fewest neighbours left).
    """
    tris = [tuple(int(x) for x in t) for t in mesh.triangles().tolist()]
    if not tris:
        return StripResult([], True)
    edges = _edge_map(tris)
    greedy = min((_greedy(tris, edges, order) for order in ("index", "fewest-neighbours")), key=len)
    if len(tris) <= exact_limit:
        best = _exact(tris, edges, len(greedy))
        if best is not None:
            return StripResult(best or greedy, True)  # [] means no fewer than the greedy's exist
    return StripResult(greedy, False)


def stripify(mesh: Mesh) -> tuple[Mesh, int]:
    """Convert a triangle mesh to strips joined by primitive restart; return (mesh, strip count)."""
    found = find_strips(mesh)
    out: list[int] = []
    for s in found.strips:
        if out:
            out.append(RESTART)
        out += s
    m = Mesh(dict(mesh.attributes), np.array(out, dtype=np.uint32), "triangle_strip", mesh.name, restart=True)
    return m, found.count

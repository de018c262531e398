"""Triangle strips (Exercise 2.2): a greedy stripifier and primitive restart.

Each strip starts at an unused triangle and walks across shared edges to the
next unused neighbour, alternating the edge it leaves by so the vertex order
stays a valid strip (the parity rule of GL_TRIANGLE_STRIP). Strips are joined
with the primitive-restart index so the whole mesh is one draw call.
"""

from __future__ import annotations

import numpy as np

from .mesh import Mesh, RESTART


def _strip_from(start: int, tris: np.ndarray, edge_map: dict, used: np.ndarray) -> list[int]:
    a, b, c = (int(x) for x in tris[start])
    used[start] = True
    best: list[int] = [a, b, c]
    # Try the three rotations of the first triangle; keep the longest strip.
    for rot in ((a, b, c), (b, c, a), (c, a, b)):
        strip = list(rot)
        taken = []
        while True:
            # The next triangle shares edge (strip[-2], strip[-1]); in a strip
            # its winding flips each step, so the shared edge is looked up in
            # the order an adjacent CCW triangle would traverse it.
            n = len(strip)
            u, v = strip[-2], strip[-1]
            key = (v, u) if n % 2 == 1 else (u, v)
            cand = edge_map.get(key)
            nxt = None
            if cand is not None:
                for t in cand:
                    if not used[t] and t not in taken:
                        nxt = t
                        break
            if nxt is None:
                break
            other = [int(x) for x in tris[nxt] if int(x) not in (u, v)]
            if len(other) != 1:
                break
            strip.append(other[0])
            taken.append(nxt)
        if len(strip) > len(best) or rot == (a, b, c):
            if len(strip) >= len(best):
                best, best_taken = strip, taken
    for t in best_taken:
        used[t] = True
    return best


def stripify(mesh: Mesh) -> tuple[Mesh, int]:
    """Convert a triangle mesh to strips joined by primitive restart; return (mesh, strip count)."""
    tris = mesh.triangles()
    edge_map: dict[tuple[int, int], list[int]] = {}
    for i, (a, b, c) in enumerate(tris.tolist()):
        for e in ((a, b), (b, c), (c, a)):
            edge_map.setdefault(e, []).append(i)
    used = np.zeros(len(tris), dtype=bool)
    out: list[int] = []
    count = 0
    for i in range(len(tris)):
        if used[i]:
            continue
        s = _strip_from(i, tris, edge_map, used)
        if out:
            out.append(RESTART)
        out += s
        count += 1
    m = Mesh(dict(mesh.attributes), np.array(out, dtype=np.uint32), "triangle_strip", mesh.name, restart=True)
    return m, count

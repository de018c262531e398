"""The Utah teapot (figures 1.1, 2.2; SPEC C2.6) from its 32 bicubic Bézier patches.

The patches ship in ``sintesis/data/teapot.bpt`` (z up, as Newell drew them).
:func:`teapot` turns them Y-up (the project's world), orients every patch so
that ∂u × ∂v points out of the teapot, tessellates each one, and welds the
coincident vertices along the patch borders into one mesh without cracks.
Importing this module registers the primitive ``"teapot"``, so
``make_primitive("teapot", divisions=8)`` and ``mesh = "teapot"`` in scene
files work.

The welded mesh is open where Newell's model is open: the rim's inner edge
and the lid's outer edge (the lid sits inside the rim without touching it),
where the handle and the spout meet the body (they pierce it, they do not
share its vertices; the handle's lower end touches a body vertex, which is
not welded since the two surfaces meet there at an angle) and at the spout's
mouth: 16 patch borders, 16·divisions boundary edges.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np

from ..errors import MeshError
from ..geometry import Mesh
from ..geometry.primitives import register_primitive
from .surfaces import BezierPatch, grid_triangles

WELD_TOLERANCE = 1e-7  # relative to the model's size; border samples agree to ~1e-15


def read_bpt(path) -> list[np.ndarray]:
    """Read a ``.bpt`` Bézier patch file: the count, then per patch ``du dv`` and (du+1)(dv+1) points.

    Returns a list of (du+1, dv+1, 3) control grids, in the file's coordinates.
    """
    try:
        text = Path(path).read_text() if not hasattr(path, "read_text") else path.read_text()
    except OSError as exc:
        raise MeshError(f"{path}: cannot read the patch file ({exc.strerror})") from None
    tokens = text.split()
    try:
        count, pos = int(tokens[0]), 1
        patches = []
        for k in range(count):
            du, dv = int(tokens[pos]), int(tokens[pos + 1])
            pos += 2
            n = (du + 1) * (dv + 1) * 3
            if du < 1 or dv < 1 or pos + n > len(tokens):
                raise IndexError
            patches.append(np.array(tokens[pos:pos + n], dtype=np.float64).reshape(du + 1, dv + 1, 3))
            pos += n
    except (ValueError, IndexError):
        raise MeshError(f"{path}: not a .bpt patch file (expected a count, then 'du dv' and "
                        f"(du+1)·(dv+1) points 'x y z' per patch)") from None
    if pos != len(tokens):
        raise MeshError(f"{path}: {len(tokens) - pos} numbers left after the {count} patches")
    return patches


def _data_file():
    return resources.files("sintesis").joinpath("data", "teapot.bpt")


def teapot_patches() -> np.ndarray:
    """The 32 teapot patches as a (32, 4, 4, 3) array, Y-up, each with ∂u × ∂v pointing outwards."""
    g = np.stack(read_bpt(_data_file()))
    # Z-up to Y-up: a rotation of −90° about X, (x, y, z) → (x, z, −y) (det +1, so winding is kept).
    g = np.stack([g[..., 0], g[..., 2], -g[..., 1]], axis=-1)
    # In the file the first index runs down the body and the second around it, which makes
    # ∂(first) × ∂(second) point inwards: swap them so that u × v points out.
    return np.ascontiguousarray(g.transpose(0, 2, 1, 3))


def _weld(pos: np.ndarray, nor: np.ndarray, candidates: np.ndarray, tol: float,
          min_cos: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the welded vertices and, for every input vertex, its welded index.

    Only ``candidates`` (the patches' border samples; interior samples are
    unique) are compared. They weld when their positions agree to ``tol`` and
    their normals to ``min_cos``: the handle's lower end touches the body at
    one point without joining it, and welding there would average two
    unrelated normals.
    """
    cand = np.nonzero(candidates)[0]
    keys = np.round(pos[cand] / tol).astype(np.int64)
    _, first, group = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    group = group.reshape(-1)
    apart = np.sum(nor[cand] * nor[cand[first]][group], axis=1) < min_cos  # against the group's first
    _, first2, sub = np.unique(np.stack([group, apart], 1), axis=0, return_index=True, return_inverse=True)
    # Welded vertex ids: first the border groups, then every interior sample on its own.
    inverse = np.empty(len(pos), np.int64)
    inverse[cand] = sub.reshape(-1)
    interior = np.nonzero(~candidates)[0]
    inverse[interior] = len(first2) + np.arange(len(interior))
    return np.concatenate([cand[first2], interior]), inverse


def _cylindrical_texcoords(pos: np.ndarray, tris: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """s = angle about Y / 2π, t = height / top; vertices of faces across the seam s = 0|1 are duplicated."""
    s = (np.arctan2(pos[:, 0], pos[:, 2]) / (2 * np.pi)) % 1.0
    y0, y1 = pos[:, 1].min(), pos[:, 1].max()
    t = (pos[:, 1] - y0) / (y1 - y0)
    st = s[tris]
    wraps = (st.max(axis=1) - st.min(axis=1)) > 0.5
    low = wraps[:, None] & (st < 0.5)  # the corners that must read s + 1 for that face
    dup = np.unique(tris[low])
    remap = np.full(len(pos), -1)
    remap[dup] = len(pos) + np.arange(len(dup))
    tris = tris.copy()
    tris[low] = remap[tris[low]]
    tex = np.concatenate([np.stack([s, t], 1), np.stack([s[dup] + 1.0, t[dup]], 1)])
    return tex, dup, tris


def teapot(divisions: int = 8, size: float = 1.0, weld: bool = True) -> Mesh:
    """The Utah teapot as a triangle mesh, Y-up, bottom on y = 0, body axis on the Y axis.

    Parameters
    ----------
    divisions : quads per patch side (32 patches); 1..256.
    size : uniform scale of Newell's units (the lid's knob is at y = 3.15·size).
    weld : share the vertices along patch borders (normals averaged there, so
        no cracks and smooth shading across borders; texture coordinates are
        cylindrical, s around Y and t up, with a seam of duplicated vertices at
        s = 0|1). With ``weld=False`` every patch keeps its own vertices and its
        own (u, v) texture coordinates, as GLUT and three.js build it.
    """
    if isinstance(divisions, bool) or not isinstance(divisions, (int, np.integer)) or not 1 <= divisions <= 256:
        raise MeshError(f"teapot: divisions must be an integer in 1..256, got {divisions!r}")
    if not np.isfinite(size) or size <= 0:
        raise MeshError(f"teapot: size must be a positive number, got {size!r}")
    patches = teapot_patches() * float(size)
    d = int(divisions)
    u = np.linspace(0.0, 1.0, d + 1)
    pos, nor = [], []
    for g in patches:
        patch = BezierPatch(g)
        pos.append(patch.point(u, u).reshape(-1, 3))
        nor.append(patch.normal(u, u).reshape(-1, 3))
    per = (d + 1) ** 2
    tris = np.concatenate([grid_triangles(d, d) + k * per for k in range(len(patches))])
    pos, nor = np.concatenate(pos), np.concatenate(nor)
    if not weld:
        uu, vv = np.meshgrid(u, u, indexing="ij")
        tex = np.tile(np.stack([uu, vv], -1).reshape(-1, 2), (len(patches), 1))
        return Mesh({"position": pos, "normal": nor, "texcoord": tex}, tris.reshape(-1), name="teapot")
    edge = np.zeros((d + 1, d + 1), bool)
    edge[[0, -1], :] = edge[:, [0, -1]] = True
    first, inverse = _weld(pos, nor, np.tile(edge.reshape(-1), len(patches)), WELD_TOLERANCE * 3.3 * float(size))
    wpos = pos[first]
    # The normal of a welded vertex: the mean of the patches' normals there (equal where the
    # patches join smoothly; at the lid's and bottom's poles this also makes it exactly ±Y).
    wnor = np.zeros_like(wpos)
    np.add.at(wnor, inverse, nor)
    length = np.linalg.norm(wnor, axis=1, keepdims=True)
    wnor = np.divide(wnor, length, out=np.tile([0.0, 1.0, 0.0], (len(wnor), 1)), where=length > 1e-12)
    t = inverse[tris]
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]  # cells collapsed at the poles
    tex, dup, t = _cylindrical_texcoords(wpos, t)
    wpos, wnor = np.concatenate([wpos, wpos[dup]]), np.concatenate([wnor, wnor[dup]])
    return Mesh({"position": wpos, "normal": wnor, "texcoord": tex}, t.reshape(-1), name="teapot")


register_primitive("teapot", teapot)

__all__ = ["teapot", "teapot_patches", "read_bpt"]

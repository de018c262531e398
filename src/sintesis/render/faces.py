"""Which faces a draw culls: the one rule for every pass (objects, instanced groups, picking)."""

from __future__ import annotations


def face_state(material, mesh, mirrored: bool) -> dict:
    """``cull`` and ``front_face`` for drawing ``mesh`` with ``material``.

    Surfaces cull their back faces unless the material is double-sided; points and
    lines never cull. A mirroring model matrix (negative determinant) turns CCW faces
    CW (Exercise 3.1), so what counts as the front flips with it.
    """
    return {"cull": not material.double_sided and mesh.is_surface, "front_face": "cw" if mirrored else "ccw"}

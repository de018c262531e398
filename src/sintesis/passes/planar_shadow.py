"""Projective shadows on a plane (section 7.3, eq 7.4, Figure 7.4).

``[shadows] method = "planar"``, ``receiver = "floor"`` (a planar object;
or any object with an explicit ``plane = [a, b, c, d]`` to project onto),
``light`` (index or name), ``casters`` (default: every other opaque
object), ``color``, ``alpha`` (translucent shadows), ``polygon_offset``,
``stencil``. The pass runs before the opaque objects:

1. the receiver is drawn, and its visible pixels set to 1 in the stencil;
2. each caster is drawn again, flattened onto the receiver's plane by the
   shadow matrix of eq 7.4 (``sintesis.transforms.planar_shadow``) and
   unlit in the shadow colour, blended with ``alpha``:

   - *polygon offset* pulls the flattened copy towards the camera, so it is
     not coplanar with the receiver and does not z-fight ("stitching");
   - *stencil*: a shadow fragment is drawn only where the stencil is 1 (on
     the receiver, never beyond its edges) and increments it, so where two
     shadow triangles overlap the pixel is darkened once, not twice.

The renderer then draws the rest of the scene as usual (the receiver is
not drawn again).
"""

from __future__ import annotations

import numpy as np

from ..geometry.planes import light_vector, object_plane, plane_equation, world_plane
from ..gl.state import Stencil, clear_stencil
from ..render.frame import Frame
from ..scene.sections import realism as sections
from ..transforms import planar_shadow

OFFSET = (-1.0, -1.0)  # glPolygonOffset(factor, units): towards the viewer


def matches(item, name: str) -> bool:
    return item.name == name or item.node.name == name


def item_plane(planes: dict, item, tolerance: float, what: str) -> tuple[np.ndarray, np.ndarray]:
    """A draw item's world-space (point, unit normal); the object-space plane is fitted once per mesh (``planes``)."""
    key = (id(item.mesh), tolerance)
    if key not in planes or planes[key][0] is not item.mesh:
        planes[key] = (item.mesh, object_plane(item.mesh, item.name, tolerance, what))
    return world_plane(*planes[key][1], item.model)


def shadow_matrix(light, plane: np.ndarray) -> np.ndarray:
    """Eq 7.4 for a scene light and a world plane."""
    return planar_shadow(light_vector(light), plane)


def draw(renderer, frame: Frame, spec: sections.Shadows, planes: dict) -> None:
    light = sections.resolve_light(frame.lights, spec.light)
    receivers = [it for it in frame.items if matches(it, spec.receiver)]
    receiving = {it.id for it in receivers}
    casters = [it for it in frame.items if not it.material.transparent and it.id not in receiving
               and (spec.casters is None or any(matches(it, c) for c in spec.casters))]
    unlit = renderer.program_for("unlit")
    shade = {"color": (*spec.color, spec.alpha), "use_vertex_color": False}
    offset = OFFSET if spec.polygon_offset is True else (tuple(spec.polygon_offset) if spec.polygon_offset else None)
    for rec in receivers:
        plane = np.asarray(spec.plane, np.float64) if spec.plane else \
            plane_equation(*item_plane(planes, rec, spec.tolerance, "shadow receiver"))
        S = shadow_matrix(light, plane)
        # 1. The receiver, writing 1 into the stencil where it is visible.
        clear_stencil(0)
        renderer.draw_item(rec, frame, stencil=Stencil("always", 1, zpass="replace") if spec.stencil else None)
        # 2. The casters flattened onto its plane: blended, offset, only on the receiver, once per pixel.
        once_on_receiver = Stencil("equal", 1, zpass="incr") if spec.stencil else None
        for c in casters:
            renderer.draw_item(c, frame, program=unlit, model=(S @ c.model).astype(np.float32), uniforms=shade,
                               depth_write=False, blend="alpha" if spec.alpha < 1 else None,
                               polygon_offset=offset, stencil=once_on_receiver, cull=False)
        frame.drawn.add(rec.id)

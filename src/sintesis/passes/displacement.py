"""Displacement mapping (section 8.5, Figure 8.7): vertices moved along the normal by a map.

``displacement = { map = "height.png" | "noise", amount = 0.2, repeat = [1, 1] }``
on a finely tessellated object (e.g. ``mesh = { primitive = "plane",
divisions = 128 }``): the vertex shader reads the map's first channel h in
[0, 1] at the vertex's texture coordinates and moves the vertex to
``P + N · h · amount`` (``materials/features/displacement.glsl``). The moved
surface is lit with its own triangles' normals. ``map = "noise"`` uses a
tileable noise height field (``scale`` cells, ``seed``).
"""

from __future__ import annotations

from ..render.technique import MATERIAL, Technique
from ..scene.sections import realism
from ._units import DISPLACEMENT_UNIT


class Displacement(Technique):
    name = "displacement"
    stage = MATERIAL
    section = realism.DISPLACEMENT
    shadings = ("phong",)

    def defines(self, item, spec: realism.Displacement) -> dict:
        return {"DISPLACEMENT": True}

    def bind(self, renderer, prog, item, frame, spec: realism.Displacement) -> None:
        if "displacement_map" not in prog:
            return  # a pass's own program (shadows, picking, …) has no such block
        renderer.textures.get(spec.texture).use(location=DISPLACEMENT_UNIT)
        prog["displacement_map"] = DISPLACEMENT_UNIT
        prog["displacement_amount"] = float(spec.amount)
        prog["displacement_repeat"] = tuple(float(x) for x in spec.repeat)


DISPLACEMENT = Displacement()

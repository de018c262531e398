"""Bump mapping (section 8.4, Figures 8.5 and 8.6): the normal is perturbed, the silhouette is not.

``bump = { kind, … }`` on an object; the perturbation is computed in the
surface's tangent space and brought to eye space with the per-vertex tangent
frame (``Mesh.with_tangents``, added by the scene loader):

- ``kind = "noise"``: a noise height field (``scale`` cells, ``seed``), its
  slope times ``strength`` tilts the normal — Figure 8.6's rippled plane;
- ``kind = "normal_map"``: a tangent-space normal map, from ``map = "file.png"``
  or generated from noise (``sintesis.textures.noise_normal_map``);
  ``strength`` scales its tilt;
- ``kind = "bumps"``: by algorithm, hemispherical bumps of ``radius`` on a
  grid of the texture coordinates (Figure 8.5).

``repeat`` tiles the map over the texture coordinates. Only the Phong program
has per-fragment normals, so bumped objects are drawn with it.
"""

from __future__ import annotations

from ..errors import ParameterError
from ..render.technique import MATERIAL, Technique
from ..scene.sections import realism
from ._units import BUMP_UNIT

KINDS = {"noise": 0, "normal_map": 1, "bumps": 2}


class Bump(Technique):
    name = "bump"
    stage = MATERIAL
    section = realism.BUMP
    shadings = ("phong",)

    def defines(self, item, spec: realism.Bump) -> dict:
        return {"BUMP": True, "BUMP_KIND": KINDS[spec.kind]}

    def bind(self, renderer, prog, item, frame, spec: realism.Bump) -> None:
        if "bump_repeat" not in prog:
            return  # a pass's own program (shadows, picking, …) has no such block
        if not item.mesh.has("tangent"):
            raise ParameterError(f"{item.name}: bump mapping needs tangents: give the mesh them with "
                                 "mesh.with_tangents() (scene files do it for you)")
        if spec.texture is not None:
            renderer.textures.get(spec.texture).use(location=BUMP_UNIT)
            prog.set_if_present("bump_map", BUMP_UNIT)
        prog["bump_repeat"] = tuple(float(x) for x in spec.repeat)
        prog.set_if_present("bump_strength", float(spec.strength))
        prog.set_if_present("bump_scale", float(spec.scale))
        prog.set_if_present("bump_radius", float(spec.radius))


BUMP = Bump()

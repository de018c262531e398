"""Lattice (section 8.2, Listing 8.3): a procedural texture that makes holes with ``discard``.

``lattice = { repeat = [8, 8], size = [0.3, 0.3] }`` on an object: its
texture coordinates are repeated ``repeat`` times and in each cell only a bar
``size`` wide in s or in t is kept (``materials/features/lattice.glsl``);
through the holes the background or what is behind shows. Works with every
shading (it only needs texture coordinates).
"""

from __future__ import annotations

from ..render.technique import ALL_SHADINGS, MATERIAL, Technique
from ..scene.sections import realism


class Lattice(Technique):
    name = "lattice"
    stage = MATERIAL
    section = realism.LATTICE
    shadings = ALL_SHADINGS

    def defines(self, item, spec: realism.Lattice) -> dict:
        return {"LATTICE": True}

    def bind(self, renderer, prog, item, frame, spec: realism.Lattice) -> None:
        if "lattice_repeat" not in prog:
            return  # a pass's own program (shadows, picking, …) has no such block
        prog["lattice_repeat"] = tuple(float(x) for x in spec.repeat)
        prog["lattice_size"] = tuple(float(x) for x in spec.size)


LATTICE = Lattice()

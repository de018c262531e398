"""Lattice (section 8.2, Listing 8.3): a procedural texture that makes holes with ``discard``.

``lattice = { repeat = [8, 8], size = [0.3, 0.3] }`` on an object: its
texture coordinates are repeated ``repeat`` times and in each cell only a bar
``size`` wide in s or in t is kept (``materials/features/lattice.glsl``);
through the holes the background or what is behind shows. Works with every
shading (it only needs texture coordinates).
"""

from __future__ import annotations

from . import sections

SHADINGS = ("unlit", "flat", "gouraud", "phong")


def defines(item) -> dict:
    return {"LATTICE": True}


def bind(renderer, prog, item, frame) -> None:
    if "lattice_repeat" not in prog:
        return  # a pass's own program (shadows, picking, …) has no such block
    spec = sections.lattice(item.material.features["lattice"])
    prog["lattice_repeat"] = tuple(float(x) for x in spec.repeat)
    prog["lattice_size"] = tuple(float(x) for x in spec.size)

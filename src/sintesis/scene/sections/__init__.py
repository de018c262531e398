"""The scene-file keys of the techniques, as plain data (no GL): one :class:`Section` each.

:data:`SECTIONS` is the list: the scene-file schema grows a field for each
(:mod:`sintesis.scene.schema`), the loader converts their values once, and
the techniques of :mod:`sintesis.passes` name the section they read. Adding
a technique with a key of its own adds its section here (one line).

- :mod:`.realism`   chapters 7–8: mirrors, shadows, skybox, environment, lattice, solid textures, bump, displacement
- :mod:`.animation` chapter 12: the ``[animation]`` timeline, ``animate`` on objects, ``[[particles]]``
- :mod:`.debug`     the teaching overlays of ``[debug]``: axes, frames, normals, view volumes, N/L/R/V, labels
"""

from __future__ import annotations

from typing import Any, Mapping

from . import animation, debug, realism
from .section import Resolve, Section, cwd_resolve

SECTIONS: tuple[Section, ...] = (
    animation.ANIMATION, animation.PARTICLES, realism.MIRRORS, realism.SHADOWS, realism.SKYBOX,
    animation.ANIMATE, realism.ENVIRONMENT, realism.LATTICE, realism.SOLID_TEXTURE, realism.BUMP,
    realism.DISPLACEMENT, debug.DEBUG,
)

SCENE_SECTIONS: dict[str, Section] = {s.key: s for s in SECTIONS if s.place == "scene"}
OBJECT_SECTIONS: dict[str, Section] = {s.key: s for s in SECTIONS if s.place == "object"}


def convert_features(features: Mapping[str, Any], resolve: Resolve = cwd_resolve) -> dict[str, Any]:
    """``features`` with each technique's value converted to its typed form (typed values pass through)."""
    out = {}
    for k, v in features.items():
        section = OBJECT_SECTIONS.get(k)
        out[k] = section.convert(v, resolve) if section is not None and section.convert is not None else v
    return out


__all__ = ["Section", "SECTIONS", "SCENE_SECTIONS", "OBJECT_SECTIONS", "convert_features", "cwd_resolve", "Resolve"]

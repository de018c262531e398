"""The ``[shadows]`` section: projective shadows on a plane (eq 7.4) or a shadow map (any receiver)."""

from __future__ import annotations

from ..render.renderer import SCENE_PASSES, Frame
from . import planar_shadow, sections, shadow_map


def shadows_pass(renderer, frame: Frame) -> None:
    spec = sections.shadows(frame.scene.extras["shadows"])
    if spec.method == "map":
        shadow_map.prepare(renderer, frame, spec)
    else:
        planar_shadow.draw(renderer, frame, spec)


SCENE_PASSES.append(("shadows", shadows_pass))

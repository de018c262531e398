"""Transparency (section 7.1, Listing 7.1, eqs 7.1 and 7.2): blended objects drawn back to front.

The renderer draws the opaque objects first; then this pass draws the
transparent ones (alpha < 1) with blending on and depth writes off — the
depth test still hides them behind opaque surfaces, but one transparent
surface does not hide another — farthest first, so each is blended over
what is behind it:

- ``blend = "alpha"`` (eq 7.1): ``C = α·Cs + (1 − α)·Cd`` — the result
  depends on the order, hence the sort;
- ``blend = "additive"`` (eq 7.2): ``C = α·Cs + Cd`` — any order gives the
  same sum, but what is seen through the objects gets brighter.

Objects are sorted by the eye-space depth of their bounding-box centres, as
most renderers do; objects that interpenetrate, or a large one around a
small one, can still be wrong — ``[render] transparency = "weighted"``
(:mod:`sintesis.passes.oit`) needs no order at all.
"""

from __future__ import annotations

import numpy as np

from ..render.frame import Frame
from ..render.technique import TRANSPARENT, Technique
from ..scene.scene import DrawItem


def draw_sorted(renderer, frame: Frame, items: list[DrawItem], pre: np.ndarray | None = None) -> None:
    """Listing 7.1 for ``items``; ``pre`` multiplies each model matrix on the left (a mirror's reflection)."""
    view = frame.view if pre is None else frame.view @ pre
    for it in renderer.back_to_front(items, view):
        model = None if pre is None else (pre @ it.model).astype(np.float32)
        # glEnable(GL_BLEND); glBlendFunc(...); glDepthMask(GL_FALSE); draw; glDisable(GL_BLEND); glDepthMask(GL_TRUE)
        renderer.draw_item(it, frame, model=model, depth_write=False, blend=it.material.blend)


class Sorted(Technique):
    """``[render] transparency = "sorted"`` (the default): Listing 7.1."""

    name = "sorted"
    stage = TRANSPARENT

    def active(self, scene) -> bool:
        return scene.transparency == self.name

    def draw(self, renderer, frame: Frame, items: list[DrawItem]) -> None:
        draw_sorted(renderer, frame, items)


SORTED = Sorted()

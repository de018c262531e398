"""The ``[shadows]`` section: projective shadows on a plane (eq 7.4) or a shadow map (any receiver)."""

from __future__ import annotations

from ..render.frame import Frame
from ..render.technique import BEFORE_OPAQUE, Technique
from ..scene.sections import realism
from . import planar_shadow, shadow_map


class _State:
    """A renderer's shadow-map depth targets by size, and the receivers' planes."""

    def __init__(self):
        self.depth_targets: dict[int, shadow_map.DepthTarget] = {}
        self.planes: dict = {}

    def release(self) -> None:
        for t in self.depth_targets.values():
            t.release()
        self.depth_targets.clear()
        self.planes.clear()


class Shadows(Technique):
    name = "shadows"
    stage = BEFORE_OPAQUE
    section = realism.SHADOWS

    def create_state(self, renderer) -> _State:
        return _State()

    def run(self, renderer, frame: Frame) -> None:
        spec = realism.shadows(frame.scene.extras["shadows"])
        state = renderer.technique_state(self)
        if spec.method == "map":
            shadow_map.prepare(renderer, frame, spec, state.depth_targets)
        else:
            planar_shadow.draw(renderer, frame, spec, state.planes)


SHADOWS = Shadows()

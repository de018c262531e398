"""What one view of a scene is while it is drawn: the camera, the items, and what the passes share."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from ..scene.camera import Camera
from ..scene.scene import DrawItem, Scene


@dataclass
class Frame:
    """What a pass needs to draw one view of a scene, and what the passes tell each other.

    The last fields are written by techniques while the frame is drawn: a shadow
    map adds its ``#define`` and uniforms for every material program and asks for
    per-fragment lighting, a mirror adds its clip plane and the reflection, passes
    that draw objects themselves (a mirror, a receiver) add their ids to ``drawn``.
    """

    scene: Scene
    items: list[DrawItem]
    camera: Camera
    view: np.ndarray
    projection: np.ndarray
    viewport: tuple[int, int, int, int]
    env: dict[str, float]
    time: float
    target: Any  # a RenderTarget, or anything with ``fbo`` and ``size``
    defines: dict[str, Any] = field(default_factory=dict)   # frame-wide #defines of material programs
    uniforms: dict[str, Any] = field(default_factory=dict)  # frame-wide uniforms of the same
    drawn: set[int] = field(default_factory=set)            # items a pass has drawn itself
    per_fragment: bool = False  # a technique shades per fragment (a shadow map): Gouraud objects use Phong
    reflection: np.ndarray | None = None  # inside a mirror: M of eq 7.3 (environment maps look up M·R)
    shadow_world_to_map: np.ndarray | None = None  # a shadow map's world → map matrix (a mirror re-aims it)

    @cached_property
    def lights(self) -> list:
        """The scene's lights at this frame's parameter values (evaluated once per frame)."""
        return self.scene.lights_at(self.env, self.camera)

    @property
    def world_to_eye(self) -> np.ndarray:
        """What takes a world point to eye space as drawn now: the view, times M inside a mirror."""
        return self.view if self.reflection is None else self.view @ self.reflection

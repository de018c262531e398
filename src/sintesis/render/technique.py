"""A technique: one object that says what a book technique adds to the renderer's frame.

The renderer takes a list of techniques (:data:`sintesis.passes.TECHNIQUES` by
default) and never names one. Each says:

- ``section``: the scene-file key it reads (a :class:`~sintesis.scene.sections.Section`,
  plain data: its schema and converter), or None;
- ``stage``: when it runs — :data:`BACKGROUND` (behind everything: a skybox),
  :data:`BEFORE_OPAQUE` (shadows, mirrors), :data:`TRANSPARENT` (how transparent
  objects are composed), :data:`AFTER` (particles), :data:`POST` (image effects on
  the finished frame) or :data:`MATERIAL` (a material feature: it adds to the
  program of each object that has its key);
- what it adds to an object's program: :meth:`defines` and :meth:`bind` (uniforms and
  textures), and ``shadings``, the programs that have its GLSL block (others draw
  the object with the Phong program);
- its GPU state: :meth:`create_state`, called on first use through
  :meth:`Renderer.technique_state <sintesis.render.renderer.Renderer.technique_state>`,
  released with the renderer.

Within a stage techniques run in list order. See ``docs/techniques.md``.
"""

from __future__ import annotations

from typing import Any, ClassVar

from ..scene.sections import Section

BACKGROUND = "background"
BEFORE_OPAQUE = "before_opaque"
TRANSPARENT = "transparent"
AFTER = "after"
POST = "post"
MATERIAL = "material"
STAGES = (BACKGROUND, BEFORE_OPAQUE, TRANSPARENT, AFTER, POST, MATERIAL)
ALL_SHADINGS = ("unlit", "flat", "gouraud", "phong")


class Technique:
    """Base class: override what the stage needs."""

    name: ClassVar[str] = ""
    stage: ClassVar[str] = MATERIAL
    section: ClassVar[Section | None] = None
    shadings: ClassVar[tuple[str, ...]] = ALL_SHADINGS  # MATERIAL: programs that have its GLSL block

    # --- scene stages ----------------------------------------------------------------------
    def active(self, scene) -> bool:
        """Whether the technique runs for ``scene`` (default: the scene has its section)."""
        return self.section is not None and self.section.key in scene.extras

    def run(self, renderer, frame) -> None:
        """BACKGROUND, BEFORE_OPAQUE and AFTER: draw into ``frame``."""

    def draw(self, renderer, frame, items: list) -> None:
        """TRANSPARENT: draw the frame's transparent ``items`` after the opaque ones."""

    def process(self, renderer, texture, scene, time: float = 0.0):
        """POST: the finished frame's colour texture (at ``time``) → a new texture (the caller releases it)."""
        return texture

    # --- material features -----------------------------------------------------------------
    def value(self, material) -> Any:
        """MATERIAL: the typed value of the technique's key on ``material``, or None when it has none."""
        return material.features.get(self.section.key) if self.section is not None else None

    def defines(self, item, value) -> dict[str, Any]:
        """MATERIAL: the ``#define``s the object's program needs."""
        return {}

    def bind(self, renderer, program, item, frame, value) -> None:
        """MATERIAL: set the program's uniforms and bind the textures for one draw."""

    # --- GPU state -------------------------------------------------------------------------
    def create_state(self, renderer) -> Any:
        """The technique's GPU objects for one renderer (with a ``release()``), made on first use."""
        return None

    def __repr__(self) -> str:
        return f"<technique {self.name} ({self.stage})>"

"""The renderer: scene → draw items → passes → framebuffer → numpy / PNG."""

from .renderer import Frame, Renderer, render_scene

__all__ = ["Renderer", "Frame", "render_scene"]

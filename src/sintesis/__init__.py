"""sintesis: image synthesis and animation on the programmable OpenGL pipeline.

The public API (imported lazily, so ``import sintesis`` stays fast):

- ``load_scene(path, overrides=(), allow_outside=False)`` → :class:`Scene`
- ``Scene``, ``Node``, ``Camera``, ``Light``, ``Material`` — plain scene data
- ``Program(vertex=..., fragment=..., uniforms=...)`` — the reader's own GLSL, from files or strings
- ``Renderer(width, height, samples=0)`` with ``render(scene, time=0.0)`` → uint8 (H, W, 4); a renderer
  belongs to the thread that made it
- ``render_scene(scene, width=None, height=None)`` — one image in one call
- ``Mesh``, ``make_primitive(name, **params)``, ``load_mesh(path)`` — chapter 2
- ``transforms`` — the book's matrices (chapters 3, 4, 7)
- ``read_image(path)``, ``write_image(path, image)`` — PNG/JPEG/… and raw ``.rgb``
- ``Texture2D``, ``load_texture(path, **sampler)`` — chapter 6; ``textures`` for cube maps, noise (chapter 8)
- ``Track``, ``MotionPath``, ``ParticleSystem``, ``FrameRange`` — chapter 12 (``animation`` for the rest)
- ``render_animation(scene, "out.mp4", frames=48, fps=24)`` — a film (or image sequence) with the CLI's
  progress bar; ``animation_frames(scene, ...)`` — the same frames as arrays; ``VideoWriter`` — your own frames
  to MP4/WebM/GIF
- ``SintesisError`` — the exception family every user error belongs to
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

_EXPORTS = {
    "load_scene": "sintesis.scene.loader", "build_scene": "sintesis.scene.loader",
    "Scene": "sintesis.scene.scene", "Node": "sintesis.scene.node", "Camera": "sintesis.scene.camera",
    "Light": "sintesis.scene.light", "Material": "sintesis.scene.material", "Program": "sintesis.scene.program",
    "Renderer": "sintesis.render.renderer", "render_scene": "sintesis.render.renderer",
    "Mesh": "sintesis.geometry.mesh", "make_primitive": "sintesis.geometry.primitives",
    "load_mesh": "sintesis.geometry.io",
    "read_image": "sintesis.images", "write_image": "sintesis.images",
    "Texture2D": "sintesis.textures.texture", "load_texture": "sintesis.textures.texture",
    "SintesisError": "sintesis.errors",
    "Track": "sintesis.animation.keyframes", "MotionPath": "sintesis.animation.paths",
    "ParticleSystem": "sintesis.animation.particles", "FrameRange": "sintesis.animation.clock",
    "render_animation": "sintesis.animation.frames", "animation_frames": "sintesis.animation.frames",
    "VideoWriter": "sintesis.animation.video",
}
_MODULES = {"transforms", "curves", "imaging", "geometry", "scene", "render", "textures", "animation", "gallery"}

__all__ = sorted(_EXPORTS) + sorted(_MODULES)


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
    elif name in _MODULES:
        value = importlib.import_module(f"sintesis.{name}")
    else:
        raise AttributeError(f"module 'sintesis' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return __all__


def _register_notebook_display() -> None:
    """Inside IPython, scenes display inline (:mod:`sintesis.notebook`); elsewhere nothing is imported."""
    import sys
    if "IPython" in sys.modules:
        try:
            from .notebook import register
            register()
        except Exception:  # a display hook must never break the import
            pass


_register_notebook_display()

"""The GL layer: the only package that imports moderngl (and makes direct GL calls).

- :mod:`.context`   the shared headless (EGL) context, GL error checks, the GL types other
  packages name (``Context``, ``Texture``, ``GLError``, …) and switches moderngl has no API
  for (clip distances, dithering, sRGB writes, multisampling)
- :mod:`.window_context` a window's context: wrapping it, copying a frame to it, reading it back
- :mod:`.shaders`   ``.glsl`` loading with ``#include``/``#define``, file:line errors and the
  shared vertex stage of fragment-only programs
- :mod:`.fullscreen` the viewport-covering triangle every per-pixel pass draws
- :mod:`.state`     depth / blend / cull / stencil state in ``with`` blocks (stencil by direct GL calls)
- :mod:`.target`    render targets with colour + depth-stencil, multisampling, resolve and readback;
  data targets with integer attachments; depth blits
- :mod:`.resources` GPU meshes made from plain data, cached and released by their owner, and the
  primitive modes by name (``MODES``)
- :mod:`.resources_textures` GPU textures made from plain data, and their cache
- :mod:`.sampling`  filter and wrap modes, mirrored repeat included
"""

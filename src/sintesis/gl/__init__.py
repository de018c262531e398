"""The GL layer: the only package that imports moderngl.

- :mod:`.context`  the shared headless (EGL) context and GL error checks
- :mod:`.shaders`  ``.glsl`` loading with ``#include``/``#define`` and file:line errors
- :mod:`.state`    depth / blend / cull / stencil state in ``with`` blocks (stencil by direct GL calls)
- :mod:`.target`   render targets with colour + depth-stencil, multisampling, resolve and readback
- :mod:`.resources` GPU meshes and textures made from plain data, cached and released by their owner
"""

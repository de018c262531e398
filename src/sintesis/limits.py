"""Limits that protect the machine, checked before anything is allocated.

A scene file, mesh, image or command line cannot make sintesis allocate
unbounded memory or run for ever: each size below is checked first and
refused with one clear line. Every limit can be raised (or lowered) with an
environment variable ``SINTESIS_MAX_<NAME>``, e.g.
``SINTESIS_MAX_RENDER_PIXELS=268435456 sintesis render …``.

===================  ===========================  ==============================================
name                 default                      what it bounds
===================  ===========================  ==============================================
RENDER_PIXELS        8192·8192 = 67,108,864       width × height of one rendered image
IMAGE_PIXELS         16384·16384 = 268,435,456    pixels of an image file read
MESH_VERTICES        20,000,000                   vertices of a mesh file
MESH_FACES           5,000,000                    faces (polygons) of a mesh file, from its header or ``f`` lines
MESH_FILE_BYTES      1 GiB                        size of a mesh file on disk
PRIMITIVE_VERTICES   4,000,000                    vertices of a generated primitive or patch
SCENE_BYTES          8 MiB                        size of a scene file
OBJECTS              100,000                      objects in a scene
DEPTH                64                           nesting depth of ``children``
NESTING              200                          nesting of arrays/tables in a TOML text or --set
FRAMES               10,000,000                   frames of one animation render
PARTICLES            10,000,000                   particles of one system
TEXTURE3D_SIZE       512                          side of a generated 3D noise texture
GLSL_BYTES           1 MiB                        size of one GLSL file (a reader's or an include)
TEXTURE_SIZE         16384                        side of an image read as a texture (and the GL's own)
ARRAY_BYTES          1 GiB                        a ``.npy`` array read (displacement field), from its header
===================  ===========================  ==============================================

The GL driver's own limits (``GL_MAX_TEXTURE_SIZE``, ``GL_MAX_3D_TEXTURE_SIZE``,
``GL_MAX_SAMPLES``, printed by ``sintesis info``) apply on top of these; once a
context exists its ``GL_MAX_TEXTURE_SIZE`` is noted (:func:`note_driver`) so an
image too large for it is refused from its header, before it is decoded.
"""

from __future__ import annotations

import os

DEFAULTS = {
    "RENDER_PIXELS": 8192 * 8192,
    "IMAGE_PIXELS": 16384 * 16384,
    "MESH_VERTICES": 20_000_000,
    "MESH_FACES": 5_000_000,
    "MESH_FILE_BYTES": 1 << 30,
    "PRIMITIVE_VERTICES": 4_000_000,
    "SCENE_BYTES": 8 << 20,
    "OBJECTS": 100_000,
    "DEPTH": 64,
    "NESTING": 200,
    "FRAMES": 10_000_000,
    "PARTICLES": 10_000_000,
    "TEXTURE3D_SIZE": 512,
    "GLSL_BYTES": 1 << 20,
    "TEXTURE_SIZE": 16384,
    "ARRAY_BYTES": 1 << 30,
}

_DRIVER: dict[str, int] = {}  # the GL's own limits, noted when a context is made


def note_driver(name: str, value: int) -> None:
    """Record a limit of the GL driver in use (``GL_MAX_TEXTURE_SIZE``), for checks made before GL is reached."""
    _DRIVER[name] = int(value)


def texture_side() -> int:
    """The largest side an image read as a texture may have: ``SINTESIS_MAX_TEXTURE_SIZE`` and the GL's own."""
    return min(limit("TEXTURE_SIZE"), _DRIVER.get("GL_MAX_TEXTURE_SIZE", limit("TEXTURE_SIZE")))


def limit(name: str) -> int:
    """The limit in force: ``SINTESIS_MAX_<NAME>`` if set to a positive integer, else the default."""
    default = DEFAULTS[name]
    raw = os.environ.get(f"SINTESIS_MAX_{name}")
    if raw is None:
        return default
    try:
        value = int(raw)
    except ValueError:
        return default
    return value if value > 0 else default

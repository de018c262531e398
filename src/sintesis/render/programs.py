"""The one place an object's program is decided: shading, textures, techniques, lights, frame.

:func:`program_parameters` turns a draw into a flat set of parameters — the
program's file and its ``#define``s — which is also the cache key of the
compiled program (the way three.js's ``WebGLPrograms.getParameters`` keys its
programs). Every object goes through it: built-in materials, material
features of chapter 8, shader animation of chapter 12, and what the frame's
techniques add (a shadow map, a mirror's clip plane, weighted transparency).
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

from ..errors import ParameterError
from .lights import MAX_LIGHTS, TYPES as LIGHT_TYPE_CODES

MAX_TEXTURES = 4  # texture units one material may combine (common/texturing.glsl)
SHADING_PROGRAMS = {"unlit": "materials/unlit", "flat": "materials/gouraud", "gouraud": "materials/gouraud",
                    "phong": "materials/phong"}


def features_of(material, techniques: Sequence) -> list[tuple[Any, Any]]:
    """(technique, value) for each material technique the material has, in list order."""
    if not material.features:
        return []
    out = []
    for t in techniques:
        v = t.value(material)
        if v is not None:
            out.append((t, v))
    return out


def shading_defines(shading: str, defines: Mapping[str, Any] | None = None) -> tuple[str, dict[str, Any]]:
    """(program name, defines) of a built-in shading; lit programs get the light-array size."""
    d = dict(defines or {})
    if shading != "unlit":
        d.setdefault("MAX_LIGHTS", MAX_LIGHTS)
    if shading == "flat":
        d["FLAT"] = True
    return SHADING_PROGRAMS[shading], d


def program_parameters(item, frame, features: list[tuple[Any, Any]],
                       defines: Mapping[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
    """(program, defines) for drawing ``item`` in ``frame``; ``features`` from :func:`features_of`.

    The program is a built-in program's name (``"materials/phong"``), or the reader's own
    :class:`~sintesis.scene.program.Program` when the object names one: it gets the same
    frame-wide defines (lights, a shadow map, a clip plane) and none of the material
    features, which are blocks of the built-in programs. ``defines`` are the caller's own
    (``INSTANCED``, a weighted-transparency pass).
    """
    m = item.material
    surface = item.mesh.is_surface
    shading = m.shading if surface else "unlit"
    d = dict(defines or {})
    user = item.node.program
    if user is not None:
        features = []
        d.pop("INSTANCED", None)
        d.pop("INSTANCE_MATERIAL", None)
    if m.textures:
        if len(m.textures) > MAX_TEXTURES:
            raise ParameterError(f"{item.name}: {len(m.textures)} textures; at most {MAX_TEXTURES} per material")
        d["TEXTURE_COUNT"] = len(m.textures)
    per_fragment = False
    if frame is not None:
        d.update(frame.defines)  # frame-wide: a shadow map, a mirror's clip plane
        per_fragment = frame.per_fragment and shading == "gouraud"
        # The number of lights and their types fixed at compile time: the loop of eq 5.7 unrolls.
        lights = frame.lights[:MAX_LIGHTS]
        d.setdefault("LIGHT_COUNT", len(lights))
        if lights:
            d.setdefault("LIGHT_TYPES", ", ".join(str(LIGHT_TYPE_CODES[l.type]) for l in lights))
            d.setdefault("LIGHT_ATTENUATED", ", ".join(
                "false" if tuple(l.attenuation) == (1.0, 0.0, 0.0) else "true" for l in lights))
        # Switches known for the whole frame become constants (common/output.glsl, common/phong.glsl).
        d.setdefault("SRGB_OUTPUT", int(frame.scene.output == "srgb"))
        d.setdefault("ORTHOGRAPHIC", int(frame.camera.projection == "ortho"))
    # The material's own switches (common/switches.glsl): unused colours and texture
    # coordinates are not passed from the vertex stage at all.
    d.setdefault("VERTEX_COLOR", int(bool(m.vertex_colors and item.mesh.has("color"))))
    d.setdefault("DOUBLE_SIDED", int(bool(m.double_sided)))
    d.setdefault("TEXCOORD", int(bool(m.textures) or bool(features)))
    if surface:
        for technique, value in features:
            d.update(technique.defines(item, value))
            per_fragment = per_fragment or shading not in technique.shadings
    if user is not None:
        d.setdefault("MAX_LIGHTS", MAX_LIGHTS)  # so a reader's program may #include "common/phong.glsl"
        return user, d
    if per_fragment:
        shading = "phong"  # normals per fragment (bump, environment, a shadow map): the Phong program has them all
    return shading_defines(shading, d)

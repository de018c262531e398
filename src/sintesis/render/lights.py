"""Packing lights into the std140 uniform block of ``common/lights.glsl``, in eye coordinates."""

from __future__ import annotations

import numpy as np

from ..scene.light import Light

MAX_LIGHTS = 16
TYPES = {"directional": 0, "point": 1, "spot": 2}
_LIGHT_FLOATS = 7 * 4  # seven vec4 per light


def pack_lights(lights: list[Light], view: np.ndarray) -> bytes:
    """The ``Lights`` block: MAX_LIGHTS lights then an ivec4 count."""
    data = np.zeros((MAX_LIGHTS, 7, 4), dtype=np.float32)
    v = np.asarray(view, dtype=np.float64)
    for i, l in enumerate(lights[:MAX_LIGHTS]):
        data[i, 0, :3] = (v @ np.r_[l.position, 1.0])[:3]
        d = v[:3, :3] @ np.asarray(l.direction, dtype=np.float64)
        data[i, 1, :3] = d / np.linalg.norm(d)
        data[i, 2, :3], data[i, 3, :3], data[i, 4, :3] = l.La, l.Ld, l.Ls
        data[i, 5, :3] = l.attenuation
        data[i, 6, :3] = (TYPES[l.type], np.cos(np.radians(l.cutoff)), l.exponent)
    count = np.array([min(len(lights), MAX_LIGHTS), 0, 0, 0], dtype=np.int32)
    return data.tobytes() + count.tobytes()


BLOCK_SIZE = MAX_LIGHTS * _LIGHT_FLOATS * 4 + 16

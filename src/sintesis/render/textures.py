"""Binding a material's 2D textures (chapter 6, Listings 6.2–6.3) to texture units.

A material's ``textures`` are :class:`~sintesis.textures.Texture2D` objects
(Python API) or the specs a scene file gives (``file``, ``wrap``, ``filter``,
``unit``, ``scale``); files are read once per renderer and uploaded through
one :class:`~sintesis.gl.resources_textures.TextureCache`, released with the
renderer.
"""

from __future__ import annotations

from typing import Any

from ..gl.resources_textures import TextureCache
from ..gl.shaders import Program
from ..textures import Texture2D, load_texture


def texture_cache(renderer) -> TextureCache:
    """The renderer's texture cache (one per renderer, released with it)."""
    return renderer.textures


def resolve(renderer, spec: Any) -> tuple[Texture2D, int, tuple[float, float]]:
    """(texture, unit, scale) for one binding."""
    if isinstance(spec, Texture2D):
        return spec, -1, (1.0, 1.0)
    tex = spec.get("texture")
    if tex is None:  # a spec built by hand: read the file once per renderer
        files = renderer.resources.setdefault(_Files, _Files())
        key = str(spec["path"])
        tex = files.get(key)
        if tex is None:
            wrap = spec.get("wrap", "repeat")
            ws, wt = (wrap, wrap) if isinstance(wrap, str) else tuple(wrap)
            tex = files[key] = load_texture(spec["path"], width=spec.get("width"), height=spec.get("height"),
                                            wrap_s=ws, wrap_t=wt, filter=spec.get("filter", "mipmap"))
    scale = tuple(spec.get("scale", (1.0, 1.0)))
    return tex, int(spec.get("unit", -1)), (float(scale[0]), float(scale[1]))


class _Files(dict):
    def release(self) -> None:  # plain data: nothing on the GPU
        self.clear()


def bind_material_textures(renderer, prog: Program, material) -> None:
    cache = texture_cache(renderer)
    units, scales = [], []
    for i, spec in enumerate(material.textures):
        tex, unit, scale = resolve(renderer, spec)
        unit = i if unit < 0 else unit
        cache.get(tex).use(location=unit)
        units.append(unit)
        scales.append(scale)
    n = len(units)
    prog.set_if_present("textures", units[0] if n == 1 else units)
    prog.set_if_present("texture_scale", scales[0] if n == 1 else scales)

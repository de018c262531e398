"""Solid textures (section 8.3, Listing 8.4, Figures 8.3 and 8.4): colour from a 3D noise texture.

``solid_texture = { kind = "wood" | "marble" | "noise", s1, s2, seed, size, colors }``
on an object: the fragment shader reads a noise volume with the object-space
position times S1 and scales the value by S2 (the book's
``texture(madera, coordVertice * S1) * S2``), then makes wood rings, marble
veins, or a mix of two ``colors`` (``materials/features/solid.glsl`` with
``common/solid_textures.glsl``). The colour multiplies the diffuse colour
(lit objects) or the flat colour (unlit ones).

The volume is :func:`sintesis.textures.noise_texture3d` — improved Perlin
noise, tileable, generated from ``seed`` (the same texels on every machine)
and cached on disk — uploaded once per renderer with the book's repeat wrap
and linear filter. Its side ``size`` is checked against the GL's
``GL_MAX_3D_TEXTURE_SIZE`` and the toolkit's ``TEXTURE3D_SIZE`` limit before
anything is generated.
"""

from __future__ import annotations

from ..errors import ParameterError
from ..limits import limit
from ..render.technique import MATERIAL, Technique
from ..scene.sections import realism
from ._units import SOLID_UNIT

KINDS = {"wood": 0, "marble": 1, "noise": 2}
NOISE_SCALE = 4      # lattice cells across the volume (the numpy references in textures/solid.py assume it)
NOISE_OCTAVES = 4
DEFAULT_COLORS = ((0.12, 0.10, 0.30), (0.95, 0.85, 0.55))


class _Volumes(dict):
    """(size, seed) → Texture3D, so the GPU cache finds the same object every frame."""

    def release(self) -> None:
        self.clear()


def noise_volume(renderer, size: int, seed: int, what: str = "solid_texture"):
    """The uploaded noise volume for (size, seed), made once per renderer."""
    from ..gl.resources_textures import check_texture3d_size
    from ..textures import Texture3D, noise_texture3d
    volumes = renderer.technique_state(SOLID_TEXTURE)
    key = (int(size), int(seed))
    tex = volumes.get(key)
    if tex is None:
        check_texture3d_size(renderer.ctx, (size, size, size), f"{what}.size")
        if size > limit("TEXTURE3D_SIZE"):
            raise ParameterError(f"{what}.size: {size}³ texels is over the limit of {limit('TEXTURE3D_SIZE')} a side "
                                 "(SINTESIS_MAX_TEXTURE3D_SIZE)")
        volume = noise_texture3d(size, seed=seed, scale=NOISE_SCALE, octaves=NOISE_OCTAVES, tileable=True)
        tex = volumes[key] = Texture3D(volume, filter="linear", name=f"noise {size}³ seed {seed}")
    return renderer.textures.get(tex)


class SolidTexture(Technique):
    name = "solid_texture"
    stage = MATERIAL
    section = realism.SOLID_TEXTURE
    shadings = ("unlit", "phong")

    def create_state(self, renderer) -> _Volumes:
        return _Volumes()

    def defines(self, item, spec: realism.SolidTexture) -> dict:
        return {"SOLID_TEXTURE": True}

    def bind(self, renderer, prog, item, frame, spec: realism.SolidTexture) -> None:
        if "solid_kind" not in prog:
            return  # a pass's own program (shadows, picking, …) has no such block
        noise_volume(renderer, spec.size, spec.seed, f"object {item.name!r}: solid_texture").use(location=SOLID_UNIT)
        prog["noise3d"] = SOLID_UNIT
        prog["solid_kind"] = KINDS[spec.kind]
        prog["solid_s1"] = float(spec.s1)
        prog["solid_s2"] = float(spec.s2)
        colors = spec.colors or DEFAULT_COLORS
        prog.set_if_present("solid_colors", [tuple(map(float, c)) for c in colors])


SOLID_TEXTURE = SolidTexture()

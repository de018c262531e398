"""Shader animation (section 12.1): a time uniform changes what an object looks like.

"It is enough to have a uniform variable that changes over time, updated by
the application; the shader uses it to modify any attribute of the objects."
An object's ``animate`` table (scene files) selects what changes:

- values: ``alpha`` (fade in/out), ``color``, ``ka``, ``kd``, ``ks``,
  ``shininess`` given as expressions of ``time`` and the scene's names, e.g.
  ``alpha = "clamp(time / 2, 0, 1)"``. ``alpha = "…"`` directly on the object is
  the same as ``animate.alpha``. They are evaluated per frame as plain data
  (:func:`sintesis.scene.sections.animation.material_at`); alpha must stay in
  [0, 1] and shininess in [0, 10000], as a literal must (a value outside is an
  error naming the object, the key and the time), and while alpha is below 1 the
  object is drawn with the transparent ones.
- ``displace_noise = { s1, s2, velocity, signed, seed }``: Listing 12.1, each
  vertex moved along its normal by ``texture(noise, uv·S1 + velocity·time)·S2``
  (the book adds ``tiempo`` to both coordinates: ``velocity = [1, 1]``); the
  displaced surface is lit with normals from screen-space derivatives.
- ``wobble = { amplitude, frequency, speed }``: texture coordinates moved by
  sines, so the image on the surface ripples.
- ``noise3d = { s1, s2, velocity, colors, seed }``: a 3D noise texture sampled
  at ``P_object·S1 + velocity·time`` (a moving 3D texture), its value times S2
  mixing the two colours into the diffuse colour.

The last three are a material feature like those of chapter 8: their GLSL
blocks (``materials/features/animate_vertex.glsl`` and
``animate_fragment.glsl``) join the object's own unlit or Phong program, so an
animated object keeps everything the frame's techniques add — shadow-map
shadows, the clip plane inside a mirror, weighted transparency, instancing.

Lights move with expressions in their own section (``position``,
``direction``), model matrices with expressions in ``transform``. The noise
textures come from :mod:`sintesis.textures.noise` (improved Perlin noise, the
same on every machine).
"""

from __future__ import annotations

from typing import Any

from ..render.technique import MATERIAL, Technique
from ..scene.sections import animation

NOISE2D_UNIT = 14
NOISE3D_UNIT = 15
NOISE2D_SIZE = 128
NOISE3D_SIZE = 64


class _Noise(dict):
    """Uploaded noise textures by (kind, seed), made once per renderer."""

    def release(self) -> None:
        for t in self.values():
            t.release()
        self.clear()


def noise2d(renderer, seed: int):
    textures = renderer.technique_state(ANIMATE)
    tex = textures.get(("2d", seed))
    if tex is None:
        from ..gl.resources_textures import upload_texture
        from ..textures import Texture2D
        from ..textures.noise import noise_texture2d
        data = noise_texture2d(NOISE2D_SIZE, seed=seed, scale=4, octaves=3, tileable=True)
        tex = textures[("2d", seed)] = upload_texture(renderer.ctx, Texture2D(data, filter="linear"))
    return tex


def noise3d(renderer, seed: int):
    textures = renderer.technique_state(ANIMATE)
    tex = textures.get(("3d", seed))
    if tex is None:
        from ..gl.resources_textures import upload_texture3d
        from ..textures.noise import noise_texture3d
        data = noise_texture3d(NOISE3D_SIZE, seed=seed, scale=4, octaves=3, tileable=True)
        tex = textures[("3d", seed)] = upload_texture3d(renderer.ctx, data, filter="linear")
    return tex


class ShaderAnimation(Technique):
    name = "animate"
    stage = MATERIAL
    section = animation.ANIMATE
    shadings = ("unlit", "phong")  # per-fragment lighting of a displaced surface: Gouraud objects use Phong

    def value(self, material) -> Any:
        anim = material.features.get("animate")
        return anim if anim is not None and anim.has_shader else None

    def create_state(self, renderer) -> _Noise:
        return _Noise()

    def defines(self, item, anim) -> dict:
        d: dict[str, Any] = {}
        if anim.displace_noise is not None:
            d["ANIMATE_DISPLACE"] = True
        if anim.wobble is not None:
            d["ANIMATE_WOBBLE"] = True
        if anim.noise3d is not None:
            d["ANIMATE_NOISE3D"] = True
        return d

    def bind(self, renderer, prog, item, frame, anim) -> None:
        dn, w, n3 = anim.displace_noise, anim.wobble, anim.noise3d
        if dn is not None and "animate_noise2d" in prog:
            noise2d(renderer, dn.seed).use(location=NOISE2D_UNIT)
            prog["animate_noise2d"] = NOISE2D_UNIT
            prog.set_if_present("animate_s1", float(dn.s1))
            prog.set_if_present("animate_s2", float(dn.s2))
            prog.set_if_present("animate_velocity", tuple(float(x) for x in dn.velocity))
            prog.set_if_present("animate_signed", bool(dn.signed))
        if w is not None:
            prog.set_if_present("animate_wobble", (float(w.amplitude), float(w.frequency), float(w.speed)))
        if n3 is not None and "animate_noise3d" in prog:
            noise3d(renderer, n3.seed).use(location=NOISE3D_UNIT)
            prog["animate_noise3d"] = NOISE3D_UNIT
            prog.set_if_present("animate_noise3d_s1", float(n3.s1))
            prog.set_if_present("animate_noise3d_s2", float(n3.s2))
            prog.set_if_present("animate_noise3d_velocity", tuple(float(x) for x in n3.velocity))
            prog.set_if_present("animate_noise3d_color_a", tuple(float(x) for x in n3.colors[0]))
            prog.set_if_present("animate_noise3d_color_b", tuple(float(x) for x in n3.colors[1]))


ANIMATE = ShaderAnimation()

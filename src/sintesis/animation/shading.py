"""Shader animation (section 12.1): a time uniform changes what an object looks like.

"It is enough to have a uniform variable that changes over time, updated by
the application; the shader uses it to modify any attribute of the objects."
An object's ``animate`` table (scene files) selects what changes:

- values: ``alpha`` (fade in/out), ``color``, ``ka``, ``kd``, ``ks``,
  ``shininess`` given as expressions of ``time`` and the scene's names, e.g.
  ``alpha = "clamp(time / 2, 0, 1)"``. ``alpha = "…"`` directly on the object is
  the same as ``animate.alpha``. Alpha is clamped to [0, 1]; while it is
  below 1 the object is drawn with the transparent ones (Listing 7.1).
- ``displace_noise = { s1, s2, velocity, signed, seed }``: Listing 12.1, each
  vertex moved along its normal by ``texture(noise, uv·S1 + velocity·time)·S2``
  (the book adds ``tiempo`` to both coordinates: ``velocity = [1, 1]``); the
  displaced surface is lit with normals from screen-space derivatives.
- ``wobble = { amplitude, frequency, speed }``: texture coordinates moved by
  sines, so the image on the surface ripples.
- ``noise3d = { s1, s2, velocity, colors, seed }``: a 3D noise texture sampled
  at ``P_object·S1 + velocity·time`` (a moving 3D texture), its value times S2
  mixing the two colours into the diffuse colour.

Lights move with expressions in their own section (``position``,
``direction``), model matrices with expressions in ``transform``.

The noise textures come from :mod:`sintesis.textures.noise` (improved Perlin
noise, the same on every machine).
"""

from __future__ import annotations

from typing import Any, Mapping

from ..scene.expressions import value
from ..scene.material import Material

NOISE2D_UNIT = 14
NOISE3D_UNIT = 15
NOISE2D_SIZE = 128
NOISE3D_SIZE = 64


def _rgb(v, env) -> tuple[float, float, float]:
    return tuple(max(0.0, value(x, env)) for x in v)


def material_at(material: Material, env: Mapping[str, float]) -> Material:
    """``material`` with its expression-valued fields evaluated in ``env`` (plain data, no GL)."""
    anim = material.features.get("animate")
    changes: dict[str, Any] = {}
    if anim is not None:
        if anim.alpha is not None:
            changes["alpha"] = min(1.0, max(0.0, value(anim.alpha, env)))
        for k in ("ka", "kd", "ks"):
            if getattr(anim, k) is not None:
                changes[k] = _rgb(getattr(anim, k), env)
        if anim.color is not None:
            c = _rgb(anim.color, env)
            changes["color"] = c
            changes.setdefault("kd", c)
        if anim.shininess is not None:
            changes["shininess"] = min(1e4, max(0.0, value(anim.shininess, env)))
    return material.with_(**changes) if changes else material


# --- the GL side: the animated program ---------------------------------------------------

def _noise2d(renderer, seed: int):
    key = f"animation.noise2d.{seed}"
    tex = renderer.resources.get(key)
    if tex is None:
        from ..gl.resources_textures import upload_texture
        from ..textures import Texture2D
        from ..textures.noise import noise_texture2d
        data = noise_texture2d(NOISE2D_SIZE, seed=seed, scale=4, octaves=3, tileable=True)
        tex = renderer.resources[key] = upload_texture(renderer.ctx, Texture2D(data, filter="linear"))
    return tex


def _noise3d(renderer, seed: int):
    key = f"animation.noise3d.{seed}"
    tex = renderer.resources.get(key)
    if tex is None:
        from ..gl.resources_textures import upload_texture3d
        from ..textures.noise import noise_texture3d
        data = noise_texture3d(NOISE3D_SIZE, seed=seed, scale=4, octaves=3, tileable=True)
        tex = renderer.resources[key] = upload_texture3d(renderer.ctx, data, filter="linear")
    return tex


def program_for_item(renderer, item, frame):
    """The animated program and its uniforms for an object with shader animation, else None.

    Called by the renderer for objects whose material has an ``animate``
    feature (see ``FEATURE_PROGRAMS`` in :mod:`sintesis.render.renderer`).
    """
    anim = item.material.features.get("animate")
    if anim is None or not anim.has_shader:
        return None
    from ..render.lights import MAX_LIGHTS
    from ..render.renderer import LIGHTS_BINDING
    m = item.material
    defines: dict[str, Any] = {}
    lit = m.lit and item.mesh.mode in ("triangles", "triangle_strip", "triangle_fan")
    if lit:
        defines["LIT"] = True
        defines["MAX_LIGHTS"] = MAX_LIGHTS
    if m.textures:
        defines["TEXTURE_COUNT"] = len(m.textures)
    uniforms: dict[str, Any] = {"time": float(frame.time)}
    d, w, n3 = anim.displace_noise, anim.wobble, anim.noise3d
    if d is not None:
        defines["DISPLACE"] = True
        _noise2d(renderer, d.seed).use(location=NOISE2D_UNIT)
        uniforms.update(noise2d=NOISE2D_UNIT, S1=float(d.s1), S2=float(d.s2), noise_velocity=tuple(d.velocity),
                        noise_signed=bool(d.signed))
    if w is not None:
        defines["WOBBLE"] = True
        uniforms["wobble"] = (float(w.amplitude), float(w.frequency), float(w.speed))
    if n3 is not None:
        defines["NOISE3D"] = True
        _noise3d(renderer, n3.seed).use(location=NOISE3D_UNIT)
        uniforms.update(noise3d=NOISE3D_UNIT, noise3d_s1=float(n3.s1), noise3d_s2=float(n3.s2),
                        noise3d_velocity=tuple(n3.velocity), noise3d_color_a=tuple(n3.colors[0]),
                        noise3d_color_b=tuple(n3.colors[1]))
    prog = renderer.shaders.get("animation/animated", defines)
    if lit:
        prog.bind_block("Lights", LIGHTS_BINDING)
    # Uniforms the compiler removed (unused in this variant) are simply not set.
    return prog, {k: v for k, v in uniforms.items() if k in prog}


__all__ = ["material_at", "program_for_item"]

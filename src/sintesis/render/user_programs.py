"""Drawing with a reader's own program (:class:`sintesis.scene.program.Program`).

The program joins the one composition path: :func:`~sintesis.render.programs.program_parameters`
gives it the frame's ``#define``s (the lights' count and types, so ``#include
"common/phong.glsl"`` works; a shadow map's, a clip plane's), and the renderer
compiles it once per set of them. Every draw fills the names sintesis knows
(:data:`~sintesis.scene.program.BUILTIN_UNIFORMS`, the book's among them) and
the program's own uniforms, expressions evaluated at the frame's values.

What a reader's program gets from the techniques around it, automatically: it
is drawn into shadow maps with its own vertex shader (a depth-only fragment
stage replaces its own), into mirrors (its model matrix is the mirrored one)
and with sorted transparency; it is drawn after the weighted-transparency
composite rather than inside it. It must implement itself: shadows it
receives, clipping at a mirror's plane, lighting beyond what it computes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import transforms as T
from ..errors import ShaderError
from ..gl.shaders import compile_sources
from ..glsl import SHADER_DIR, preprocess, preprocess_text
from ..scene.program import BOOK_DIR

USER_TEXTURE_UNIT = 16  # the reader's sampler uniforms bind from here up (materials use 0–3, techniques 8–15)
_STAGE_KEYS = {"vertex": "vertex_shader", "fragment": "fragment_shader", "geometry": "geometry_shader"}
_INTEGER = ("int", "uint", "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4")


class UserPrograms:
    """A renderer's compiled user programs, by (program, defines), and their depth-only variants."""

    def __init__(self, renderer):
        self.renderer = renderer
        self._cache: dict[tuple, Any] = {}

    def get(self, program, defines: dict[str, Any], depth_only: bool = False):
        key = (id(program), tuple(sorted(defines.items())), depth_only)
        hit = self._cache.get(key)
        if hit is not None and hit[0] is program:
            return hit[1]
        sources = {}
        for stage, src in program.sources.items():
            if depth_only and stage == "fragment":
                continue
            path = program.paths.get(stage)
            search = [SHADER_DIR] if path is None else [path.parent, SHADER_DIR]
            if path is None and program.folder is not None:
                search.insert(0, program.folder)
            text = getattr(program, stage)
            try:
                sources[_STAGE_KEYS[stage]] = preprocess(path, defines, search) if path is not None else \
                    preprocess_text(text, f"<{stage} source>", defines, search)
            except ShaderError as exc:
                raise ShaderError(f"{program.label}: {exc}") from None
        if depth_only:
            sources["fragment_shader"] = preprocess(SHADER_DIR / "passes/shadow_depth.frag.glsl", {}, [SHADER_DIR])
        prog = compile_sources(self.renderer.ctx, sources, program.label, one_per_line=True)
        prog.bind_block("Lights", 0)
        self._cache[key] = (program, prog)
        return prog

    def release(self) -> None:
        for _, prog in self._cache.values():
            prog.release()
        self._cache.clear()


def _vec(v, n: int) -> tuple:
    v = tuple(float(x) for x in v)
    return v[:n] if n <= len(v) else v + (1.0,) * (n - len(v))


def bind_builtins(renderer, prog, item, frame, model: np.ndarray) -> None:
    """The built-in names a reader's program may declare, for one draw (the book's names too)."""
    m = item.material
    mv = frame.view @ model
    for name in ("model", "transf", "M"):
        prog.set_if_present(name, model)
    for name in ("view", "camera"):
        prog.set_if_present(name, frame.view)
    prog.set_if_present("projection", frame.projection)
    prog.set_if_present("model_view", mv)
    if "normal_matrix" in prog or "normal" in prog:
        nm = T.normal_matrix(mv)
        prog.set_if_present("normal_matrix", nm)
        prog.set_if_present("normal", nm)
    if "N" in prog:
        prog.set_if_present("N", T.normal_matrix(model))
    for names, value in ((("ka", "Ka"), m.ka), (("kd", "Kd"), m.kd), (("ks", "Ks"), m.ks)):
        for name in names:
            n = prog.size_of(name)
            if n:
                prog[name] = _vec(value, n)
    for name in ("shininess", "alfa"):
        prog.set_if_present(name, float(m.shininess))
    prog.set_if_present("alpha", float(m.alpha))
    for field, value in (("ka", m.ka), ("kd", m.kd), ("ks", m.ks), ("shininess", float(m.shininess))):
        prog.set_if_present(f"material.{field}", value)  # #include "common/phong.glsl": its Material struct
    prog.set_if_present("orthographic", frame.camera.projection == "ortho")
    n = prog.size_of("color")
    if n:
        prog["color"] = _vec((*m.color, m.alpha), n)
    lights = frame.lights
    prog.set_if_present("light_count", len(lights))
    if lights and any(k in prog for k in ("Lp", "La", "Ld", "Ls")):
        first = lights[0]
        v = np.asarray(frame.world_to_eye, dtype=np.float64)  # inside a mirror, the mirrored light
        if first.type == "directional":
            d = v[:3, :3] @ -np.asarray(first.direction, dtype=np.float64)
            lp = (*(d / np.linalg.norm(d)), 0.0)
        else:
            lp = (*(v @ np.r_[first.position, 1.0])[:3], 1.0)
        for name, value in (("Lp", lp), ("La", first.La), ("Ld", first.Ld), ("Ls", first.Ls)):
            n = prog.size_of(name)
            if n:
                prog[name] = _vec(value, n)
    renderer.lights_ubo.bind_to_uniform_block(0)
    for name in ("time", "tiempo"):
        prog.set_if_present(name, float(frame.time))
    prog.set_if_present("resolution", (float(frame.viewport[2]), float(frame.viewport[3])))
    if m.textures and ("textura" in prog or "textures" in prog):
        from .textures import bind_material_textures
        bind_material_textures(renderer, prog, m)
        prog.set_if_present("textura", 0 if not isinstance(m.textures[0], dict) else int(m.textures[0].get("unit", 0)))


def bind_own_uniforms(renderer, prog, program, frame) -> None:
    """The program's own uniforms at the frame's values; images on units from :data:`USER_TEXTURE_UNIT`."""
    unit = USER_TEXTURE_UNIT
    for name, value in program.evaluate(frame.env).items():
        if name not in prog:
            continue  # declared but unused: the compiler removed it
        kind, _ = program.values[name]
        try:
            if kind == "texture":
                renderer.textures.get(value).use(location=unit)
                prog[name] = unit
                unit += 1
                continue
            glsl_type, length = program.declared[name]
            if glsl_type.startswith("mat"):
                k = int(glsl_type[3])
                a = np.asarray(value, dtype=np.float32).reshape(-1, k, k)
                prog[name] = a[0] if not length else a
            elif glsl_type in _INTEGER:
                prog[name] = int(round(value)) if not isinstance(value, tuple) else tuple(int(round(x)) for x in value)
            elif glsl_type == "bool":
                prog[name] = bool(value)
            elif length and isinstance(value, tuple) and glsl_type.startswith("vec"):
                n = int(glsl_type[-1])
                prog[name] = [value[i:i + n] for i in range(0, len(value), n)]
            else:
                prog[name] = value
        except ShaderError:
            raise
        except Exception as exc:  # a driver's refusal of a value: one line, the uniform named
            raise ShaderError(f"{program.label}: uniforms.{name}: {' '.join(str(exc).split())}") from None


__all__ = ["UserPrograms", "bind_builtins", "bind_own_uniforms", "BOOK_DIR"]

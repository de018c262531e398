"""The particle pass (section 12.3): every ``[[particles]]`` system, drawn after the transparent objects.

Each system's particles are generated once (:class:`~sintesis.animation.particles.ParticleSystem`)
and uploaded once, one buffer object per attribute; the renderer keeps them
for as long as it lives. A frame then costs the CPU a handful of uniforms
(time, camera) and one draw call: the vertex shader ``particles/particles``
decides unborn / alive / dead and moves each particle (instanced squares for
billboards and quads, ``GL_POINTS`` for points). Blending is additive or
alpha with depth writes off (particles are not sorted: with ``"alpha"`` the
overlap order is the buffer's).

``mode = "simulate"`` keeps a position/velocity state in two buffers and
advances it by transform feedback (``particles/simulate``) in fixed steps of
``dt`` from time 0; a frame at time t uses the state after ⌊t/dt⌋ steps plus
one partial step, so it does not depend on which frames came before (going
back in time restarts from 0).

A section may name its own ``vertex``/``fragment`` shader and give its
``uniforms`` values (read and checked when the scene is loaded, see
:func:`~sintesis.scene.sections.animation.particle_program`): the pass feeds
that program the same buffers under the names of
:data:`~sintesis.scene.sections.animation.PARTICLE_ATTRIBUTES` and the same
uniforms (:data:`~sintesis.scene.sections.animation.PARTICLE_UNIFORMS`),
compiles it once per system, and evaluates the section's uniform expressions
every frame. Its compile errors are one ``file:line: …`` line each.

Python scenes may put :class:`ParticleSystem` objects in
``scene.extras["particles"]`` beside or instead of scene-file sections.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..animation.particles import ParticleSystem, plane_basis
from ..errors import ParameterError
from ..gl.context import Buffer, VertexArray
from ..gl.resources import MODES
from ..gl.shaders import compile_sources
from ..render.frame import Frame
from ..render.technique import AFTER, Technique
from ..scene.sections.animation import (BUILTIN_PROGRAM, MAX_STOPS, PARTICLES as PARTICLES_SECTION, ParticleSection,
                                        particle_defines, particle_program, uniform_values)

NOISE_UNIT = 0
SPRITE_UNIT = 1
NOISE_SIZE = 32
MAX_STEPS = 2_000_000
SPRITES = {"square": 0, "round": 1, "soft": 2}
_FORMATS = {"p0": "3f", "v0": "3f", "birth": "1f", "life": "1f", "tint": "4f", "rand": "4f"}
# The vertex shader's names for the buffers (the documented PARTICLE_ATTRIBUTES).
_ATTRIBUTES = {"in_start": "p0", "in_velocity": "v0", "in_birth": "birth", "in_life": "life", "in_tint": "tint",
               "in_random": "rand"}
_SIM_POSITION, _SIM_VELOCITY = "in_sim_position", "in_sim_velocity"
_POINTS, _TRIANGLE_STRIP = MODES["points"], MODES["triangle_strip"]


def _noise_volume(renderer, seed: int):
    """Three channels of tileable noise (a displacement field), shared by systems with the same seed."""
    state = renderer.technique_state(PARTICLES)
    key = ("noise", seed)
    tex = state.noise.get(key)
    if tex is None:
        from ..gl.resources_textures import upload_texture3d
        from ..textures.noise import noise_texture3d
        vol = np.stack([noise_texture3d(NOISE_SIZE, seed=3 * seed + k, scale=4, octaves=2, tileable=True)
                        for k in range(3)], axis=-1)
        tex = state.noise[key] = upload_texture3d(renderer.ctx, np.ascontiguousarray(vol), filter="linear")
    return tex


def _corner_strip(segments: int) -> np.ndarray:
    """A square [-0.5, 0.5]² as a triangle strip with ``segments`` columns (more for waving flags)."""
    x = np.linspace(-0.5, 0.5, segments + 1)
    return np.stack([np.repeat(x, 2), np.tile([-0.5, 0.5], segments + 1)], axis=1).astype(np.float32)


class _Simulation:
    """Transform-feedback state (position, velocity) stepped in fixed ``dt`` from time 0."""

    def __init__(self, gpu: "GpuParticles"):
        s = gpu.system
        ctx = gpu.ctx
        self.gpu, self.system = gpu, s
        self.initial = np.ascontiguousarray(np.concatenate([s.position, s.velocity], axis=1), np.float32).tobytes()
        self.a = ctx.buffer(self.initial)
        self.b = ctx.buffer(reserve=len(self.initial))
        self.partial = ctx.buffer(reserve=len(self.initial))
        self.steps = 0
        self.vaos: dict[tuple, VertexArray] = {}

    def _vao(self, prog, state) -> VertexArray:
        key = (id(prog.gl), id(state))
        v = self.vaos.get(key)
        if v is None:
            content = self.gpu.static_content(prog, instanced=False)
            content.append(_state_binding(prog, state, instanced=False))
            v = self.vaos[key] = self.gpu.ctx.vertex_array(prog.gl, [c for c in content if c is not None])
        return v

    def _step(self, prog, src, dst, t0: float, dt: float) -> None:
        prog["time"] = float(t0)
        prog["dt"] = float(dt)
        self._vao(prog, src).transform(dst, mode=_POINTS, vertices=self.system.count)

    def state_at(self, renderer, t: float) -> Buffer:
        s = self.system
        n = max(0, int(np.floor(t / s.dt + 1e-6)))
        if n > MAX_STEPS:
            raise ParameterError(f"particles {s.name!r}: time {t:g} s needs {n:,} simulation steps of {s.dt:g} s "
                                 f"(more than {MAX_STEPS:,}); use a larger simulate.dt")
        if n < self.steps:  # going back in time: start again from the initial state
            self.a.write(self.initial)
            self.steps = 0
        prog = renderer.shaders.get("particles/simulate", varyings=("out_pos", "out_vel"))
        uniforms = dict(gravity=tuple(s.gravity), drag=float(s.drag), loop_life=bool(s.loop), noise=NOISE_UNIT,
                        noise_motion=(s.noise_strength, s.noise_scale, s.noise_speed),
                        has_ground=s.ground is not None, ground=float(s.ground or 0.0),
                        restitution=float(s.restitution), friction=float(s.friction))
        for k, v in uniforms.items():
            prog.set_if_present(k, v)
        self.gpu.noise.use(location=NOISE_UNIT)
        while self.steps < n:
            self._step(prog, self.a, self.b, self.steps * s.dt, s.dt)
            self.a, self.b = self.b, self.a
            self.steps += 1
        rest = t - n * s.dt
        if rest > 1e-7:
            self._step(prog, self.a, self.partial, n * s.dt, rest)
            return self.partial
        return self.a

    def release(self) -> None:
        for v in self.vaos.values():
            v.release()
        for b in (self.a, self.b, self.partial):
            b.release()
        self.vaos.clear()


def _state_binding(prog, state, instanced: bool):
    attrs = set(prog.attributes)
    pos, vel = _SIM_POSITION in attrs, _SIM_VELOCITY in attrs
    suffix = "/i" if instanced else ""
    if pos and vel:
        return (state, "3f 3f" + suffix, _SIM_POSITION, _SIM_VELOCITY)
    if pos:
        return (state, "3f 3x4" + suffix, _SIM_POSITION)
    if vel:
        return (state, "3x4 3f" + suffix, _SIM_VELOCITY)
    return None


class GpuParticles:
    """One system's buffers, textures and vertex arrays; released with the renderer."""

    def __init__(self, renderer, system: ParticleSystem, section: ParticleSection | None = None):
        self.ctx = ctx = renderer.ctx
        # A reader's program (checked at load) and its uniforms; compiled at the first draw.
        self.section = section if section is not None and section._program is not None else None
        self.program = None
        self.system = s = system
        arrays = {"p0": s.position, "v0": s.velocity, "birth": s.birth, "life": s.lifetime, "tint": s.tint,
                  "rand": s.random}
        self.buffers = {k: ctx.buffer(np.ascontiguousarray(v, np.float32).tobytes()) for k, v in arrays.items()}
        corners = _corner_strip(s.wave_segments if s.wave is not None else 1)
        self.corner_count = len(corners)
        self.corners = ctx.buffer(corners.tobytes())
        self.noise = _noise_volume(renderer, s.noise_seed)
        self.sprite_texture = None
        if s.texture is not None:
            from ..textures import Texture2D
            tex = Texture2D(s.texture, wrap_s="clamp", wrap_t="clamp", filter="linear", name=f"particles {s.name}")
            self.sprite_texture = renderer.textures.get(tex)
        self.sim = _Simulation(self) if s.mode == "simulate" else None
        self.vaos: dict[tuple, VertexArray] = {}
        stops = np.zeros((MAX_STOPS, 4), np.float32)
        stops[:len(s.color_stops)] = s.color_stops
        sizes = np.zeros(MAX_STOPS, np.float32)
        sizes[:len(s.size_stops)] = s.size_stops[:, 0]
        self.color_stops, self.sizes = stops, sizes

    def static_content(self, prog, instanced: bool) -> list:
        suffix = "/i" if instanced else ""
        out = []
        for attr in prog.attributes:
            name = _ATTRIBUTES.get(attr)
            if name is not None:
                out.append((self.buffers[name], _FORMATS[name] + suffix, attr))
            elif attr == "in_corner":
                out.append((self.corners, "2f", attr))
        return out

    def _vao(self, prog, state=None) -> VertexArray:
        key = (id(prog.gl), id(state))
        v = self.vaos.get(key)
        if v is None:
            instanced = self.system.render != "point"
            content = self.static_content(prog, instanced)
            if state is not None:
                content.append(_state_binding(prog, state, instanced))
            v = self.vaos[key] = self.ctx.vertex_array(prog.gl, [c for c in content if c is not None])
        return v

    def _program(self, renderer):
        s = self.system
        if self.section is not None:
            if self.program is None:
                p = self.section._program
                self.program = compile_sources(self.ctx, p.sources, p.name, one_per_line=True)
            return self.program
        defines = particle_defines(s.render, s.wave is not None, self.sprite_texture is not None, self.sim is not None)
        return renderer.shaders.get(BUILTIN_PROGRAM, defines)

    def draw(self, renderer, frame: Frame) -> None:
        s = self.system
        prog = self._program(renderer)
        state = self.sim.state_at(renderer, frame.time) if self.sim is not None else None
        view = np.asarray(frame.view, np.float64)
        uniforms = dict(view=frame.view, camera=frame.view, projection=frame.projection, time=float(frame.time),
                        tiempo=float(frame.time), camera_right=tuple(view[0, :3]), camera_up=tuple(view[1, :3]),
                        gravity=tuple(s.gravity), loop_life=bool(s.loop), noise=NOISE_UNIT,
                        noise_motion=(s.noise_strength, s.noise_scale, s.noise_speed),
                        color_stops=self.color_stops, color_count=len(s.color_stops), size_stops=self.sizes,
                        size_count=len(s.size_stops), sprite=SPRITES[s.sprite],
                        viewport_height=float(frame.viewport[3]), srgb_output=frame.scene.output == "srgb")
        if s.render == "quad":
            n = np.asarray(s.facing, np.float64)
            n = n / np.linalg.norm(n)
            right = np.cross(s.up, n)
            if np.linalg.norm(right) < 1e-9:
                right, _ = plane_basis(n)
            right = right / np.linalg.norm(right)
            uniforms.update(quad_right=tuple(right), quad_up=tuple(np.cross(n, right)), quad_normal=tuple(n))
            if s.wave is not None:
                uniforms["wave"] = tuple(float(x) for x in s.wave)
        if self.sprite_texture is not None:
            self.sprite_texture.use(location=SPRITE_UNIT)
            uniforms["sprite_texture"] = SPRITE_UNIT
        if self.section is not None:
            uniforms.update(uniform_values(self.section, frame.env))
        for k, v in uniforms.items():
            prog.set_if_present(k, v)  # a uniform the program does not use is not active: skipped
        self.noise.use(location=NOISE_UNIT)
        vao = self._vao(prog, state)
        with renderer.state(depth_write=s.depth_write, blend=s.blend,
                      framebuffer=frame.target.fbo):
            self.ctx.viewport = frame.viewport
            if s.render == "point":
                vao.render(_POINTS, vertices=s.count)
            else:
                vao.render(_TRIANGLE_STRIP, vertices=self.corner_count, instances=s.count)

    def release(self) -> None:
        for v in self.vaos.values():
            v.release()
        self.vaos.clear()
        if self.program is not None:
            self.program.release()
            self.program = None
        if self.sim is not None:
            self.sim.release()
        for b in self.buffers.values():
            b.release()
        self.buffers.clear()
        self.corners.release()


class _Systems(dict):
    """The renderer's particle systems by content key; released with the renderer."""

    def release(self) -> None:
        for g in self.values():
            g.release()
        self.clear()


def _base(frame: Frame) -> Path:
    src = frame.scene.source
    return Path(src).resolve().parent if src is not None and Path(src).name != "<scene>" else Path.cwd()


def gpu_system(renderer, spec, frame: Frame) -> GpuParticles:
    """The GPU particles for one entry of ``scene.extras["particles"]`` (made on first use)."""
    systems = renderer.technique_state(PARTICLES).systems
    if isinstance(spec, ParticleSection):
        if (spec.vertex is not None or spec.fragment is not None) and spec._program is None:
            # A section built in Python, not loaded: read its program now, beside the scene's folder.
            spec = particle_program(spec, lambda ref: (_base(frame) / ref).resolve())
        digest = spec._program.digest if spec._program is not None else ""
        key = ("section", spec.model_dump_json(), str(_base(frame)), digest)
    elif isinstance(spec, ParticleSystem):
        key = ("system", id(spec))
    else:
        raise ParameterError(f"particles: expected a [[particles]] section or a ParticleSystem, got {type(spec).__name__}")
    g = systems.get(key)
    if g is None or (key[0] == "system" and g.system is not spec):
        if isinstance(spec, ParticleSection):
            g = systems[key] = GpuParticles(renderer, ParticleSystem.from_section(spec, _base(frame)), spec)
        else:
            g = systems[key] = GpuParticles(renderer, spec)
    return g


def particle_pass(renderer, frame: Frame) -> None:
    """Draw every particle system of the scene."""
    for spec in frame.scene.extras.get("particles") or []:
        gpu_system(renderer, spec, frame).draw(renderer, frame)


class _State:
    """A renderer's particle systems (by content key) and their noise volumes (by seed)."""

    def __init__(self):
        self.systems = _Systems()
        self.noise = _Systems()

    def release(self) -> None:
        self.systems.release()
        self.noise.release()


class Particles(Technique):
    name = "particles"
    stage = AFTER
    section = PARTICLES_SECTION

    def create_state(self, renderer) -> _State:
        return _State()

    def run(self, renderer, frame: Frame) -> None:
        particle_pass(renderer, frame)


PARTICLES = Particles()

__all__ = ["particle_pass", "GpuParticles", "gpu_system", "PARTICLES"]

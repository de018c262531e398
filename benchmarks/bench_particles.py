"""GPU particles (section 12.3): sintesis's particle pass against a raw-moderngl floor, in one run.

Per frame at 800×600, read back included: clear, draw N particles whose
vertex shader decides unborn / alive / dead and moves them (analytic motion
plus the noise texture), read the RGBA image back to numpy.

- sintesis: ``Renderer.render`` of a scene holding one
  :class:`~sintesis.animation.particles.ParticleSystem` (billboards, soft
  sprites, additive): the whole frame path — scene collection, pass
  dispatch, uniforms, the instanced draw, readback.
- floor: the same ``particles/particles`` GLSL (the same assembled source),
  one program, one interleaved per-particle VBO plus the 4-corner strip, one
  VAO, the same uniforms, drawn into a plain moderngl framebuffer and read.

Both render the same 24 frame times; the contenders run interleaved, three
times each, and keep their best mean frame time. The ratio is sintesis / floor (1.0 = no
overhead). Particles are small (a few pixels) so the vertex work dominates.
Run: ``.venv/bin/python benchmarks/bench_particles.py [--counts 100000 1000000]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

W, H = 800, 600
FRAMES = 24
REPEATS = 3


def _system(n: int):
    from sintesis.animation.particles import ParticleSystem
    from sintesis.scene.sections.animation import ParticleSection
    s = ParticleSection(count=n, seed=1, emitter={"shape": "sphere", "radius": 0.5}, birth=[0.0, 2.0],
                        lifetime=[1.0, 2.0], loop=True, velocity={"speed": [0.5, 1.5], "spread": 60},
                        gravity=[0, -0.5, 0], color=[[1, 0.8, 0.3, 0.6], [1, 0.2, 0.0, 0.0]], size=[0.02, 0.01],
                        noise={"strength": 0.2})
    return ParticleSystem.from_section(s)


def _camera():
    from sintesis.scene import Camera
    return Camera(eye=(0, 0.5, 4), target=(0, 0.5, 0), fovy=45)


def setup_sintesis(system):
    """A frame function for sintesis's whole path, and its release."""
    from sintesis.render import Renderer
    from sintesis.scene import Scene
    scene = Scene(camera=_camera(), background=(0, 0, 0), extras={"particles": [system]})
    r = Renderer(W, H)
    r.render(scene, time=0.0)  # upload once, compile once

    def frame(t):
        r.render(scene, time=t)
    return frame, r.release


def setup_floor(system):
    """The same vertex and fragment work with one program, one VBO (+ corners), one VAO."""
    import moderngl
    from sintesis.gl.context import get_context
    from sintesis.gl.shaders import SHADER_DIR, preprocess
    from sintesis.passes.particles import NOISE_UNIT, _corner_strip
    from sintesis.textures.noise import noise_texture3d
    ctx = get_context()
    defines = {"BILLBOARD": True}
    vs = preprocess(SHADER_DIR / "particles" / "particles.vert.glsl", defines).text
    fs = preprocess(SHADER_DIR / "particles" / "particles.frag.glsl", defines).text
    prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
    s = system
    inter = np.concatenate([s.position, s.velocity, s.birth[:, None], s.lifetime[:, None], s.tint, s.random],
                           axis=1).astype(np.float32)
    vbo = ctx.buffer(inter.tobytes())
    corners = ctx.buffer(_corner_strip(1).tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "3f 3f 1f 1f 4f 4f/i", "in_p0", "in_v0", "in_birth", "in_life", "in_tint",
                                   "in_rand"), (corners, "2f", "in_corner")])
    vol = np.stack([noise_texture3d(32, seed=k, scale=4, octaves=2) for k in range(3)], axis=-1)
    noise = ctx.texture3d((32, 32, 32), 3, vol.astype(np.float32).tobytes(), dtype="f4")
    noise.repeat_x = noise.repeat_y = noise.repeat_z = True
    noise.filter = (moderngl.LINEAR, moderngl.LINEAR)
    color = ctx.texture((W, H), 4)
    depth = ctx.depth_renderbuffer((W, H))
    fbo = ctx.framebuffer([color], depth)
    cam = _camera()
    view, proj = cam.view_matrix(), cam.projection_matrix(W / H)
    stops = np.zeros((8, 4), np.float32)
    stops[:2] = s.color_stops
    sizes = np.zeros(8, np.float32)
    sizes[:2] = s.size_stops[:, 0]
    prog["view"].write(np.ascontiguousarray(view.T, np.float32).tobytes())
    prog["projection"].write(np.ascontiguousarray(proj.T, np.float32).tobytes())
    prog["gravity"].value = tuple(s.gravity)
    prog["loop_life"].value = True
    prog["noise"].value = NOISE_UNIT
    prog["noise_motion"].value = (s.noise_strength, s.noise_scale, s.noise_speed)
    prog["color_stops"].write(stops.tobytes())
    prog["color_count"].value = 2
    prog["size_stops"].write(sizes.tobytes())
    prog["size_count"].value = 2
    prog["sprite"].value = 2
    prog["srgb_output"].value = False

    def frame(t):
        fbo.use()
        fbo.clear(0, 0, 0, 1)
        ctx.enable_only(moderngl.DEPTH_TEST | moderngl.BLEND)
        ctx.blend_func = moderngl.SRC_ALPHA, moderngl.ONE
        fbo.depth_mask = False
        noise.use(location=NOISE_UNIT)
        prog["time"].value = t
        vao.render(moderngl.TRIANGLE_STRIP, vertices=4, instances=s.count)
        fbo.depth_mask = True
        np.frombuffer(fbo.read(components=4, alignment=1), np.uint8)

    def release():
        for o in (vao, vbo, corners, noise, fbo, color, depth, prog):
            o.release()
    frame(0.0)
    return frame, release


def _mean_frame(frame, times) -> float:
    t0 = time.perf_counter()
    for t in times:
        frame(t)
    return (time.perf_counter() - t0) / len(times)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--counts", type=int, nargs="+", default=[100_000, 1_000_000])
    args = p.parse_args(argv)
    from sintesis.gl.context import get_context
    ctx = get_context()
    print(f"particles at {W}x{H}, read back, {FRAMES} frames, best of {REPEATS}; "
          f"GL: {ctx.info['GL_RENDERER']}")
    times = [k / 24 for k in range(FRAMES)]
    print(f"{'particles':>10} {'sintesis ms':>12} {'floor ms':>10} {'ratio':>7} {'M particles/s':>14}")
    for n in args.counts:
        system = _system(n)
        (fa, ra), (fb, rb) = setup_sintesis(system), setup_floor(system)
        a = b = float("inf")
        for _ in range(REPEATS):  # interleaved, so a busy machine slows both alike
            a = min(a, _mean_frame(fa, times))
            b = min(b, _mean_frame(fb, times))
        ra()
        rb()
        print(f"{n:>10,} {a * 1e3:>12.2f} {b * 1e3:>10.2f} {a / b:>7.2f} {n / a / 1e6:>14.1f}")


if __name__ == "__main__":
    main()

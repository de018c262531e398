"""Where sintesis's time per object goes in W2 (2,000 cubes), each step timed on its own, no profiler.

Builds the W2 scene through the API with one material per cube, draws one frame, then times, over the
2,000 draw items of that frame (best of 5 loops, µs per object), every step
that ``Renderer.draw_item`` takes for an opaque Phong object drawn on its own (objects
that cannot be instanced: those of a technique's own program, or groups of fewer than
``batching.MIN_INSTANCES``), called the way
it calls them, plus the per-frame steps (collect, lights, clear, readback).
The renderer is only read, never changed. Prints one JSON line.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np


def best_loop(fn, items, reps: int = 5, after=None) -> float:
    """Best time of ``for it in items: fn(it)`` over ``reps`` loops, in µs per item."""
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        for it in items:
            fn(it)
        best = min(best, time.perf_counter() - t0)
        if after:
            after()
    return best / len(items) * 1e6


def best_once(fn, reps: int = 5, after=None) -> float:
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
        if after:
            after()
    return best * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, required=True)
    ap.add_argument("--samples", type=int, default=0)
    args = ap.parse_args()
    from sintesis_peer import build_api_scene
    from sintesis import transforms as T
    from sintesis.gl.state import gl_state
    from sintesis.render.lights import pack_lights
    from sintesis.render.renderer import LIGHTS_BINDING, Renderer
    scene = build_api_scene("W2", args.data, own_materials=True)
    r = Renderer(800, 600, samples=args.samples)
    r.render(scene)
    ctx = r.ctx
    frame = r.frames(scene)[0]
    items = frame.items
    n = len(items)
    finish = ctx.finish
    per_object: dict[str, float] = {}
    per_frame: dict[str, float] = {}

    def draw(it):
        r.draw_item(it, frame, depth_test=True, polygon_offset=None)
    frame.target.use()
    per_object["draw_item, whole (incl. the GL draw call)"] = best_loop(draw, items, after=finish)

    prog = r.material_program(items[0])
    m = items[0].material
    gpu = r.meshes.get(items[0].mesh)
    vao = gpu.vao(prog)
    mv = frame.view @ items[0].model
    nm = T.normal_matrix(mv)
    steps = {
        "material_program (program_for → ShaderLibrary.get: dict + sorted key)": lambda it: r.material_program(it),
        "view @ model": lambda it: frame.view @ it.model,
        "T.normal_matrix(mv) (cross products + det)": lambda it: T.normal_matrix(mv),
        "np.linalg.det(model[:3, :3]) (front-face test)": lambda it: np.linalg.det(it.model[:3, :3]),
        "4 matrix uniforms (model, view, projection, normal_matrix) via _write": lambda it: (
            prog.set_if_present("model", it.model), prog.set_if_present("view", frame.view),
            prog.set_if_present("projection", frame.projection), prog.set_if_present("normal_matrix", nm)),
        "12 scalar/vector uniforms via set_if_present (color … texcoord_mode)": lambda it: (
            prog.set_if_present("color", (*m.color[:3], m.alpha)), prog.set_if_present("alpha", m.alpha),
            prog.set_if_present("use_vertex_color", False), prog.set_if_present("point_size", 4.0),
            prog.set_if_present("srgb_output", False), prog.set_if_present("double_sided", False),
            prog.set_if_present("orthographic", False), prog.set_if_present("material.ka", m.ka),
            prog.set_if_present("material.kd", m.kd), prog.set_if_present("material.ks", m.ks),
            prog.set_if_present("material.shininess", float(m.shininess)),
            prog.set_if_present("texcoord_mode", 0)),
        "set_material_uniforms (whole: view, projection and the 12 above)": lambda it: r.set_material_uniforms(
            prog, it, frame),
        "lights_ubo.bind_to_uniform_block": lambda it: r.lights_ubo.bind_to_uniform_block(LIGHTS_BINDING),
        "meshes.get(mesh) (MeshCache, weakref check)": lambda it: r.meshes.get(it.mesh),
        "gpu.vao(program) (VAO dict lookup)": lambda it: gpu.vao(prog),
        "gl_state(...) enter + exit, empty body": None,
        "ctx.viewport = …": lambda it: setattr(ctx, "viewport", frame.viewport),
        "vao.render (the GL draw call itself)": lambda it: vao.render(gpu.mode, vertices=gpu.count, instances=1),
    }

    def state(it):
        with gl_state(ctx, framebuffer=frame.target.fbo, depth_test=True, polygon_offset=None, cull=True,
                      front_face="ccw"):
            pass
    steps["gl_state(...) enter + exit, empty body"] = state
    for k, fn in steps.items():
        try:
            per_object[k] = best_loop(fn, items, after=finish)
        except Exception as exc:  # the renderer changed under us: say so, keep going
            per_object[k] = float("nan")
            per_object[k + f" (failed: {type(exc).__name__}: {exc})"] = float("nan")
    # One uniform write, three ways, to show what _write costs over moderngl.
    mat_bytes = np.ascontiguousarray(items[0].model.T).tobytes()
    u = prog.gl["model"]
    per_object["· one matrix: prog.set_if_present('model', ndarray)"] = best_loop(
        lambda it: prog.set_if_present("model", it.model), items)
    per_object["· one matrix: moderngl Uniform.write(bytes) (the floor's way)"] = best_loop(
        lambda it: u.write(mat_bytes), items)
    per_object["· one scalar: prog.set_if_present('alpha', 1.0)"] = best_loop(
        lambda it: prog.set_if_present("alpha", 1.0), items)

    env = scene.env(0.0)
    per_frame["scene.env + scene.collect (2,000 nodes)"] = best_once(lambda: scene.collect(env=scene.env(0.0)))
    per_frame["Renderer.frames (env, collect, camera matrices)"] = best_once(lambda: r.frames(scene))
    per_frame["pack_lights + lights_ubo.write"] = best_once(
        lambda: r.lights_ubo.write(pack_lights(scene.lights_at(env), frame.view)))
    per_frame["opaque/transparent split + wireframe scan (list comprehensions)"] = best_once(
        lambda: ([it for it in items if not it.material.transparent], [it for it in items if it.material.transparent],
                 [it for it in items if it.material.wireframe is not None]))
    per_frame["target.clear"] = best_once(lambda: r.target.clear((0.2, 0.2, 0.25, 1.0)), after=finish)
    per_frame["target.read (resolve + read + flip copy), nothing drawn"] = best_once(lambda: r.target.read())
    per_frame["Renderer.draw (whole frame, no readback; ends with ctx.finish)"] = best_once(
        lambda: (r.draw(scene), finish()))
    per_frame["Renderer.render (whole frame + readback)"] = best_once(lambda: r.render(scene))
    print(json.dumps({"objects": n, "per_object_us": per_object, "per_frame_ms": per_frame,
                      "samples": r.samples}))


if __name__ == "__main__":
    main()

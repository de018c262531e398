"""The floor: raw moderngl doing each workload's work with the least Python possible.

One program, a VBO per attribute and an IBO, one VAO, one framebuffer,
uniform writes of pre-packed bytes, ``read_into`` a preallocated numpy array
(the returned image is a flipped view, no copy). Variants:

- ``minimal`` (default): the floor's own one-light Phong GLSL (``glsl/``);
- ``instanced`` (W2): all cubes in one instanced draw, matrices as per-instance attributes;
- ``sintesis-glsl``: the same raw loop, but with sintesis's compiled Phong
  program and its lights uniform block, so (floor → floor with sintesis GLSL)
  is the cost of the general shader and (that → sintesis) is the cost of the
  renderer's Python.
"""

from __future__ import annotations

import time

import moderngl
import numpy as np

from _common import (BACKGROUND, GLSL, KA, KD, KS, LIGHT_RGB, SHININESS, WORKLOADS, load, measure, parser,
                     report, save_png, view_setup, normal_matrices)


def f4(m) -> bytes:
    """A matrix as GL wants it (column-major): numpy's row-major bytes of the transpose."""
    return np.ascontiguousarray(np.asarray(m, np.float32).T).tobytes()


def floor_program(ctx, instanced: bool):
    vert = (GLSL / ("phong_instanced.vert.glsl" if instanced else "phong.vert.glsl")).read_text()
    return ctx.program(vertex_shader=vert, fragment_shader=(GLSL / "phong.frag.glsl").read_text())


def set_floor_uniforms(prog, view, proj, light_eye) -> None:
    prog["view"].write(f4(view))
    prog["projection"].write(f4(proj))
    prog["light_eye"].value = tuple(light_eye)
    for k in ("La", "Ld", "Ls"):
        prog[k].value = LIGHT_RGB
    prog["ka"].value, prog["kd"].value, prog["ks"].value = KA, KD, KS
    prog["shininess"].value = SHININESS


def sintesis_program(ctx, view, proj, workload):
    """sintesis's own Phong program with every uniform its renderer sets, set once."""
    from sintesis.gl.shaders import ShaderLibrary
    from sintesis.render.lights import BLOCK_SIZE, MAX_LIGHTS, pack_lights
    from sintesis.scene.light import Light
    # The defines Renderer.material_program gives these scenes' objects: one point light of attenuation
    # (1, 0, 0), linear output, perspective, one-sided, no vertex colours, no textures.
    defines = {"MAX_LIGHTS": MAX_LIGHTS, "LIGHT_COUNT": 1, "LIGHT_TYPES": "1", "LIGHT_ATTENUATED": "false",
               "SRGB_OUTPUT": 0, "ORTHOGRAPHIC": 0, "DOUBLE_SIDED": 0, "VERTEX_COLOR": 0, "TEXCOORD": 0}
    prog = ShaderLibrary(ctx).get("materials/phong", defines)
    prog.bind_block("Lights", 0)
    ubo = ctx.buffer(pack_lights([Light(type="point", position=WORKLOADS[workload]["light"], La=LIGHT_RGB,
                                        Ld=LIGHT_RGB, Ls=LIGHT_RGB)], view))
    assert ubo.size == BLOCK_SIZE
    ubo.bind_to_uniform_block(0)
    g = prog.gl
    g["view"].write(f4(view))
    g["projection"].write(f4(proj))
    for name, v in (("color", (*KD, 1.0)), ("alpha", 1.0), ("use_vertex_color", False), ("srgb_output", False),
                    ("double_sided", False), ("orthographic", False), ("material.ka", KA), ("material.kd", KD),
                    ("material.ks", KS), ("material.shininess", SHININESS), ("texcoord_mode", 0)):
        if name in g:
            g[name].value = v
    return g, ubo


class Target:
    """Draw framebuffer (multisampled or not) and the single-sampled one read back."""

    def __init__(self, ctx, w, h, samples: int, depth: bool):
        self.ctx, self.size, self.want_depth = ctx, (w, h), depth
        if samples:
            self.fbo = ctx.framebuffer(ctx.renderbuffer((w, h), 4, samples=samples),
                                       ctx.depth_renderbuffer((w, h), samples=samples))
            self.read_fbo = ctx.framebuffer(ctx.renderbuffer((w, h), 4), ctx.depth_renderbuffer((w, h)))
        else:
            self.fbo = ctx.framebuffer(ctx.texture((w, h), 4), ctx.depth_renderbuffer((w, h)))
            self.read_fbo = self.fbo
        self.color = np.empty((h, w, 4), np.uint8)
        self.depth = np.empty((h, w), np.float32) if depth else None

    def begin(self) -> None:
        self.fbo.use()
        self.fbo.clear(*BACKGROUND, 1.0, depth=1.0)

    def read(self):
        if self.read_fbo is not self.fbo:
            self.ctx.copy_framebuffer(self.read_fbo, self.fbo)  # MSAA resolve (colour and depth)
        self.read_fbo.read_into(self.color, components=4, alignment=1)
        if self.depth is not None:
            self.read_fbo.read_into(self.depth, components=1, attachment=-1, dtype="f4", alignment=1)
            return self.color[::-1], self.depth[::-1]
        return self.color[::-1], None


def main() -> None:
    args = parser(__doc__.splitlines()[0]).parse_args()
    t_setup = time.perf_counter()
    ctx = moderngl.create_standalone_context(require=330, backend="egl")
    variant = args.variant or ("per-object" if args.workload == "W2" else "minimal")
    w, h, view, proj, light_eye = view_setup(args.workload)
    target = Target(ctx, w, h, args.samples, args.depth)
    ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)

    if args.workload == "W3":
        def frame():
            target.begin()
            return target.read()
    elif args.workload == "W1":
        d = load(args.data, "W1")
        if variant == "sintesis-glsl":
            prog, _ubo = sintesis_program(ctx, view, proj, "W1")
        else:
            prog = floor_program(ctx, False)
            set_floor_uniforms(prog, view, proj, light_eye)
        prog["model"].write(f4(np.eye(4)))
        prog["normal_matrix"].write(f4(normal_matrices(view, np.eye(4)[None])[0]))
        vao = ctx.vertex_array(prog, [(ctx.buffer(d["positions"]), "3f", "in_position"),
                                      (ctx.buffer(d["normals"]), "3f", "in_normal")],
                               ctx.buffer(d["indices"]), index_element_size=4)

        def frame():
            target.begin()
            vao.render()
            return target.read()
    else:  # W2 and start-up: cubes
        d = load(args.data, "W2")
        models = np.eye(4, dtype=np.float32)[None] if args.workload == "startup" else d["models"]
        normals = normal_matrices(view, models).astype(np.float32)
        vbo = [(ctx.buffer(d["cube_positions"]), "3f", "in_position"),
               (ctx.buffer(d["cube_normals"]), "3f", "in_normal")]
        ibo = ctx.buffer(d["cube_indices"])
        if variant == "instanced":
            prog = floor_program(ctx, True)
            set_floor_uniforms(prog, view, proj, light_eye)
            inst = np.concatenate([np.transpose(models, (0, 2, 1)).reshape(-1, 16),
                                   np.transpose(normals, (0, 2, 1)).reshape(-1, 9)], axis=1).astype(np.float32)
            vao = ctx.vertex_array(prog, vbo + [(ctx.buffer(inst), "16f 9f/i", "inst_model", "inst_normal")],
                                   ibo, index_element_size=4)
            n = len(models)

            def frame():
                target.begin()
                vao.render(instances=n)
                return target.read()
        else:
            if variant == "sintesis-glsl":
                prog, _ubo = sintesis_program(ctx, view, proj, "W2")
            else:
                prog = floor_program(ctx, False)
                set_floor_uniforms(prog, view, proj, light_eye)
            vao = ctx.vertex_array(prog, vbo, ibo, index_element_size=4)
            per_object = [(f4(m), f4(nm)) for m, nm in zip(models, normals)]
            u_model, u_normal, render = prog["model"].write, prog["normal_matrix"].write, vao.render

            def frame():
                target.begin()
                for m, nm in per_object:
                    u_model(m)
                    u_normal(nm)
                    render()
                return target.read()

    setup = time.perf_counter() - t_setup
    if args.workload == "startup":
        color, _ = frame()
        save_png(args.save, color)
        return
    result = measure(frame, args, setup)
    result.update(contender="floor", variant=variant, gl_renderer=ctx.info["GL_RENDERER"],
                  gl_version=ctx.info["GL_VERSION"], gl_vendor=ctx.info["GL_VENDOR"])
    report(result)


if __name__ == "__main__":
    main()

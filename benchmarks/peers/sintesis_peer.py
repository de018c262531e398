"""sintesis doing each workload through its public API: ``Renderer(w, h, samples).render(scene)``.

Variants: ``api`` (the scene built with ``Scene``/``Node``/``Material``/``Light``/``Camera``)
and, for W2, ``scene-file`` (the same cubes read from a generated TOML by
``load_scene``: each object's transform is a list of operations, with no
expression, so the scene is static), ``api-materials`` (each cube its own material,
shininess 40 + i·10⁻⁶, invisible: one instanced draw with per-instance materials) and
``api-unbatched`` (``api`` with automatic instancing turned off,
``batching.MIN_INSTANCES`` raised: the one-draw-per-object path);
``api-view`` is ``api`` reading with ``copy=False`` (a view of the renderer's readback
buffer, as the floor reads, instead of a fresh array). Depth is
``renderer.target.read_depth()`` (with MSAA, from the resolve ``render()`` made).

``--profile PATH`` also runs the timed frames once more under cProfile and
writes the stats (``pstats`` format) there; ``--pyinstrument PATH`` writes a
pyinstrument text report.
"""

from __future__ import annotations

import time
from pathlib import Path


from _common import (BACKGROUND, FAR, FOVY, KA, KD, KS, LIGHT_RGB, NEAR, SHININESS, UP, WORKLOADS, load, measure,
                     parser, report)


def build_api_scene(workload: str, data: Path, own_materials: bool = False):
    from sintesis.geometry import Mesh
    from sintesis.scene import Camera, Light, Material, Node, Scene
    w = WORKLOADS[workload]
    material = Material(color=KD, shading="phong", ka=KA, kd=KD, ks=KS, shininess=SHININESS)
    nodes = []
    if workload == "W1":
        d = load(data, "W1")
        mesh = Mesh({"position": d["positions"], "normal": d["normals"]}, d["indices"], name="sphere")
        nodes = [Node("sphere", mesh=mesh, material=material)]
    elif workload == "W2":
        d = load(data, "W2")
        cube = Mesh({"position": d["cube_positions"], "normal": d["cube_normals"]}, d["cube_indices"], name="cube")
        mats = [material.with_(shininess=SHININESS + i * 1e-6) if own_materials else material
                for i in range(len(d["models"]))]
        nodes = [Node(f"cube{i}", mesh=cube, material=mats[i], transform=m) for i, m in enumerate(d["models"])]
    return Scene(nodes=nodes, camera=Camera(eye=w["eye"], target=w["target"], up=UP, fovy=FOVY, near=NEAR, far=FAR),
                 lights=[Light(type="point", position=w["light"], La=LIGHT_RGB, Ld=LIGHT_RGB, Ls=LIGHT_RGB)],
                 background=BACKGROUND, size=w["size"])


def main() -> None:
    p = parser(__doc__.splitlines()[0])
    p.add_argument("--profile", type=Path, help="write cProfile stats of the timed frames here")
    p.add_argument("--pyinstrument", type=Path, help="write a pyinstrument text report here")
    args = p.parse_args()
    t_setup = time.perf_counter()
    from sintesis.render.renderer import Renderer
    from sintesis.scene import load_scene
    variant = args.variant or "api"
    if variant == "scene-file":
        scene = load_scene(args.data / f"{args.workload.lower()}.toml")
    else:
        scene = build_api_scene(args.workload, args.data, own_materials=variant == "api-materials")
    if variant == "api-unbatched":
        from sintesis.render import batching
        batching.MIN_INSTANCES = 10 ** 9
    w, h = WORKLOADS[args.workload]["size"]
    renderer = Renderer(w, h, samples=args.samples)
    target = renderer.target
    copy = variant != "api-view"

    def frame():
        color = renderer.render(scene, copy=copy)
        if not args.depth:
            return color, None
        return color, target.read_depth(copy=copy)

    setup = time.perf_counter() - t_setup
    result = measure(frame, args, setup)
    result.update(contender="sintesis", variant=variant, gl_renderer=renderer.ctx.info["GL_RENDERER"],
                  samples_obtained=target.samples, objects=len(scene.collect()))
    if args.profile:
        import cProfile
        prof = cProfile.Profile()
        prof.enable()
        for _ in range(args.frames):
            frame()
        prof.disable()
        prof.dump_stats(str(args.profile))
        result["profile_frames"] = args.frames
    if args.pyinstrument:
        from pyinstrument import Profiler
        prof = Profiler(interval=0.0005)
        prof.start()
        for _ in range(args.frames):
            frame()
        prof.stop()
        args.pyinstrument.write_text(prof.output_text(unicode=True, color=False, show_all=False))
    report(result)


if __name__ == "__main__":
    main()

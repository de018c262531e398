"""pyrender's OffscreenRenderer over EGL (``PYOPENGL_PLATFORM=egl``, set before any import).

pyrender always draws into a 4× multisampled framebuffer and always reads the
depth buffer back (and linearises it) whatever the flags, so it fits only the
"4× MSAA, colour + depth" configuration; ``RenderFlags.RGBA`` makes it read
RGBA like everyone else. It shades with its metallic-roughness PBR model, not
Phong: the light's intensity is d² (inverse-square falloff) so the
diffuse term is about the same brightness; the images are alike, not equal.
W2 variants: ``nodes`` (one scene node per cube, one shared mesh) and
``instanced`` (one mesh with 2,000 poses: pyrender's instanced draw).
"""

from __future__ import annotations

import os

os.environ["PYOPENGL_PLATFORM"] = "egl"

import time  # noqa: E402

import numpy as np  # noqa: E402

from _common import (BACKGROUND, FAR, FOVY, KA, KD, NEAR, UP, WORKLOADS, load, look_at, measure, parser,  # noqa: E402
                     report, save_png)


def main() -> None:
    args = parser(__doc__.splitlines()[0]).parse_args()
    t_setup = time.perf_counter()
    import pyrender
    import trimesh
    from OpenGL import GL
    wl = WORKLOADS[args.workload]
    w, h = wl["size"]
    variant = args.variant or ("nodes" if args.workload in ("W2", "startup") else "default")
    scene = pyrender.Scene(bg_color=np.array([*BACKGROUND, 1.0]), ambient_light=np.array(KA))
    material = pyrender.MetallicRoughnessMaterial(baseColorFactor=np.array([*KD, 1.0]), metallicFactor=0.0,
                                                  roughnessFactor=0.5)
    if args.workload == "W1":
        d = load(args.data, "W1")
        tm = trimesh.Trimesh(d["positions"], d["indices"].reshape(-1, 3), vertex_normals=d["normals"], process=False)
        scene.add(pyrender.Mesh.from_trimesh(tm, material=material, smooth=True))
    elif args.workload in ("W2", "startup"):
        d = load(args.data, "W2")
        tm = trimesh.Trimesh(d["cube_positions"], d["cube_indices"].reshape(-1, 3), vertex_normals=d["cube_normals"],
                             process=False)
        models = np.eye(4)[None] if args.workload == "startup" else d["models"].astype(np.float64)
        if variant == "instanced":
            scene.add(pyrender.Mesh.from_trimesh(tm, material=material, smooth=True, poses=models))
        else:
            mesh = pyrender.Mesh.from_trimesh(tm, material=material, smooth=True)
            for m in models:
                scene.add(mesh, pose=m)
    cam = pyrender.PerspectiveCamera(yfov=np.radians(FOVY), znear=NEAR, zfar=FAR, aspectRatio=w / h)
    scene.add(cam, pose=np.linalg.inv(look_at(wl["eye"], wl["target"], UP)))
    if args.workload != "W3":
        d2 = float(np.sum(np.subtract(wl["light"], wl["target"]) ** 2))
        light_pose = np.eye(4)
        light_pose[:3, 3] = wl["light"]
        scene.add(pyrender.PointLight(color=np.ones(3), intensity=d2), pose=light_pose)
    r = pyrender.OffscreenRenderer(w, h)
    flags = pyrender.RenderFlags.RGBA

    def frame():
        color, depth = r.render(scene, flags=flags)
        return color, depth

    setup = time.perf_counter() - t_setup
    if args.workload == "startup":
        color, _ = frame()
        save_png(args.save, color)
        return
    result = measure(frame, args, setup)
    result.update(contender="pyrender", variant=variant, gl_renderer=GL.glGetString(GL.GL_RENDERER).decode(),
                  note="always 4× MSAA and depth readback (linearised)")
    r.delete()
    report(result)


if __name__ == "__main__":
    main()

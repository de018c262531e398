"""PyVista/VTK offscreen over EGL: ``VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow``, no DISPLAY.

Without the variable, VTK's default X window first fails ("bad X server
connection") and only then falls back to EGL; with it, VTK opens its EGL
window directly. A ``pyvista.Plotter(off_screen=True, lighting="none")`` holds
the scene; pyvista's default anti-aliasing (its theme asks 8× MSAA) is
replaced by the configuration's sample count. Objects are plain VTK actors
(one shared mapper for the 2,000 cubes, each actor with its own user matrix),
shaded by VTK's Phong (ambient / diffuse / specular / specular power, back
faces culled) under one positional scene light. Each frame is
``render_window.Render()`` then ``GetRGBACharPixelData`` (RGBA, what
``Plotter.screenshot`` reads through ``vtkWindowToImageFilter``) and, for
depth, ``GetZbufferData``.
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.pop("DISPLAY", None)

import time  # noqa: E402

import numpy as np  # noqa: E402

from _common import (BACKGROUND, FAR, FOVY, KA, KD, KS, NEAR, SHININESS, UP, WORKLOADS, load, measure,  # noqa: E402
                     parser, report, save_png)


def polydata(positions, normals, indices):
    import pyvista as pv
    tris = indices.reshape(-1, 3).astype(np.int64)
    faces = np.hstack([np.full((len(tris), 1), 3, np.int64), tris]).ravel()
    poly = pv.PolyData(np.asarray(positions, np.float32), faces)
    poly.point_data["Normals"] = np.asarray(normals, np.float32)
    poly.point_data.active_normals_name = "Normals"
    return poly


def main() -> None:
    args = parser(__doc__.splitlines()[0]).parse_args()
    t_setup = time.perf_counter()
    import pyvista as pv
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkFloatArray, vtkUnsignedCharArray
    from vtkmodules.vtkCommonMath import vtkMatrix4x4
    from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper
    pv.OFF_SCREEN = True
    wl = WORKLOADS[args.workload]
    w, h = wl["size"]
    p = pv.Plotter(off_screen=True, window_size=[w, h], lighting="none")
    rw = p.render_window
    rw.SetMultiSamples(args.samples)
    p.set_background(BACKGROUND)
    ren = p.renderer

    prop = None
    if args.workload != "W3":
        actor0 = vtkActor()
        prop = actor0.GetProperty()
        prop.SetInterpolationToPhong()
        prop.SetAmbient(1.0)
        prop.SetAmbientColor(*KA)
        prop.SetDiffuse(1.0)
        prop.SetDiffuseColor(*KD)
        prop.SetSpecular(1.0)
        prop.SetSpecularColor(*KS)
        prop.SetSpecularPower(SHININESS)
        prop.BackfaceCullingOn()
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPositional(True)
        light.SetConeAngle(90.0)  # ≥ 90°: a point light, not a spot
        light.SetPosition(*wl["light"])
        light.SetFocalPoint(*wl["target"])
        light.SetColor(1.0, 1.0, 1.0)
        light.SetIntensity(1.0)
        light.SetAttenuationValues(1.0, 0.0, 0.0)
        ren.AddLight(light)
    if args.workload == "W1":
        d = load(args.data, "W1")
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(polydata(d["positions"], d["normals"], d["indices"]))
        mapper.ScalarVisibilityOff()
        actor0.SetMapper(mapper)
        ren.AddActor(actor0)
    elif args.workload in ("W2", "startup"):
        d = load(args.data, "W2")
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(polydata(d["cube_positions"], d["cube_normals"], d["cube_indices"]))
        mapper.ScalarVisibilityOff()
        models = np.eye(4)[None] if args.workload == "startup" else d["models"].astype(np.float64)
        for m in models:
            a = vtkActor()
            a.SetMapper(mapper)
            a.SetProperty(prop)
            mat = vtkMatrix4x4()
            mat.DeepCopy(m.ravel().tolist())  # row-major, column vectors: the same convention as ours
            a.SetUserMatrix(mat)
            ren.AddActor(a)
    cam = p.camera
    cam.position, cam.focal_point, cam.up = wl["eye"], wl["target"], UP
    cam.view_angle = FOVY
    cam.clipping_range = (NEAR, FAR)
    p.camera_set = True
    p.show(auto_close=False)  # the first render (off screen); later frames call Render() directly

    rgba, zbuf = vtkUnsignedCharArray(), vtkFloatArray()

    def frame():
        rw.Render()
        rw.GetRGBACharPixelData(0, 0, w - 1, h - 1, 1, rgba)
        color = vtk_to_numpy(rgba).reshape(h, w, 4)[::-1]
        if not args.depth:
            return color, None
        rw.GetZbufferData(0, 0, w - 1, h - 1, zbuf)
        return color, vtk_to_numpy(zbuf).reshape(h, w)[::-1]

    setup = time.perf_counter() - t_setup
    if args.workload == "startup":
        color, _ = frame()
        save_png(args.save, color)
        p.close()
        return
    caps = rw.ReportCapabilities()
    renderer = next((l.split(":", 1)[1].strip() for l in caps.splitlines() if "renderer string" in l), "?")
    result = measure(frame, args, setup)
    result.update(contender="pyvista", variant=args.variant or "actors", gl_renderer=renderer,
                  window=rw.GetClassName(), samples_obtained=rw.GetMultiSamples())
    p.close()
    report(result)


if __name__ == "__main__":
    main()

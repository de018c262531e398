"""``make bench``: every benchmark in one run on one machine, one table, written to ``benchmarks/RESULTS.md``.

W1–W5 come from ``bench_render.py`` (sintesis, the raw-moderngl floor, pyrender,
PyVista/VTK, each in its own process); W6 from ``bench_particles.py``, W7 from
``bench_image.py`` when those exist, W8 (scene-load scaling) from ``bench_scene_load.py``, MESH from ``bench_mesh.py`` (big meshes against trimesh) and W10 (frames on dask workers) from ``bench_frames.py``; then a profile of W2 through sintesis (where
its time per object goes). First frames go to ``benchmarks/out/`` with one
side-by-side picture per workload, so a person can see that every contender
drew the same thing.

Run: ``.venv/bin/python benchmarks/run.py [--quick] [--only W1,W3] [--results PATH] [--out DIR]``.
``--quick`` is a smoke run (3 frames, two configurations, small images for W7).
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import platform
import pstats
import subprocess
import sys
import tempfile
import time
from importlib import metadata
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import bench_render as br  # noqa: E402

ALL = ["W1", "W2", "W3", "W4", "W5", "W6", "W7", "W8", "MESH", "W10"]
PACKAGES = ["numpy", "moderngl", "glcontext", "pyrender", "PyOpenGL", "trimesh", "pyvista", "vtk", "scipy",
            "opencv-python-headless", "pyinstrument"]


# --- the machine ----------------------------------------------------------------------
def source_state() -> str:
    """The commit sintesis was measured at, and whether the tree had changes on top."""
    def git(*a):
        p = subprocess.run(["git", *a], capture_output=True, text=True, cwd=str(HERE.parent))
        return p.stdout.strip() if p.returncode == 0 else ""
    head = git("rev-parse", "--short", "HEAD") or "?"
    dirty = git("status", "--porcelain", "--", "src")
    return f"sintesis at commit {head}" + (" with uncommitted changes under src/" if dirty else "")


def machine(gl: dict) -> list[str]:
    cpu = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions = []
    for p in PACKAGES:
        try:
            versions.append(f"{p} {metadata.version(p)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{p} (not installed)")
    return [f"- GL: {gl.get('gl_renderer', '?')} — {gl.get('gl_version', '?')} ({gl.get('gl_vendor', '?')}), "
            "headless EGL for every contender",
            f"- CPU: {cpu}; {len(os.sched_getaffinity(0))} cores usable ({os.cpu_count()} online)",
            f"- Python {platform.python_version()} on {platform.system()} {platform.release()}; {source_state()}",
            "- " + ", ".join(versions)]


# --- pictures ---------------------------------------------------------------------------
def read_rgb(path: str | None) -> np.ndarray | None:
    if not path or not Path(path).is_file():
        return None
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB"))


def image_diffs(results: list[dict]) -> dict[str, float]:
    """Mean absolute difference (8-bit levels) of each first frame from the floor's of the same configuration."""
    diffs = {}
    for r in results:
        if r["contender"] != "floor" or r["variant"] not in ("minimal", "per-object"):
            continue
        ref = read_rgb(r.get("image"))
        if ref is None:
            continue
        for o in results:
            if (o["workload"], o["samples"], o["depth"]) == (r["workload"], r["samples"], r["depth"]):
                img = read_rgb(o.get("image"))
                if img is not None and img.shape == ref.shape:
                    diffs[o["image"]] = float(np.abs(img.astype(np.int16) - ref).mean())
    return diffs


def composites(results: list[dict], out: Path) -> list[str]:
    """One labelled side-by-side picture per workload (4× MSAA colour when run, else the first configuration)."""
    from sintesis.gallery.compose import tile
    made = []
    for wl in ("W1", "W2", "W3"):
        rows = [r for r in results if r["workload"] == wl and r.get("image")]
        if not rows:
            continue
        pick = (4, False) if any((r["samples"], r["depth"]) == (4, False) for r in rows) else \
            (rows[0]["samples"], rows[0]["depth"])
        sel = [r for r in rows if (r["samples"], r["depth"]) == pick] + \
              [r for r in rows if r["contender"] == "pyrender" and (r["samples"], r["depth"]) != pick]
        imgs, labels = [], []
        for r in sel:
            img = read_rgb(r["image"])
            if img is None:
                continue
            k = max(1, img.shape[1] // 400)
            imgs.append(img[::k, ::k])
            labels.append(br.label(r) + ("" if (r["samples"], r["depth"]) == pick else " [4×+depth]"))
        if imgs:
            from PIL import Image
            path = out / f"{wl}_compare.png"
            Image.fromarray(tile(imgs, labels, cols=min(4, len(imgs)))).save(path)
            made.append(f"- `{path.relative_to(HERE.parent) if path.is_relative_to(HERE.parent) else path}`: "
                        f"{wl}, {br.config_name(*pick)}: " + ", ".join(labels))
    return made


# --- other developers' benchmarks -------------------------------------------------------
def run_module(name: str, argv: list[str], timeout: float = 900.0) -> tuple[str, float]:
    """Run ``benchmarks/<name>.py``'s ``main`` in its own process; (its output, wall seconds)."""
    code = ("import inspect, json, sys; sys.path.insert(0, sys.argv[1]); import %s as b; "
            "argv = json.loads(sys.argv[2]); "
            "b.main(argv) if inspect.signature(b.main).parameters else b.main()" % name)
    t0 = time.perf_counter()
    try:
        p = subprocess.run([sys.executable, "-c", code, str(HERE), json.dumps(argv)], capture_output=True, text=True,
                           timeout=timeout, cwd=str(HERE.parent))
    except subprocess.TimeoutExpired:
        return f"timed out after {timeout:.0f} s", time.perf_counter() - t0
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        tail = "\n".join(p.stderr.strip().splitlines()[-5:])
        return f"failed (exit {p.returncode}):\n{tail}", dt
    return p.stdout.strip(), dt


def module_section(title: str, name: str, argv: list[str], note: str) -> list[str]:
    path = HERE / f"{name}.py"
    if not path.is_file():
        print(f"  {title}: not available yet ({path.name} does not exist)")
        return [f"## {title}", "", f"Not available yet: `benchmarks/{name}.py` does not exist.", ""]
    print(f"  {title}: running {path.name} {' '.join(argv)}")
    text, dt = run_module(name, argv)
    print("\n".join("    " + l for l in text.splitlines()))
    return [f"## {title}", "", f"`benchmarks/{name}.py` {' '.join(argv)} ({note}; {dt:.0f} s wall):", "",
            "```", text, "```", ""]


# --- the profile of W2 --------------------------------------------------------------------
def profile_top(prof: Path, frames: int, objects: int, top: int = 18) -> list[str]:
    st = pstats.Stats(str(prof))
    rows = []
    for (file, line, fn), (cc, nc, tt, ct, _) in st.stats.items():
        rows.append((tt, ct, nc, f"{Path(file).parent.name}/{Path(file).name}:{line}({fn})" if line else fn))
    rows.sort(key=lambda r: -r[0])
    total = sum(r[0] for r in rows)
    per = frames * objects
    lines = [f"cProfile, {frames} frames × {objects} objects; total {total * 1e3 / frames:.1f} ms/frame "
             "(cProfile's own overhead inflates small calls)", "",
             "| function | calls/frame | self µs/object | cumulative µs/object |", "|---|---:|---:|---:|"]
    for tt, ct, nc, name in rows[:top]:
        lines.append(f"| `{name}` | {nc / frames:.0f} | {tt / per * 1e6:.2f} | {ct / per * 1e6:.2f} |")
    return lines


def profile_section(data: Path, out: Path, frames: int) -> list[str]:
    print("  profile of W2 through sintesis")
    lines = ["## Where sintesis's time goes in W2 (2,000 cubes, no MSAA, colour)", ""]
    peer = br.PEERS / "sintesis_peer.py"
    for variant in ("api", "api-unbatched"):
        prof, pyi = out / f"profile_W2_{variant}.prof", out / f"profile_W2_{variant}.txt"
        cmd = [sys.executable, str(peer), "--workload", "W2", "--data", str(data), "--frames", str(frames),
               "--reps", "1", "--max-seconds", "60", "--variant", variant, "--profile", str(prof),
               "--pyinstrument", str(pyi)]
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=str(HERE.parent))
        res = [l for l in p.stdout.splitlines() if l.startswith("{")]
        if p.returncode != 0 or not res:
            lines += [f"Profile of `{variant}` failed: {(p.stderr.strip().splitlines() or ['?'])[-1]}", ""]
            continue
        r = json.loads(res[-1])
        lines += [f"### `{variant}`: {r['fps']:.1f} fps unprofiled ({r['ms']:.1f} ms/frame, "
                  f"CPU {r['cpu_ms']:.1f} ms/frame)", ""]
        lines += profile_top(prof, frames, r["objects"]) + [""]
        tree = [l for l in pyi.read_text().splitlines() if l.strip()]
        start = next((i for i, l in enumerate(tree) if "main" in l and "sintesis_peer" in l), 0)
        lines += [f"pyinstrument (sampling, {frames} frames; full report in `{pyi.name}`):", "", "```",
                  *tree[start:start + 45], "```", ""]
    p = subprocess.run([sys.executable, str(br.PEERS / "sintesis_breakdown.py"), "--data", str(data)],
                       capture_output=True, text=True, cwd=str(HERE.parent))
    res = [l for l in p.stdout.splitlines() if l.startswith("{")]
    if p.returncode != 0 or not res:
        lines += [f"Step breakdown failed: {(p.stderr.strip().splitlines() or ['?'])[-1]}", ""]
        return lines
    b = json.loads(res[-1])
    lines += ["### One draw per object, step by step (`peers/sintesis_breakdown.py`, no profiler)", "",
              f"{b['objects']} objects, each its own material (so nothing is batched); every step of "
              "`Renderer.draw_item` called the way it calls it, best of 5 loops over all objects.", "",
              "| step | µs per object |", "|---|---:|"]
    lines += [f"| {k} | {br.fmt(v, 2)} |" for k, v in b["per_object_us"].items() if v == v]
    lines += ["", "| per frame | ms |", "|---|---:|"]
    lines += [f"| {k} | {br.fmt(v, 2)} |" for k, v in b["per_frame_ms"].items()]
    lines.append("")
    return lines


# --- the report -----------------------------------------------------------------------------
NOTES = """\
How to read the tables. **fps** is the better of the runs (each run: up to {frames} frames drawn and read back,
{w3frames} for W3, stopping early after {secs:g} s; the first frame, with shader compilation and uploads, is timed apart as
**first frame**). **÷ floor** is the contender's time per frame over the floor's (the floor doing the same
draws: `minimal`, or `per-object` for W2); below 1 is faster than the floor. **÷ sintesis** is over sintesis
through its Python API. **CPU ms/frame** is the contender process's CPU time per frame, all threads (on llvmpipe the rasteriser's
threads are the process's own), the least of the runs: load from other programs inflates wall time much more
than CPU time, so the CPU ratios are the steadier ones. **fps of each run** shows the noise. **mean |Δ| vs floor** is the mean absolute difference,
in 8-bit levels, between the contender's first frame and the floor's (0: the same pixels); all first frames
are in `benchmarks/out/`.

Contenders, all over headless EGL on the same GL, each in its own process, on the same prepared data
(a {w1} triangle UV sphere; {n} cubes with their model matrices; the same camera, point light and material):

- **floor**: raw moderngl with the least Python: one program, VBO/IBO, VAO, framebuffer, uniform writes of
  pre-packed bytes, `read_into` a preallocated array (the image is a flipped view, not a copy). `minimal` uses a
  one-light Phong shader (`peers/glsl/`); `instanced` draws the {n} cubes in one instanced call (matrices as
  per-instance attributes: the best raw technique); `sintesis-glsl` is the floor's loop with sintesis's own
  compiled Phong program and lights block, so *floor → floor (sintesis-glsl)* is the price of the general shader
  and *floor (sintesis-glsl) → sintesis* the price of the renderer's Python.
- **sintesis**: `Renderer(w, h, samples).render(scene)` (+ `renderer.target.read_depth()`). `api`: the scene
  built with `Scene`/`Node`/`Material`/`Light`/`Camera`; `api-view`: the same, read with `copy=False`;
  `scene-file`: the same cubes loaded from a generated TOML (transforms as operation lists, without
  expressions, so the scene is static and flattened once); `api-materials`: each cube its own material (shininess
  40 + i·10⁻⁶, invisible): one instanced draw with per-instance materials; `api-unbatched`: `api` with
  automatic instancing off (`batching.MIN_INSTANCES` raised), one draw per object.
- **pyvista**: `pyvista.Plotter(off_screen=True, lighting="none")` with VTK actors (one shared mapper for the
  cubes, a user matrix each), VTK's Phong, back faces culled; each frame `render_window.Render()` then
  `GetRGBACharPixelData` / `GetZbufferData`. Runs on EGL with `VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow`
  and no `DISPLAY` (without the variable VTK first fails on X, then falls back to EGL). pyvista's theme asks
  8× MSAA by default; the configuration's count is set on the render window instead.
- **pyrender**: `OffscreenRenderer` with `PYOPENGL_PLATFORM=egl`, `RenderFlags.RGBA`. It always renders 4× MSAA
  and always reads depth back (and linearises it), so it appears only in the *MSAA 4×, colour+depth* rows. It
  shades with metallic-roughness PBR, not Phong: its pictures are alike, not equal. `nodes`: one scene node per
  cube; `instanced`: one mesh with {n} poses. pyrender 0.1.45 pins `PyOpenGL==3.1.0`; the project's venv keeps
  PyOpenGL 3.1.10 (the viewer needs it), which pyrender runs on here.

Fairness notes. With MSAA, sintesis's `read_depth()` reads the resolve that `render()` made.
sintesis's `render()` returns a fresh top-row-first copy by default; the floor returns a flipped view of a
reused array (what a streaming consumer needs; a caller keeping 30 frames would copy). `api-view` is
sintesis doing what the floor does, `render(scene, copy=False)` and `read_depth(copy=False)`. Every contender reads RGBA uint8
(and float32 depth); pyrender's depth is linearised by pyrender."""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smoke run: 3 frames, two configurations, small W7")
    ap.add_argument("--only", default=",".join(ALL), help="comma-separated workloads (default all)")
    ap.add_argument("--results", type=Path, default=HERE / "RESULTS.md", help="where to write the markdown")
    ap.add_argument("--out", type=Path, default=br.OUT, help="folder for first frames and profiles")
    ap.add_argument("--no-profile", action="store_true", help="skip the W2 profile")
    args = ap.parse_args(argv)
    only = [w.strip().upper() for w in args.only.split(",") if w.strip()]
    opts = br.Options.quick(args.out) if args.quick else br.Options(out=args.out)
    args.out.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()
    load0 = os.getloadavg()
    started = _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    print(f"benchmarks ({'quick' if args.quick else 'full'}): {', '.join(only)}; load average {load0[0]:.1f}")
    sections: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        data = br.prepare(Path(tmp))
        render = [w for w in only if w in ("W1", "W2", "W3")]
        results = br.render_workloads(data, opts, render) if render else []
        diffs = image_diffs(results)
        pictures = composites(results, args.out) if results else []
        if results:
            sections += ["## W1–W3: drawing and reading back", "",
                         "W1: one mesh of 10⁶ triangles, 800×600. W2: 2,000 cubes, each its own model matrix, 800×600. "
                         "W3: clear and read back only, 1920×1080.", ""]
            sections += br.render_table(results, diffs) + [""]
            sections += ["First frames side by side:", "", *pictures, ""]
        rows = []
        if "W4" in only:
            print("  W4: start-up")
            rows += br.startup_workloads(data, opts)
        if "W5" in only:
            print("  W5: gallery")
            rows += br.gallery_workload(opts)
        if rows:
            sections += ["## W4, W5: start-up and the gallery (whole processes, best of "
                         f"{opts.startup_reps} / imports best of {opts.import_reps} / gallery best of "
                         f"{opts.gallery_reps})", ""]
            sections += br.seconds_table(rows) + [""]
            if "W4" in only:
                sections += ["The W4 cube scripts of the floor and the peers create a context, draw the cube "
                             "800×600 and write a PNG, as `sintesis render` does. The slowest imports of "
                             "`sintesis render cube.toml` (`python -X importtime`; cumulative, self; "
                             "indented under what imported them):", "", "```",
                             *br.import_profile(data / "cube.toml", args.out / "W4_importtime.png"), "```", ""]
        if "W6" in only:
            sections += module_section("W6: GPU particles", "bench_particles",
                                       ["--counts", "10000"] if args.quick else [],
                                       "10⁵ and 10⁶ particles, 800×600, read back")
        if "W7" in only:
            sections += module_section("W7: image processing", "bench_image",
                                       ["--size", "256"] if args.quick else [],
                                       "convolution 5×5, 15×15, a random 7×5 and a 3-effect chain, GL and cpu "
                                       "backends, scipy and OpenCV, "
                                       + ("256×256 (quick)" if args.quick else "2048² and 4096² RGBA"))
        if "W8" in only:
            sections += module_section("W8: scene-load scaling", "bench_scene_load",
                                       ["--counts", "1,100,1000", "--reps", "2", "--profile", "1000"] if args.quick
                                       else [], "whole-process `sintesis render` of 1 to 10⁵ objects")
        if "MESH" in only:
            sections += module_section("MESH: big meshes against trimesh", "bench_mesh",
                                       ["--reps", "1"] if args.quick else [],
                                       "`sintesis mesh info` and the first render of the Stanford bunny, each a whole "
                                       "process, against `trimesh.load` of the same file alone; goal ≤ 1.5×")
        if "W10" in only:
            sections += module_section("W10: frames on workers", "bench_frames",
                                       ["--frames", "24", "--repeats", "1"] if args.quick else [],
                                       ("24" if args.quick else "240") + " frames at 320×240 to PNG: serial against "
                                       "1 and 2 local dask workers that share no disk with the client")
        if not args.no_profile and not args.quick and "W2" in only:
            sections += profile_section(data, args.out, frames=10)
    gl = next((r for r in results if r.get("contender") == "floor" and "gl_renderer" in r), {})
    load1 = os.getloadavg()
    wall = time.perf_counter() - t_start
    head = ["# Benchmarks", "",
            f"Written by `benchmarks/run.py`{' --quick' if args.quick else ''} (`make bench`) on {started}; "
            f"{wall / 60:.1f} min. All contenders measured in this one run on this machine:", "",
            *machine(gl),
            f"- Load average (1 min) at the start {load0[0]:.1f}, at the end {load1[0]:.1f}: other work shared "
            "the cores, so single numbers are noisy; compare ratios within one group, and the runs column.", "",
            NOTES.format(frames=opts.frames, w3frames=opts.frames * br.W3_FRAMES_FACTOR, secs=opts.max_seconds, w1="10⁶", n=br.N_CUBES), ""]
    text = "\n".join(head + sections).rstrip() + "\n"
    args.results.parent.mkdir(parents=True, exist_ok=True)
    tmp_path = args.results.with_suffix(".md.tmp")
    tmp_path.write_text(text, encoding="utf-8")
    tmp_path.replace(args.results)
    print()
    print("\n".join(sections))
    print(f"written {args.results} ({wall / 60:.1f} min)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

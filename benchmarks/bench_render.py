"""Rendering (W1–W3), start-up (W4) and the gallery (W5): sintesis against the raw-moderngl floor and its peers.

- W1: one mesh of 10⁶ triangles (a UV sphere, 1000 × 500, smooth normals),
  one point light, Phong, perspective, 800×600;
- W2: 2,000 cubes, each with its own model matrix, the same lighting,
  800×600; sintesis through the Python API and through a scene file;
- W3: clear and read back only, 1920×1080 (the readback floor);

each with MSAA off and 4×, reading back colour (RGBA uint8) or colour and
depth (float32), up to 30 frames per repetition, two repetitions, the better
kept. Every contender runs in its own process (``peers/*.py``) on the same
prepared data and saves its first frame to ``benchmarks/out/``.

- W4: ``sintesis render`` of a one-cube scene to PNG, whole-process wall time
  (best of 3), against the same cube by the floor and the peers as whole
  processes; ``import`` times (``python -c "import X"`` minus ``python -c pass``).
- W5: ``sintesis gallery``, whole-process wall time (best of 2).

Run ``.venv/bin/python benchmarks/bench_render.py [--quick]``; ``benchmarks/run.py`` runs it with the others.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
PEERS = HERE / "peers"
ROOT = HERE.parent
OUT = HERE / "out"
PYTHON = sys.executable
SCRIPTS = {"floor": "floor_moderngl.py", "sintesis": "sintesis_peer.py", "pyrender": "pyrender_peer.py",
           "pyvista": "pyvista_peer.py"}
CONFIGS = [(0, False), (0, True), (4, False), (4, True)]  # (MSAA samples, depth readback)
N_CUBES = 2000
# W3's frames take about 2 ms: 30 of them are too short a run to rise above the machine's noise.
W3_FRAMES_FACTOR = 10

sys.path.insert(0, str(PEERS))
from _common import KD, KS, LIGHT_RGB, SHININESS, WORKLOADS, BACKGROUND, FOVY, NEAR, FAR  # noqa: E402


@dataclass
class Options:
    frames: int = 30          # frames per timed run (fewer when a run passes max_seconds)
    rounds: int = 2           # every contender runs this many times, interleaved with the others; best kept
    max_seconds: float = 2.0
    min_frames: int = 5
    startup_reps: int = 3
    import_reps: int = 5
    gallery_reps: int = 2
    gallery_only: str = "*"
    configs: list = field(default_factory=lambda: list(CONFIGS))
    out: Path = OUT
    timeout: float = 300.0

    @classmethod
    def quick(cls, out: Path = OUT) -> "Options":
        return cls(frames=3, rounds=2, max_seconds=1.0, min_frames=2, startup_reps=2, import_reps=2, gallery_reps=2,
                   gallery_only="fig-1*", configs=[(0, False), (4, True)], out=out, timeout=180.0)


# --- the data every contender reads -----------------------------------------------
def cube_transforms(n: int = N_CUBES, seed: int = 7):
    """A 20 × 10 × 10 block of cubes: translations, rotation (degrees, axis) and scale per cube."""
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(np.arange(20), np.arange(10), np.arange(10), indexing="ij"), -1).reshape(-1, 3)[:n]
    t = (g - np.array([9.5, 4.5, 4.5])) * np.array([1.0, 1.0, 1.0])
    axes = rng.normal(size=(n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(0.0, 360.0, n)
    scales = rng.uniform(0.35, 0.6, n)
    return t, angles, axes, scales


def prepare(data: Path) -> Path:
    """Write the workloads' data (``w1.npz``, ``w2.npz``, ``w2.toml``, ``cube.toml``) into ``data``."""
    from sintesis import transforms as T
    from sintesis.geometry import make_primitive
    data.mkdir(parents=True, exist_ok=True)
    s = make_primitive("sphere", segments=1000, rings=500)
    np.savez(data / "w1.npz", positions=s.attributes["position"].astype(np.float32),
             normals=s.attributes["normal"].astype(np.float32), indices=s.indices.astype(np.uint32))
    cube = make_primitive("cube")
    t, angles, axes, scales = cube_transforms()
    models = np.stack([T.translate(t[i]) @ T.rotate(np.radians(angles[i]), axes[i]) @ T.scale(scales[i])
                       for i in range(len(t))]).astype(np.float32)
    np.savez(data / "w2.npz", cube_positions=cube.attributes["position"].astype(np.float32),
             cube_normals=cube.attributes["normal"].astype(np.float32), cube_indices=cube.indices.astype(np.uint32),
             models=models)
    (data / "w2.toml").write_text(scene_toml("W2", [
        f'{{ translate = [{a:.6f}, {b:.6f}, {c:.6f}] }}, {{ rotate = [{ang:.6f}, {x:.6f}, {y:.6f}, {z:.6f}] }}, '
        f'{{ scale = {sc:.6f} }}' for (a, b, c), ang, (x, y, z), sc in zip(t, angles, axes, scales)]))
    (data / "cube.toml").write_text(scene_toml("startup", ["{ scale = 1.0 }"]))
    return data


def scene_toml(workload: str, transforms: list[str]) -> str:
    w = WORKLOADS[workload]
    vec = lambda v: "[" + ", ".join(f"{x:g}" for x in v) + "]"  # noqa: E731
    head = f"""# Generated by benchmarks/bench_render.py ({workload}).
[render]
size = {vec(w['size'])}
background = {vec(BACKGROUND)}

[camera]
eye = {vec(w['eye'])}
target = {vec(w['target'])}
fovy = {FOVY:g}
near = {NEAR:g}
far = {FAR:g}

[[lights]]
type = "point"
position = {vec(w['light'])}
La = {vec(LIGHT_RGB)}
Ld = {vec(LIGHT_RGB)}
Ls = {vec(LIGHT_RGB)}

[materials.m]
color = {vec(KD)}
ks = {vec(KS)}
shininess = {SHININESS:g}
"""
    objs = "".join(f'\n[[objects]]\nname = "cube{i}"\nmesh = "cube"\nmaterial = "m"\ntransform = [ {tr} ]\n'
                   for i, tr in enumerate(transforms))
    return head + objs


# --- running contenders --------------------------------------------------------------
def run_contender(contender: str, workload: str, data: Path, opts: Options, samples: int = 0, depth: bool = False,
                  variant: str = "", save: Path | None = None, extra: list[str] = ()) -> dict:
    """Run one contender in its own process; its result (the JSON of its last stdout line) or an error."""
    cmd = [PYTHON, str(PEERS / SCRIPTS[contender]), "--workload", workload, "--data", str(data),
           "--samples", str(samples), "--frames", str(opts.frames * W3_FRAMES_FACTOR if workload == "W3" else opts.frames),
           "--reps", "1",
           "--max-seconds", str(opts.max_seconds), "--min-frames", str(opts.min_frames), *extra]
    if depth:
        cmd.append("--depth")
    if variant:
        cmd += ["--variant", variant]
    if save is not None:
        cmd += ["--save", str(save)]
    base = {"contender": contender, "variant": variant, "workload": workload, "samples": samples, "depth": depth,
            "image": str(save) if save else None}
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=opts.timeout, cwd=str(ROOT))
    except subprocess.TimeoutExpired:
        return {**base, "error": f"timed out after {opts.timeout:.0f} s"}
    wall = time.perf_counter() - t0
    lines = [l for l in p.stdout.splitlines() if l.startswith("{")]
    if p.returncode != 0 or not lines:
        err = (p.stderr.strip().splitlines() or p.stdout.strip().splitlines() or [f"exit {p.returncode}"])[-1]
        return {**base, "error": err[:300]}
    r = json.loads(lines[-1])
    r.update({k: v for k, v in base.items() if k not in r or not r[k]})
    r["variant"] = r.get("variant") or variant
    r["process_s"] = wall
    return r


def render_plan() -> list[tuple[str, str, str, list | None]]:
    """(workload, contender, variant, the configurations it runs in: None = all)."""
    forced = [(4, True)]  # pyrender: always 4× MSAA and depth
    return [
        ("W1", "floor", "minimal", None), ("W1", "floor", "sintesis-glsl", None), ("W1", "sintesis", "api", None),
        ("W1", "sintesis", "api-view", None),
        ("W1", "pyvista", "actors", None), ("W1", "pyrender", "default", forced),
        ("W2", "floor", "per-object", None), ("W2", "floor", "instanced", None),
        ("W2", "floor", "sintesis-glsl", None), ("W2", "sintesis", "api", None), ("W2", "sintesis", "api-view", None),
        ("W2", "sintesis", "scene-file", None), ("W2", "sintesis", "api-materials", None),
        ("W2", "sintesis", "api-unbatched", None),
        ("W2", "pyvista", "actors", None), ("W2", "pyrender", "nodes", forced), ("W2", "pyrender", "instanced", forced),
        ("W3", "floor", "minimal", None), ("W3", "sintesis", "api", None), ("W3", "sintesis", "api-view", None), ("W3", "pyvista", "actors", None),
        ("W3", "pyrender", "default", forced),
    ]


def config_name(samples: int, depth: bool) -> str:
    return f"{'MSAA 4×' if samples else 'no MSAA'}, {'colour+depth' if depth else 'colour'}"


def image_path(out: Path, workload: str, samples: int, depth: bool, contender: str, variant: str) -> Path:
    return out / f"{workload}_msaa{samples}{'_depth' if depth else ''}_{contender}-{variant}.png"


def merge_runs(runs: list[dict]) -> dict:
    """One contender's runs (one per round) → the best, with every run's fps kept."""
    ok = [r for r in runs if "fps" in r]
    if not ok:
        return runs[-1]
    best = dict(max(ok, key=lambda r: r["fps"]))
    best["runs_fps"] = [r.get("fps") for r in runs]
    best["image"] = next((r["image"] for r in runs if r.get("image")), None)
    best["first_frame_s"] = min(r["first_frame_s"] for r in ok)
    best["cpu_ms"] = min(r["cpu_ms"] for r in ok)
    return best


def render_workloads(data: Path, opts: Options, workloads=("W1", "W2", "W3"), log=print) -> list[dict]:
    """Every (workload, configuration, contender) ``opts.rounds`` times, round after round; the best run kept."""
    jobs = []
    for workload, contender, variant, only in render_plan():
        if workload in workloads:
            jobs += [(workload, samples, depth, contender, variant) for samples, depth in opts.configs
                     if only is None or (samples, depth) in only]
    jobs.sort(key=lambda j: ("W1", "W2", "W3").index(j[0]))  # keep each workload's runs together
    runs: dict[tuple, list[dict]] = {j: [] for j in jobs}
    for k in range(max(1, opts.rounds)):
        for wl in workloads:
            log(f"  round {k + 1}/{opts.rounds}, {wl}; load average {os.getloadavg()[0]:.1f}")
            for job in (j for j in jobs if j[0] == wl):
                workload, samples, depth, contender, variant = job
                save = image_path(opts.out, workload, samples, depth, contender, variant) if k == 0 else None
                r = run_contender(contender, workload, data, opts, samples, depth, variant, save)
                if save is not None:
                    r["image"] = str(save)
                r["load_avg"] = os.getloadavg()[0]
                runs[job].append(r)
                what = f"{workload} {config_name(samples, depth):<22} {contender:>8} {variant:<13}"
                log(f"    {what} " + (f"{r['fps']:8.1f} fps" if "fps" in r else f"FAILED: {r['error']}"))
    return [merge_runs(v) for v in runs.values()]


# --- W4, W5: whole processes ---------------------------------------------------------
def wall(cmd: list[str], reps: int, env: dict | None = None, timeout: float = 300.0) -> tuple[float, str]:
    """Best wall time of ``cmd`` over ``reps`` runs, and its last output line (or the error)."""
    best, last = float("inf"), ""
    for _ in range(max(1, reps)):
        t0 = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout, cwd=str(ROOT))
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            return float("nan"), (p.stderr.strip().splitlines() or [f"exit {p.returncode}"])[-1][:300]
        best = min(best, dt)
        last = (p.stdout.strip().splitlines() or [""])[-1]
    return best, last


def sintesis_cli() -> list[str]:
    exe = Path(PYTHON).with_name("sintesis")
    return [str(exe)] if exe.exists() else [PYTHON, "-m", "sintesis.cli"]


PEER_ENV = {"pyrender": {"PYOPENGL_PLATFORM": "egl"}, "pyvista": {"VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"}}


def startup_workloads(data: Path, opts: Options, log=print) -> list[dict]:
    rows = []
    png = opts.out / "W4_cube_sintesis.png"
    t, msg = wall([*sintesis_cli(), "render", str(data / "cube.toml"), "-o", str(png), "--size", "800x600"],
                  opts.startup_reps)
    rows.append({"workload": "W4", "what": "render one cube to PNG (whole process)", "contender": "sintesis",
                 "variant": "sintesis render", "seconds": t, "image": str(png), "info": msg})
    for who in ("floor", "pyvista", "pyrender"):
        png = opts.out / f"W4_cube_{who}.png"
        env = {**os.environ, **PEER_ENV.get(who, {})}
        t, msg = wall([PYTHON, str(PEERS / SCRIPTS[who]), "--workload", "startup", "--data", str(data),
                       "--save", str(png)], opts.startup_reps, env)
        rows.append({"workload": "W4", "what": "render one cube to PNG (whole process)", "contender": who,
                     "variant": "script", "seconds": t, "image": str(png), "info": msg})
    base, _ = wall([PYTHON, "-c", "pass"], opts.import_reps)
    for mod, env in (("sintesis", {}), ("moderngl", {}), ("pyrender", PEER_ENV["pyrender"]),
                     ("pyvista", PEER_ENV["pyvista"])):
        t, msg = wall([PYTHON, "-c", f"import {mod}"], opts.import_reps, {**os.environ, **env})
        rows.append({"workload": "W4", "what": "import time (minus python -c pass)", "contender": mod,
                     "variant": f"import {mod}", "seconds": t - base, "info": msg})
    for r in rows:
        log(f"  W4 {r['variant']:<18} {r['contender']:>9} {r['seconds']:8.3f} s")
    return rows


def import_profile(scene: Path, png: Path, top: int = 15) -> list[str]:
    """The slowest imports of ``sintesis render scene -o png`` (``python -X importtime``), as text lines."""
    p = subprocess.run([PYTHON, "-X", "importtime", "-m", "sintesis.cli", "render", str(scene), "-o", str(png)],
                       capture_output=True, text=True, cwd=str(ROOT))
    rows = []
    for k, line in enumerate(p.stderr.splitlines()):
        m = re.match(r"import time:\s+(\d+) \|\s+(\d+) \|( *)(\S+)", line)
        if m:
            rows.append((int(m.group(2)), int(m.group(1)), len(m.group(3)), m.group(4), k))
    keep = sorted(sorted(rows, key=lambda r: -r[0])[:top], key=lambda r: r[4])
    # importtime prints children before their parent: reverse so each parent comes first.
    return [f"{c / 1e3:7.0f} ms {s / 1e3:6.0f} ms  {' ' * (d - 1)}{name}" for c, s, d, name, _ in reversed(keep)]


def gallery_workload(opts: Options, log=print) -> list[dict]:
    with tempfile.TemporaryDirectory() as tmp:
        t, msg = wall([*sintesis_cli(), "gallery", "-o", tmp, "--only", opts.gallery_only], opts.gallery_reps,
                      timeout=opts.timeout)
        n = len(list(Path(tmp).glob("*.png")))
    row = {"workload": "W5", "what": f"sintesis gallery ({n} images)", "contender": "sintesis",
           "variant": "sintesis gallery" + ("" if opts.gallery_only == "*" else f" --only '{opts.gallery_only}'"),
           "seconds": t, "info": msg}
    log(f"  W5 {row['variant']:<18} {t:8.2f} s  ({msg})")
    return [row]


# --- tables ---------------------------------------------------------------------------
def fmt(v: float, digits: int = 1) -> str:
    return "—" if v is None or v != v else f"{v:.{digits}f}"


def label(r: dict) -> str:
    return r["contender"] + (f" ({r['variant']})" if r.get("variant") and r["variant"] not in ("default",) else "")


def runs_text(r: dict) -> str:
    fps = r.get("runs_fps") or [r.get("fps")]
    return " / ".join(fmt(f) for f in fps) + f" ({r['frames']} fr)"


def render_table(results: list[dict], diffs: dict | None = None) -> list[str]:
    """Markdown rows: fps, ms/frame, time ÷ floor (same draws), time ÷ sintesis (api), Δ vs floor image."""
    diffs = diffs or {}
    lines = ["| workload | configuration | contender | fps | ms/frame | ÷ floor | ÷ sintesis | CPU ms/frame "
             "| ÷ floor (CPU) | ÷ sintesis (CPU) | fps of each run | first frame (s) | mean \\|Δ\\| vs floor |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    groups: dict = {}
    for r in results:
        groups.setdefault((r["workload"], r["samples"], r["depth"]), []).append(r)
    for (wl, s, d), rows in groups.items():
        floor = next((r for r in rows if r["contender"] == "floor" and r["variant"] in ("minimal", "per-object")
                      and "ms" in r), None)
        ours = next((r for r in rows if r["contender"] == "sintesis" and r["variant"] == "api" and "ms" in r), None)
        for r in rows:
            if "ms" not in r:
                lines.append(f"| {wl} | {config_name(s, d)} | {label(r)} | failed: {r.get('error', '?')} ||||||||||")
                continue
            rf = r["ms"] / floor["ms"] if floor else float("nan")
            rs = r["ms"] / ours["ms"] if ours else float("nan")
            cf = r["cpu_ms"] / floor["cpu_ms"] if floor else float("nan")
            cs = r["cpu_ms"] / ours["cpu_ms"] if ours else float("nan")
            diff = diffs.get(r.get("image"))
            lines.append(f"| {wl} | {config_name(s, d)} | {label(r)} | {fmt(r['fps'])} | {fmt(r['ms'], 2)} | "
                         f"{fmt(rf, 2)} | {fmt(rs, 2)} | {fmt(r['cpu_ms'], 1)} | {fmt(cf, 2)} | {fmt(cs, 2)} | "
                         f"{runs_text(r)} | {fmt(r['first_frame_s'], 2)} | "
                         f"{fmt(diff, 2) if diff is not None else '—'} |")
    return lines


def seconds_table(rows: list[dict]) -> list[str]:
    lines = ["| workload | what | contender | seconds | ÷ sintesis |", "|---|---|---|---:|---:|"]
    base: dict = {}
    for r in rows:
        if r["contender"] == "sintesis":
            base[r["what"]] = r["seconds"]
    for r in rows:
        b = base.get(r["what"])
        ratio = r["seconds"] / b if b and b == b and b > 0 else float("nan")
        sec = fmt(r["seconds"], 3) if r["seconds"] == r["seconds"] else f"failed: {r.get('info', '')}"
        lines.append(f"| {r['workload']} | {r['what']} | {r['variant'] if r['contender'] == 'sintesis' else r['contender']}"
                     f" | {sec} | {fmt(ratio, 2)} |")
    return lines


def main(argv: list[str] | None = None) -> str:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a smoke run: few frames, two configurations")
    ap.add_argument("--only", default="W1,W2,W3,W4,W5", help="comma-separated workloads")
    args = ap.parse_args(argv if argv is not None else [])
    opts = Options.quick() if args.quick else Options()
    only = args.only.split(",")
    opts.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        data = prepare(Path(tmp))
        results = render_workloads(data, opts, [w for w in only if w in ("W1", "W2", "W3")])
        rows = startup_workloads(data, opts) if "W4" in only else []
        rows += gallery_workload(opts) if "W5" in only else []
    text = "\n".join(render_table(results) + [""] + seconds_table(rows))
    print(text)
    return text


if __name__ == "__main__":
    main(sys.argv[1:])

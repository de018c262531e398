"""What every contender shares: the workloads' scene data, the timing loop and the JSON report.

A contender is a script in this folder run in its own process (so GL
platforms do not clash: pyrender wants ``PYOPENGL_PLATFORM=egl``, VTK its own
EGL window, sintesis and the floor moderngl's). It reads the scene data that
``bench_render.prepare`` wrote once into an ``.npz`` (the same triangles,
matrices, camera, light and material for everyone), draws the workload, saves
its first frame and prints one JSON line as the last line of its stdout.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

GLSL = Path(__file__).resolve().parent / "glsl"

# One look for every contender: a point light, a Phong material (eqs 5.1–5.7).
BACKGROUND = (0.2, 0.2, 0.25)
KD = (0.8, 0.5, 0.2)
KA = tuple(0.2 * c for c in KD)  # a scene file's default ka for a given colour
KS = (0.5, 0.5, 0.5)
SHININESS = 40.0
LIGHT_RGB = (1.0, 1.0, 1.0)  # La = Ld = Ls

# Per workload: image size, camera (eye, target, up, fovy degrees, near, far), world-space light position.
WORKLOADS = {
    "W1": dict(size=(800, 600), eye=(0.0, 0.0, 3.2), target=(0.0, 0.0, 0.0), light=(2.0, 2.0, 4.0)),
    "W2": dict(size=(800, 600), eye=(0.0, 7.0, 19.0), target=(0.0, 0.0, 0.0), light=(5.0, 12.0, 20.0)),
    "W3": dict(size=(1920, 1080), eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), light=(0.0, 5.0, 5.0)),
    "startup": dict(size=(800, 600), eye=(2.0, 1.5, 2.5), target=(0.0, 0.0, 0.0), light=(2.0, 3.0, 4.0)),
}
UP, FOVY, NEAR, FAR = (0.0, 1.0, 0.0), 45.0, 0.1, 100.0


def look_at(eye, target, up) -> np.ndarray:
    """World → eye (right-handed, camera looking down −Z), as gluLookAt."""
    eye, target, up = (np.asarray(v, np.float64) for v in (eye, target, up))
    f = target - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fovy_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective (NDC depth −1..1)."""
    f = 1.0 / np.tan(np.radians(fovy_deg) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def view_setup(workload: str):
    """(width, height, view, projection, light position in eye space) of a workload."""
    w = WORKLOADS[workload]
    width, height = w["size"]
    view = look_at(w["eye"], w["target"], UP)
    proj = perspective(FOVY, width / height, NEAR, FAR)
    light_eye = (view @ np.r_[w["light"], 1.0])[:3]
    return width, height, view, proj, light_eye


def normal_matrices(view: np.ndarray, models: np.ndarray) -> np.ndarray:
    """Inverse transpose of the upper 3×3 of view·model, one per model (eye-space normals)."""
    mv = np.einsum("ij,njk->nik", view[:3, :3], models[:, :3, :3].astype(np.float64))
    return np.transpose(np.linalg.inv(mv), (0, 2, 1))


def load(data_dir: Path, workload: str) -> dict:
    with np.load(Path(data_dir) / f"{workload.lower()}.npz") as z:
        return {k: z[k] for k in z.files}


def parser(description: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--workload", required=True, choices=["W1", "W2", "W3", "startup"])
    p.add_argument("--data", type=Path, required=True, help="folder with the prepared .npz / .toml")
    p.add_argument("--samples", type=int, default=0, help="MSAA samples (0 = off)")
    p.add_argument("--depth", action="store_true", help="read depth back too")
    p.add_argument("--frames", type=int, default=30, help="frames per repetition")
    p.add_argument("--reps", type=int, default=2, help="timed repetitions in this process; the best is kept")
    p.add_argument("--max-seconds", type=float, default=8.0,
                   help="stop a repetition early after this long (at least --min-frames)")
    p.add_argument("--min-frames", type=int, default=5)
    p.add_argument("--variant", default="", help="contender-specific way of doing the work")
    p.add_argument("--save", type=Path, help="PNG of the first frame")
    return p


def save_png(path: Path | None, rgba: np.ndarray) -> None:
    if path is None:
        return
    from PIL import Image
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(rgba[..., :3])).save(path)


def measure(frame: Callable[[], tuple[np.ndarray, np.ndarray | None]], args, setup_s: float) -> dict:
    """Time ``frame`` (draw + read back, returns (colour, depth|None)): first frame apart, then the reps.

    The first frame includes lazy work (shader compilation, buffer upload) and
    is reported on its own; each repetition then draws up to ``--frames``
    frames, stopping early past ``--max-seconds``; the best repetition counts.
    Besides wall time, the process's CPU time per frame (all threads: on
    llvmpipe the rasteriser's threads are this process's) is kept: other
    programs on the machine inflate wall time far more than CPU time.
    """
    t0 = time.perf_counter()
    color, depth = frame()
    first = time.perf_counter() - t0
    save_png(args.save, color)
    checks = {"mean_rgb": float(np.asarray(color[..., :3], np.float64).mean())}
    reps = []
    for _ in range(max(1, args.reps)):
        n = 0
        c0, t0 = time.process_time(), time.perf_counter()
        while n < args.frames:
            frame()
            n += 1
            if n >= args.min_frames and time.perf_counter() - t0 > args.max_seconds:
                break
        dt, cpu = time.perf_counter() - t0, time.process_time() - c0
        reps.append({"frames": n, "seconds": dt, "fps": n / dt, "cpu_ms": cpu / n * 1000.0})
    best = max(reps, key=lambda r: r["fps"])
    return {"fps": best["fps"], "ms": 1000.0 / best["fps"], "cpu_ms": min(r["cpu_ms"] for r in reps),
            "frames": best["frames"], "reps": reps,
            "first_frame_s": first, "setup_s": setup_s, "checks": checks,
            "shape": list(color.shape), "depth_shape": list(depth.shape) if depth is not None else None}


def report(result: dict) -> None:
    """The contender's result as the last line of stdout."""
    sys.stdout.flush()
    print(json.dumps(result), flush=True)

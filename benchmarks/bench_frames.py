"""Frames per second of a whole film: 240 frames at 320×240 to a PNG sequence, in-process and on workers.

Contenders (each run at least twice, best wall time kept, the output folder
emptied before each run):

- serial: ``render_frames`` — one process, one renderer, frames in order;
- ``--workers 1`` and ``--workers 2``: ``render_distributed`` on a dask
  LocalCluster of that many processes (one thread each), each with its own
  renderer; the time includes starting and stopping the cluster, as the CLI
  pays it.

The scene is ``examples/scenes/anim_shaders.toml`` (noise displacement,
wobble, a moving 3D texture, a fade, a moving light) unless ``--scene`` says
otherwise. Ratios are against serial. On a machine with C cores llvmpipe
already uses them all for one frame, so workers help only where a frame's
fixed costs (Python, PNG encoding) dominate. Run:
``.venv/bin/python benchmarks/bench_frames.py [--frames 240] [--scene PATH]``.
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

REPEATS = 2


def main(argv=None) -> None:
    from sintesis.animation.clock import FrameRange
    from sintesis.animation.distributed import render_distributed
    from sintesis.animation.frames import FrameJob, render_frames
    from sintesis.gallery import scene_path
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=240)
    p.add_argument("--size", default="320x240")
    p.add_argument("--scene", type=Path, default=None)
    args = p.parse_args(argv)
    w, h = (int(x) for x in args.size.split("x"))
    scene = args.scene or scene_path("anim_shaders.toml")
    job = FrameJob(str(scene), size=(w, h), fps=24.0)
    frames = FrameRange(0, args.frames)
    tmp = Path(tempfile.mkdtemp(prefix="sintesis-bench-frames-"))
    contenders = {
        "serial": lambda out: render_frames(job, frames, out),
        "workers=1": lambda out: render_distributed(job, frames, out, workers=1),
        "workers=2": lambda out: render_distributed(job, frames, out, workers=2),
    }
    best = {k: float("inf") for k in contenders}
    try:
        for _ in range(REPEATS):
            for name, fn in contenders.items():
                folder = tmp / name
                shutil.rmtree(folder, ignore_errors=True)
                t0 = time.perf_counter()
                report = fn(folder / "%04d.png")
                dt = time.perf_counter() - t0
                assert len(report.rendered) == args.frames
                best[name] = min(best[name], dt)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{args.frames} frames at {w}x{h} of {Path(scene).name} to PNG, best of {REPEATS}")
    print(f"{'contender':>10} {'wall s':>8} {'frames/s':>9} {'vs serial':>10}")
    for name, dt in best.items():
        print(f"{name:>10} {dt:>8.2f} {args.frames / dt:>9.1f} {best['serial'] / dt:>10.2f}")


if __name__ == "__main__":
    main()

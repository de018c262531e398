"""W10, frames per second of a whole film: 240 frames at 320×240 to a PNG sequence, in-process and on workers.

Contenders (each run ``--repeats`` times, best wall time kept, the output folder emptied before each run):

- serial: ``render_frames`` — one process, one renderer, frames in order;
- ``workers=1`` and ``workers=2``: ``render_distributed`` on a dask LocalCluster of that many processes
  (one thread each), each worker with its own renderer kept for all its frames, the scene's files sent
  to it once (no shared disk needed) and the frames coming back as PNG bytes, written here; each worker
  gets ``LP_NUM_THREADS = cores // workers`` llvmpipe threads (the rule ``render_distributed`` applies);
  the time includes starting and stopping the cluster, as the CLI pays it;
- ``workers=2, LP=cores``: the same with every worker given all the cores (what the rule avoids).

``fixed s`` is the cost of a cluster of that size that renders nothing: start it, import sintesis and make a
GL context in each worker, close it (measured separately, best of the repeats). ``frames/s net`` is the
frames over (wall − fixed): the rate once the cluster is up, which is what a long film converges to.
The files each contender wrote are checked byte for byte against serial's. Ratios are against serial.

The scene is ``examples/scenes/anim_shaders.toml`` (noise displacement, wobble, a moving 3D texture, a
fade, a moving light) unless ``--scene`` says otherwise. Run:
``.venv/bin/python benchmarks/bench_frames.py [--frames 240] [--size 320x240] [--scene PATH] [--repeats 2]``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path


def _warm_worker() -> int:
    from sintesis.animation import distributed  # noqa: F401 - what a worker imports for its first task
    from sintesis.gl.context import get_context
    get_context()
    return os.getpid()


@contextmanager
def lp_threads(value: str | None):
    """``LP_NUM_THREADS`` set to ``value`` for the block (None: left unset, so the workers get the rule's)."""
    old = os.environ.pop("LP_NUM_THREADS", None)
    if value is not None:
        os.environ["LP_NUM_THREADS"] = value
    try:
        yield
    finally:
        os.environ.pop("LP_NUM_THREADS", None)
        if old is not None:
            os.environ["LP_NUM_THREADS"] = old


def fixed_cost(workers: int) -> float:
    """Seconds to start a LocalCluster as render_distributed does, warm each worker, and close it."""
    import distributed as dd
    from sintesis.animation.distributed import _client, _close, _quiet_engine, environ_kept
    t0 = time.perf_counter()
    with _quiet_engine(), environ_kept():
        client, cluster = _client(dd, workers, None)
        try:
            client.run(_warm_worker)
        finally:
            _close(client, cluster)
    return time.perf_counter() - t0


def main(argv=None) -> None:
    from sintesis.animation.clock import FrameRange
    from sintesis.animation.distributed import render_distributed, worker_threads
    from sintesis.animation.frames import FrameJob, render_frames
    from sintesis.gallery import scene_path
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=240)
    p.add_argument("--size", default="320x240")
    p.add_argument("--scene", type=Path, default=None)
    p.add_argument("--repeats", type=int, default=2)
    args = p.parse_args(argv)
    w, h = (int(x) for x in args.size.split("x"))
    scene = args.scene or scene_path("anim_shaders.toml")
    job = FrameJob(str(scene), size=(w, h), fps=24.0)
    frames = FrameRange(0, args.frames)
    cores = len(os.sched_getaffinity(0))
    contenders = {  # name → (run, workers, LP_NUM_THREADS given to the workers; None: the rule's)
        "serial": (lambda out: render_frames(job, frames, out), 0, None),
        "workers=1": (lambda out: render_distributed(job, frames, out, workers=1), 1, None),
        "workers=2": (lambda out: render_distributed(job, frames, out, workers=2), 2, None),
        "workers=2, LP=cores": (lambda out: render_distributed(job, frames, out, workers=2), 2, str(cores)),
    }
    best = {k: float("inf") for k in contenders}
    fixed = {}
    tmp = Path(tempfile.mkdtemp(prefix="sintesis-bench-frames-"))
    try:
        for _ in range(args.repeats):
            for name, (fn, n, threads) in contenders.items():
                folder = tmp / name.replace(", ", "-").replace("=", "")
                shutil.rmtree(folder, ignore_errors=True)
                with lp_threads(threads):
                    t0 = time.perf_counter()
                    report = fn(folder / "%04d.png")
                    dt = time.perf_counter() - t0
                    if n:
                        fixed[name] = min(fixed.get(name, float("inf")), fixed_cost(n))
                assert len(report.rendered) == args.frames, name
                best[name] = min(best[name], dt)
        serial = sorted((tmp / "serial").glob("*.png"))
        for name in contenders:
            folder = tmp / name.replace(", ", "-").replace("=", "")
            assert [f.read_bytes() for f in sorted(folder.glob("*.png"))] == [f.read_bytes() for f in serial], name
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{args.frames} frames at {w}x{h} of {Path(scene).name} to PNG, best of {args.repeats}; {cores} cores; "
          f"every contender's files byte-identical to serial's")
    print(f"{'contender':>20} {'LP threads':>11} {'wall s':>7} {'frames/s':>9} {'vs serial':>9} {'fixed s':>8} "
          f"{'frames/s net':>12} {'net vs serial':>13}")
    s_fps = args.frames / best["serial"]
    for name, (_, n, threads) in contenders.items():
        threads = "-" if not n else threads or worker_threads(n, cores) + " (rule)"
        dt = best[name]
        fps = args.frames / dt
        fx = fixed.get(name, 0.0)
        net = args.frames / max(dt - fx, 1e-9)
        print(f"{name:>20} {threads:>11} {dt:>7.2f} {fps:>9.1f} {fps / s_fps:>9.2f} "
              f"{(f'{fx:.2f}' if n else '-'):>8} {net:>12.1f} {net / s_fps:>13.2f}")


if __name__ == "__main__":
    main()

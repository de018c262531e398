"""Frames spread over worker processes with dask.distributed (``--workers N``, ``--scheduler ADDRESS``).

``--workers N`` starts a :class:`distributed.LocalCluster` on this machine
(``processes=True``, one thread per worker); ``--scheduler tcp://HOST:8786``
sends the same tasks to a running cluster instead. Each task draws one frame
in the worker process with that process's own scene and
:class:`~sintesis.render.Renderer` (its own headless GL context, made on
first use and kept for the worker's later frames). Image sequences are
written by the workers, atomically (a remote cluster must see the same
scene and output paths, e.g. a shared disk); for a video the frames come
back and are appended in order here as they arrive. Workers of an external
cluster should run one thread each (``dask worker --nthreads 1``); a lock
serialises frames within a process anyway.
"""

from __future__ import annotations

import logging
import uuid
from pathlib import Path

from ..errors import ParameterError
from .clock import FrameRange
from .frames import FrameJob, FrameRenderer, Report, pending_frames, progress_bar
from .video import VideoWriter, frame_path, output_kind

_RENDERERS: dict[tuple, FrameRenderer] = {}  # per worker process: job key → its scene and renderer


def _frame_renderer(job: FrameJob) -> FrameRenderer:
    fr = _RENDERERS.get(job.key())
    if fr is None:
        for old in _RENDERERS.values():  # one film at a time per worker
            old.release()
        _RENDERERS.clear()
        fr = _RENDERERS[job.key()] = FrameRenderer(job)
    return fr


def render_frame_task(job: FrameJob, frame: int, pattern: str | None):
    """Run in a worker: draw ``frame``; write it to ``pattern`` (returns the frame number) or return the image."""
    fr = _frame_renderer(job)
    image = fr.render(frame)
    if pattern is None:
        return frame, image
    from ..images import write_image
    write_image(frame_path(pattern, frame), image)
    return frame, None


def _client(workers: int | None, scheduler: str | None):
    from ..errors import require
    dd = require("dask.distributed", "distributed", "--workers/--scheduler")
    Client, LocalCluster = dd.Client, dd.LocalCluster
    if scheduler:
        try:
            return Client(scheduler, timeout="20s"), None
        except (OSError, TimeoutError) as exc:
            raise ParameterError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
    cluster = LocalCluster(n_workers=int(workers), processes=True, threads_per_worker=1, dashboard_address=None,
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def render_distributed(job: FrameJob, frames: FrameRange, output: str | Path, workers: int | None = None,
                       scheduler: str | None = None, resume: bool = False, progress: bool | None = None) -> Report:
    """Render ``frames`` on dask workers: a local cluster of ``workers`` processes or ``scheduler``'s cluster."""
    if workers is not None and workers < 1:
        raise ParameterError(f"--workers must be ≥ 1, got {workers}")
    if workers is None and not scheduler:
        raise ParameterError("render_distributed needs workers or a scheduler address")
    kind = output_kind(output)
    report = Report()
    if kind == "sequence":
        todo, report.skipped = pending_frames(frames, output, resume)
        pattern = str(Path(output).resolve())
        Path(pattern).parent.mkdir(parents=True, exist_ok=True)
    else:
        todo, pattern = list(frames), None
    # The scene is loaded here too: bad input fails now, with one line, not inside a worker.
    from ..scene import load_scene
    scene = load_scene(job.scene, job.overrides, allow_outside=job.allow_outside)
    w, h = job.size or scene.size
    report.size = (int(w), int(h))
    job = FrameJob(str(Path(job.scene).resolve()), job.overrides, job.allow_outside, (int(w), int(h)),
                   job.samples, job.fps)
    if not todo:
        return report
    client, cluster = _client(workers, scheduler)  # a missing dask is one line, before anything starts
    from dask.distributed import as_completed
    try:
        tag = uuid.uuid4().hex[:12]
        futures = [client.submit(render_frame_task, job, k, pattern, pure=False, key=f"sintesis-frame-{tag}-{k}")
                   for k in todo]
        with progress_bar(len(todo), progress) as bar:
            if kind == "sequence":
                for fut in as_completed(futures):
                    k, _ = fut.result()
                    report.rendered.append(k)
                    bar.update(1)
                report.rendered.sort()
            else:
                waiting: dict[int, object] = {}
                order = iter(todo)
                nxt = next(order, None)
                with VideoWriter(output, job.fps) as out:
                    for fut in as_completed(futures):
                        k, image = fut.result()
                        fut.release()
                        waiting[k] = image
                        bar.update(1)
                        while nxt is not None and nxt in waiting:  # append strictly in frame order
                            out.append(waiting.pop(nxt))
                            report.rendered.append(nxt)
                            nxt = next(order, None)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return report


__all__ = ["render_distributed", "render_frame_task"]

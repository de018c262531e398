"""Rendering a frame range: in this process (one renderer) or through :mod:`.distributed` workers.

A :class:`FrameJob` says everything needed to draw any frame of a film — the
scene file, its overrides, image size, samples, fps — and is small and
picklable, so workers rebuild the scene themselves. Frame ``k`` is drawn at
``t = k / fps`` (:mod:`.clock`), so it is the same image whichever process
draws it and in whatever order.
"""

from __future__ import annotations

import sys
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable

import numpy as np

from .clock import FrameRange, check_fps
from .video import SequenceWriter, VideoWriter, frame_path, is_complete, output_kind, remove_stale_temporaries


@dataclass(frozen=True)
class FrameJob:
    """What a film is: scene file, overrides, size, samples, fps."""

    scene: str
    overrides: tuple[str, ...] = ()
    allow_outside: bool = False
    size: tuple[int, int] | None = None
    samples: int | None = None
    fps: float = 24.0

    def key(self) -> tuple:
        return (str(Path(self.scene).resolve()), self.overrides, self.allow_outside, self.size, self.samples)

    def time(self, frame: int) -> float:
        return frame / self.fps


@dataclass
class Report:
    """What a render did."""

    rendered: list[int] = field(default_factory=list)
    skipped: list[int] = field(default_factory=list)
    size: tuple[int, int] = (0, 0)


class FrameRenderer:
    """One scene and one renderer, drawing frames of a job (one per process; GL is not shared)."""

    def __init__(self, job: FrameJob, scene=None):
        from ..render import Renderer
        from ..scene import load_scene
        self.job = job
        self.scene = scene if scene is not None else load_scene(job.scene, job.overrides,
                                                                allow_outside=job.allow_outside)
        w, h = job.size or self.scene.size
        self.size = (int(w), int(h))
        self.renderer = Renderer(w, h, self.scene.samples if job.samples is None else job.samples)
        self.lock = threading.Lock()  # one GL context per process: draw one frame at a time

    def render(self, frame: int) -> np.ndarray:
        from ..errors import SceneError
        from ..scene.scene import evaluation_error
        with self.lock:
            try:
                return self.renderer.render(self.scene, time=self.job.time(frame))
            except SceneError as exc:  # say the frame too, not only the time
                raise evaluation_error(self.scene, exc, self.job.time(frame), frame) from None

    def release(self) -> None:
        self.renderer.release()


def progress_bar(total: int, enabled: bool | None, desc: str = "render"):
    """A tqdm bar on stderr (frames/s and time left); ``enabled=None`` means only on a terminal."""
    show = sys.stderr.isatty() if enabled is None else bool(enabled)
    if not show:
        return _NoBar()
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is in the video extra
        return _NoBar()
    return tqdm(total=total, file=sys.stderr, unit="frame", desc=desc, dynamic_ncols=True, smoothing=0.1)


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        pass


def pending_frames(frames: Iterable[int], output: str | Path, resume: bool) -> tuple[list[int], list[int]]:
    """(frames to render, frames already complete) for an image sequence; resume tidies stale temporaries."""
    todo, done = [], []
    for k in frames:
        p = frame_path(output, k)
        if resume and is_complete(p):
            done.append(k)
            continue
        if resume:
            remove_stale_temporaries(p)
        todo.append(k)
    return todo, done


def render_frames(job: FrameJob, frames: FrameRange, output: str | Path, resume: bool = False,
                  progress: bool | None = None, on_frame: Callable[[int], None] | None = None,
                  scene=None) -> Report:
    """Render ``frames`` of ``job`` here, to an image sequence or a video file (``scene``: already loaded)."""
    check_fps(job.fps)
    kind = output_kind(output)
    report = Report()
    if kind == "sequence":
        todo, report.skipped = pending_frames(frames, output, resume)
    else:
        todo = list(frames)
    fr = FrameRenderer(job, scene)
    report.size = fr.size
    try:
        with progress_bar(len(todo), progress) as bar:
            if kind == "sequence":
                with SequenceWriter(output) as out:
                    for k in todo:
                        out.write(k, fr.render(k))
                        report.rendered.append(k)
                        bar.update(1)
                        if on_frame:
                            on_frame(k)
            else:
                with VideoWriter(output, job.fps) as out:
                    for k in todo:
                        out.append(fr.render(k))
                        report.rendered.append(k)
                        bar.update(1)
                        if on_frame:
                            on_frame(k)
    finally:
        fr.release()
    return report


__all__ = ["FrameJob", "FrameRenderer", "Report", "render_frames", "pending_frames", "progress_bar"]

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
from typing import TYPE_CHECKING, Any, Callable, Iterable, Iterator

if TYPE_CHECKING:
    from ..scene.scene import Scene

import numpy as np

from .clock import FrameRange, check_fps
from .video import SequenceWriter, VideoWriter, frame_path, is_complete, output_kind, remove_stale_temporaries


@dataclass(frozen=True)
class FrameJob:
    """What a film is: scene file, overrides, size, samples, fps (small and picklable, for workers)."""

    scene: str
    overrides: tuple[str, ...] = ()
    allow_outside: bool = False
    size: tuple[int, int] | None = None
    samples: int | None = None
    fps: float = 24.0

    def key(self) -> tuple:
        """What identifies the scene a worker builds (its renderers are kept per key)."""
        return (str(Path(self.scene).resolve()), self.overrides, self.allow_outside, self.size, self.samples)

    def time(self, frame: int) -> float:
        """Scene time of ``frame``: ``frame / fps``."""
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
        """Frame ``frame`` of the job as RGBA uint8 (H, W, 4)."""
        from ..errors import SceneError
        from ..scene.scene import evaluation_error
        with self.lock:
            try:
                return self.renderer.render(self.scene, time=self.job.time(frame))
            except SceneError as exc:  # say the frame too, not only the time
                raise evaluation_error(self.scene, exc, self.job.time(frame), frame) from None

    def release(self) -> None:
        """Free the renderer."""
        self.renderer.release()


def progress_bar(total: int, enabled: bool | None, desc: str = "render", unit: str = "frame", delay: float = 0.0):
    """A tqdm bar on stderr (frames/s and time left); ``enabled=None`` means only on a terminal.

    ``delay``: seconds before the bar appears, so that a job shorter than that shows none.
    """
    show = sys.stderr.isatty() if enabled is None else bool(enabled)
    if not show:
        return _NoBar()
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a core dependency
        return _NoBar()
    return tqdm(total=total, file=sys.stderr, unit=unit, desc=desc, dynamic_ncols=True, smoothing=0.1, delay=delay)


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass

    def close(self) -> None:
        pass

    def set_postfix_str(self, s: str = "", refresh: bool = True) -> None:
        pass

    @staticmethod
    def write(s: str, file=None) -> None:
        print(s, file=file)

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


def _python_job(scene: Any, fps: float | None, size: tuple[int, int] | None, samples: int | None) -> FrameJob:
    from ..scene.scene import Scene
    from ..errors import ParameterError
    if not isinstance(scene, Scene):
        raise ParameterError(f"expected a sintesis Scene (sintesis.load_scene(path) or Scene(...)), got "
                             f"{'None' if scene is None else type(scene).__name__}")
    if fps is None:
        anim = scene.extras.get("animation")
        fps = anim.fps if anim is not None and getattr(anim, "fps", None) else 24.0
    if size is not None:
        from ..render.renderer import check_size
        size = check_size(*size, what="size")
    return FrameJob(str(scene.source or "<python>"), (), False, size, samples, check_fps(fps))


def render_animation(scene: "Scene", output: str | Path, frames: "int | range | str | FrameRange | None" = None, fps: float | None = None,
                     size: tuple[int, int] | None = None, samples: int | None = None,
                     progress: bool | None = None, resume: bool = False) -> Report:
    """Render an animation of ``scene`` to a video (MP4, WebM, GIF) or an image sequence, as ``sintesis render --frames``.

    Parameters
    ----------
    scene : a :class:`~sintesis.scene.Scene` (``sintesis.load_scene(path)`` or one built in Python).
    output : ``"out.mp4"``, ``"out.webm"``, ``"out.gif"`` (the ``video`` extra) or an image sequence
        ``"frames/%04d.png"``. A video appears only when complete (written under a temporary name).
    frames : a frame count (``48``: frames 0…47), a ``range``, ``"a:b[:step]"`` or a
        :class:`~sintesis.animation.FrameRange`; None is one second of frames.
    fps : frames per second; frame ``k`` is drawn at time ``k / fps``. Default: the scene's
        ``[animation] fps``, else 24.
    size : (width, height); default the scene's ``size``.
    samples : multisample count; default the scene's.
    progress : the CLI's progress bar on stderr (frames/s, time left): None shows it on a terminal only.
    resume : for an image sequence, keep frames already complete.

    Returns
    -------
    Report
        ``rendered`` (frame numbers), ``skipped`` and ``size``.
    """
    from .clock import as_frame_range
    job = _python_job(scene, fps, size, samples)
    rng = as_frame_range(round(job.fps) if frames is None else frames)
    return render_frames(job, rng, output, resume=resume, progress=progress, scene=scene)


def animation_frames(scene: "Scene", frames: "int | range | str | FrameRange | None" = None, fps: float | None = None, size: tuple[int, int] | None = None,
                     samples: int | None = None, progress: bool | None = False) -> Iterator[np.ndarray]:
    """The images of an animation of ``scene``, one RGBA uint8 (H, W, 4) array per frame, in order.

    The same frames and times as :func:`render_animation` (frame ``k`` at ``k / fps``), kept in memory:
    for a notebook (:func:`sintesis.notebook.show_video`) or your own writer. One renderer draws them
    all, in the calling thread, and is released when the iteration ends.
    """
    from .clock import as_frame_range
    job = _python_job(scene, fps, size, samples)
    rng = as_frame_range(round(job.fps) if frames is None else frames)
    fr = FrameRenderer(job, scene)
    try:
        with progress_bar(len(rng), progress) as bar:
            for k in rng:
                image = fr.render(k)
                bar.update(1)
                yield image
    finally:
        fr.release()


__all__ = ["FrameJob", "FrameRenderer", "Report", "render_frames", "render_animation", "animation_frames",
           "pending_frames", "progress_bar"]

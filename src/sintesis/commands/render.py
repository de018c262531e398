"""``sintesis render``: a scene file to an image, or a frame range to a video or an image sequence.

One image::

    sintesis render scene.toml -o out.png [--time 2.5]

A film (frame k at time k / fps, never the wall clock)::

    sintesis render scene.toml --frames 0:240 --fps 24 -o film.mp4          # .webm, .mkv, .mov, .gif too
    sintesis render scene.toml --frames 0:240 -o frames/%04d.png --resume   # skips complete frames
    sintesis render scene.toml --frames 0:2400 -o frames/%04d.png --workers 4 [--scheduler tcp://HOST:8786]

Live preview for an editor that shows a PNG (see ``WATCH_HELP``)::

    sintesis render scene.toml -o preview.png --watch

``SINTESIS_WATCH_MAX_RENDERS=N`` ends the watch after N renders (errors count), for tests and scripts.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ._args import finite, size

WATCH_HELP = """\
--watch: render once, then watch the scene file and every file it reads (its
base scenes, meshes, images, cube-map folders, GLSL files and their
#includes) and render again after each save, printing one line per render:

  rendered OUT (W×H) in N ms
  error: MESSAGE              (one line per error line; a shader names file:line)

OUT is replaced only by a complete new image, so after an error the last good
image stays. Changes are polled four times a second and rendered once they
have settled, so an editor's two-step or atomic save gives one render. Ctrl-C
ends the watch after the current render, with exit status 0. --watch is for
one still image: not with --frames.
"""


def add_parser(sub) -> None:
    from ._args import with_examples
    p = sub.add_parser("render", help="render a scene file to PNG (or .jpg, .rgb), or frames to a video / sequence",
                       **with_examples(WATCH_HELP,
                                       "sintesis render crane.toml -o crane.png --set crane.turn=30",
                                       "sintesis render model.obj -o model.png     # a mesh file: default light and camera",
                                       "sintesis render anim_crane.toml --frames 0:96 --fps 24 -o crane.mp4"))
    p.add_argument("scene", type=Path, help="scene file (TOML), or a mesh file (OBJ, STL, PLY, OFF, glTF, …) for a "
                                            "quick look: a default light, material and a camera that frames it")
    p.add_argument("-o", "--output", type=Path, required=True,
                   help="output image file; with --frames a video (.mp4 .webm .mkv .mov .avi .gif) "
                        "or an image sequence such as frames/%%04d.png")
    p.add_argument("--size", type=size, help="WIDTHxHEIGHT (default: the scene's [render] size)")
    p.add_argument("--samples", type=int, help="multisample count (default: the scene's)")
    p.add_argument("--time", type=finite, default=0.0, help="scene time in seconds of a single image (default 0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a scene parameter or key (repeatable), e.g. --set crane.turn=30")
    p.add_argument("--allow-outside", action="store_true",
                   help="let the scene refer to files outside its folder")
    p.add_argument("--watch", action="store_true",
                   help="render again whenever the scene or a file it reads is saved (see below)")
    a = p.add_argument_group("animation (chapter 12)")
    a.add_argument("--frames", metavar="A:B[:STEP]",
                   help="render frames A … B−1 (every STEP-th) at times k / fps")
    a.add_argument("--fps", type=float, help="frames per second (default: the scene's [animation] fps, else 24)")
    a.add_argument("--resume", action="store_true",
                   help="image sequences: skip frames whose files are already complete")
    a.add_argument("--workers", type=int, metavar="N",
                   help="spread the frames over N worker processes on this machine (dask LocalCluster)")
    a.add_argument("--scheduler", metavar="ADDRESS",
                   help="send the frames to a running dask cluster, e.g. tcp://HOST:8786 (its workers need not "
                        "see this machine's files: the scene's files go to them, the frames come back)")
    a.add_argument("--progress", action="store_true",
                   help="show the progress bar even when stderr is not a terminal")
    p.set_defaults(func=run)


def note(command: str, line: str | None) -> None:
    """A note for the user (not an error): one line on stderr, ``sintesis COMMAND: note: …``."""
    if line:
        print(f"sintesis {command}: note: {line}", file=sys.stderr, flush=True)


def _probe_samples(requested: int | None) -> str | None:
    """What a render target of ``requested`` samples gets from this machine's driver, as a note (or None)."""
    if requested is None or requested <= 1:
        return None
    from ..errors import SintesisError
    from ..gl.context import get_context
    from ..gl.target import RenderTarget
    try:
        with RenderTarget(get_context(), 1, 1, samples=requested) as probe:
            return probe.samples_note
    except SintesisError:
        return None  # the render itself will say what is wrong


def _single(args) -> int:
    import gc
    from ..images import write_image
    from ..render import Renderer
    from ..scene.mesh_scene import load_any
    scene = load_any(args.scene, args.set, allow_outside=args.allow_outside)
    # One frame and the process ends: the scene's objects live till then, so the cycle collector need not
    # walk them again (10⁵ objects: seconds of full collections during the first frame; benchmark W8).
    gc.freeze()
    w, h = args.size or scene.size
    with Renderer(w, h, scene.samples if args.samples is None else args.samples) as r:
        note("render", r.target.samples_note)  # fewer samples than asked: said, and the render goes on
        image = r.render(scene, time=args.time)
    write_image(args.output, image)
    print(f"{args.output} ({w}x{h})")
    return 0


def _render_once(args, watcher) -> None:
    """Load, render and write once for ``--watch``, print the outcome, and tell ``watcher`` what to watch.

    Nothing a file can contain ends the watch: every failure is printed as ``error:`` lines.
    """
    import time
    from ..images import write_image
    from ..render import render_scene
    from ..scene.mesh_scene import load_any
    from ..watch import watched_files
    t0 = time.perf_counter()
    scene_file = args.scene.resolve()
    try:
        scene = load_any(args.scene, args.set, allow_outside=args.allow_outside)
    except Exception as exc:  # reported, and the watch goes on
        # What the broken scene would read is unknown: keep watching what it read before, and its
        # folder, so that adding a missing file (not only editing a known one) renders again.
        watcher.watch([scene_file, *watcher.paths, scene_file.parent])
        _print_error(exc)
        return
    watcher.watch(watched_files([scene_file, *scene.files]))  # now: an edit while rendering is seen next
    try:
        w, h = args.size or scene.size
        image = render_scene(scene, w, h, samples=args.samples, time=args.time)
        write_image(args.output, image)  # a temporary file renamed onto OUT: the last good image stays
    except Exception as exc:
        _print_error(exc)
        return
    ms = (time.perf_counter() - t0) * 1000.0
    print(f"rendered {args.output} ({w}×{h}) in {ms:.0f} ms", flush=True)


def _print_error(exc: Exception) -> None:
    from ..watch import error_lines
    for line in error_lines(exc):
        print(f"error: {line}", flush=True)


def _watch(args) -> int:
    """``--watch``: render, wait for a change, render again; Ctrl-C ends it after the current render."""
    import signal
    from ..watch import Watcher, max_renders, wait_for_change
    limit = max_renders()
    watcher = Watcher([args.scene.resolve()])
    state = {"rendering": False, "stop": False}

    def interrupt(signum, frame):
        if state["rendering"] and not state["stop"]:
            state["stop"] = True  # let this render finish; a second Ctrl-C stops at once
            return
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGINT, interrupt)
    except ValueError:  # not the main thread (an embedding program): Ctrl-C stays theirs
        previous = None
    renders = 0
    try:
        while True:
            state["rendering"] = True
            watcher.mark()  # an edit made while this render runs is a change afterwards
            _render_once(args, watcher)
            state["rendering"] = False
            renders += 1
            if state["stop"] or (limit is not None and renders >= limit):
                break
            wait_for_change(watcher)
    except KeyboardInterrupt as exc:
        from ..errors import Interrupted
        if isinstance(exc, Interrupted):
            raise  # SIGTERM ends the watch as it ends any command: "interrupted", status 143

    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
    return 0


def _check_image_suffix(path: Path) -> None:
    """Refuse, before the watch starts, an output no render could write (it would fail on every save)."""
    from ..errors import ParameterError
    from ..images import _FORMATS
    suffix = path.suffix.lower()
    if suffix == ".rgb" or suffix in _FORMATS:
        return
    from PIL import Image
    if suffix not in Image.registered_extensions():
        raise ParameterError(f"{path}: unknown image format {suffix or '(no suffix)'!r} "
                             "(use .png, .jpg, .bmp, .tif or .rgb)")


def _check_output(args) -> None:
    """Refuse, before the scene is read, an -o no file can be written to (a folder, /proc, read-only…)."""
    from .._atomic import check_output
    out = args.output
    if args.frames is not None and "%" in str(out):
        from ..animation.video import check_pattern, frame_path
        out = frame_path(check_pattern(out), 0)
    check_output(out)


def run(args) -> int:
    from ..errors import ParameterError
    _check_output(args)
    if args.watch:
        if args.frames is not None:
            raise ParameterError("--watch renders one still image; it cannot be used with --frames")
        from ..animation.video import VIDEO_SUFFIXES
        if args.output.suffix.lower() in VIDEO_SUFFIXES:
            raise ParameterError(f"--watch renders one still image, not a video ({args.output})")
        _check_image_suffix(args.output)
        from ..watch import max_renders
        max_renders()  # a bad SINTESIS_WATCH_MAX_RENDERS fails before the first render
        return _watch(args)
    if args.frames is None:
        for flag, given in (("--fps", args.fps is not None), ("--resume", args.resume),
                            ("--workers", args.workers is not None), ("--scheduler", args.scheduler is not None)):
            if given:
                raise ParameterError(f"{flag} needs --frames A:B")
        from ..animation.video import VIDEO_SUFFIXES
        if args.output.suffix.lower() in VIDEO_SUFFIXES:
            raise ParameterError(f"{args.output}: a video needs --frames A:B (and --fps)")
        return _single(args)

    from ..scene.mesh_scene import is_mesh_file
    if is_mesh_file(args.scene):
        raise ParameterError(f"{args.scene}: a mesh file renders one image; for --frames write a scene file "
                             f"that loads it (mesh = \"{args.scene.name}\")")
    from ..animation.clock import FrameRange, check_fps
    from ..animation.frames import FrameJob, render_frames
    from ..animation.video import output_kind
    frames = FrameRange.parse(args.frames)
    if args.fps is not None:
        check_fps(args.fps)
    kind = output_kind(args.output)
    if args.time != 0.0:
        raise ParameterError("--time is for a single image; with --frames frame k is drawn at time k / fps")
    if args.resume and kind != "sequence":
        raise ParameterError(f"--resume needs an image sequence such as frames/%04d.png, not {args.output}")
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers must be ≥ 1, got {args.workers}")
    if args.samples is not None and args.samples < 0:
        raise ParameterError(f"--samples must be ≥ 0, got {args.samples}")
    from ..scene import load_scene
    scene = load_scene(args.scene, args.set, allow_outside=args.allow_outside)  # bad input fails here, once
    anim = scene.extras.get("animation")
    fps = args.fps if args.fps is not None else (anim.fps if anim is not None and anim.fps else 24.0)
    job = FrameJob(str(args.scene), tuple(args.set), args.allow_outside, args.size, args.samples, float(fps))
    progress = True if args.progress else None
    if args.scheduler is None:  # frames drawn on this machine: its driver decides the samples they get
        note("render", _probe_samples(scene.samples if args.samples is None else args.samples))
    if args.workers is not None or args.scheduler is not None:
        from ..animation.distributed import render_distributed
        report = render_distributed(job, frames, args.output, workers=args.workers, scheduler=args.scheduler,
                                    resume=args.resume, progress=progress, scene=scene)
    else:
        report = render_frames(job, frames, args.output, resume=args.resume, progress=progress, scene=scene)
    w, h = report.size
    skipped = f", {len(report.skipped)} already there" if report.skipped else ""
    print(f"{args.output}: {len(report.rendered)} frames rendered{skipped} ({w}x{h}, {fps:g} fps)")
    return 0

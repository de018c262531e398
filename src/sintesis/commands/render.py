"""``sintesis render``: a scene file to an image, or a frame range to a video or an image sequence.

One image::

    sintesis render scene.toml -o out.png [--time 2.5]

A film (frame k at time k / fps, never the wall clock)::

    sintesis render scene.toml --frames 0:240 --fps 24 -o film.mp4          # .webm, .mkv, .mov, .gif too
    sintesis render scene.toml --frames 0:240 -o frames/%04d.png --resume   # skips complete frames
    sintesis render scene.toml --frames 0:2400 -o frames/%04d.png --workers 4 [--scheduler tcp://HOST:8786]
"""

from __future__ import annotations

from pathlib import Path

from ._args import size


def add_parser(sub) -> None:
    p = sub.add_parser("render", help="render a scene file to PNG (or .jpg, .rgb), or frames to a video / sequence")
    p.add_argument("scene", type=Path, help="scene file (TOML)")
    p.add_argument("-o", "--output", type=Path, required=True,
                   help="output image file; with --frames a video (.mp4 .webm .mkv .mov .avi .gif) "
                        "or an image sequence such as frames/%%04d.png")
    p.add_argument("--size", type=size, help="WIDTHxHEIGHT (default: the scene's [render] size)")
    p.add_argument("--samples", type=int, help="multisample count (default: the scene's)")
    p.add_argument("--time", type=float, default=0.0, help="scene time in seconds of a single image (default 0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a scene parameter or key (repeatable), e.g. --set crane.turn=30")
    p.add_argument("--allow-outside", action="store_true",
                   help="let the scene refer to files outside its folder")
    a = p.add_argument_group("animation (chapter 12)")
    a.add_argument("--frames", metavar="A:B[:STEP]",
                   help="render frames A … B−1 (every STEP-th) at times k / fps")
    a.add_argument("--fps", type=float, help="frames per second (default: the scene's [animation] fps, else 24)")
    a.add_argument("--resume", action="store_true",
                   help="image sequences: skip frames whose files are already complete")
    a.add_argument("--workers", type=int, metavar="N",
                   help="spread the frames over N worker processes on this machine (dask LocalCluster)")
    a.add_argument("--scheduler", metavar="ADDRESS",
                   help="send the frames to a running dask cluster, e.g. tcp://HOST:8786")
    a.add_argument("--progress", action="store_true",
                   help="show the progress bar even when stderr is not a terminal")
    p.set_defaults(func=run)


def _single(args) -> int:
    from ..images import write_image
    from ..render import render_scene
    from ..scene import load_scene
    scene = load_scene(args.scene, args.set, allow_outside=args.allow_outside)
    w, h = args.size or scene.size
    image = render_scene(scene, w, h, samples=args.samples, time=args.time)
    write_image(args.output, image)
    print(f"{args.output} ({w}x{h})")
    return 0


def run(args) -> int:
    from ..errors import ParameterError
    if args.frames is None:
        for flag, given in (("--fps", args.fps is not None), ("--resume", args.resume),
                            ("--workers", args.workers is not None), ("--scheduler", args.scheduler)):
            if given:
                raise ParameterError(f"{flag} needs --frames A:B")
        from ..animation.video import VIDEO_SUFFIXES
        if args.output.suffix.lower() in VIDEO_SUFFIXES:
            raise ParameterError(f"{args.output}: a video needs --frames A:B (and --fps)")
        return _single(args)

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
    if args.workers is not None or args.scheduler:
        from ..animation.distributed import render_distributed
        report = render_distributed(job, frames, args.output, workers=args.workers, scheduler=args.scheduler,
                                    resume=args.resume, progress=progress)
    else:
        report = render_frames(job, frames, args.output, resume=args.resume, progress=progress, scene=scene)
    w, h = report.size
    skipped = f", {len(report.skipped)} already there" if report.skipped else ""
    print(f"{args.output}: {len(report.rendered)} frames rendered{skipped} ({w}x{h}, {fps:g} fps)")
    return 0

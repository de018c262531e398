"""``sintesis render``: a scene file to an image."""

from __future__ import annotations

from pathlib import Path

from ._args import size


def add_parser(sub) -> None:
    p = sub.add_parser("render", help="render a scene file to PNG (or .jpg, .rgb)")
    p.add_argument("scene", type=Path, help="scene file (TOML)")
    p.add_argument("-o", "--output", type=Path, required=True, help="output image file")
    p.add_argument("--size", type=size, help="WIDTHxHEIGHT (default: the scene's [render] size)")
    p.add_argument("--samples", type=int, help="multisample count (default: the scene's)")
    p.add_argument("--time", type=float, default=0.0, help="scene time in seconds (default 0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a scene parameter or key (repeatable), e.g. --set crane.turn=30")
    p.add_argument("--allow-outside", action="store_true",
                   help="let the scene refer to files outside its folder")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..images import write_image
    from ..render import render_scene
    from ..scene import load_scene
    scene = load_scene(args.scene, args.set, allow_outside=args.allow_outside)
    w, h = args.size or scene.size
    image = render_scene(scene, w, h, samples=args.samples, time=args.time)
    write_image(args.output, image)
    print(f"{args.output} ({w}x{h})")
    return 0

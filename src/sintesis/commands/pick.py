"""``sintesis pick``: the name of the object under a pixel of the rendered scene (section 10.3)."""

from __future__ import annotations

from pathlib import Path

from ._args import finite, size


def add_parser(sub) -> None:
    from ._args import examples
    p = sub.add_parser("pick", help="print the name of the object under pixel X Y (origin top-left); "
                                    "exit 1 when there is none",
                       **examples("sintesis pick picking.toml 400 300",
                                  "sintesis pick crane.toml 120 80 --size 320x240 --details"))
    p.add_argument("scene", type=Path, help="scene file (TOML)")
    p.add_argument("x", type=float, help="column, 0 at the left")
    p.add_argument("y", type=float, help="row, 0 at the top")
    p.add_argument("--size", type=size, help="image WIDTHxHEIGHT (default: the scene's [render] size)")
    p.add_argument("--time", type=finite, default=0.0, help="scene time in seconds (default 0)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a scene parameter or key (repeatable)")
    p.add_argument("--allow-outside", action="store_true", help="let the scene refer to files outside its folder")
    p.add_argument("--details", action="store_true",
                   help="also print the triangle, instance, depth and world position")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..errors import ParameterError
    from ..render.picking import pick
    from ..scene import load_scene
    scene = load_scene(args.scene, args.set, allow_outside=args.allow_outside)
    w, h = args.size or scene.size
    if not (0 <= args.x < w and 0 <= args.y < h):
        raise ParameterError(f"pixel ({args.x:g}, {args.y:g}) is outside the {w}x{h} image "
                             f"(x in 0..{w - 1}, y in 0..{h - 1})")
    hit = pick(scene, args.x, args.y, w, h, time=args.time)
    if hit is None:
        return 1
    if args.details:
        x, y, z = hit.world
        print(f"{hit.name}\ttriangle={hit.primitive}\tinstance={hit.instance}\tdepth={hit.depth:.6f}\t"
              f"world=({x:.4f}, {y:.4f}, {z:.4f})")
    else:
        print(hit.name)
    return 0

"""``sintesis view``: a scene file in an interactive window (chapter 10)."""

from __future__ import annotations

from pathlib import Path

from ._args import size


def add_parser(sub) -> None:
    from ._args import examples
    p = sub.add_parser("view", help="open a scene file in an interactive window (F1 in the window lists the keys); "
                                    "it reloads when the scene or a file it reads is saved",
                       **examples("sintesis view crane.toml",
                                  "sintesis view model.obj                 # a mesh file: default light and camera",
                                  "sintesis view crane.toml --set crane.turn=90 --size 1024x768"))
    p.add_argument("scene", type=Path, help="scene file (TOML), or a mesh file (OBJ, STL, PLY, OFF, glTF, …) for a "
                                            "quick look: a default light, material and a camera that frames it")
    p.add_argument("--size", type=size, help="window WIDTHxHEIGHT (default: the scene's [render] size)")
    p.add_argument("--samples", type=int, help="multisample count (default: the scene's)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a scene parameter or key (repeatable), e.g. --set crane.turn=30")
    p.add_argument("--allow-outside", action="store_true",
                   help="let the scene refer to files outside its folder")
    p.add_argument("--screenshot", type=Path, default=Path("sintesis-view.png"),
                   help="where F12 saves the window's image (default sintesis-view.png)")
    p.add_argument("--max-seconds", type=float, help="close the window after this many seconds (for scripts)")
    p.set_defaults(func=run)


def run(args) -> int:
    import sys
    from ..app.viewer import Viewer
    from ..app.window import Window
    from ..errors import ParameterError
    from ..scene.mesh_scene import load_any

    def load():
        return load_any(args.scene, args.set, allow_outside=args.allow_outside)

    def err(line: str) -> None:
        print(f"sintesis view: error: {line}", file=sys.stderr, flush=True)

    scene = load()
    w, h = args.size or scene.size
    samples = scene.samples if args.samples is None else args.samples
    if samples < 0:
        raise ParameterError(f"--samples must be ≥ 0, got {samples}")
    # Live reload: the scene's files are watched; a save loads it again the same way (same --set,
    # --allow-outside), keeping the camera; an error is shown in the window while the last good scene stays.
    viewer = Viewer(scene, w, h, screenshot=args.screenshot, loader=load, err=err)  # checks keys and menu first
    window = Window(viewer, samples=samples)
    if window.renderer is not None:
        from .render import note
        note("view", window.renderer.target.samples_note)  # fewer samples than asked: said, the window opens
    print(f"viewing {args.scene} ({w}x{h}); F1 for keys, Esc to quit", flush=True)
    return window.run(max_seconds=args.max_seconds)

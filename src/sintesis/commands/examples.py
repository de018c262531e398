"""``sintesis examples DIR``: a copy of the example scenes, meshes, textures, images and notebooks to work in.

The examples ship with the package (``sintesis/examples/`` in the wheel, ``examples/`` in a checkout,
see :func:`sintesis.gallery.examples_dir`), so a ``pip install sintesis`` has them too. Files already in
DIR are left alone unless ``--force``; the command says what to run next.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from ._args import examples

FOLDERS = ("scenes", "textures", "images", "notebooks")  # what is copied, from the shipped examples


def add_parser(sub) -> None:
    p = sub.add_parser("examples", help="copy the example scenes, meshes, textures, images and notebooks into DIR",
                       description="Copy the examples that ship with sintesis into DIR (created if needed), "
                                   "to render, view and edit them: the scenes of every chapter with their "
                                   "meshes and shaders, textures, test images and the notebooks.",
                       **examples("sintesis examples sintesis-examples",
                                  "cd sintesis-examples/scenes && sintesis render crane.toml -o crane.png",
                                  "sintesis examples . --force        # copy again over changed files"))
    p.add_argument("dir", type=Path, metavar="DIR", help="where to put the examples (created if needed)")
    p.add_argument("--force", action="store_true", help="overwrite files of DIR that have the same names")
    p.set_defaults(func=run)


def shipped_files() -> list[tuple[Path, Path]]:
    """(source, path relative to DIR) of every example file that is copied."""
    from ..gallery import examples_dir
    root = examples_dir()
    out = []
    for folder in FOLDERS:
        for f in sorted((root / folder).rglob("*")):
            if f.is_file() and "__pycache__" not in f.parts and f.suffix not in (".pyc",) and \
                    ".ipynb_checkpoints" not in f.parts:
                out.append((f, f.relative_to(root)))
    return out


def run(args) -> int:
    from ..errors import ParameterError
    files = shipped_files()
    dest: Path = args.dir
    if dest.exists() and not dest.is_dir():
        raise ParameterError(f"{dest}: exists and is not a folder")
    clashes = [rel for _, rel in files if (dest / rel).exists()]
    if clashes and not args.force:
        raise ParameterError(f"{dest}: {len(clashes)} of the example files are already there (such as "
                             f"{clashes[0].as_posix()}); use --force to overwrite them, or choose another DIR")
    for src, rel in files:
        target = dest / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, target)
    folders = ", ".join(f"{f}/" for f in FOLDERS if (dest / f).is_dir())
    print(f"copied {len(files)} example files into {dest} ({folders})")
    print("next:")
    print(f"  cd {dest / 'scenes'}")
    print("  sintesis render crane.toml -o crane.png --set crane.turn=60")
    print("  sintesis view crane.toml                 # a window: F1 lists the keys")
    print("  sintesis render meshes/closed_cube.obj -o cube.png")
    print("  jupyter lab ../notebooks                 # the notebooks (pip install jupyterlab)")
    return 0

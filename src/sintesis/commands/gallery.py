"""``sintesis gallery``: every gallery entry to PNG, with an index.html.

Readable by default: each entry drawn again at the whole scale that makes it at least twice its small
size, 512 pixels on its long side and 256 on its short one, with 4× MSAA (``sintesis.gallery.readable``);
``--small`` writes the small images the image tests compare.
"""

from __future__ import annotations

import fnmatch
import html
import sys
import time
from pathlib import Path


def add_parser(sub) -> None:
    from ._args import examples
    p = sub.add_parser("gallery", help="render every figure, listing and exercise to PNG + index.html",
                       **examples("sintesis gallery -o gallery/        # then open gallery/index.html",
                                  "sintesis gallery --list",
                                  "sintesis gallery --only 'figure-5.*' -o gallery/"))
    p.add_argument("-o", "--output", type=Path, default=Path("gallery"), help="output folder (default gallery/)")
    p.add_argument("--only", default="*", help="glob of entry ids to render (default all)")
    p.add_argument("--list", action="store_true", help="list the entries and exit")
    p.add_argument("--small", action="store_true",
                   help="the small images the image tests compare (default: readable, at least 512 pixels on the "
                        "long side, with MSAA)")
    p.add_argument("--samples", type=int, default=4,
                   help="MSAA samples of the readable images (default 4; fewer where the driver gives fewer)")
    p.set_defaults(func=run)


def run(args) -> int:
    from .._atomic import atomic_path
    from ..errors import ParameterError, SintesisError
    from ..gallery import entries
    from ..images import write_image
    chosen = [e for e in entries() if fnmatch.fnmatch(e.id, args.only)]
    if args.list:
        for e in chosen:
            print(f"{e.id:<28} ch{e.chapter:<3} {', '.join(e.spec):<16} {e.title}")
        return 0
    if not chosen:
        raise SintesisError(f"no gallery entry matches {args.only!r}")
    if args.samples < 0:
        raise ParameterError(f"--samples must be ≥ 0, got {args.samples}")
    out = args.output
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # a file there, /proc, a read-only place: one line
        from .._atomic import cause
        from ..errors import OutputError
        raise OutputError(f"{out}: cannot make the gallery folder: {cause(exc)}") from None
    from ._progress import bar
    rows, failed = [], 0
    t0 = time.perf_counter()
    with bar(len(chosen), "gallery", unit="entry") as progress:  # k/N entries on a terminal
        for e in chosen:
            t = time.perf_counter()
            try:
                img = e.render() if args.small else e.render_readable(args.samples)
            except SintesisError as exc:
                failed += 1
                progress.write(f"{e.id}: FAILED: {exc}", file=sys.stderr)
                progress.update(1)
                continue
            write_image(out / f"{e.id}.png", img)
            rows.append(e)
            progress.write(f"{e.id:<28} {img.shape[1]}x{img.shape[0]}  {time.perf_counter() - t:5.2f} s",
                           file=sys.stdout)
            progress.update(1)
    with atomic_path(out / "index.html") as tmp:
        tmp.write_text(_index(rows, args.small), encoding="utf-8")
    print(f"{len(rows)} entries in {time.perf_counter() - t0:.1f} s → {out}/index.html")
    return 1 if failed else 0


def _index(entries, small: bool = False) -> str:
    cells = []
    chapter = None
    for e in entries:
        if e.chapter != chapter:
            chapter = e.chapter
            cells.append(f"<h2>Chapter {chapter}</h2>")
        cells.append(f'<figure><img src="{html.escape(e.id)}.png" alt="{html.escape(e.title)}">'
                     f"<figcaption><b>{html.escape(e.id)}</b> — {html.escape(e.title)}"
                     f"<br><small>{html.escape(', '.join(e.spec))}</small></figcaption></figure>")
    # Small images are shown enlarged pixel by pixel; readable ones at their size, or narrower to fit.
    figure = "max-width:540px" if small else "max-width:min(100%,1200px)"
    img = "image-rendering:pixelated" if small else "max-width:100%;height:auto"
    return ("<!doctype html><meta charset='utf-8'><title>sintesis gallery</title>"
            "<style>body{font-family:sans-serif;margin:2em}figure{display:inline-block;margin:1em;"
            f"vertical-align:top;{figure}}}img{{{img};border:1px solid #ccc}}</style>"
            "<h1>sintesis gallery</h1>" + "\n".join(cells))

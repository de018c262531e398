"""Live reload: which files a scene depends on, and a poller that says when they changed.

A :class:`Watcher` polls each file's modification time, size and inode (no
file-system events, no thread): the viewer polls from a timer, ``sintesis
render --watch`` from a loop with a sleep. A change is reported only once
the files have looked the same on two polls in a row, so an editor that
saves in two steps (or writes a temporary file and renames it) causes one
reload of the complete file, not one of a half-written one. A file that is
missing is a state like any other: it never raises, and a file that comes
back is a change.
"""

from __future__ import annotations

import os
import time as _time
from pathlib import Path
from typing import Callable, Iterable

from .errors import ParameterError, SintesisError
from .glsl import SHADER_DIR, preprocess

POLL_SECONDS = 0.25  # four polls a second: a save shows within about half a second
GLSL_SUFFIXES = {".glsl", ".vert", ".frag", ".geom", ".tesc", ".tese", ".comp", ".vs", ".fs", ".gs"}

Stamp = tuple | None  # what a file looks like on one poll; None: missing


def stamp(path: Path) -> Stamp:
    """(mtime_ns, size, inode) of a file; for a folder, those of the files in it; None if it is missing."""
    try:
        st = path.stat()
        if not path.is_dir():
            return (st.st_mtime_ns, st.st_size, st.st_ino)
        entries = []
        for child in sorted(path.iterdir()):
            try:
                cs = child.stat()
            except OSError:
                continue  # vanished between the listing and the stat: the next poll sees it
            if not child.is_dir():
                entries.append((child.name, cs.st_mtime_ns, cs.st_size, cs.st_ino))
        return ("dir", tuple(entries))
    except OSError:
        return None


def glsl_files(path: Path) -> list[Path]:
    """A GLSL file and the files it ``#include``\\ s (just the file when it cannot be read or resolved)."""
    try:
        return [Path(p) for p in preprocess(path, search=[path.parent, SHADER_DIR]).files]
    except (SintesisError, OSError, ValueError):
        return [path]  # a broken include is reported by the load; its fix changes this file anyway


def watched_files(files: Iterable[Path]) -> list[Path]:
    """The files to watch for a scene's ``files``: each one, and the includes of its GLSL files."""
    out: dict[Path, None] = {}
    for f in files:
        f = Path(f)
        if f.suffix.lower() in GLSL_SUFFIXES:
            out.update(dict.fromkeys(glsl_files(f)))
        out[f] = None
    return list(out)


class Watcher:
    """Polls a set of files and reports changes once they have settled.

    Use it as a loop does: :meth:`mark` just before reading the files, then
    :meth:`watch` the files the read found, as soon as it is known (before
    rendering). A path watched before keeps the state it had at :meth:`mark`
    (or, without a mark since, the state last accepted), so an edit made while
    the scene was loading and rendering is still a change afterwards; a new
    path starts from what it looks like when :meth:`watch` is called.
    """

    def __init__(self, paths: Iterable[Path] = ()):
        self._known: dict[Path, Stamp] = {}   # the state last accepted (rendered)
        self._pending: dict[Path, Stamp] | None = None  # a change seen once, waiting to settle
        self._marked: dict[Path, Stamp] = {}
        self.watch(paths)

    @property
    def paths(self) -> list[Path]:
        """The files watched now."""
        return list(self._known)

    def mark(self) -> None:
        """Remember what the watched files look like now (call it just before reading them)."""
        self._marked = {p: stamp(p) for p in self._known}

    def watch(self, paths: Iterable[Path]) -> None:
        """Watch ``paths`` from now on (one seen before keeps its state at :meth:`mark`, or its last accepted one)."""
        paths = list(dict.fromkeys(Path(p) for p in paths))
        known = {**self._known, **self._marked}
        self._known = {p: known[p] if p in known else stamp(p) for p in paths}
        self._marked = {}
        self._pending = None

    def poll(self) -> list[Path]:
        """The files that changed and have settled since the last report (empty: nothing to do)."""
        now = {p: stamp(p) for p in self._known}
        if now == self._known:
            self._pending = None
            return []
        if now != self._pending:
            self._pending = now  # changed, or still changing: wait one more poll
            return []
        changed = [p for p in now if now[p] != self._known[p]]
        self._known, self._pending = now, None
        return changed


def wait_for_change(watcher: Watcher, interval: float = POLL_SECONDS,
                    sleep: Callable[[float], None] = _time.sleep) -> list[Path]:
    """Poll until something changed; return what did."""
    while True:
        sleep(interval)
        changed = watcher.poll()
        if changed:
            return changed


def error_lines(exc: BaseException) -> list[str]:
    """What to show for a failed reload: the error's lines (a shader error has one ``file:line: message``
    line per error). An error sintesis did not raise on purpose is named by its type, on one line."""
    if isinstance(exc, SintesisError):
        text = str(exc)
    elif isinstance(exc, OSError) and exc.strerror:
        text = f"{exc.filename}: {exc.strerror}" if exc.filename else exc.strerror
    else:
        text = f"{type(exc).__name__}: {' '.join(str(exc).split())}".rstrip(": ")
    lines = [line.rstrip() for line in text.splitlines() if line.strip()]
    return lines or [type(exc).__name__]


def max_renders() -> int | None:
    """``SINTESIS_WATCH_MAX_RENDERS``: stop watching after this many renders (tests, scripts); None: never."""
    v = os.environ.get("SINTESIS_WATCH_MAX_RENDERS", "").strip()
    if not v:
        return None
    try:
        n = int(v)
    except ValueError:
        raise ParameterError(f"SINTESIS_WATCH_MAX_RENDERS must be a whole number, got {v!r}") from None
    return n if n > 0 else None

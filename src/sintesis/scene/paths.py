"""File references of a scene file resolved to paths, safely.

A scene names meshes, images, GLSL files and base scenes relative to its own
folder. :func:`resolve_reference` turns such a name into an absolute path and
refuses, with one :class:`~sintesis.errors.SceneError` line, every name the
operating system would choke on later: a NUL byte, a file name longer than
the file system allows (``NAME_MAX``, 255 bytes on Linux) or a path longer
than ``PATH_MAX``, a symbolic link loop (``loop.obj → loop.obj``, or
``a.toml → b.toml → a.toml``), and — unless ``allow_outside`` — a path
outside the scene's folder.
"""

from __future__ import annotations

import errno
import os
from pathlib import Path

from ..errors import SceneError

NAME_MAX = 255  # bytes of one path component (Linux, macOS, Windows NTFS)
PATH_MAX = 4096  # bytes of a whole path (Linux)


def check_name(ref: str, what: str = "") -> None:
    """Refuse a NUL byte, an over-long component or an over-long path in ``ref`` (one line)."""
    where = f"{what}: " if what else ""
    if "\x00" in ref:
        raise SceneError(f"{where}{ref!r}: a file name may not contain a NUL byte")
    name_max, path_max = NAME_MAX, PATH_MAX
    encoded = os.fsencode(ref) if isinstance(ref, str) else bytes(ref)
    if len(encoded) > path_max:
        raise SceneError(f"{where}{ref[:40]!r}…: path longer than {path_max} bytes")
    for part in encoded.split(b"/"):
        if len(part) > name_max:
            raise SceneError(f"{where}{ref[:40]!r}…: a file name longer than {name_max} bytes")


def resolve_reference(folder: Path, ref: str | os.PathLike, what: str = "", allow_outside: bool = False,
                      outside_hint: str = " (use --allow-outside to permit it)") -> Path:
    """``ref`` relative to ``folder`` as an absolute path with links followed; one-line errors.

    ``what`` names the file and key in messages (``"scene.toml: objects[0].mesh"``).
    """
    where = f"{what}: " if what else ""
    text = os.fspath(ref)
    if not isinstance(text, str):
        text = os.fsdecode(text)
    check_name(text, what)
    folder = Path(folder)
    try:
        p = (folder / Path(text).expanduser()).resolve()
    except RuntimeError:  # Python < 3.13: "Symlink loop from …"
        raise SceneError(f"{where}{text!r}: a symbolic link loop") from None
    except (OSError, ValueError) as exc:
        if getattr(exc, "errno", None) == errno.ELOOP:
            raise SceneError(f"{where}{text!r}: a symbolic link loop") from None
        raise SceneError(f"{where}{text!r}: {_reason(exc)}") from None
    check_name(str(p), what)
    if not allow_outside and not p.is_relative_to(folder):
        raise SceneError(f"{where}{text!r} is outside the scene's folder{outside_hint}")
    return p


def _reason(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror[0].lower() + exc.strerror[1:]
    return str(exc).splitlines()[0] if str(exc) else type(exc).__name__


def is_file(path: Path) -> bool:
    """``path.is_file()`` that says False, not raises, for an over-long name or a link loop."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False

"""Write files completely or not at all: the one writing path of sintesis.

Every file sintesis writes (images, image sequences, videos, GIFs, caches,
the gallery's pages) goes through :func:`atomic_path`:

1. :func:`check_output` refuses, before any work is done, an output that can
   never be written: a name with a NUL byte or longer than the file system
   allows, an existing folder, device, pipe or socket, a parent that is a file,
   a folder on a kernel interface (``/proc``, ``/sys``, ``/dev``) or a
   read-only or unwritable folder. Commands call it first, so a bad ``-o`` costs
   nothing.
2. The block writes a temporary file beside the target (``.NAME.XXXXXXXX.SUFFIX``);
   when it ends (the file written and closed, so a full disk has said so)
   it is renamed onto the target: a reader sees the old file or the whole
   new one, never a part.
   :func:`write_bytes` is the path for anything encoded in memory (images):
   it writes the bytes itself and checks that all of them reached the file.
3. Any ``OSError`` on the way (a full disk, a quota, a folder removed
   meanwhile) becomes one :class:`~sintesis.errors.OutputError` line naming
   the file and the cause; on that, on any other exception, on Ctrl-C and on
   SIGTERM (the CLI raises it as :class:`~sintesis.errors.Interrupted`) the
   temporary file is deleted. An encoder that reports failure (ffmpeg's exit
   status) raises inside the block and is cleaned up the same way.
"""

from __future__ import annotations

import errno
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from .errors import OutputError

# File systems that are kernel interfaces, not storage: nothing sintesis makes belongs there.
_PSEUDO_FS = frozenset({"proc", "sysfs", "devtmpfs", "devpts", "cgroup", "cgroup2", "debugfs", "tracefs",
                        "securityfs", "pstore", "bpf", "configfs", "fusectl", "mqueue", "hugetlbfs",
                        "efivarfs", "binfmt_misc", "autofs", "nsfs"})
_RANDOM = 8  # characters mkstemp adds


def cause(exc: OSError) -> str:
    """The reason of an OSError in words, without the file name it repeats ("No space left on device")."""
    if exc.errno:
        return os.strerror(exc.errno)
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _name_max(folder: Path) -> int:
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):
        return 255


def _mount_type(path: Path) -> str | None:
    """The file system type of the mount holding ``path`` (Linux: /proc/self/mounts), or None."""
    try:
        with open("/proc/self/mounts", encoding="utf-8", errors="replace") as fh:
            mounts = [line.split()[1:3] for line in fh if len(line.split()) > 2]
    except OSError:
        return None
    text = str(path)
    best, kind = "", None
    for point, fstype in mounts:
        point = point.replace("\\040", " ")
        inside = text == point or text.startswith(point.rstrip("/") + "/")
        if inside and len(point) >= len(best):
            best, kind = point, fstype
    return kind


def temporary_prefix(target: Path) -> str:
    """The start of the temporary names of ``target``: ``.NAME.``, shortened where NAME is near the limit."""
    prefix = f".{target.name}."
    room = _name_max(target.parent if target.parent.is_dir() else Path(".")) - _RANDOM \
        - len(os.fsencode(target.suffix))
    while len(os.fsencode(prefix)) > room and len(prefix) > 2:
        prefix = prefix[:-2] + "."
    return prefix


def check_output(path: str | Path) -> Path:
    """``path`` as a Path if a file can be written there; else one :class:`OutputError` line saying why.

    Nothing is created: missing folders are made only when the file is written.
    """
    text = os.fspath(path) if not isinstance(path, str) else path
    if "\x00" in text:
        raise OutputError(f"{text!r}: an output file name cannot contain a NUL byte")
    if not text.strip():
        raise OutputError("output file name is empty")
    target = Path(text)
    if text.endswith(("/", os.sep)) or target.name in ("", ".", ".."):
        raise OutputError(f"{text}: is a folder; give a file name (such as {target / 'out.png'})")
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except NotADirectoryError:
        st = None  # a parent is a file: found below
    except OSError as exc:
        if exc.errno == errno.ENAMETOOLONG:
            st = None  # said below with the limit
        else:
            raise OutputError(f"{target}: cannot write: {cause(exc)}") from None
    if st is not None:
        import stat as _stat
        if _stat.S_ISDIR(st.st_mode):
            raise OutputError(f"{target}: is a folder; give a file name (such as {target / 'out.png'})")
        if not _stat.S_ISREG(st.st_mode):
            raise OutputError(f"{target}: is not a regular file (a device, pipe or socket); sintesis writes "
                              "only ordinary files, renamed into place")
    folder = target.parent
    while not os.path.lexists(folder) and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise OutputError(f"{target}: {folder} is a file, not a folder")
    n = len(os.fsencode(target.name))
    if n > _name_max(folder):
        raise OutputError(f"{target.parent / target.name[:40]}…{target.suffix}: the file name is {n} bytes, over the "
                          f"{_name_max(folder)} bytes this file system allows")
    try:
        real = folder.resolve()
    except (OSError, RuntimeError):  # a link loop: the mkstemp below says so
        real = folder
    kind = _mount_type(real)
    if kind in _PSEUDO_FS:
        raise OutputError(f"{target}: {real} is on {kind}, a kernel interface, not a place for files")
    if not os.access(real, os.W_OK | os.X_OK):
        try:
            read_only = bool(os.statvfs(real).f_flag & os.ST_RDONLY)
        except OSError:
            read_only = False
        why = "is on a read-only file system" if read_only else "is not writable (permission denied)"
        raise OutputError(f"{target}: the folder {real} {why}")
    return target


@contextmanager
def atomic_path(path: str | Path, suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it onto ``path`` only if the block succeeds.

    See the module's text: the output is checked first, an ``OSError`` is one
    :class:`OutputError` line, and nothing is left behind on failure.
    """
    target = check_output(path)
    named: list[Path] = []  # the temporary's name, known before the file exists
    try:
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            with signals_held():  # a Ctrl-C or SIGTERM now waits until the name is known, to be removed
                tmp_path = _create_temporary(target, suffix or target.suffix or ".tmp", named)
        except OSError as exc:
            raise OutputError(f"{target}: cannot write: {cause(exc)}") from None
        yield tmp_path
        _commit(tmp_path, target)
    except OSError as exc:
        _discard(*named)
        raise OutputError(f"{target}: cannot write: {cause(exc)}") from None
    except BaseException:
        _discard(*named)
        raise


@contextmanager
def signals_held() -> Iterator[None]:
    """Hold SIGINT and SIGTERM for a few statements (a file or process made and its name kept), then let
    them through: their handler then runs with the name known, so the clean-up can remove what was made."""
    import signal
    if not hasattr(signal, "pthread_sigmask"):  # pragma: no cover - not POSIX
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _commit(tmp: Path, target: Path) -> None:
    """The finished (closed) temporary file onto ``target``, with the mode an ordinary open() gives."""
    # No fsync: it cost 5–8 ms a file here (a 2,400-frame sequence: 15 s), and errors a file system reports
    # late (NFS write-back) arrive at close(), which the writers above check. A crash of the machine itself
    # may lose the last files renamed, as with most renderers' outputs; never a half file under its name.
    # mkstemp makes the file private (0600); give it the mode an ordinary open() would.
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    os.replace(tmp, target)


def _create_temporary(target: Path, suffix: str, named: list[Path]) -> Path:
    """A new empty file ``.NAME.XXXXXXXX.SUFFIX`` beside ``target``, made as mkstemp makes one (O_EXCL, 0600).

    Each name is put in ``named`` before the file is made, so the caller can remove it even if a signal
    interrupts at once: the mask of :func:`signals_held` holds a signal sent to this thread only, and one
    the kernel gives to another thread (a driver's, an encoder's) still reaches Python's handler here.
    """
    prefix = temporary_prefix(target)
    names = tempfile._get_candidate_names()
    for _ in range(tempfile.TMP_MAX):
        tmp = target.parent / f"{prefix}{next(names)}{suffix}"
        named.append(tmp)
        try:
            fd = os.open(tmp, os.O_RDWR | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o600)
        except FileExistsError:
            named.pop()  # somebody else's file: not ours to remove
            continue
        os.close(fd)
        return tmp
    raise FileExistsError(errno.EEXIST, f"no free temporary name beside {target}")


def _discard(*tmps: Path | None) -> None:
    for tmp in tmps:
        if tmp is None:
            continue
        try:
            tmp.unlink(missing_ok=True)
        except OSError:
            pass


def write_bytes(path: str | Path, data: bytes | bytearray | memoryview) -> Path:
    """``data`` as the whole content of ``path``, atomically (see :func:`atomic_path`).

    Encoders are given memory, not the file, and the bytes are written here and counted: a C encoder
    writing to a file descriptor itself can miss a short write on a full disk (Pillow's JPEG writer
    reports success with the file cut at the last free block), which this cannot.
    """
    view = memoryview(data).cast("B")
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(view)
        size = os.stat(tmp).st_size
        if size != view.nbytes:
            raise OSError(errno.EIO, f"{size} of {view.nbytes} bytes written")
    return Path(path)


__all__ = ["atomic_path", "check_output", "cause", "signals_held", "temporary_prefix", "write_bytes"]

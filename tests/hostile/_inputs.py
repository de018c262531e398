"""What every hostile-input test asserts: exit status 2, one line on stderr naming the file or key, and
nothing new in the output folder."""

from __future__ import annotations

import re
import struct
import warnings
import zlib
from pathlib import Path

SCENE = """\
[render]
size = [32, 24]
[camera]
eye = [0.0, 0.0, 5.0]
[[objects]]
mesh = "cube"
"""


def scene(folder: Path, extra: str = "", name: str = "scene.toml", text: str | None = None) -> Path:
    """A small scene file in ``folder`` (a cube, 32×24) with ``extra`` lines added to its object."""
    p = folder / name
    p.write_text((SCENE if text is None else text) + extra, encoding="utf-8")
    return p


def refused(run_cli, out: Path, *args, names: str | tuple[str, ...] = (), command: str = "render") -> str:
    """Run ``sintesis ARGS``; assert status 2, one line that names each of ``names``, nothing written to
    ``out``. The line is returned for further checks."""
    before = sorted(out.rglob("*")) if out.exists() else []
    with warnings.catch_warnings(record=True) as caught:  # numpy's or Pillow's warnings: none may get out
        warnings.simplefilter("always")
        code, stdout, stderr = run_cli(command, *args)
    noisy = [str(w.message) for w in caught if not issubclass(w.category, (DeprecationWarning, PendingDeprecationWarning))]
    assert not noisy, noisy
    lines = stderr.strip().splitlines()
    assert code == 2, (code, stdout, stderr)
    assert len(lines) == 1, stderr
    assert lines[0].startswith(f"sintesis {command}: error: "), stderr
    assert "Traceback" not in stderr and "Warning" not in stderr, stderr
    for n in (names,) if isinstance(names, str) else names:
        assert n in lines[0], (n, lines[0])
    after = sorted(out.rglob("*")) if out.exists() else []
    assert after == before, f"files left in the output folder: {sorted(set(after) - set(before))}"
    return lines[0]


def repeated_prefix(line: str) -> str | None:
    """A part of an error line said twice in a row (``camera: camera far``), or None: each place once."""
    m = re.search(r"(?<![\w.'])([\w.\[\]']+)(?::| ) \1\b", line)
    return m.group(0) if m else None


def png_header(width: int, height: int) -> bytes:
    """A PNG whose header says ``width``×``height`` (8-bit grey) with a few bytes of pixel data: Pillow
    opens it and reports the size without decoding anything."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\x00" * 64)) + chunk(b"IEND", b""))

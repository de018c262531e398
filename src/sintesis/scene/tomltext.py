"""Reading TOML text: one parser for every scene file, chosen on measurement.

The standard library's ``tomllib`` is pure Python: a 10,000-object scene file
(2 MB) took over a second to parse, a third of its whole load (benchmark W8,
``benchmarks/bench_scene_load.py``). ``rtoml`` (a compiled parser, the Rust
``toml`` crate) reads the same text five to ten times faster, and refuses a
document nested too deeply with an error instead of exhausting the stack;
it is a dependency, and ``tomllib`` stays the fallback where it is missing and
for the rare document nested deeper than rtoml's 80 inline levels.
Measured on the 10⁵-object file, per object: tomllib about 130 µs, tomli
(compiled) 60, pytomlpp 40, rtoml 33, toml-rs 21 (which overflows its stack
on 10⁴ nested arrays, so it was not taken).

A big file of ``[[objects]]`` tables is given to rtoml in pieces of
:data:`CHUNK` objects (the text split at its ``[[objects]]`` header lines, the
pieces' arrays joined in order): the same document, but the parser's own
structures for 20 MB of text at once took 700 MB, whose page faults cost a
fifth of the parse. Only where the split cannot change the meaning: no
multi-line strings, nothing but the objects after the first ``[[objects]]``
(else the whole text is parsed at once, so duplicates and errors are found and
placed as before; any error in a piece re-parses the whole text for its
message).

Either way an error is one :class:`TOMLError` whose text is the parser's
message and its place, ``"… (at line L, column C)"``, as ``tomllib`` writes it.
"""

from __future__ import annotations

import re
import sys
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

try:
    import rtoml as _rtoml
except ImportError:  # pragma: no cover - a dependency; tomllib is the fallback
    _rtoml = None

__all__ = ["TOMLError", "loads", "PARSER"]

PARSER = "rtoml" if _rtoml is not None else "tomllib"

_AT = re.compile(r"\s*at line (\d+) column (\d+)\s*$")


class TOMLError(ValueError):
    """Text that is not valid TOML: ``msg`` and, when the parser says, ``lineno`` and ``colno`` (1-based)."""

    def __init__(self, msg: str, lineno: int | None = None, colno: int | None = None):
        self.msg, self.lineno, self.colno = msg, lineno, colno
        at = f" (at line {lineno}, column {colno})" if lineno is not None else ""
        super().__init__(f"{msg}{at}")


CHUNK = 2000  # objects a piece
CHUNK_BYTES = 1 << 20  # smaller texts are parsed whole
_OBJECTS = "\n[[objects]]\n"


def _pieces(text: str) -> dict[str, Any] | None:
    """The document read piece by piece (see the module's docstring), or None where that is not done."""
    if len(text) < CHUNK_BYTES or '"""' in text or "'''" in text:
        return None
    parts = text.split(_OBJECTS)
    if len(parts) <= CHUNK:
        return None
    try:
        doc = _rtoml.loads(parts[0])
        if "objects" in doc:
            return None
        objects: list = []
        for i in range(1, len(parts), CHUNK):
            piece = _rtoml.loads("[[objects]]\n" + _OBJECTS.join(parts[i:i + CHUNK]))
            if len(piece) != 1 or type(piece.get("objects")) is not list:
                return None  # a table after the objects: the whole text at once
            objects.extend(piece["objects"])
    except _rtoml.TomlParsingError:
        return None  # the whole text gives the error and its place
    doc["objects"] = objects
    return doc


def loads(text: str) -> dict[str, Any]:
    """The TOML document in ``text`` as plain Python values (tables are dicts, arrays lists)."""
    if _rtoml is not None:
        try:
            return _pieces(text) or _rtoml.loads(text)
        except _rtoml.TomlParsingError as exc:
            if "recurse" not in str(exc):
                raise _from_rtoml(str(exc)) from None
            # rtoml stops at 80 nested inline values; the scene's own limit (SINTESIS_MAX_NESTING, checked
            # on the text before this) is higher, so a document between the two is read by tomllib.
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TOMLError(str(exc)) from None


def _from_rtoml(text: str) -> TOMLError:
    """rtoml's ``"message at line L column C"`` (sometimes several lines) as one message and its place."""
    text = " ".join(text.split())
    m = _AT.search(text)
    if m is None:
        return TOMLError(text)
    return TOMLError(text[:m.start()].rstrip(" ,;"), int(m.group(1)), int(m.group(2)))

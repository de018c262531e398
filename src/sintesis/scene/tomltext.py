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


def loads(text: str) -> dict[str, Any]:
    """The TOML document in ``text`` as plain Python values (tables are dicts, arrays lists)."""
    if _rtoml is not None:
        try:
            return _rtoml.loads(text)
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

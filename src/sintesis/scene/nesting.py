"""How deeply a TOML text nests, measured before any parser sees it.

TOML parsers recurse once per level of arrays and inline tables, so a value
nested 50,000 deep (``x = [[[[…]]]]``) exhausts Python's stack inside the
parser. :func:`check_nesting` scans the text once — brackets and braces
outside strings and comments, and the parts of dotted keys and table headers
— and refuses, with one :class:`~sintesis.errors.SceneError` line, anything
deeper than ``SINTESIS_MAX_NESTING`` (default 200: room for ``children``
nested ``SINTESIS_MAX_DEPTH`` = 64 deep, two levels each). It runs on the text,
whatever parser reads it afterwards; :func:`document_depth` measures an already
parsed document without recursing (dotted keys build nesting no bracket shows).
"""

from __future__ import annotations

from typing import Any

from ..errors import SceneError
from ..limits import limit

_OPEN = {"[": "]", "{": "}"}


def nesting_depth(text: str) -> int:
    """The deepest nesting of ``[``/``{`` (and of dotted key parts) in a TOML text, strings and comments skipped.

    A tolerant scan, not a parser: on malformed text it still returns a number,
    which is all a limit needs (the parser reports the malformation).
    """
    depth = deepest = 0
    i, n = 0, len(text)
    key_parts = 0  # dots in the key being read at this level: ``a.b.c = 1`` nests 3 deep
    while i < n:
        c = text[i]
        if c == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
            continue
        if c in "\"'":
            triple = text.startswith(c * 3, i)
            quote = c * 3 if triple else c
            j = i + len(quote)
            while j < n:
                if c == '"' and text[j] == "\\":
                    j += 2
                    continue
                if text.startswith(quote, j):
                    break
                if not triple and text[j] == "\n":
                    break  # an unterminated single-line string: the parser will say so
                j += 1
            i = j + len(quote)
            continue
        if c in _OPEN:
            depth += 1
            deepest = max(deepest, depth + key_parts)
        elif c in "]}":
            depth = max(0, depth - 1)
        elif c == ".":
            # A dot between key parts (not in a number: 1.5, 1e-3.. have a digit before it).
            prev = text[i - 1] if i else ""
            nxt = text[i + 1] if i + 1 < n else ""
            if not (prev.isdigit() and nxt.isdigit()):
                key_parts += 1
                deepest = max(deepest, depth + key_parts + 1)
        elif c in "=,\n":
            key_parts = 0
        i += 1
    return deepest


def document_depth(doc: Any) -> int:
    """The nesting depth of a parsed document (tables and arrays), measured without recursion."""
    deepest = 0
    stack = [(doc, 0)]
    while stack:
        value, d = stack.pop()
        if isinstance(value, dict):
            deepest = max(deepest, d + 1)
            stack.extend((v, d + 1) for v in value.values())
        elif isinstance(value, list):
            deepest = max(deepest, d + 1)
            stack.extend((v, d + 1) for v in value)
    return deepest - 1 if deepest else 0  # the document's own top-level table is not a level


def check_nesting(text: str, what: str) -> None:
    """Refuse a TOML text nested deeper than ``SINTESIS_MAX_NESTING``; ``what`` names it in the message."""
    most = limit("NESTING")
    if len(text) > most and nesting_depth(text) > most:
        raise SceneError(f"{what}: nested more than {most} levels deep (SINTESIS_MAX_NESTING)")


def check_document(doc: Any, what: str) -> None:
    """The same limit on a parsed document (a Python dict, or what dotted keys built)."""
    most = limit("NESTING")
    if document_depth(doc) > most:
        raise SceneError(f"{what}: nested more than {most} levels deep (SINTESIS_MAX_NESTING)")

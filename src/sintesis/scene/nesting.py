"""How deeply a TOML text nests, measured before any parser sees it.

TOML parsers recurse once per level of arrays and inline tables, so a value
nested 50,000 deep (``x = [[[[…]]]]``) exhausts Python's stack inside the
parser. :func:`check_nesting` scans the text once — brackets and braces
outside strings and comments, and the parts of dotted keys and table headers
— and refuses, with one :class:`~sintesis.errors.SceneError` line, anything
deeper than ``SINTESIS_MAX_NESTING`` (default 200: room for ``children``
nested ``SINTESIS_MAX_DEPTH`` = 64 deep, two levels each). It runs on the text,
whatever parser reads it afterwards; :func:`document_depth` measures an already
parsed document without recursing (dotted keys inside inline tables build
nesting that no bracket shows: :func:`check_document` is run on what the
parser returns when the text has such keys).

The scan is done by the regular-expression engine and numpy (strings and
comments removed, then a running sum over the brackets), so it costs a
fraction of the parse.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from ..errors import SceneError
from ..limits import limit

# Strings and comments, removed before brackets are counted.
_STRINGS = re.compile(
    r'"""(?:[^"\\]|\\.|"(?!""))*(?:"""|\Z)'  # multi-line basic string
    r"|'''[\s\S]*?(?:'''|\Z)"  # multi-line literal string
    r'|"(?:[^"\\\n]|\\.)*(?:"|$)'  # basic string (unterminated: to the end of the line)
    r"|'[^'\n]*(?:'|$)"  # literal string
    r"|#[^\n]*",  # comment
    re.M)
_DOT_DOT = re.compile(r"\.[ \t]*[\w-]+[ \t]*\.")  # a quick look for a key of three parts or more
_DOTTED = re.compile(r"(?:[\w-]+[ \t]*\.[ \t]*){2,}[\w-]+")  # such a key: a.b.c
_STEP = np.zeros(256, dtype=np.int8)
_STEP[[ord("["), ord("{")]] = 1
_STEP[[ord("]"), ord("}")]] = -1


_MAX_COMMENTS = 1000  # more '#' than this: the general scan


def _plain_strings(text: str) -> tuple[str, np.ndarray] | None:
    """The text with its strings blanked and its bytes, by numpy, where every string is a one-line ``"…"``.

    Without ``'``, backslashes and triple quotes, and with ``#`` only on comment lines, the only strings are basic ones without escapes, so on
    each line the quotes pair up; where every line has an even number of them, a byte is inside a string
    when the count of quotes before it is odd. Each string becomes as many spaces as it has bytes (the
    regular expression makes one space of it: the same for counting brackets and dotted keys). None when
    the text is not of that kind.
    """
    if "'" in text or "\\" in text or '"""' in text:
        return None
    b = np.frombuffer(text.encode("utf-8", "replace"), dtype=np.uint8)
    quote = b == 34
    comment = None
    if "#" in text:  # comments on lines of their own (a few): blanked first, their quotes not counted
        hashes = np.flatnonzero(b == 35)
        if hashes.size > _MAX_COMMENTS:
            return None
        comment = np.zeros(b.size, dtype=bool)
        for p in hashes.tolist():
            if comment[p]:
                continue
            start = text.rfind("\n", 0, p) + 1 if text.isascii() else -1
            if start < 0 or text[start:p].strip(" \t"):
                return None  # after a value on its line (or a non-ASCII text): the general scan
            end = text.find("\n", p)
            comment[p:end if end >= 0 else b.size] = True
        quote &= ~comment
    inside = np.bitwise_xor.accumulate(quote.view(np.uint8)).view(bool)
    if inside[b == 10].any():
        return None  # a line with an odd number of quotes (an unterminated string): the general scan
    inside |= quote
    if comment is not None:
        inside |= comment
    if not inside.any():
        return text, b
    blank = np.where(inside, np.uint8(32), b)
    return blank.tobytes().decode("utf-8"), blank


def _scan(text: str) -> tuple[int, int]:
    """(deepest bracket nesting, most parts of one dotted key) of a TOML text, strings and comments removed."""
    plain = _plain_strings(text)
    if plain is not None:
        bare, codes = plain
    else:
        bare = _STRINGS.sub(" ", text)
        codes = np.frombuffer(bare.encode("utf-8", "replace"), dtype=np.uint8)
    steps = _STEP[codes]
    steps = steps[steps != 0]  # the level changes only at a bracket: the running sum over those alone
    deepest = 0
    if steps.size:
        level = np.cumsum(steps, dtype=np.int64)
        # The depth with stray closers clamped at zero: level − min(0, the lowest level so far).
        deepest = int((level - np.minimum(np.minimum.accumulate(level), 0)).max())
    parts = 1
    if _DOT_DOT.search(bare):
        parts = max((m.group().count(".") + 1 for m in _DOTTED.finditer(bare)), default=1)
    return deepest, parts


def nesting_depth(text: str) -> int:
    """How deeply a TOML text nests: its brackets and braces (outside strings and comments) plus the
    parts of its longest dotted key of three parts or more (``a.b.c = 1``).

    A tolerant scan, not a parser: on malformed text it still returns a number, which is all a
    limit needs (the parser reports the malformation).
    """
    deepest, parts = _scan(text)
    return deepest + (parts if parts > 2 else 0)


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


def _refuse(what: str, most: int):
    raise SceneError(f"{what}: nested more than {most} levels deep (SINTESIS_MAX_NESTING)")


def check_nesting(text: str, what: str) -> bool:
    """Refuse a TOML text nested deeper than ``SINTESIS_MAX_NESTING``; ``what`` names it in the message.

    Returns whether the text has dotted keys of three parts or more, whose full depth only the
    parsed document shows: then call :func:`check_document` on what the parser returns.
    """
    most = limit("NESTING")
    if len(text) <= most:
        return False  # too short to nest deeper than the limit
    deepest, parts = _scan(text)
    if deepest + (parts if parts > 2 else 0) > most:
        _refuse(what, most)
    return parts > 2


def check_document(doc: Any, what: str) -> None:
    """The same limit on a parsed document (a Python dict, or what dotted keys built)."""
    most = limit("NESTING")
    if document_depth(doc) > most:
        _refuse(what, most)

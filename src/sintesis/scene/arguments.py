"""Calling a scene class with a wrong argument: a :class:`~sintesis.errors.ParameterError` with a suggestion.

The scene classes are dataclasses, whose generated ``__init__`` raises ``TypeError`` for an unknown
keyword (``Camera(fov=30)``) or too many positional arguments. :func:`checked_init` wraps a class's
``__init__`` so that these become one line naming the class, the argument, the closest field
("did you mean 'fovy'?") and the fields there are, as every other sintesis error does.
"""

from __future__ import annotations

import difflib
import functools
import re
from dataclasses import fields
from typing import TypeVar

from ..errors import ParameterError

C = TypeVar("C", bound=type)
_UNKNOWN = re.compile(r"unexpected keyword argument '(\w+)'")
_POSITIONAL = re.compile(r"takes from \d+ to \d+ positional arguments|takes \d+ positional argument")


def checked_init(cls: C) -> C:
    """Wrap ``cls.__init__`` (a dataclass's) so that argument mistakes are :class:`ParameterError`."""
    init = cls.__init__
    names = [f.name for f in fields(cls) if not f.name.startswith("_")]

    @functools.wraps(init)
    def __init__(self, *args, **kwargs):
        try:
            init(self, *args, **kwargs)
        except TypeError as exc:
            text = str(exc)
            m = _UNKNOWN.search(text)
            if m:
                close = difflib.get_close_matches(m.group(1), names, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise ParameterError(f"{cls.__name__}: unknown argument {m.group(1)!r}{hint}; expected one of "
                                     f"{', '.join(names)}") from None
            if _POSITIONAL.search(text):
                raise ParameterError(f"{cls.__name__}: {len(args)} positional arguments, at most "
                                     f"{len(names)} ({', '.join(names)})") from None
            raise
    cls.__init__ = __init__
    return cls

"""Arrays read from ``.npy`` files (a sampler3D volume, an image morph's displacement field).

:func:`read_npy` reads the file's header first — shape and dtype, with
:mod:`numpy.lib.format` — and refuses, with one line, an array larger than
``SINTESIS_MAX_ARRAY_BYTES`` (default 1 GiB) or larger than the file can
hold, before anything is allocated: a 200-byte file whose header claims
(100000, 100000, 2) float64 is refused, not an ``Unable to allocate 149 GiB``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import SintesisError
from ..limits import limit


def read_npy(path: str | Path, what: str | None = None,
             error: Callable[[str], SintesisError] | type[SintesisError] = SintesisError) -> np.ndarray:
    """The array in a ``.npy`` file, its header checked before it is read; ``error`` is the exception raised."""
    p = Path(path)
    name = what or str(p)
    most = limit("ARRAY_BYTES")
    try:
        with open(p, "rb") as f:
            version = np.lib.format.read_magic(f)
            if version == (1, 0):
                shape, fortran, dtype = np.lib.format.read_array_header_1_0(f)
            elif version in ((2, 0), (3, 0)):
                shape, fortran, dtype = np.lib.format.read_array_header_2_0(f)
            else:  # pragma: no cover - read_magic already refuses unknown versions
                raise ValueError(f"unknown .npy version {version}")
            offset = f.tell()
            f.seek(0, 2)
            available = f.tell() - offset
    except (OSError, ValueError, EOFError, SyntaxError, TypeError) as exc:
        raise error(f"{name}: not a readable .npy array ({_first_line(exc)})") from None
    if dtype.hasobject:
        raise error(f"{name}: a .npy array of Python objects is not read (numbers only)")
    size = math.prod(int(n) for n in shape) * dtype.itemsize
    if size > most:
        raise error(f"{name}: its header says {'×'.join(map(str, shape)) or 'a scalar'} {dtype} = {size:,} bytes, "
                    f"over the limit of {most:,} (SINTESIS_MAX_ARRAY_BYTES)")
    if size > available:
        raise error(f"{name}: truncated: its header says {size:,} bytes of data, the file holds {available:,}")
    try:
        return np.load(p, allow_pickle=False)
    except (OSError, ValueError, EOFError) as exc:
        raise error(f"{name}: not a readable .npy array ({_first_line(exc)})") from None


def _first_line(exc: BaseException) -> str:
    return str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__

"""Convolution with any m×n filter (eq 9.1, Listing 9.3, Exercise 9.2, Table 9.1).

Eq 9.1 is, strictly, a correlation: the filter is not flipped. Tap (i, j) of
an ``rows × cols`` kernel reads the pixel ``(y + i − rows // 2, x + j − cols // 2)``,
which is ``scipy.ndimage.correlate`` with ``origin=0``; for an odd size that
is the book's ``(m − 1) / 2`` centre, for an even size the centre is the
lower of the two middle taps counted from 0 (row ``rows // 2``, column
``cols // 2``), so there is one more tap before the centre than after it.

As Listing 9.3 advises, the application works out once every tap's offset in
texture units and its weight; zero weights are dropped. A kernel of rank 1
(checked with the SVD) is run as two 1-D passes, a row and then a column,
through a float intermediate: m + n taps instead of m·n.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ...errors import ParameterError
from .core import WRAP_MODES, Pass, Surface, fullscreen, set_sampling

# Table 9.1 (a) blur: ones divided by 9, as the text says; (b) sharpen; (c) edge detection.
PRESETS: dict[str, np.ndarray] = {
    "blur": np.full((3, 3), 1.0 / 9.0),
    "sharpen": np.array([[0, -1, 0], [-1, 5, -1], [0, -1, 0]], dtype=np.float64),
    "edges": np.array([[0, 1, 0], [1, -4, 1], [0, 1, 0]], dtype=np.float64),
}
MAX_SIDE = 255
MID_DTYPE = "f4"
_NUMBER = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")


def parse_kernel(text: str) -> np.ndarray:
    """``"0,-1,0;-1,5,-1;0,-1,0"``: rows separated by ``;`` (or new lines), weights by ``,`` or spaces.

    A weight may be a fraction ``1/9``.
    """
    if not isinstance(text, str) or not text.strip():
        raise ParameterError("kernel: empty kernel string (expected rows like \"0,-1,0;-1,5,-1;0,-1,0\")")
    rows = [r for r in re.split(r"[;\n]", text.strip()) if r.strip()]
    values: list[list[float]] = []
    for n, row in enumerate(rows, start=1):
        cells = [c for c in re.split(r"[,\s]+", row.strip()) if c]
        parsed = []
        for c in cells:
            num, _, den = c.partition("/")
            if not _NUMBER.match(num) or (den and not _NUMBER.match(den)):
                raise ParameterError(f"kernel {text!r}: row {n}: {c!r} is not a number")
            v = float(num) / float(den) if den else float(num)
            if not np.isfinite(v):
                raise ParameterError(f"kernel {text!r}: row {n}: {c!r} is not a finite number")
            parsed.append(v)
        values.append(parsed)
    lengths = {len(r) for r in values}
    if len(lengths) != 1:
        raise ParameterError(f"kernel {text!r}: rows differ in length ({', '.join(str(len(r)) for r in values)} weights)")
    return np.array(values, dtype=np.float64)


def as_kernel(kernel, normalize: bool = False) -> np.ndarray:
    """A preset name, a kernel string or an array → a (rows, cols) float64 kernel."""
    if isinstance(kernel, str):
        k = PRESETS[kernel].copy() if kernel in PRESETS else None
        if k is None:
            if not any(ch.isdigit() for ch in kernel):
                raise ParameterError(f"kernel {kernel!r}: not a preset ({', '.join(PRESETS)}) nor rows of numbers")
            k = parse_kernel(kernel)
    else:
        try:
            k = np.array(kernel, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError("kernel must be a preset name, a string of rows or a 2-D array of numbers") from None
        if k.ndim == 1:
            k = k[None, :]
        if k.ndim != 2 or k.size == 0:
            raise ParameterError(f"kernel must be a non-empty 2-D array, got shape {k.shape}")
        if not np.all(np.isfinite(k)):
            raise ParameterError("kernel weights must be finite numbers")
    if max(k.shape) > MAX_SIDE:
        raise ParameterError(f"kernel {k.shape[0]}x{k.shape[1]} is larger than {MAX_SIDE} a side")
    if normalize:
        total = k.sum()
        if abs(total) < 1e-12:
            raise ParameterError("kernel weights sum to 0: it cannot be normalised (drop --normalize)")
        k = k / total
    return k


def centre(shape: tuple[int, int]) -> tuple[int, int]:
    """(row, column) of the tap that sits on the output pixel (scipy.ndimage's origin=0)."""
    return shape[0] // 2, shape[1] // 2


def even_note(kernel: np.ndarray) -> str | None:
    """A one-line note on where an even-sized kernel is centred, or None for odd sizes."""
    r, c = kernel.shape
    if r % 2 and c % 2:
        return None
    cy, cx = centre(kernel.shape)
    return (f"note: the {r}x{c} kernel has an even side; its centre is row {cy}, column {cx} "
            f"(counting from 0, as scipy.ndimage.correlate with origin=0)")


def taps(kernel: np.ndarray, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Offsets (N, 2) in texture units and weights (N,) of the non-zero taps (Listing 9.3).

    One texel is 1/width across and 1/height down (not 1/(width − 1): we
    sample texel centres).
    """
    w, h = size
    cy, cx = centre(kernel.shape)
    rows, cols = np.nonzero(kernel)
    if rows.size == 0:  # an all-zero kernel still needs one tap
        rows, cols = np.array([cy]), np.array([cx])
    offsets = np.stack([(cols - cx) / w, (rows - cy) / h], axis=1).astype(np.float32)
    return offsets, kernel[rows, cols].astype(np.float32)


def separate(kernel: np.ndarray, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray] | None:
    """(column, row) vectors with ``outer(column, row) == kernel`` when the kernel has rank 1, else None."""
    if min(kernel.shape) == 1:
        return None
    u, s, vt = np.linalg.svd(kernel)
    if s[0] == 0 or (s.size > 1 and s[1] > tol * s[0]):
        return None
    root = np.sqrt(s[0])
    col, row = u[:, 0] * root, vt[0] * root
    if not np.allclose(np.outer(col, row), kernel, atol=1e-9 * max(1.0, np.abs(kernel).max())):
        return None
    return col, row


@dataclass
class Convolution(Pass):
    """Eq 9.1 with ``kernel`` (rows × cols); borders by ``wrap`` (clamp, repeat, mirror).

    ``separable``: None decides by rank and tap count, True/False forces it.
    """

    kernel: np.ndarray = field(default_factory=lambda: PRESETS["blur"])
    wrap: str = "clamp"
    normalize: bool = False
    separable: bool | None = None
    name = "convolve"

    def __post_init__(self):
        self.kernel = as_kernel(self.kernel, self.normalize)
        if self.wrap not in WRAP_MODES:
            raise ParameterError(f"wrap {self.wrap!r}: expected one of {', '.join(WRAP_MODES)}")
        rows, cols = self.kernel.shape
        self.halo = max(rows, cols) // 2
        parts = separate(self.kernel)
        if self.separable is None:
            nonzero = int(np.count_nonzero(self.kernel))
            self._parts = parts if parts is not None and nonzero > rows + cols else None
        elif self.separable:
            if parts is None:
                raise ParameterError(f"kernel {rows}x{cols} has rank > 1: it cannot be run as two 1-D passes")
            self._parts = parts
        else:
            self._parts = None

    @property
    def uses_separable(self) -> bool:
        return self._parts is not None

    def describe(self):
        return f"convolve {self.kernel.shape[0]}x{self.kernel.shape[1]}"

    def _draw(self, gl, source, kernel: np.ndarray, out: Surface) -> None:
        offsets, weights = taps(kernel, (source.width, source.height))
        n = len(weights)
        if 2 * n + 8 > gl.max_uniform_vectors:
            raise ParameterError(f"kernel {self.kernel.shape[0]}x{self.kernel.shape[1]} has {n} non-zero taps, more "
                                 f"than this GL's {gl.max_uniform_vectors} fragment uniform vectors allow")
        prog = gl.program("convolution", {"KERNEL_SIZE": n})
        set_sampling(source, "nearest", self.wrap)
        # Flat arrays: a (2, 2) offsets array must not be taken for a matrix and transposed.
        fullscreen(gl, prog, {"image": source}, out, {"offsets": offsets.ravel(), "weights": weights})

    def apply(self, gl, sources, out, pool):
        src = sources[0]
        if self._parts is None:
            self._draw(gl, src, self.kernel, out)
            return
        col, row = self._parts
        # A float intermediate keeps the row pass's negative and > 1 values for the column pass.
        mid = pool.take((src.width, src.height), MID_DTYPE)
        try:
            self._draw(gl, src, row[None, :], mid)
            self._draw(gl, mid.texture, col[:, None], out)
        finally:
            pool.give(mid)

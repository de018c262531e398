"""Convolution with any m×n filter (eq 9.1, Listing 9.3, Exercise 9.2, Table 9.1).

Eq 9.1 is, strictly, a correlation: the filter is not flipped. Tap (i, j) of
an ``rows × cols`` kernel reads the pixel ``(y + i − rows // 2, x + j − cols // 2)``,
which is ``scipy.ndimage.correlate`` with ``origin=0``; for an odd size that
is the book's ``(m − 1) / 2`` centre, for an even size the centre is the
lower of the two middle taps counted from 0 (row ``rows // 2``, column
``cols // 2``), so there is one more tap before the centre than after it.

As Listing 9.3 advises, the application works out once every tap's offset in
texture units and its weight; zero weights are dropped, and the centre tap is
read once for its weight and its opacity. A kernel of rank 1
(checked with the SVD) is run as two 1-D passes, a row and then a column,
through a float intermediate: m + n taps instead of m·n.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ...errors import ParameterError
from ...gl.sampling import WRAP_MODES, set_sampling
from .core import Pass, Surface, fullscreen
from .fusion import point_defines, set_point_params

# Table 9.1 (a) blur: ones divided by 9, as the text says; (b) sharpen; (c) edge detection.
PRESETS: dict[str, np.ndarray] = {
    "blur": np.full((3, 3), 1.0 / 9.0),
    "sharpen": np.array([[0, -1, 0], [-1, 5, -1], [0, -1, 0]], dtype=np.float64),
    "edges": np.array([[0, 1, 0], [1, -4, 1], [0, 1, 0]], dtype=np.float64),
}
MAX_SIDE = 255
# The row pass of a separable filter may write to half floats when their
# rounding (2^-11 relative, times the column pass's gain) stays well under a
# level of an 8-bit result; RGBA16F is half the memory traffic of RGBA32F.
HALF_GAIN_LIMIT = 2.0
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
            v = float(num) / float(den) if den and float(den) != 0 else (float(num) if not den else np.inf)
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


def taps(kernel: np.ndarray, size: tuple[int, int]) -> tuple[float, np.ndarray, np.ndarray]:
    """The centre's weight, and offsets (N, 2) in texture units and weights (N,) of the other
    non-zero taps (Listing 9.3).

    One texel is 1/width across and 1/height down (not 1/(width − 1): we
    sample texel centres).
    """
    w, h = size
    cy, cx = centre(kernel.shape)
    nonzero = kernel != 0
    nonzero[cy, cx] = False
    rows, cols = np.nonzero(nonzero)
    offsets = np.stack([(cols - cx) / w, (rows - cy) / h], axis=1).astype(np.float32)
    return float(kernel[cy, cx]), offsets, kernel[rows, cols].astype(np.float32)


def separate(kernel: np.ndarray, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray] | None:
    """(column, row) vectors with ``outer(column, row) == kernel`` when the kernel has rank 1, else None."""
    if min(kernel.shape) == 1:
        return None
    u, s, vt = np.linalg.svd(kernel)
    if s[0] == 0 or (s.size > 1 and s[1] > tol * s[0]):
        return None
    # Scale so the row pass has unit gain (sum |row| = 1) and, when it can, only positive weights:
    # its output then stays in the input's range.
    v = vt[0] if vt[0].sum() >= 0 else -vt[0]
    row = v / np.abs(v).sum()
    col = u[:, 0] * s[0] * np.abs(vt[0]).sum() * (1.0 if vt[0].sum() >= 0 else -1.0)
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
    fusable = True  # a chain may give it per-pixel effects to apply before and after (fusion.py)

    def __post_init__(self):
        self.pre: list[Pass] = []   # per-pixel effects applied to every texel read
        self.post: list[Pass] = []  # and to the result
        self.kernel = as_kernel(self.kernel, self.normalize)
        if self.wrap not in WRAP_MODES:
            raise ParameterError(f"wrap {self.wrap!r}: expected one of {', '.join(WRAP_MODES)}")
        rows, cols = self.kernel.shape
        self.halo = max(rows, cols) // 2
        parts = separate(self.kernel)
        if self.separable is None:
            nonzero = int(np.count_nonzero(self.kernel))
            # A second pass costs about as much as a few taps: separate only when it saves many.
            self._parts = parts if parts is not None and nonzero > 2 * (rows + cols) else None
        elif self.separable:
            if parts is None:
                raise ParameterError(f"kernel {rows}x{cols} has rank > 1: it cannot be run as two 1-D passes")
            self._parts = parts
        else:
            self._parts = None

    def intermediate(self, source_dtype: str) -> str:
        """Format of the row pass's result for an 8-bit ("f1") or float ("f4") source.

        8 bits when the row pass has only positive weights (its result stays in
        [0, 1]) and the column pass's gain is at most 1: the rounding of the
        intermediate then moves the result by at most half a level before the
        final rounding, so it stays within one level of the exact value, as
        the one-pass filter does. Half floats when their rounding is small
        against a level; 32-bit floats otherwise and for float images.
        """
        if source_dtype != "f1" or self._parts is None:
            return "f4"
        col, row = self._parts
        if np.all(row >= 0) and np.abs(col).sum() <= 1.0 + 1e-9:
            return "f1"
        return "f2" if np.abs(self.kernel).sum() < HALF_GAIN_LIMIT else "f4"

    @property
    def uses_separable(self) -> bool:
        return self._parts is not None

    def describe(self):
        fused = "".join(f"{p.describe()} → " for p in self.pre)
        after = "".join(f" → {p.describe()}" for p in self.post)
        return f"{fused}convolve {self.kernel.shape[0]}x{self.kernel.shape[1]}{after}"

    def _draw(self, gl, source, kernel: np.ndarray, out: Surface, pre=(), post=(), storage: str = "f1") -> None:
        center_weight, offsets, weights = taps(kernel, (source.width, source.height))
        n = len(weights)
        if 2 * n + 8 > gl.max_uniform_vectors:
            raise ParameterError(f"kernel {self.kernel.shape[0]}x{self.kernel.shape[1]} has {n} non-zero taps, more "
                                 f"than this GL's {gl.max_uniform_vectors} fragment uniform vectors allow")
        prog = gl.program("convolution", {"KERNEL_SIZE": n, **point_defines(pre, post, storage, kernel=True)})
        set_sampling(source, "nearest", self.wrap)
        uniforms = {"center_weight": center_weight}
        set_point_params(prog, [*pre, *post])
        if n:
            # Flat arrays: a (2, 2) offsets array must not be taken for a matrix and transposed.
            uniforms.update(offsets=offsets.ravel(), weights=weights)
        fullscreen(gl, prog, {"image": source}, out, uniforms)

    def apply(self, gl, sources, out, pool):
        src = sources[0]
        if self._parts is None:
            self._draw(gl, src, self.kernel, out, self.pre, self.post, out.dtype)
            return
        col, row = self._parts
        mid = pool.take((src.width, src.height), self.intermediate(src.dtype))
        try:
            self._draw(gl, src, row[None, :], mid, self.pre, [], out.dtype)
            self._draw(gl, mid.texture, col[:, None], out, [], self.post, out.dtype)
        finally:
            pool.give(mid)

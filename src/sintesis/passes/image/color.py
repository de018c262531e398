"""Per-pixel effects of section 9.1: brightness, negative, greyscale, blend, difference.

Each changes a pixel from its own colour only, so it can run on tiles with
no halo. Colour (rgb) changes; the source's opacity (a) is kept, except in
blend, which mixes all four channels as Listing 9.2 does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import ParameterError
from ...gl.sampling import set_sampling
from .core import Pass, fullscreen

GREY_WEIGHTS = {
    "average": (1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0),   # section 9.1.3
    "rec709": (0.2126, 0.7152, 0.0722),              # ITU-R BT.709 luma
}


def _number(value, what: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{what} must be a number, got {value!r}") from None
    if not np.isfinite(v):
        raise ParameterError(f"{what} must be finite, got {value!r}")
    return v


@dataclass
class Brightness(Pass):
    """Listing 9.1: colour × alpha (the book's figure uses 1.6)."""

    factor: float = 1.6
    name = "brightness"

    def __post_init__(self):
        self.factor = _number(self.factor, "brightness factor")
        if self.factor <= 0:
            raise ParameterError(f"brightness factor must be > 0, got {self.factor:g}")

    def apply(self, gl, sources, out, pool):
        prog = gl.program("brightness")
        set_sampling(sources[0], "nearest")
        fullscreen(gl, prog, {"image": sources[0]}, out, {"alpha": self.factor})

    def point(self):
        return "brightness", (self.factor, 0.0, 0.0, 0.0)

    def describe(self):
        return f"brightness {self.factor:g}"


@dataclass
class Negative(Pass):
    """Section 9.1.2: one minus the colour."""

    name = "negative"

    def apply(self, gl, sources, out, pool):
        set_sampling(sources[0], "nearest")
        fullscreen(gl, gl.program("negative"), {"image": sources[0]}, out)

    def point(self):
        return "negative", (0.0, 0.0, 0.0, 0.0)


@dataclass
class Grayscale(Pass):
    """Section 9.1.3: a weighted mean of r, g, b (``"average"`` as in the book, or ``"rec709"``)."""

    weights: str | tuple = "average"
    name = "grayscale"

    def __post_init__(self):
        if isinstance(self.weights, str):
            if self.weights not in GREY_WEIGHTS:
                raise ParameterError(f"greyscale weights {self.weights!r}: expected one of {', '.join(GREY_WEIGHTS)} "
                                     "or three numbers")
            self._w = GREY_WEIGHTS[self.weights]
        else:
            w = np.asarray(self.weights, dtype=np.float64).ravel()
            if w.size != 3 or not np.all(np.isfinite(w)):
                raise ParameterError(f"greyscale weights must be three numbers, got {self.weights!r}")
            self._w = tuple(float(x) for x in w)

    def apply(self, gl, sources, out, pool):
        set_sampling(sources[0], "nearest")
        fullscreen(gl, gl.program("grayscale"), {"image": sources[0]}, out, {"weights": self._w})

    def point(self):
        return "grayscale", (*self._w, 0.0)


def check_alpha(alpha, what: str = "blend alpha") -> float:
    a = _number(alpha, what)
    if not 0.0 <= a <= 1.0:
        raise ParameterError(f"{what} must be in [0, 1], got {a:g}")
    return a


@dataclass
class Blend(Pass):
    """Listing 9.2: mix(a, b, alpha) of two images of the same size."""

    alpha: float = 0.5
    name = "blend"
    inputs = 2

    def __post_init__(self):
        self.alpha = check_alpha(self.alpha)

    def apply(self, gl, sources, out, pool):
        for s in sources:
            set_sampling(s, "nearest")
        fullscreen(gl, gl.program("blend"), {"image_a": sources[0], "image_b": sources[1]}, out,
                   {"alpha": self.alpha})

    def describe(self):
        return f"blend {self.alpha:g}"


@dataclass
class Difference(Pass):
    """Exercise 9.1: |a − b| per colour channel."""

    name = "difference"
    inputs = 2

    def apply(self, gl, sources, out, pool):
        for s in sources:
            set_sampling(s, "nearest")
        fullscreen(gl, gl.program("difference"), {"image_a": sources[0], "image_b": sources[1]}, out)

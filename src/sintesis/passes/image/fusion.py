"""A chain of chapter 9 effects in fewer passes: per-pixel effects fused together and into a convolution.

On the GPU each pass reads every pixel of its source and writes every pixel
of its result; on a software rasteriser that traffic, not the arithmetic, is
most of an effect's cost. So :func:`fuse` rewrites a chain before it runs:

- a run of per-pixel effects (brightness, negative, greyscale) becomes one
  :class:`Points` pass;
- per-pixel effects just before a convolution are applied to every texel it
  reads, and those just after it to its result (``Convolution.pre``/``post``).

Between two fused effects the shader rounds the colour as storing it in the
chain's intermediate image would (``stored`` in ``shaders/image/point.glsl``),
so a fused chain gives the pixels of the same effects run one by one (within one
level where a value falls on a rounding tie).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ...gl.sampling import set_sampling
from .core import Pass, fullscreen


def point_step(p: Pass) -> tuple[str, tuple[float, float, float, float]] | None:
    """A per-pixel effect as (GLSL function of ``point.glsl``, its four parameters); None for any other pass."""
    fn = getattr(p, "point", None)
    return fn() if fn is not None else None


def step_defines(steps: Sequence[Pass], first: int, store_last: bool, store_first: bool = False) -> str:
    """GLSL statements applying ``steps`` to ``c``, their parameters at ``point_params[first…]``."""
    code = []
    for k, p in enumerate(steps):
        fn, _ = point_step(p)
        if k > 0 or store_first:
            code.append("c = stored(c);")
        code.append(f"c = {fn}(c, point_params[{first + k}]);")
    if store_last:
        code.append("c = stored(c);")
    return " ".join(code)


def point_defines(pre: Sequence[Pass], post: Sequence[Pass], storage: str, kernel: bool) -> dict:
    """Defines for a pass that applies ``pre`` to what it reads and ``post`` to what it writes.

    ``kernel``: the pass is a convolution, so what ``pre`` makes is an intermediate image
    (rounded as stored) that the kernel reads; ``storage`` is the chain's image format.
    """
    d: dict = {}
    if pre or post:
        d["POINT_STEPS"] = len(pre) + len(post)
        if storage == "f1":
            d["STORAGE_8BIT"] = True
    if pre:
        d["PRE_STEPS"] = step_defines(pre, 0, store_last=kernel)
    if post:
        d["POST_STEPS"] = step_defines(post, len(pre), store_last=False, store_first=True)
    return d


def set_point_params(prog, steps: Sequence[Pass]) -> None:
    """Write the steps' parameters into ``point_params``: each step's four numbers.

    The compiler keeps the array only up to the last element a step reads (a negative reads
    none), so as many vec4 as the program has are written, or none if it has none left.
    """
    if "point_params" not in prog:
        return
    u = prog.gl["point_params"]
    data = np.array([point_step(p)[1] for p in steps], dtype=np.float32)[:max(1, u.array_length)]
    u.write(data.tobytes())


@dataclass
class Points(Pass):
    """Several per-pixel effects in one pass (``shaders/image/points.frag.glsl``)."""

    steps: list = field(default_factory=list)
    name = "points"

    def apply(self, gl, sources, out, pool):
        prog = gl.program("points", point_defines(self.steps, (), out.dtype, kernel=False))
        set_sampling(sources[0], "nearest")
        set_point_params(prog, self.steps)
        fullscreen(gl, prog, {"image": sources[0]}, out)

    def describe(self):
        return " + ".join(p.describe() for p in self.steps)


def fuse(passes: Sequence[Pass]) -> list[Pass]:
    """The same chain in fewer passes (the passes given are not changed)."""
    out: list[Pass] = []
    pending: list[Pass] = []

    def flush() -> None:
        if len(pending) == 1:
            out.append(pending[0])
        elif pending:
            out.append(Points(list(pending)))
        pending.clear()

    for p in passes:
        if point_step(p) is not None:
            last = out[-1] if out else None
            if not pending and getattr(last, "fusable", False):
                last.post.append(p)  # after a convolution: applied to its result
            else:
                pending.append(p)
        elif getattr(p, "fusable", False):
            fused = copy.copy(p)
            fused.pre, fused.post = list(pending), []
            pending.clear()
            out.append(fused)
        else:
            flush()
            out.append(p)
    flush()
    return out

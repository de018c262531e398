"""Random distributions of particle attributes (``birth``, ``lifetime``, ``velocity.speed``): plain data.

A number (constant), ``[min, max]`` (uniform) or a table with ``distribution``
one of ``"constant"``, ``"uniform"``, ``"normal"`` or ``"even"``; see
:mod:`sintesis.animation.particles`. Validated when a scene file is loaded
(:mod:`sintesis.scene.sections.animation`) and drawn when a system is built.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import ParameterError

DISTRIBUTIONS = ("constant", "uniform", "normal", "even")


def check_distribution(spec: Any, what: str) -> None:
    """Raise :class:`ParameterError` unless ``spec`` is a distribution as documented above."""
    _draw(spec, np.random.default_rng(0), 1, what)


def _num(d: dict, key: str, what: str, default=None) -> float:
    if key not in d:
        if default is None:
            raise ParameterError(f"{what}: the {d.get('distribution')!r} distribution needs {key!r}")
        return default
    v = d[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise ParameterError(f"{what}.{key}: expected a number, got {v!r}")
    return float(v)


def _draw(spec: Any, rng: np.random.Generator, n: int, what: str) -> np.ndarray:
    if isinstance(spec, bool):
        raise ParameterError(f"{what}: expected a number, [min, max] or a distribution table")
    if isinstance(spec, (int, float)):
        return np.full(n, float(spec))
    if isinstance(spec, (list, tuple)):
        if len(spec) != 2 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in spec):
            raise ParameterError(f"{what}: [min, max] needs two numbers, got {spec!r}")
        lo, hi = float(spec[0]), float(spec[1])
        if hi < lo:
            raise ParameterError(f"{what}: [min, max] with max < min: {spec!r}")
        return rng.uniform(lo, hi, n)
    if isinstance(spec, dict):
        kind = spec.get("distribution", "uniform")
        allowed = {"constant": {"value"}, "uniform": {"min", "max"}, "normal": {"mean", "std", "min", "max"},
                   "even": {"min", "max"}}
        if kind not in allowed:
            raise ParameterError(f"{what}: distribution {kind!r}: expected one of {', '.join(DISTRIBUTIONS)}")
        extra = set(spec) - allowed[kind] - {"distribution"}
        if extra:
            raise ParameterError(f"{what}: unknown key {sorted(extra)[0]!r} for a {kind} distribution")
        if kind == "constant":
            return np.full(n, _num(spec, "value", what))
        if kind == "normal":
            mean, std = _num(spec, "mean", what), _num(spec, "std", what)
            if std < 0:
                raise ParameterError(f"{what}: std must be ≥ 0, got {std}")
            x = rng.normal(mean, std, n)
            return np.clip(x, _num(spec, "min", what, -np.inf), _num(spec, "max", what, np.inf))
        lo, hi = _num(spec, "min", what), _num(spec, "max", what)
        if hi < lo:
            raise ParameterError(f"{what}: max < min ({hi} < {lo})")
        if kind == "even":
            return lo + (hi - lo) * (np.arange(n) / max(n, 1))
        return rng.uniform(lo, hi, n)
    raise ParameterError(f"{what}: expected a number, [min, max] or a distribution table, got {spec!r}")


def draw(spec: Any, rng: np.random.Generator, n: int, what: str) -> np.ndarray:
    """``n`` samples of the distribution ``spec`` (``what`` names it in errors)."""
    return _draw(spec, rng, n, what)

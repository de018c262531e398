"""Keyframe tracks: a value given at a few times, interpolated in between.

A track holds keys ``(t_i, v_i)`` with strictly increasing times; values are
numbers or equal-length vectors. Between two keys, with
``s = (t − t_i) / (t_{i+1} − t_i)``:

- ``"linear"``: ``v_i + (v_{i+1} − v_i)·s``;
- ``"step"``: ``v_i`` (the value jumps at each key);
- ``"smooth"``: ``v_i + (v_{i+1} − v_i)·(3s² − 2s³)`` (ease in and out: the
  value stops at every key, smoothstep);
- ``"cubic"``: a Catmull-Rom cubic through the keys (C1), the Hermite segment
  with tangents ``m_i = (v_{i+1} − v_{i−1}) / (t_{i+1} − t_{i−1})`` (one-sided
  at the ends), for motion that passes keys without stopping.

Outside the keys ``extrapolate`` decides: ``"hold"`` keeps the first/last value,
``"loop"`` repeats the keyed stretch, ``"pingpong"`` plays it back and forth.

In a scene file tracks live in the ``[animation]`` section and put their value
into the names expressions see (``time`` already is one), so any transform,
visibility, material value or light that accepts an expression can be keyed::

    [[animation.tracks]]
    name = "crane.turn"          # a [params] name (the track wins) or a new name
    keys = [[0, 0.0], [4, 90.0], [8, 0.0]]
    interpolation = "smooth"
    extrapolate = "loop"

A vector track (``keys = [[0, [0, 1, 2]], …]``) gives ``name.x``, ``name.y``,
``name.z`` (and ``name.w``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ParameterError

INTERPOLATIONS = ("linear", "step", "smooth", "cubic")
EXTRAPOLATIONS = ("hold", "loop", "pingpong")
COMPONENTS = ("x", "y", "z", "w")
MAX_KEYS = 100_000


@dataclass
class Track:
    """Keys ``times`` (K,) and ``values`` (K,) or (K, D) with an interpolation and an extrapolation."""

    times: np.ndarray
    values: np.ndarray
    interpolation: str = "linear"
    extrapolate: str = "hold"
    name: str = ""
    _slopes: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self):
        label = f"track {self.name!r}" if self.name else "track"
        t = np.asarray(self.times, dtype=np.float64).reshape(-1)
        try:
            v = np.asarray(self.values, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(f"{label}: key values must be numbers or equal-length lists of numbers") from None
        if len(t) < 1 or len(t) > MAX_KEYS:
            raise ParameterError(f"{label}: expected 1..{MAX_KEYS} keys, got {len(t)}")
        if v.shape[:1] != t.shape or v.ndim > 2 or (v.ndim == 2 and not 1 <= v.shape[1] <= 4):
            raise ParameterError(f"{label}: expected one value (a number or 1-4 numbers) per key time")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise ParameterError(f"{label}: key times and values must be finite")
        if np.any(np.diff(t) <= 0):
            raise ParameterError(f"{label}: key times must be strictly increasing, got {t.tolist()}")
        if self.interpolation not in INTERPOLATIONS:
            raise ParameterError(f"{label}: interpolation {self.interpolation!r}: expected one of "
                                 f"{', '.join(INTERPOLATIONS)}")
        if self.extrapolate not in EXTRAPOLATIONS:
            raise ParameterError(f"{label}: extrapolate {self.extrapolate!r}: expected one of "
                                 f"{', '.join(EXTRAPOLATIONS)}")
        self.times, self.values = t, v
        if self.interpolation == "cubic":
            self._slopes = _catmull_rom_slopes(t, v.reshape(len(t), -1))

    @classmethod
    def from_keys(cls, keys: Sequence[Sequence], interpolation: str = "linear", extrapolate: str = "hold",
                  name: str = "") -> "Track":
        """From ``[[t0, v0], [t1, v1], …]`` as scene files write them."""
        label = f"track {name!r}" if name else "track"
        if not isinstance(keys, (list, tuple)) or not keys:
            raise ParameterError(f"{label}: keys must be a non-empty list of [time, value] pairs")
        times, values = [], []
        for i, k in enumerate(keys):
            if not isinstance(k, (list, tuple)) or len(k) != 2:
                raise ParameterError(f"{label}: keys[{i}] must be [time, value], got {k!r}")
            times.append(k[0])
            values.append(k[1])
        try:
            t = np.asarray(times, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(f"{label}: key times must be numbers") from None
        return cls(t, values, interpolation, extrapolate, name)

    @property
    def dim(self) -> int:
        """How many numbers each key holds (1 for a scalar track)."""
        return 1 if self.values.ndim == 1 else int(self.values.shape[1])

    @property
    def duration(self) -> float:
        """Time from the first key to the last, in seconds."""
        return float(self.times[-1] - self.times[0])

    def _local_time(self, t: np.ndarray) -> np.ndarray:
        t0, d = self.times[0], self.duration
        if self.extrapolate == "hold" or d == 0:
            return np.clip(t, t0, self.times[-1])
        x = t - t0
        if self.extrapolate == "loop":
            return t0 + np.mod(x, d)
        x = np.mod(x, 2 * d)
        return t0 + np.where(x > d, 2 * d - x, x)

    def __call__(self, t: ArrayLike) -> "np.ndarray | float":
        """The value at time(s) ``t``: scalar t gives a float (or (D,)); an array gives (N,) or (N, D)."""
        ts = np.asarray(t, dtype=np.float64)
        scalar = ts.ndim == 0
        tt = self._local_time(ts.reshape(-1))
        v = self.values.reshape(len(self.times), -1)
        if len(self.times) == 1:
            out = np.repeat(v, len(tt), axis=0)
        else:
            i = np.clip(np.searchsorted(self.times, tt, side="right") - 1, 0, len(self.times) - 2)
            t0, t1 = self.times[i], self.times[i + 1]
            h = t1 - t0
            s = ((tt - t0) / h)[:, None]
            a, b = v[i], v[i + 1]
            if self.interpolation == "linear":
                out = a + (b - a) * s
            elif self.interpolation == "step":
                out = np.where(s >= 1.0, b, a)  # the key at t1 itself belongs to the next segment
            elif self.interpolation == "smooth":
                out = a + (b - a) * (s * s * (3.0 - 2.0 * s))
            else:
                m0, m1 = self._slopes[i], self._slopes[i + 1]
                s2, s3 = s * s, s * s * s
                hh = h[:, None]
                out = ((2 * s3 - 3 * s2 + 1) * a + (s3 - 2 * s2 + s) * hh * m0
                       + (-2 * s3 + 3 * s2) * b + (s3 - s2) * hh * m1)
        if self.values.ndim == 1:
            out = out[:, 0]
        return (float(out[0]) if self.values.ndim == 1 else out[0]) if scalar else out

    value = __call__

    def env_values(self, t: float) -> dict[str, float]:
        """The names this track gives expressions at time ``t``."""
        v = self(t)
        if self.values.ndim == 1:
            return {self.name: float(v)}
        return {f"{self.name}.{c}": float(x) for c, x in zip(COMPONENTS, v)}


def _catmull_rom_slopes(t: np.ndarray, v: np.ndarray) -> np.ndarray:
    m = np.zeros_like(v)
    if len(t) < 2:
        return m
    m[1:-1] = (v[2:] - v[:-2]) / (t[2:] - t[:-2])[:, None]
    m[0] = (v[1] - v[0]) / (t[1] - t[0])
    m[-1] = (v[-1] - v[-2]) / (t[-1] - t[-2])
    return m


def interpolate(keys: Sequence[Sequence], t: ArrayLike, interpolation: str = "linear",
                extrapolate: str = "hold") -> "np.ndarray | float":
    """One-shot: the value of ``keys`` (``[[t, v], …]``) at ``t``."""
    return Track.from_keys(keys, interpolation, extrapolate)(t)


__all__ = ["Track", "interpolate", "INTERPOLATIONS", "EXTRAPOLATIONS"]

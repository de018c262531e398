"""Scene-graph nodes: a mesh, a material and a transform relative to the parent.

A node's transform is either a fixed 4×4 matrix or a list of operations
``[("translate", [x, y, z]), ("rotate", [deg, ax, ay, az]), ...]`` whose
arguments may be expression strings (``"crane.turn"``, ``"time * 30"``),
evaluated each frame. The list multiplies left to right, as the book writes
``M = T·R·S``: the last operation is applied to the vertices first.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

from .. import transforms as T
from ..errors import SceneError
from ..geometry.mesh import FLOAT32_MAX, Mesh
from .expressions import value
from .material import Material
from .revision import Tracked

OPS = ("translate", "rotate", "rotate_x", "rotate_y", "rotate_z", "scale", "matrix")
IDENTITY = np.eye(4, dtype=np.float32)
IDENTITY.flags.writeable = False


def _args(op: str, args: Any, env: Mapping[str, float]) -> list[float]:
    seq = list(args) if isinstance(args, (list, tuple, np.ndarray)) else [args]
    return [value(a, env) for a in seq]


def op_matrix(op: str, args: Any, env: Mapping[str, float]) -> np.ndarray:
    """One transform operation's matrix. Angles in degrees, as in scene files."""
    try:
        a = _args(op, args, env)
    except SceneError as exc:  # an expression that fails: name the operation it belongs to
        raise SceneError(f"transform.{op}: {exc}") from None
    big = max((abs(x) for x in a), default=0.0)
    if big > FLOAT32_MAX:  # a matrix holds float32: 1e300 would become inf (with numpy's overflow warning)
        raise SceneError(f"transform.{op}: {big:g} is beyond the float32 range (±{FLOAT32_MAX:.3g})")
    if op == "translate" and len(a) == 3:
        return T.translate(a)
    if op == "scale" and len(a) in (1, 3):
        return T.scale(a)
    if op == "rotate" and len(a) == 4:
        if a[1:] == [0.0, 0.0, 0.0]:
            raise SceneError("rotate: the axis must not be (0, 0, 0)")
        return T.rotate(np.radians(a[0]), a[1:])
    if op in ("rotate_x", "rotate_y", "rotate_z") and len(a) == 1:
        return getattr(T, op)(np.radians(a[0]))
    if op == "matrix" and len(a) == 16:
        return np.asarray(a, dtype=np.float32).reshape(4, 4)
    expected = {"translate": "[x, y, z]", "scale": "a number or [sx, sy, sz]", "rotate": "[degrees, x, y, z]",
                "rotate_x": "degrees", "rotate_y": "degrees", "rotate_z": "degrees",
                "matrix": "16 numbers, row by row"}
    if op not in expected:
        raise SceneError(f"unknown transform {op!r}: expected one of {', '.join(OPS)}")
    raise SceneError(f"{op}: expected {expected[op]}, got {args!r}")


def _has_expression(ops: Sequence[tuple[str, Any]]) -> bool:
    for _, args in ops:
        seq = args if isinstance(args, (list, tuple)) else [args]
        if any(isinstance(a, str) for a in seq):
            return True
    return False


def ops_matrix(ops: Sequence[tuple[str, Any]], env: Mapping[str, float]) -> np.ndarray:
    m = np.eye(4, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        for op, args in ops:
            m = m @ op_matrix(op, args, env)
    return checked_float32(m, "transform")


def checked_float32(m: np.ndarray, what: str) -> np.ndarray:
    """A matrix as float32, or a :class:`SceneError` when a product overflowed (scale 1e30 twice)."""
    if not np.all(np.isfinite(m)) or np.abs(m).max() > FLOAT32_MAX:
        raise SceneError(f"{what}: the matrix overflows the float32 range (±{FLOAT32_MAX:.3g})")
    return m.astype(np.float32)


@dataclass(eq=False)
class Node(Tracked):
    """A scene-graph node. ``mesh`` may be None for a pure transform (a group)."""

    name: str = ""
    mesh: Mesh | None = None
    material: Material = field(default_factory=Material)
    transform: Any = None  # None, a (4, 4) array, or a list of (op, args)
    children: list["Node"] = field(default_factory=list)
    visible: Any = True  # a bool or an expression
    pickable: bool = True
    features: dict[str, Any] = field(default_factory=dict)  # per-object technique options
    program: Any = None  # a reader's Program (scene/program.py) the object is drawn with, or None
    _static: tuple | None = field(default=None, repr=False, compare=False)

    def local_matrix(self, env: Mapping[str, float] | None = None) -> np.ndarray:
        """The transform relative to the parent at these parameter values.

        A transform with no expressions is computed once and reused until
        ``transform`` is assigned another value (in-place edits of a matrix
        array are not seen: assign a new array).
        """
        t = self.transform
        if t is None:
            return IDENTITY
        cached = self._static
        if cached is not None and cached[0] is t:
            return cached[1]
        if isinstance(t, np.ndarray):
            m = np.asarray(t, dtype=np.float32)
            self._static = (t, m)
            return m
        m = ops_matrix(t, env or {})
        if not _has_expression(t):
            self._static = (t, m)
        return m

    def is_visible(self, env: Mapping[str, float]) -> bool:
        if not isinstance(self.visible, str):
            return bool(self.visible)
        try:
            return bool(value(self.visible, env))
        except SceneError as exc:
            raise SceneError(f"visible: {exc}") from None

    def add(self, *children: "Node") -> "Node":
        self.children.extend(children)
        return self

    def walk(self, prefix: str = ""):
        path = f"{prefix}/{self.name}" if prefix else self.name
        yield path, self
        for c in self.children:
            yield from c.walk(path)

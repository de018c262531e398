"""Scene-graph nodes: a mesh, a material and a transform relative to the parent.

A node's transform is either a fixed 4×4 matrix or a list of operations
``[("translate", [x, y, z]), ("rotate", [deg, ax, ay, az]), ...]`` whose
arguments may be expression strings (``"crane.turn"``, ``"time * 30"``),
evaluated each frame. The list multiplies left to right, as the book writes
``M = T·R·S``: the last operation is applied to the vertices first.
"""

from __future__ import annotations

import math
from array import array as _array
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

from .. import transforms as T
from ..errors import SceneError
from ..geometry.mesh import Mesh
from .expressions import value
from .material import Material
from .revision import Tracked

OPS = ("translate", "rotate", "rotate_x", "rotate_y", "rotate_z", "scale", "matrix")
IDENTITY = np.eye(4, dtype=np.float32)
IDENTITY.flags.writeable = False


def _args(op: str, args: Any, env: Mapping[str, float]) -> list[float]:
    seq = list(args) if isinstance(args, (list, tuple, np.ndarray)) else [args]
    # A finite float is its own value (a - a is 0 only for finite numbers); the rest goes through value().
    return [a if type(a) is float and a - a == 0.0 else value(a, env) for a in seq]


def op_matrix(op: str, args: Any, env: Mapping[str, float]) -> np.ndarray:
    """One transform operation's matrix. Angles in degrees, as in scene files."""
    a = _args(op, args, env)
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
        if isinstance(args, (list, tuple)):
            for a in args:
                if isinstance(a, str):
                    return True
        elif isinstance(args, str):
            return True
    return False


def ops_matrix(ops: Sequence[tuple[str, Any]], env: Mapping[str, float]) -> np.ndarray:
    """The product of the operations' matrices, left to right, as float32.

    Each operation's matrix is :func:`op_matrix`'s (rounded to float32) and the
    product is taken in float64, as ``m @ op_matrix(...)`` would; translate,
    scale and the rotations are applied to the product in Python floats
    instead (only the entries they change), so that a scene file's thousands
    of transforms cost no numpy call per operation. Anything else (``matrix``,
    a wrong argument count, a zero axis) goes through :func:`op_matrix` and
    its errors.
    """
    m = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    for op, args in ops:
        a = _args(op, args, env)
        n = len(a)
        r = None
        if op == "translate" and n == 3:
            t0, t1, t2 = _array("f", a).tolist()
            for row in m:
                row[3] += row[0] * t0 + row[1] * t1 + row[2] * t2
            continue
        if op == "scale" and n in (1, 3):
            s0, s1, s2 = _array("f", a * 3 if n == 1 else a).tolist()
            for row in m:
                row[0] *= s0
                row[1] *= s1
                row[2] *= s2
            continue
        if op == "rotate" and n == 4 and (a[1] != 0.0 or a[2] != 0.0 or a[3] != 0.0):
            r = T._rotation3(math.radians(a[0]), a[1], a[2], a[3])
        elif op in _AXES and n == 1:
            c, s = _array("f", (math.cos(math.radians(a[0])), math.sin(math.radians(a[0])))).tolist()
            r = _AXES[op](c, s)
        if r is None:  # the general product (and op_matrix's checks and errors)
            o = op_matrix(op, args, env).astype(np.float64).tolist()
            m = [[sum(row[k] * o[k][j] for k in range(4)) for j in range(4)] for row in m]
            continue
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = r
        for row in m:
            x, y, z = row[0], row[1], row[2]
            row[0] = x * r00 + y * r10 + z * r20
            row[1] = x * r01 + y * r11 + z * r21
            row[2] = x * r02 + y * r12 + z * r22
    return np.array(m, dtype=np.float32)


# The 3×3 of rotate_x, rotate_y, rotate_z (eqs 3.6–3.8) from c = cos, s = sin (already float32-rounded).
_AXES = {
    "rotate_x": lambda c, s: ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c)),
    "rotate_y": lambda c, s: ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c)),
    "rotate_z": lambda c, s: ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0)),
}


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
        return bool(value(self.visible, env)) if isinstance(self.visible, str) else bool(self.visible)

    def add(self, *children: "Node") -> "Node":
        self.children.extend(children)
        return self

    def walk(self, prefix: str = ""):
        path = f"{prefix}/{self.name}" if prefix else self.name
        yield path, self
        for c in self.children:
            yield from c.walk(path)

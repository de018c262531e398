"""Scene-graph nodes: a mesh, a material and a transform relative to the parent.

A node's transform is either a fixed 4×4 matrix or a list of operations
``[("translate", [x, y, z]), ("rotate", [deg, ax, ay, az]), ...]`` whose
arguments may be expression strings (``"crane.turn"``, ``"time * 30"``),
evaluated each frame. The scene file's form, a list of one-key tables
``[{"translate": [1, 0, 0]}, {"rotate_y": 30}]``, is accepted too. Angles are
in **degrees**, as in scene files (only :mod:`sintesis.transforms`, the book's
matrices, takes radians). The list multiplies left to right, as the book writes
``M = T·R·S``: the last operation is applied to the vertices first.
"""

from __future__ import annotations

import math
from array import array as _array
from dataclasses import dataclass, field
from typing import Any, Iterator, Mapping, Sequence

import numpy as np

from .. import transforms as T
from ..errors import MeshError, ParameterError, SceneError
from ..geometry.mesh import FLOAT32_MAX, Mesh, as_mesh
from .arguments import checked_init
from .expressions import value
from .material import Material
from .revision import Tracked

OPS = ("translate", "rotate", "rotate_x", "rotate_y", "rotate_z", "scale", "matrix")
_COUNTS = {"translate": (3,), "scale": (1, 3), "rotate": (4,), "rotate_x": (1,), "rotate_y": (1,), "rotate_z": (1,),
           "matrix": (16,)}
_FORMS = ("a 4×4 matrix, or a list of operations such as [('translate', [1, 0, 0]), ('rotate_y', 30)] or, as in "
          "scene files, [{'translate': [1, 0, 0]}, {'rotate_y': 30}] (angles in degrees)")


def normalize_transform(t: Any, where: str = "transform") -> Any:
    """A node's ``transform`` in its stored form: None, a float32 (4, 4) array, or a list of ``(op, args)``.

    Accepts a 4×4 array or nested list, ``(op, args)`` pairs and the scene file's one-key tables
    ``{"translate": [1, 0, 0]}``. Operation names and argument counts are checked here (expressions
    are checked when evaluated); anything else is a :class:`~sintesis.errors.ParameterError` naming the forms.
    """
    if t is None:
        return None
    if isinstance(t, np.ndarray) or (isinstance(t, (list, tuple)) and len(t) == 4 and
                                     all(isinstance(r, (list, tuple, np.ndarray)) and len(r) == 4 and
                                         not isinstance(r[0], str) for r in t)):
        try:
            m = np.asarray(t, dtype=np.float32)
        except (TypeError, ValueError):
            raise ParameterError(f"{where}: expected {_FORMS}") from None
        if m.shape != (4, 4) or not np.all(np.isfinite(m)):
            raise ParameterError(f"{where}: a matrix must be 4×4 finite numbers, got shape {m.shape}")
        return m
    if isinstance(t, (dict, tuple)) and t and (isinstance(t, dict) or isinstance(t[0], str)):
        t = [t]  # one operation on its own
    if not isinstance(t, (list, tuple)):
        raise ParameterError(f"{where}: expected {_FORMS}; got a {type(t).__name__}")
    ops = []
    for i, op in enumerate(t):
        if isinstance(op, Mapping):
            if len(op) != 1:
                raise ParameterError(f"{where}[{i}]: a table holds one operation, e.g. {{'translate': [1, 0, 0]}}; "
                                 f"got keys {', '.join(map(str, op)) or 'none'}")
            (name, args), = op.items()
        elif isinstance(op, (list, tuple)) and len(op) == 2 and isinstance(op[0], str):
            name, args = op
        elif isinstance(op, (list, tuple)) and len(op) > 2 and isinstance(op[0], str):
            name, args = op[0], list(op[1:])  # ("translate", 1, 2, 3)
        else:
            raise ParameterError(f"{where}[{i}]: expected an operation ('name', args) or {{'name': args}}, got {op!r}")
        if name not in OPS:
            raise ParameterError(f"{where}[{i}]: unknown transform {name!r}: expected one of {', '.join(OPS)}")
        seq = list(args) if isinstance(args, (list, tuple, np.ndarray)) else [args]
        if name == "matrix" and len(seq) == 4 and all(isinstance(r, (list, tuple, np.ndarray)) for r in seq):
            seq = [x for r in seq for x in r]
        if len(seq) not in _COUNTS[name] or not all(
                isinstance(a, str) or (isinstance(a, (int, float, np.number)) and not isinstance(a, bool)) for a in seq):
            expected = {"translate": "[x, y, z]", "scale": "a number or [sx, sy, sz]",
                        "rotate": "[degrees, x, y, z]", "matrix": "16 numbers, row by row"}.get(name, "degrees")
            raise ParameterError(f"{where}[{i}]: {name}: expected {expected} (numbers or expressions), got {args!r}")
        ops.append((name, seq if len(seq) > 1 or isinstance(args, (list, tuple, np.ndarray)) else seq[0]))
    return ops

IDENTITY = np.eye(4, dtype=np.float32)
IDENTITY.flags.writeable = False


def _args(op: str, args: Any, env: Mapping[str, float]) -> list[float]:
    seq = list(args) if isinstance(args, (list, tuple, np.ndarray)) else [args]
    # A finite float is its own value (a - a is 0 only for finite numbers); the rest goes through value().
    return [a if type(a) is float and a - a == 0.0 else value(a, env) for a in seq]


def _checked_args(op: str, args: Any, env: Mapping[str, float]) -> list[float]:
    """An operation's numbers at ``env``: an expression that fails, or a value beyond float32, names the operation."""
    try:
        a = _args(op, args, env)
    except SceneError as exc:  # an expression that fails: name the operation it belongs to
        raise SceneError(f"transform.{op}: {exc}") from None
    for x in a:
        if not -FLOAT32_MAX <= x <= FLOAT32_MAX:  # a matrix holds float32: 1e300 would become inf
            raise SceneError(f"transform.{op}: {abs(x):g} is beyond the float32 range (±{FLOAT32_MAX:.3g})")
    return a


def op_matrix(op: str, args: Any, env: Mapping[str, float]) -> np.ndarray:  # noqa: C901
    """One transform operation's matrix. Angles in degrees, as in scene files."""
    a = _checked_args(op, args, env)
    if op == "translate" and len(a) == 3:
        return T.translate(a)
    if op == "scale" and len(a) in (1, 3):
        return T.scale(a)
    if op == "rotate" and len(a) == 4:
        if a[1:] == [0.0, 0.0, 0.0]:
            raise ParameterError("rotate: the axis must not be (0, 0, 0)")
        return T.rotate(np.radians(a[0]), a[1:])
    if op in ("rotate_x", "rotate_y", "rotate_z") and len(a) == 1:
        return getattr(T, op)(np.radians(a[0]))
    if op == "matrix" and len(a) == 16:
        return np.asarray(a, dtype=np.float32).reshape(4, 4)
    expected = {"translate": "[x, y, z]", "scale": "a number or [sx, sy, sz]", "rotate": "[degrees, x, y, z]",
                "rotate_x": "degrees", "rotate_y": "degrees", "rotate_z": "degrees",
                "matrix": "16 numbers, row by row"}
    if op not in expected:
        raise ParameterError(f"unknown transform {op!r}: expected one of {', '.join(OPS)}")
    raise ParameterError(f"{op}: expected {expected[op]}, got {args!r}")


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
    its errors. A product beyond float32's range is a :class:`SceneError`.
    """
    m = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    for op, args in ops:
        a = _checked_args(op, args, env)
        n = len(a)
        r = None
        if op == "translate" and n == 3:
            times_translation(m, *_array("f", a).tolist())
            continue
        if op == "scale" and n in (1, 3):
            times_scale(m, *_array("f", a * 3 if n == 1 else a).tolist())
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
        times_rotation(m, r)
    return checked_float32(np.array(m, dtype=np.float64), "transform")


# A 4×4 product as rows of numbers, times one operation, changing only the entries it changes. The entries
# may be floats (ops_matrix: one list) or numpy columns (transform_batch: many lists at once), with the same
# float operations in the same order either way, so both give the same bits.

def times_translation(m: list, t0, t1, t2) -> None:
    """``m ← m · T(t)``."""
    for row in m:
        row[3] = row[3] + (row[0] * t0 + row[1] * t1 + row[2] * t2)


def times_scale(m: list, s0, s1, s2) -> None:
    """``m ← m · S(s)``."""
    for row in m:
        row[0] = row[0] * s0
        row[1] = row[1] * s1
        row[2] = row[2] * s2


def times_rotation(m: list, r) -> None:
    """``m ← m · R``, ``R`` the 3×3 ``((r00, r01, r02), (r10, r11, r12), (r20, r21, r22))``."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = r
    for row in m:
        x, y, z = row[0], row[1], row[2]
        row[0] = x * r00 + y * r10 + z * r20
        row[1] = x * r01 + y * r11 + z * r21
        row[2] = x * r02 + y * r12 + z * r22


def checked_float32(m: np.ndarray, what: str) -> np.ndarray:
    """A matrix as float32, or a :class:`SceneError` when a product overflowed (scale 1e30 twice)."""
    if not np.all(np.isfinite(m)) or np.abs(m).max() > FLOAT32_MAX:
        raise SceneError(f"{what}: the matrix overflows the float32 range (±{FLOAT32_MAX:.3g})")
    return m.astype(np.float32)


# The 3×3 of rotate_x, rotate_y, rotate_z (eqs 3.6–3.8) from c = cos, s = sin (already float32-rounded).
_AXES = {
    "rotate_x": lambda c, s: ((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c)),
    "rotate_y": lambda c, s: ((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c)),
    "rotate_z": lambda c, s: ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0)),
}


@checked_init
@dataclass(eq=False)
class Node(Tracked):
    """A scene-graph node: a mesh drawn with a material, placed by a transform relative to its parent.

    Parameters
    ----------
    name : the node's name (paths join names with ``/``: ``"crane/arm"``).
    mesh : a :class:`~sintesis.geometry.Mesh`, a ``trimesh.Trimesh`` or ``trimesh.Scene``, anything with
        ``vertices`` and ``faces`` arrays, or None for a pure transform (a group).
    material : the :class:`~sintesis.scene.material.Material` (``Material()``, lit light grey, by default).
    transform : None, a 4×4 matrix, or a list of operations, angles in degrees:
        ``[("translate", [1, 0, 0]), ("rotate_y", 30)]`` or the scene file's
        ``[{"translate": [1, 0, 0]}, {"rotate_y": 30}]``; arguments may be expressions (``"time * 30"``).
    children : child nodes, placed relative to this one.
    visible : a bool or an expression.
    """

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

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "transform":
            label = self.__dict__.get("name")
            value = normalize_transform(value, f"{label}: transform" if label else "transform")
        elif name == "mesh" and value is not None and not isinstance(value, Mesh):
            try:
                value = as_mesh(value)
            except MeshError as exc:
                raise ParameterError(f"{self.__dict__.get('name') or 'node'}: mesh: {exc}") from None
        elif name == "material" and not isinstance(value, Material):
            if value is None:
                value = Material()
            elif isinstance(value, str):
                value = Material.named(value)
            else:
                raise ParameterError(f"{self.__dict__.get('name') or 'node'}: material: expected a Material or a "
                                     f"Table 5.1 name such as 'ruby', got a {type(value).__name__}")
        elif name == "children":
            value = list(value) if not isinstance(value, list) else value
            bad = [c for c in value if not isinstance(c, Node)]
            if bad:
                raise ParameterError(f"{self.__dict__.get('name') or 'node'}: children: expected Node objects, "
                                     f"got a {type(bad[0]).__name__}")
        super().__setattr__(name, value)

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
        """Whether the node (and so its children) is drawn at these parameter values."""
        if not isinstance(self.visible, str):
            return bool(self.visible)
        try:
            return bool(value(self.visible, env))
        except SceneError as exc:
            raise SceneError(f"visible: {exc}") from None

    def add(self, *children: "Node") -> "Node":
        """Append children; returns the node (``arm.add(hook)``)."""
        for c in children:
            if not isinstance(c, Node):
                raise SceneError(f"{self.name or 'node'}.add: expected Node objects, got a {type(c).__name__}")
        self.children.extend(children)
        return self

    def walk(self, prefix: str = "") -> "Iterator[tuple[str, Node]]":
        """This node and its descendants, depth first, as ``(path, node)``; path names joined by ``/``."""
        path = f"{prefix}/{self.name}" if prefix else self.name
        yield path, self
        for c in self.children:
            yield from c.walk(path)

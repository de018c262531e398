"""The fixed transforms of many nodes computed at once: one numpy pass per kind of operation list.

A scene file of 10⁵ objects has 10⁵ operation lists such as
``[translate, rotate, scale]`` with plain numbers. :func:`fill_static` groups
the nodes whose lists have the same shape (the same operations with the same
argument counts) and composes each group's matrices with numpy, column by
column, doing exactly the float operations :func:`~sintesis.scene.node.ops_matrix`
does for one list (each operation's matrix rounded to float32, the running
product in float64; cosines and sines from :mod:`math`, as there), so the
matrices are bit-identical to it. Each result goes into the node's cache
(``Node._static``), which :meth:`Node.local_matrix` reads.

Anything this pass does not take — an expression, a ``matrix`` operation, a
wrong argument count, a zero axis, a number or product beyond float32's range
— is left alone: the node's matrix is made by ``ops_matrix`` when first asked
for, with its checks and its one-line errors.
"""

from __future__ import annotations

import math
from typing import Iterable

import numpy as np

from ..geometry.mesh import FLOAT32_MAX
from .node import _AXES, Node, times_rotation, times_scale, times_translation

_SHAPES = {("translate", 3), ("scale", 1), ("scale", 3), ("rotate", 4),
           ("rotate_x", 1), ("rotate_y", 1), ("rotate_z", 1)}
_NUMBERS = frozenset({float, int})  # plain numbers (a bool is not one: ops_matrix refuses it)
_DEG = math.pi / 180.0  # math.radians(x) is x · (π / 180)


def _nodes(roots: Iterable[Node]) -> Iterable[Node]:
    stack = list(roots)[::-1]
    while stack:
        n = stack.pop()
        yield n
        if n.children:
            stack.extend(reversed(n.children))


def fill_static(roots: Iterable[Node]) -> int:
    """Compute and cache the local matrices of the fixed operation lists under ``roots``; how many were filled."""
    groups: dict[tuple, tuple[list, list]] = {}
    for node in _nodes(roots):
        t = node.transform
        if type(t) is not list or not t:
            continue
        cached = node._static
        if cached is not None and cached[0] is t:
            continue
        shape = []
        values: list = []
        try:
            for op, args in t:
                if type(args) is list or type(args) is tuple:
                    shape.append((op, len(args)))
                    values.extend(args)
                else:
                    shape.append((op, 1))
                    values.append(args)
        except (TypeError, ValueError):  # not (op, args) pairs: ops_matrix says what is wrong
            continue
        key = tuple(shape)
        g = groups.get(key)
        if g is None:
            g = groups[key] = ([], [])
        g[0].append(node)
        g[1].append(values)
    filled = 0
    for shape, (nodes, values) in groups.items():
        if not all(s in _SHAPES for s in shape):
            continue  # a matrix, a wrong count, an unknown operation: ops_matrix
        if not {type(x) for v in values for x in v} <= _NUMBERS:  # an expression, a bool, …: those nodes left out
            keep = [i for i, v in enumerate(values) if all(type(x) is float or type(x) is int for x in v)]
            nodes, values = [nodes[i] for i in keep], [values[i] for i in keep]
            if not nodes:
                continue
        filled += _fill(shape, nodes, values)
    return filled


def _f32(a: np.ndarray) -> np.ndarray:
    return a.astype(np.float32).astype(np.float64)


def _cos_sin(degrees: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """cos and sin of the angles as math computes them (rounded to float32 afterwards, as ops_matrix does)."""
    rad = (degrees * _DEG).tolist()
    return _f32(np.array([math.cos(x) for x in rad])), _f32(np.array([math.sin(x) for x in rad]))


def _rotation3(angle: np.ndarray, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> list[list[np.ndarray]]:
    """:func:`sintesis.transforms._rotation3` for arrays of angles (degrees) and axes, the same float operations."""
    n = np.sqrt(x * x + y * y + z * z)
    d0, d1, d2 = x / n, y / n, z / n
    a0, a1, a2 = np.abs(d0), np.abs(d1), np.abs(d2)
    first = (a0 <= a1) & (a0 <= a2)
    second = ~first & (a1 <= a2)
    zero = np.zeros_like(d0)
    e0 = np.where(first, zero, np.where(second, -d2, -d1))
    e1 = np.where(first, -d2, np.where(second, zero, d0))
    e2 = np.where(first, d1, np.where(second, d0, zero))
    ne = np.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
    e0, e1, e2 = e0 / ne, e1 / ne, e2 / ne
    f0, f1, f2 = d1 * e2 - d2 * e1, d2 * e0 - d0 * e2, d0 * e1 - d1 * e0
    c, s = _cos_sin(angle)
    u0, u1, u2 = c * e0 + s * f0, c * e1 + s * f1, c * e2 + s * f2
    w0, w1, w2 = c * f0 - s * e0, c * f1 - s * e1, c * f2 - s * e2
    d, u, w, e, f = (d0, d1, d2), (u0, u1, u2), (w0, w1, w2), (e0, e1, e2), (f0, f1, f2)
    return [[_f32(d[p] * d[q] + u[p] * e[q] + w[p] * f[q]) for q in range(3)] for p in range(3)]


def _fill(shape: tuple, nodes: list[Node], values: list) -> int:
    try:
        v = np.array(values, dtype=np.float64)
    except (OverflowError, ValueError, TypeError):  # an integer beyond float64: ops_matrix says so
        return 0
    count = len(nodes)
    ok = np.all(np.abs(v) <= FLOAT32_MAX, axis=1)  # also false for nan; the rest go through ops_matrix
    m = [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]
    j = 0
    with np.errstate(all="ignore"):
        for op, n in shape:
            a = v[:, j:j + n]
            j += n
            if op == "translate":
                times_translation(m, *(_f32(a[:, k]) for k in range(3)))
                continue
            if op == "scale":
                times_scale(m, *((_f32(a[:, 0]),) * 3 if n == 1 else (_f32(a[:, k]) for k in range(3))))
                continue
            if op == "rotate":
                ok &= (a[:, 1] != 0.0) | (a[:, 2] != 0.0) | (a[:, 3] != 0.0)  # a zero axis: ops_matrix's error
                r = _rotation3(a[:, 0], a[:, 1], a[:, 2], a[:, 3])
            else:
                r = _AXES[op](*_cos_sin(a[:, 0]))
            times_rotation(m, r)
    out = np.empty((count, 4, 4), dtype=np.float64)
    for r in range(4):
        for c in range(4):
            out[:, r, c] = m[r][c]
    flat = out.reshape(count, 16)
    ok &= np.all(np.isfinite(flat), axis=1) & np.all(np.abs(flat) <= FLOAT32_MAX, axis=1)
    with np.errstate(over="ignore"):  # the rows that overflow are not kept
        mats = out.astype(np.float32)
    filled = 0
    for i in np.flatnonzero(ok).tolist():
        node = nodes[i]
        node._static = (node.transform, mats[i])
        filled += 1
    return filled

"""A restricted evaluator for the expressions scene files may contain.

Scene files are data: an expression such as ``"turn * 2"`` or
``"sin(time) * 30"`` is parsed with :mod:`ast` and only numbers, names of
parameters (``time``, ``pi``, the scene's ``[params]``, dotted for nested
tables: ``crane.turn``), arithmetic, comparisons, ``a if c else b`` and a
fixed list of maths functions are allowed. Nothing is ever passed to ``eval``.
"""

from __future__ import annotations

import ast
import math
import operator
from functools import lru_cache
from typing import Mapping

from ..errors import SceneError

MAX_LENGTH = 400

FUNCTIONS = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos,
    "atan": math.atan, "atan2": math.atan2, "sqrt": math.sqrt, "abs": abs, "min": min, "max": max,
    "floor": math.floor, "ceil": math.ceil, "exp": math.exp, "log": math.log, "radians": math.radians,
    "degrees": math.degrees, "fmod": math.fmod,
    "clamp": lambda x, lo, hi: min(max(x, lo), hi),
    "mix": lambda a, b, t: a + (b - a) * t,
    "step": lambda edge, x: 0.0 if x < edge else 1.0,
    "smoothstep": lambda e0, e1, x: (lambda t: t * t * (3 - 2 * t))(min(max((x - e0) / (e1 - e0), 0.0), 1.0)),
}
CONSTANTS = {"pi": math.pi, "e": math.e, "tau": math.tau}
_BINOPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
           ast.Pow: operator.pow, ast.Mod: operator.mod, ast.FloorDiv: operator.floordiv}
_CMPOPS = {ast.Lt: operator.lt, ast.LtE: operator.le, ast.Gt: operator.gt, ast.GtE: operator.ge,
           ast.Eq: operator.eq, ast.NotEq: operator.ne}


def _dotted(node: ast.AST) -> str | None:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        base = _dotted(node.value)
        return f"{base}.{node.attr}" if base else None
    return None


@lru_cache(maxsize=4096)
def parse(text: str) -> ast.Expression:
    if len(text) > MAX_LENGTH:
        raise SceneError(f"expression longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        raise SceneError(f"expression {text!r} does not parse") from None
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Constant, ast.Name, ast.Load,
                                 ast.Attribute, ast.Call, ast.Compare, ast.IfExp, ast.BoolOp, ast.And, ast.Or,
                                 ast.USub, ast.UAdd, ast.Not, *_BINOPS, *_CMPOPS)):
            raise SceneError(f"expression {text!r}: {type(node).__name__} is not allowed")
        if isinstance(node, ast.Constant) and not isinstance(node.value, (int, float)) or \
                isinstance(node, ast.Constant) and isinstance(node.value, bool):
            raise SceneError(f"expression {text!r}: only numbers are allowed as constants")
        if isinstance(node, ast.Call) and (not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS
                                           or node.keywords):
            name = _dotted(node.func) or "?"
            raise SceneError(f"expression {text!r}: unknown function {name!r} (known: {', '.join(sorted(FUNCTIONS))})")
    return tree


def names(text: str) -> set[str]:
    """The parameter names an expression refers to."""
    tree = parse(text)
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Name, ast.Attribute)):
            d = _dotted(node)
            if d and not (isinstance(node, ast.Name) and node.id in FUNCTIONS):
                out.add(d)
    # keep only outermost dotted names
    return {n for n in out if not any(o != n and o.startswith(n + ".") for o in out)}


def evaluate(text: str, env: Mapping[str, float]) -> float:
    """Evaluate an expression with the given names; raise :class:`SceneError` on any problem."""
    tree = parse(text)

    def ev(node: ast.AST):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, (ast.Name, ast.Attribute)):
            name = _dotted(node)
            if name in env:
                return float(env[name])
            if name in CONSTANTS:
                return CONSTANTS[name]
            known = ", ".join(sorted(set(env) | set(CONSTANTS)))
            raise SceneError(f"expression {text!r}: unknown name {name!r} (known: {known})")
        if isinstance(node, ast.UnaryOp):
            v = ev(node.operand)
            return -v if isinstance(node.op, ast.USub) else (float(not v) if isinstance(node.op, ast.Not) else v)
        if isinstance(node, ast.BinOp):
            a, b = ev(node.left), ev(node.right)
            if isinstance(node.op, ast.Pow) and abs(b) > 1024:
                raise SceneError(f"expression {text!r}: exponent {b:g} is too large")
            return float(_BINOPS[type(node.op)](a, b))
        if isinstance(node, ast.Compare):
            left = ev(node.left)
            for op, comp in zip(node.ops, node.comparators):
                right = ev(comp)
                if not _CMPOPS[type(op)](left, right):
                    return 0.0
                left = right
            return 1.0
        if isinstance(node, ast.BoolOp):
            vals = [ev(v) for v in node.values]
            return float(all(vals) if isinstance(node.op, ast.And) else any(vals))
        if isinstance(node, ast.IfExp):
            return ev(node.body) if ev(node.test) else ev(node.orelse)
        if isinstance(node, ast.Call):
            return float(FUNCTIONS[node.func.id](*[ev(a) for a in node.args]))
        raise SceneError(f"expression {text!r}: {type(node).__name__} is not allowed")

    try:
        value = ev(tree)
    except SceneError:
        raise
    except (ZeroDivisionError, OverflowError, ValueError, TypeError) as exc:
        raise SceneError(f"expression {text!r}: {exc}") from None
    if not math.isfinite(value):
        raise SceneError(f"expression {text!r} is not finite ({value})")
    return value


def value(v, env: Mapping[str, float]) -> float:
    """A number, or an expression string evaluated in ``env``."""
    if isinstance(v, str):
        return evaluate(v, env)
    if isinstance(v, bool) or not isinstance(v, (int, float)) and not hasattr(v, "__float__"):
        raise SceneError(f"expected a number or an expression, got {v!r}")
    out = float(v)
    if out != out or out in (float("inf"), float("-inf")):
        raise SceneError(f"expected a finite number, got {v!r}")
    return out

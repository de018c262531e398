"""Primitives (C2.6): cube, sphere, torus, cone, cylinder, plane/grid.

Each is CCW seen from outside, with normals and texture coordinates. The Utah
teapot, built from its Bézier patches, is in :mod:`sintesis.curves.teapot`.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .mesh import Mesh
from ..errors import MeshError
from ..limits import limit


def cube(size: float = 1.0) -> Mesh:
    """Axis-aligned cube of side ``size`` centred at the origin; 24 vertices (one normal per face)."""
    h = size / 2.0
    faces = [  # (normal, u axis, v axis): u × v = normal, so the quad is CCW from outside
        ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
    ]
    pos, nor, uv, idx = [], [], [], []
    for f, (n, u, v) in enumerate(faces):
        n, u, v = map(np.asarray, (n, u, v))
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append((n + su * u + sv * v) * h)
            nor.append(n)
            uv.append(((su + 1) / 2, (sv + 1) / 2))
        b = 4 * f
        idx += [b, b + 1, b + 2, b, b + 2, b + 3]
    return Mesh({"position": pos, "normal": nor, "texcoord": uv}, np.array(idx), name="cube")


def _check(name: str, **counts: int) -> None:
    total = 1
    for k, (v, lo) in counts.items():
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < lo:
            raise MeshError(f"{name}: {k} must be an integer ≥ {lo}, got {v!r}")
        total *= int(v) + 1
    if total > limit("PRIMITIVE_VERTICES"):
        raise MeshError(f"{name}: {' × '.join(f'{k}={v}' for k, (v, _) in counts.items())} makes {total} vertices, "
                        f"over the limit of {limit('PRIMITIVE_VERTICES')} (SINTESIS_MAX_PRIMITIVE_VERTICES)")


def _grid_indices(rows: int, cols: int) -> np.ndarray:
    """Two CCW triangles per cell of a (rows+1)×(cols+1) vertex grid (row-major, u along cols)."""
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = r * (cols + 1) + c
    b, d = a + 1, a + cols + 1
    e = d + 1
    return np.stack([a, b, e, a, e, d], axis=-1).reshape(-1)


def sphere(radius: float = 1.0, segments: int = 32, rings: int = 16) -> Mesh:
    """UV sphere: ``segments`` around Y, ``rings`` from pole to pole."""
    _check("sphere", segments=(segments, 3), rings=(rings, 2))
    v, u = np.meshgrid(np.linspace(0, 1, rings + 1), np.linspace(0, 1, segments + 1), indexing="ij")
    theta, phi = u * 2 * np.pi, v * np.pi  # phi from the south pole (−Y) to the north pole
    n = np.stack([np.sin(phi) * np.sin(theta), -np.cos(phi), np.sin(phi) * np.cos(theta)], axis=-1).reshape(-1, 3)
    uv = np.stack([u, v], axis=-1).reshape(-1, 2)
    return Mesh({"position": n * radius, "normal": n, "texcoord": uv}, _grid_indices(rings, segments), name="sphere")


def torus(radius: float = 1.0, tube: float = 0.3, segments: int = 48, rings: int = 16, *,
          sides: int | None = None) -> Mesh:
    """Torus around Y: ``radius`` to the tube's centre, ``tube`` its radius; ``segments`` around Y (as a
    sphere's), ``rings`` around the tube (``sides``, the older name, is the same)."""
    if sides is not None:
        if rings != 16 and rings != sides:
            raise MeshError(f"torus: rings={rings} and sides={sides} are the same count (sides is its older name)")
        rings = sides
    sides = rings
    _check("torus", segments=(segments, 3), rings=(sides, 3))
    if not 0 < tube < radius:
        raise MeshError(f"torus: need 0 < tube < radius, got tube={tube} radius={radius}")
    v, u = np.meshgrid(np.linspace(0, 1, sides + 1), np.linspace(0, 1, segments + 1), indexing="ij")
    a, b = u * 2 * np.pi, v * 2 * np.pi
    centre = np.stack([np.sin(a), np.zeros_like(a), np.cos(a)], axis=-1)
    n = np.stack([np.cos(b) * np.sin(a), np.sin(b), np.cos(b) * np.cos(a)], axis=-1)
    p = centre * radius + n * tube
    idx = _grid_indices(sides, segments)
    return Mesh({"position": p.reshape(-1, 3), "normal": n.reshape(-1, 3),
                 "texcoord": np.stack([u, v], -1).reshape(-1, 2)}, idx, name="torus")


def _revolve(profile: np.ndarray, normals: np.ndarray, segments: int, name: str) -> Mesh:
    """Revolve a (K, 2) profile of (r, y) points, bottom to top, about Y."""
    k = len(profile)
    u = np.linspace(0, 1, segments + 1)
    theta = u * 2 * np.pi
    s, c = np.sin(theta)[None, :], np.cos(theta)[None, :]
    r, y = profile[:, 0:1], profile[:, 1:2]
    pos = np.stack([r * s, np.broadcast_to(y, (k, segments + 1)), r * c], -1).reshape(-1, 3)
    nr, ny = normals[:, 0:1], normals[:, 1:2]
    nor = np.stack([nr * s, np.broadcast_to(ny, (k, segments + 1)), nr * c], -1).reshape(-1, 3)
    v = np.linspace(0, 1, k)
    uv = np.stack(np.meshgrid(u, v), -1).reshape(-1, 2)
    return Mesh({"position": pos, "normal": nor, "texcoord": uv}, _grid_indices(k - 1, segments), name=name)


def _disk(y: float, radius: float, segments: int, up: bool) -> Mesh:
    theta = np.linspace(0, 2 * np.pi, segments + 1)
    rim = np.stack([radius * np.sin(theta), np.full_like(theta, y), radius * np.cos(theta)], -1)
    pos = np.vstack([[0, y, 0], rim])
    nor = np.tile([0, 1 if up else -1, 0], (len(pos), 1))
    uv = np.vstack([[0.5, 0.5], np.c_[0.5 + 0.5 * np.sin(theta), 0.5 + 0.5 * np.cos(theta)]])
    i = np.arange(1, segments + 1)
    tri = np.stack([np.zeros_like(i), i, i + 1], -1) if up else np.stack([np.zeros_like(i), i + 1, i], -1)
    return Mesh({"position": pos, "normal": nor, "texcoord": uv}, tri.reshape(-1))


def cylinder(radius: float = 0.5, height: float = 1.0, segments: int = 32, caps: bool = True) -> Mesh:
    """Cylinder along Y from y = 0 to y = height (the book's habit: base on the XZ plane)."""
    _check("cylinder", segments=(segments, 3))
    side = _revolve(np.array([[radius, 0.0], [radius, height]]), np.array([[1.0, 0.0], [1.0, 0.0]]), segments, "cylinder")
    parts = [side] + ([_disk(0.0, radius, segments, False), _disk(height, radius, segments, True)] if caps else [])
    m = Mesh.merge(parts)
    m.name = "cylinder"
    return m


def cone(radius: float = 0.5, height: float = 1.0, segments: int = 32, cap: bool = True) -> Mesh:
    """Cone along Y, base at y = 0, apex at y = height."""
    _check("cone", segments=(segments, 3))
    slope = np.array([height, radius]) / np.hypot(height, radius)
    # Apex as a ring of tiny radius so every apex vertex keeps its own normal.
    side = _revolve(np.array([[radius, 0.0], [0.0, height]]), np.array([slope, slope]), segments, "cone")
    m = Mesh.merge([side] + ([_disk(0.0, radius, segments, False)] if cap else []))
    m.name = "cone"
    return m


def plane(size: float | tuple[float, float] = 1.0, divisions: int | tuple[int, int] = 1) -> Mesh:
    """Square grid on XZ facing +Y, centred at the origin (a receiver, a mirror, a floor)."""
    sx, sz = (size, size) if np.isscalar(size) else size
    nx, nz = (divisions, divisions) if np.isscalar(divisions) else divisions
    _check("plane", divisions_x=(nx, 1), divisions_z=(nz, 1))
    v, u = np.meshgrid(np.linspace(0, 1, int(nz) + 1), np.linspace(0, 1, int(nx) + 1), indexing="ij")
    pos = np.stack([(u - 0.5) * sx, np.zeros_like(u), (0.5 - v) * sz], -1).reshape(-1, 3)
    nor = np.tile([0.0, 1.0, 0.0], (len(pos), 1))
    return Mesh({"position": pos, "normal": nor, "texcoord": np.stack([u, v], -1).reshape(-1, 2)},
                _grid_indices(int(nz), int(nx)), name="plane")


def quad() -> Mesh:
    """The unit square in XY facing +Z, from (−1,−1) to (1,1): full-screen passes and image planes."""
    pos = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    return Mesh({"position": pos, "normal": [(0, 0, 1)] * 4, "texcoord": [(0, 0), (1, 0), (1, 1), (0, 1)]},
                np.array([0, 1, 2, 0, 2, 3]), name="quad")


def axes(length: float = 1.0) -> Mesh:
    """The coordinate axes as three coloured lines: X red, Y green, Z blue (as the book draws them)."""
    pos = [(0, 0, 0), (length, 0, 0), (0, 0, 0), (0, length, 0), (0, 0, 0), (0, 0, length)]
    col = [(1, 0, 0), (1, 0, 0), (0, 0.7, 0), (0, 0.7, 0), (0, 0, 1), (0, 0, 1)]
    return Mesh({"position": pos, "color": col}, mode="lines", name="axes")


PRIMITIVES: dict[str, Callable[..., Mesh]] = {
    "axes": axes,
    "cube": cube, "sphere": sphere, "torus": torus, "cone": cone, "cylinder": cylinder,
    "plane": plane, "quad": quad,
}


def register_primitive(name: str, factory: Callable[..., Mesh]) -> None:
    """Make ``mesh = "name"`` available in scene files (the teapot registers itself so)."""
    PRIMITIVES[name] = factory


def is_primitive(name) -> bool:
    """Whether ``name`` is a built-in mesh: a primitive here or one another package registers (the teapot)."""
    if not isinstance(name, str):
        return False
    if name not in PRIMITIVES:
        _load_plugins()
    return name in PRIMITIVES


def primitive_keywords(name: str) -> list[str]:
    """The keywords a primitive takes (``["radius", "segments", "rings"]`` for the sphere), in order."""
    import inspect
    if name not in PRIMITIVES:
        _load_plugins()
    sig = inspect.signature(PRIMITIVES[name])
    return [p.name for p in sig.parameters.values() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]


def make_primitive(name: str, **params) -> Mesh:
    """A primitive mesh by name (``cube``, ``sphere``, ``torus``, …, ``teapot``) with its parameters.

    The counts have the same names on every primitive: ``segments`` around the Y axis (sphere, torus,
    cylinder, cone), ``rings`` across them (a sphere's from pole to pole, a torus's around the tube) and
    ``divisions`` for a grid (plane, and each teapot patch). An unknown keyword is an error that lists
    the ones the primitive takes.
    """
    from ..errors import did_you_mean
    if name not in PRIMITIVES:
        _load_plugins()
    if name not in PRIMITIVES:
        raise MeshError(f"unknown primitive {name!r}{did_you_mean(name, PRIMITIVES)}: expected one of "
                        f"{', '.join(sorted(PRIMITIVES))} or a mesh file path")
    import inspect
    sig = inspect.signature(PRIMITIVES[name])
    if not any(p.kind == p.VAR_KEYWORD for p in sig.parameters.values()):
        known = primitive_keywords(name)
        for key in params:
            if key not in known:
                raise MeshError(f"primitive {name!r}: unknown keyword {key!r}{did_you_mean(key, known)} "
                                f"(it takes {', '.join(known) or 'none'})")
    try:
        return PRIMITIVES[name](**params)
    except TypeError as exc:
        raise MeshError(f"primitive {name!r}: {exc}") from None


def _load_plugins() -> None:
    """Primitives defined by other packages of sintesis (the teapot, in curves)."""
    import importlib
    for mod in ("sintesis.curves.teapot",):
        try:
            importlib.import_module(mod)
        except ImportError:
            pass

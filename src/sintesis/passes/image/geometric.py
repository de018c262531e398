"""Geometric image transforms (section 9.4) and the swirl of Figure 9.1.

- flips and scaling move the corners of the textured full-screen triangle in
  the vertex shader (Exercise 9.4); a scaled image is drawn into a framebuffer of
  ``round(factor · size)``, keeping the aspect ratio, with linear filtering;
- warping draws a grid mesh whose vertices are displaced while their texture
  coordinates stay put (Figure 9.5);
- morphing moves every vertex of a mesh on image A towards its place on image
  B while the two images cross-fade (section 9.4).

Mesh coordinates are pixels, x to the right and y down the image's rows, with
the image's corners at (0, 0) and (width, height).

Displacement files (``--displace``) hold one (dx, dy) offset in pixels per
grid vertex, vertices in rows from the top-left corner: a ``.npy`` array of
shape (rows + 1, cols + 1, 2), or a text file (``.txt``, ``.csv``) with one
``dx dy`` pair per line, (rows + 1) · (cols + 1) lines, ``#`` comments allowed.
Correspondence files for morphing hold one point pair per line,
``xa ya xb yb`` in pixels: the point (xa, ya) of image A is (xb, yb) of image B.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...errors import ParameterError
from ...limits import limit
from ...gl.context import Context
from ...gl.resources import MODES
from ...gl.sampling import set_sampling
from .core import Pass, fullscreen

MAX_GRID = 1024
DEFAULT_GRID = (16, 16)


def _positive(value, what: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{what} must be a number, got {value!r}") from None
    if not np.isfinite(v) or v <= 0:
        raise ParameterError(f"{what} must be > 0, got {value!r}")
    return v


def scaled_size(size: tuple[int, int], factor: float) -> tuple[int, int]:
    """round(factor · width), round(factor · height), halves up, at least 1."""
    return tuple(max(1, int(math.floor(factor * s + 0.5))) for s in size)


@dataclass
class Flip(Pass):
    """Mirror the image left–right (``horizontal``) or top–bottom (``vertical``), or both."""

    horizontal: bool = False
    vertical: bool = False
    name = "flip"
    halo = None

    def __post_init__(self):
        if isinstance(self.horizontal, str):  # flip("horizontal"), chain step "flip:vertical"
            which = self.horizontal
            if which not in ("horizontal", "vertical", "both"):
                raise ParameterError(f"flip {which!r}: expected horizontal, vertical or both")
            self.horizontal = which in ("horizontal", "both")
            self.vertical = self.vertical or which in ("vertical", "both")
        if not (self.horizontal or self.vertical):
            raise ParameterError("flip needs a direction: horizontal or vertical")

    def apply(self, gl, sources, out, pool):
        prog = gl.program("transform")
        set_sampling(sources[0], "nearest")
        m = np.diag([-1.0 if self.horizontal else 1.0, -1.0 if self.vertical else 1.0, 1.0])
        fullscreen(gl, prog, {"image": sources[0]}, out, {"transform": m})

    def describe(self):
        return "flip " + ("both" if self.horizontal and self.vertical else "horizontal" if self.horizontal else "vertical")


@dataclass
class Scale(Pass):
    """Scale by ``factor`` keeping the aspect ratio: output round(factor · size), linear filtering."""

    factor: float = 0.5
    name = "scale"
    halo = None

    def __post_init__(self):
        self.factor = _positive(self.factor, "scale factor")

    def output_size(self, size):
        return scaled_size(size, self.factor)

    def apply(self, gl, sources, out, pool):
        # The full-screen triangle fills a framebuffer of the scaled size: the scale is in the viewport.
        prog = gl.program("transform")
        set_sampling(sources[0], "linear")
        fullscreen(gl, prog, {"image": sources[0]}, out, {"transform": np.eye(3)})

    def describe(self):
        return f"scale {self.factor:g}"


@dataclass
class Swirl(Pass):
    """Figure 9.1: turn by ``angle · (1 − r / R)²`` inside a circle of radius R about ``center``.

    ``radius`` is a fraction of the shorter side, ``center`` a fraction of
    (width, height) (default the middle); the angle in degrees, as every angle a user
    gives outside :mod:`sintesis.transforms` (the shader takes radians).
    """

    angle: float = 180.0
    radius: float = 0.5
    center: tuple[float, float] = (0.5, 0.5)
    name = "swirl"
    halo = None

    def __post_init__(self):
        try:
            self.angle = float(self.angle)
        except (TypeError, ValueError):
            raise ParameterError(f"swirl angle must be a number, got {self.angle!r}") from None
        if not np.isfinite(self.angle):
            raise ParameterError(f"swirl angle must be finite, got {self.angle!r}")
        self.radius = _positive(self.radius, "swirl radius")
        c = np.asarray(self.center, dtype=np.float64).ravel()
        if c.size != 2 or not np.all(np.isfinite(c)):
            raise ParameterError(f"swirl center must be two numbers, got {self.center!r}")
        self.center = (float(c[0]), float(c[1]))

    def pixels(self, size: tuple[int, int]) -> tuple[tuple[float, float], float]:
        """Centre and radius in pixels for an image of ``size`` (width, height)."""
        w, h = size
        return (self.center[0] * w, self.center[1] * h), self.radius * min(w, h)

    def apply(self, gl, sources, out, pool):
        src = sources[0]
        size = (src.width, src.height)
        c, r = self.pixels(size)
        set_sampling(src, "linear")
        fullscreen(gl, gl.program("swirl"), {"image": src}, out,
                   {"size": size, "center": c, "radius": r, "angle": math.radians(self.angle)})

    def describe(self):
        return f"swirl {self.angle:g}"


# --------------------------------------------------------------------------- meshes

def parse_grid(text) -> tuple[int, int]:
    """``"16x16"`` (columns × rows of cells) or a pair → (cols, rows)."""
    if isinstance(text, str):
        m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text)
        if not m:
            raise ParameterError(f"grid {text!r}: expected COLSxROWS, e.g. 16x16")
        cols, rows = int(m.group(1)), int(m.group(2))
    else:
        try:
            cols, rows = (int(v) for v in text)
        except (TypeError, ValueError):
            raise ParameterError(f"grid must be (cols, rows), got {text!r}") from None
    if not (1 <= cols <= MAX_GRID and 1 <= rows <= MAX_GRID):
        raise ParameterError(f"grid {cols}x{rows}: each side must be 1..{MAX_GRID} cells")
    return cols, rows


def grid_vertices(grid: tuple[int, int], size: tuple[int, int]) -> np.ndarray:
    """Vertex positions (rows + 1, cols + 1, 2) in pixels of a regular grid over the image."""
    cols, rows = grid
    w, h = size
    ys, xs = np.meshgrid(np.linspace(0.0, h, rows + 1), np.linspace(0.0, w, cols + 1), indexing="ij")
    return np.stack([xs, ys], axis=-1)


def grid_indices(grid: tuple[int, int]) -> np.ndarray:
    """Two triangles per cell, vertices numbered in rows from the top-left."""
    cols, rows = grid
    k = np.arange((rows + 1) * (cols + 1)).reshape(rows + 1, cols + 1)
    a, b, c, d = k[:-1, :-1], k[:-1, 1:], k[1:, :-1], k[1:, 1:]
    return np.stack([a, b, d, a, d, c], axis=-1).reshape(-1).astype(np.uint32)


RIPPLE_PHASE = math.pi / 4  # never a multiple of π at grid vertices for the default waves: see ripple()


def check_ripple_grid(grid: tuple[int, int]) -> None:
    """The ripple moves only inner vertices (the border stays put): it needs at least 2 × 2 cells."""
    cols, rows = grid
    if cols < 2 or rows < 2:
        raise ParameterError(f"warp ripple: a {cols}x{rows} grid has no inner vertex to move (the border stays put); "
                             "use at least 2x2 cells")


def ripple(grid: tuple[int, int], size: tuple[int, int], amplitude: float = 0.03, waves: float = 2.0,
           phase: float = RIPPLE_PHASE) -> np.ndarray:
    """Built-in warp: sine waves across the image, ``amplitude`` a fraction of the shorter side.

    The waves fade out towards the border, so the mesh still covers the frame.
    Vertex k of n along a side sits at t = k / n, where a wave without
    ``phase`` is sin(2π · waves · k / n): zero at every vertex when 2 · waves / n
    is a whole number (4 × 4 cells with two waves), and the image would not
    move. The default phase of π/4 leaves at least one vertex of every grid of
    2 × 2 cells or more at 0.7 of the amplitude or more (with two waves).
    """
    check_ripple_grid(grid)
    v = grid_vertices(grid, size)
    w, h = size
    u, t = v[..., 0] / w, v[..., 1] / h
    envelope = np.sin(np.pi * u) * np.sin(np.pi * t)
    a = amplitude * min(w, h) * envelope
    return np.stack([a * np.sin(2 * np.pi * waves * t + phase), a * np.sin(2 * np.pi * waves * u + phase)], axis=-1)


WARP_FUNCTIONS = {"ripple": ripple}


def check_displacement(d, grid: tuple[int, int] | None, what: str = "displacement") -> tuple[np.ndarray, tuple[int, int]]:
    """Validate per-vertex offsets; (rows + 1, cols + 1, 2) or (N, 2) with ``grid`` given."""
    try:
        a = np.asarray(d, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: expected numbers") from None
    if a.ndim == 3 and a.shape[2] == 2 and a.shape[0] >= 2 and a.shape[1] >= 2:
        g = (a.shape[1] - 1, a.shape[0] - 1)
        if grid is not None and tuple(grid) != g:
            raise ParameterError(f"{what}: offsets for a {g[0]}x{g[1]} grid, but the grid is {grid[0]}x{grid[1]}")
        grid = g
    elif a.ndim == 2 and a.shape[1] == 2:
        if grid is None:
            raise ParameterError(f"{what}: {a.shape[0]} offsets in a list need the grid size (--grid COLSxROWS)")
        need = (grid[0] + 1) * (grid[1] + 1)
        if a.shape[0] != need:
            raise ParameterError(f"{what}: {a.shape[0]} offsets, but a {grid[0]}x{grid[1]} grid has {need} vertices")
        a = a.reshape(grid[1] + 1, grid[0] + 1, 2)
    else:
        raise ParameterError(f"{what}: shape {a.shape}, expected (rows+1, cols+1, 2) or (N, 2)")
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"{what}: offsets must be finite numbers")
    parse_grid(grid)
    return a, grid


def load_displacement(path: str | Path, grid: tuple[int, int] | None = None) -> tuple[np.ndarray, tuple[int, int]]:
    """Read a displacement file (see the module docstring)."""
    p = Path(path)
    if not p.is_file():
        raise ParameterError(f"{p}: no such displacement file")
    if p.suffix.lower() != ".npy" and p.stat().st_size > limit("ARRAY_BYTES"):
        raise ParameterError(f"{p}: a displacement text file larger than {limit('ARRAY_BYTES'):,} bytes "
                             f"(SINTESIS_MAX_ARRAY_BYTES)")
    try:
        if p.suffix.lower() == ".npy":
            from ...scene.arrays import read_npy
            a = read_npy(p, str(p), ParameterError)  # shape × itemsize from the header, before any allocation
        else:
            a = np.loadtxt(p, dtype=np.float64, comments="#", delimiter=None if p.suffix.lower() != ".csv" else ",",
                           ndmin=2)
    except (OSError, ValueError, EOFError, UnicodeDecodeError) as exc:
        raise ParameterError(f"{p}: not a displacement file ({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})") from None
    return check_displacement(a, grid, what=str(p))


def load_pairs(path: str | Path) -> np.ndarray:
    """Read a correspondence file: (N, 4) rows ``xa ya xb yb`` in pixels."""
    p = Path(path)
    if not p.is_file():
        raise ParameterError(f"{p}: no such correspondence file")
    try:
        a = np.loadtxt(p, dtype=np.float64, comments="#", delimiter="," if p.suffix.lower() == ".csv" else None, ndmin=2)
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        raise ParameterError(f"{p}: not a correspondence file ({str(exc).splitlines()[0] if str(exc) else type(exc).__name__})") from None
    return check_pairs(a, str(p))


def check_pairs(pairs, what: str = "point pairs") -> np.ndarray:
    try:
        a = np.asarray(pairs, dtype=np.float64).reshape(-1, 4) if np.size(pairs) else np.zeros((0, 4))
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: expected rows of four numbers xa ya xb yb") from None
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"{what}: point coordinates must be finite")
    return a


def pin_border(d: np.ndarray) -> np.ndarray:
    """Zero the offsets that would pull the mesh's border off the frame's edges."""
    d = d.copy()
    d[:, 0, 0] = d[:, -1, 0] = 0.0   # left and right columns move only up and down
    d[0, :, 1] = d[-1, :, 1] = 0.0   # top and bottom rows move only sideways
    return d


def displacement_from_pairs(pairs: np.ndarray, grid: tuple[int, int], size: tuple[int, int]) -> np.ndarray:
    """Offsets at the grid vertices that carry each point A of ``pairs`` to its B.

    A Gaussian radial-basis interpolation of the pairs' offsets (and of zero
    offset at the corners and edge midpoints), with the border pinned, so the
    mesh on image B is a smooth deformation of the regular mesh on image A.
    """
    w, h = size
    verts = grid_vertices(grid, size)
    if len(pairs) == 0:
        return np.zeros_like(verts)
    anchors = np.array([[0, 0], [w, 0], [0, h], [w, h], [w / 2, 0], [w / 2, h], [0, h / 2], [w, h / 2]], float)
    centres = np.concatenate([pairs[:, :2], anchors])
    values = np.concatenate([pairs[:, 2:] - pairs[:, :2], np.zeros_like(anchors)])
    sigma = 0.25 * min(w, h)

    def phi(p, q):
        d2 = ((p[:, None, :] - q[None, :, :]) ** 2).sum(-1)
        return np.exp(-d2 / (2 * sigma * sigma))

    system = phi(centres, centres) + 1e-6 * np.eye(len(centres))
    weights = np.linalg.lstsq(system, values, rcond=None)[0]
    flat = verts.reshape(-1, 2)
    d = (phi(flat, centres) @ weights).reshape(verts.shape)
    return pin_border(d)


class _GridMesh:
    """A vertex and index buffer for one draw of a grid mesh; released after the draw."""

    def __init__(self, ctx: Context, program, arrays: dict[str, np.ndarray], grid: tuple[int, int]):
        data = np.concatenate([a.reshape(-1, 2) for a in arrays.values()], axis=1).astype("f4")
        self.vbo = ctx.buffer(np.ascontiguousarray(data).tobytes())
        self.ibo = ctx.buffer(grid_indices(grid).tobytes())
        layout = " ".join(["2f"] * len(arrays))
        self.vao = ctx.vertex_array(program.gl, [(self.vbo, layout, *arrays)], self.ibo, index_element_size=4)

    def render(self) -> None:
        self.vao.render(MODES["triangles"])

    def release(self) -> None:
        self.vao.release()
        self.ibo.release()
        self.vbo.release()


def _draw_mesh(gl, program, arrays, grid, textures, out, uniforms) -> None:
    for unit, (name, tex) in enumerate(textures.items()):
        tex.use(unit)
        program[name] = unit
    for k, v in uniforms.items():
        program[k] = v
    mesh = _GridMesh(gl.ctx, program, arrays, grid)
    try:
        with out.drawing(clear=(0.0, 0.0, 0.0, 0.0)):  # what the mesh leaves uncovered is transparent
            mesh.render()
    finally:
        mesh.release()


@dataclass
class Warp(Pass):
    """Figure 9.5: draw the image on a grid mesh whose vertices are moved by ``displacement`` (pixels).

    ``displacement`` is an array (rows + 1, cols + 1, 2), the name of a
    built-in function (``"ripple"``), or None (no change).
    """

    displacement: object = "ripple"
    grid: tuple[int, int] | str | None = None   # default 16 × 16, or the displacement array's
    name = "warp"
    halo = None

    def __post_init__(self):
        given = self.displacement is not None and not isinstance(self.displacement, str)
        self.grid = parse_grid(self.grid) if self.grid is not None else (None if given else DEFAULT_GRID)
        if isinstance(self.displacement, str):
            if self.displacement not in WARP_FUNCTIONS:
                raise ParameterError(f"warp function {self.displacement!r}: expected one of {', '.join(WARP_FUNCTIONS)}")
            if self.displacement == "ripple":
                check_ripple_grid(self.grid)  # before any drawing: a grid the ripple cannot move says so
        elif self.displacement is not None:
            self.displacement, self.grid = check_displacement(self.displacement, self.grid)

    def offsets(self, size: tuple[int, int]) -> np.ndarray:
        if self.displacement is None:
            return np.zeros(grid_vertices(self.grid, size).shape)
        if isinstance(self.displacement, str):
            return WARP_FUNCTIONS[self.displacement](self.grid, size)
        return self.displacement

    def apply(self, gl, sources, out, pool):
        src = sources[0]
        size = (src.width, src.height)
        base = grid_vertices(self.grid, size)
        prog = gl.program("warp")
        set_sampling(src, "linear")
        _draw_mesh(gl, prog, {"in_position": base + self.offsets(size), "in_texcoord": base / np.array(size, float)},
                   self.grid, {"image": src}, out, {"size": size})


@dataclass
class Morph(Pass):
    """Section 9.4: frame ``t`` of the morph from image A to image B.

    The mesh on A is a regular ``grid``; the mesh on B is that grid moved by
    ``displacement`` (pixels) or by the offsets interpolated from point
    ``pairs`` (N × [xa, ya, xb, yb]). With neither, both meshes are the same and
    the morph is a cross-dissolve.
    """

    t: float = 0.5
    grid: tuple[int, int] | str = (16, 16)
    displacement: object = None
    pairs: object = None
    name = "morph"
    inputs = 2
    halo = None

    def __post_init__(self):
        try:
            self.t = float(self.t)
        except (TypeError, ValueError):
            raise ParameterError(f"morph t must be a number, got {self.t!r}") from None
        if not 0.0 <= self.t <= 1.0:
            raise ParameterError(f"morph t must be in [0, 1], got {self.t:g}")
        self.grid = parse_grid(self.grid)
        if self.displacement is not None and self.pairs is not None:
            raise ParameterError("morph takes a displacement or point pairs, not both")
        if self.displacement is not None:
            self.displacement, self.grid = check_displacement(self.displacement, self.grid)
        if self.pairs is not None:
            self.pairs = check_pairs(self.pairs)

    def meshes(self, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
        """Vertex positions of the mesh on A and on B (pixels)."""
        a = grid_vertices(self.grid, size)
        if self.displacement is not None:
            return a, a + self.displacement
        if self.pairs is not None:
            return a, a + displacement_from_pairs(self.pairs, self.grid, size)
        return a, a.copy()

    def apply(self, gl, sources, out, pool):
        size = (sources[0].width, sources[0].height)
        pa, pb = self.meshes(size)
        for s in sources:
            set_sampling(s, "linear")
        _draw_mesh(gl, gl.program("morph"), {"in_position_a": pa, "in_position_b": pb}, self.grid,
                   {"image_a": sources[0], "image_b": sources[1]}, out, {"size": size, "t": self.t})

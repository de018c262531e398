"""GPU particle systems (section 12.3): the data, made once on the CPU.

Each particle has a birth time, a lifetime, an initial position and velocity,
a tint and four random numbers. They are generated once from a seed
(``numpy.random.default_rng``, the same numbers on every machine), uploaded
once into a buffer object, and from then on the **vertex shader** decides at
every frame, from the global time alone, whether the particle is unborn
(``t < birth``), alive or dead (``t ≥ birth + lifetime``) and where it is::

    age = t − birth                      (with loop: age mod lifetime once born)
    p   = p0 + v0·age + ½·g·age²  +  strength·(2·noise(rand + p·scale + speed·t) − 1)·min(age, 1)

the last term being the noise texture "accessed with the time so as not to
read always the same value" that the book uses to move living particles.
Colour and size follow the life fraction ``age / lifetime`` through up to 8
evenly spaced stops. Per frame the CPU only sets uniforms (time, camera).

Beyond the book, ``mode = "simulate"`` integrates forces (gravity, drag, the
noise as a force) and bounces on a ground plane in a transform-feedback
vertex shader, stepping with a fixed ``dt`` from time 0, so frame ``k`` is
still a function of its time only (rendering out of order re-simulates from
the start; in order it continues).

Scene files::

    [[particles]]
    name = "fire"
    count = 20000
    emitter = { shape = "disc", radius = 0.4 }          # point | disc | box | sphere | grid
    birth = { distribution = "even", min = 0.0, max = 4.0 }
    lifetime = [0.8, 1.6]                                 # [min, max] is uniform
    loop = true
    velocity = { direction = [0, 1, 0], speed = [1.0, 2.0], spread = 15 }
    gravity = [0, 0.5, 0]
    color = [[1, 0.9, 0.4, 1], [1, 0.3, 0.05, 0.8], [0.2, 0.2, 0.2, 0]]
    size = [0.15, 0.35, 0.05]
    render = "billboard"                                  # or "point", "quad"
    sprite = "soft"                                       # square | round | soft; texture = "file.png"
    blend = "additive"
    noise = { strength = 0.2, scale = 0.5, speed = 0.3 }

Distributions (``birth``, ``lifetime``, ``velocity.speed``): a number
(constant), ``[min, max]`` (uniform) or a table with ``distribution`` one of
``"constant"`` (``value``), ``"uniform"`` (``min``, ``max``), ``"normal"``
(``mean``, ``std``, optional ``min``/``max`` clip) or ``"even"`` (``min``,
``max``: evenly spaced in particle order, a steady emission rate).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..limits import limit
from ..scene.sections.animation import MAX_PARTICLES, MAX_STOPS, ParticleSection
from .distributions import DISTRIBUTIONS, check_distribution, draw as _draw

MIN_LIFETIME = 1e-4


def _unit(v, what: str) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(a)
    if n == 0 or not np.isfinite(n):
        raise ParameterError(f"{what} must be a non-zero vector, got {list(v)!r}")
    return a / n


def plane_basis(normal) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors (a, b) spanning the plane ⟂ ``normal`` with a × b = normal (a = +X for Y and Z normals)."""
    n = _unit(normal, "normal")
    helper = np.array([0.0, 0.0, -1.0]) if abs(n[1]) > 0.9 else np.array([0.0, 1.0, 0.0])
    a = np.cross(helper, n)
    a /= np.linalg.norm(a)
    return a, np.cross(n, a)


def _cone(rng, d: np.ndarray, spread_deg: float, n: int) -> np.ndarray:
    """Unit vectors uniformly distributed in the cone of half-angle ``spread`` around ``d`` (n, 3)."""
    if spread_deg <= 0:
        return np.tile(d, (n, 1))
    c = rng.uniform(np.cos(np.radians(spread_deg)), 1.0, n)
    phi = rng.uniform(0.0, 2 * np.pi, n)
    s = np.sqrt(np.maximum(0.0, 1 - c * c))
    a, b = plane_basis(d)
    return c[:, None] * d + s[:, None] * (np.cos(phi)[:, None] * a + np.sin(phi)[:, None] * b)


def _stops(values, width: int, what: str) -> np.ndarray:
    a = np.asarray(values, dtype=np.float32)
    if a.ndim == 1:
        a = a[:, None]
    if width == 4 and a.shape[1] == 3:
        a = np.concatenate([a, np.ones((len(a), 1), np.float32)], axis=1)
    if not 1 <= len(a) <= MAX_STOPS or a.shape[1] != width:
        raise ParameterError(f"{what}: 1..{MAX_STOPS} stops of {width} numbers each")
    return a


@dataclass
class ParticleSystem:
    """Per-particle arrays (uploaded once) and the system's shared settings (uniforms).

    Build one from a scene section with :meth:`from_section`, or give the
    arrays directly (``position``, ``velocity`` (N, 3), ``birth``, ``lifetime`` (N,),
    optionally ``tint`` (N, 4) and ``random`` (N, 4) in [0, 1)).
    """

    position: np.ndarray
    velocity: np.ndarray
    birth: np.ndarray
    lifetime: np.ndarray
    tint: np.ndarray | None = None
    random: np.ndarray | None = None
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    color_stops: np.ndarray = field(default_factory=lambda: np.ones((1, 4), np.float32))
    size_stops: np.ndarray = field(default_factory=lambda: np.full((1, 1), 0.1, np.float32))
    loop: bool = False
    render: str = "billboard"
    sprite: str = "soft"
    texture: np.ndarray | None = None  # (H, W, C) uint8, first row at the top
    blend: str = "additive"
    depth_write: bool = False
    noise_strength: float = 0.0
    noise_scale: float = 1.0
    noise_speed: float = 0.25
    noise_seed: int = 0
    facing: tuple[float, float, float] = (0.0, 0.0, 1.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    wave: tuple[float, float, float] | None = None  # amplitude, frequency, speed
    wave_segments: int = 8
    mode: str = "analytic"
    dt: float = 1.0 / 120.0
    ground: float | None = None
    restitution: float = 0.5
    friction: float = 0.2
    drag: float = 0.0
    name: str = ""

    def __post_init__(self):
        label = f"particles {self.name!r}" if self.name else "particles"
        self.position = np.ascontiguousarray(self.position, dtype=np.float32).reshape(-1, 3)
        n = len(self.position)
        if not 1 <= n <= limit("PARTICLES"):
            raise ParameterError(f"{label}: {n:,} particles; expected 1 to {limit('PARTICLES'):,} (SINTESIS_MAX_PARTICLES)")
        self.velocity = np.ascontiguousarray(self.velocity, dtype=np.float32).reshape(-1, 3)
        self.birth = np.ascontiguousarray(self.birth, dtype=np.float32).reshape(-1)
        self.lifetime = np.ascontiguousarray(self.lifetime, dtype=np.float32).reshape(-1)
        if self.tint is None:
            self.tint = np.ones((n, 4), np.float32)
        self.tint = np.ascontiguousarray(self.tint, dtype=np.float32).reshape(n, -1)
        if self.tint.shape[1] == 3:
            self.tint = np.concatenate([self.tint, np.ones((n, 1), np.float32)], axis=1)
        if self.random is None:
            self.random = np.random.default_rng(0).random((n, 4), dtype=np.float32)
        self.random = np.ascontiguousarray(self.random, dtype=np.float32).reshape(n, 4)
        for k in ("velocity", "birth", "lifetime", "tint"):
            if len(getattr(self, k)) != n:
                raise ParameterError(f"{label}: {k} has {len(getattr(self, k))} rows, position has {n}")
        for k in ("position", "velocity", "birth", "lifetime", "tint", "random"):
            if not np.all(np.isfinite(getattr(self, k))):
                raise ParameterError(f"{label}: {k} has NaN or infinite values")
        if np.any(self.lifetime <= 0):
            raise ParameterError(f"{label}: every lifetime must be > 0")
        self.color_stops = _stops(self.color_stops, 4, f"{label}: color")
        self.size_stops = _stops(self.size_stops, 1, f"{label}: size")
        for k, allowed in (("render", ("billboard", "point", "quad")), ("sprite", ("square", "round", "soft")),
                           ("blend", ("additive", "alpha")), ("mode", ("analytic", "simulate"))):
            if getattr(self, k) not in allowed:
                raise ParameterError(f"{label}: {k} {getattr(self, k)!r}: expected one of {', '.join(allowed)}")
        if self.mode == "simulate" and self.wave is not None:
            raise ParameterError(f"{label}: wave is not available with mode = 'simulate'")

    @property
    def count(self) -> int:
        """The number of particles."""
        return len(self.position)

    # --- from a scene section ------------------------------------------------------
    @classmethod
    def from_section(cls, s: ParticleSection, base: Path | None = None) -> "ParticleSystem":
        """Generate the particles a ``[[particles]]`` section describes (deterministic from ``seed``)."""
        label = f"particles {s.name!r}" if s.name else "particles"
        n = s.count
        rng = np.random.default_rng(s.seed)
        e = s.emitter
        c = np.asarray(e.center, dtype=np.float64)
        u = rng.random((n, 3))
        if e.shape == "point":
            pos = np.tile(c, (n, 1))
        elif e.shape == "box":
            pos = c + (u - 0.5) * np.asarray(e.size)
        elif e.shape == "disc":
            a, b = plane_basis(e.normal)
            r = e.radius * np.sqrt(u[:, 0])
            th = 2 * np.pi * u[:, 1]
            pos = c + (r * np.cos(th))[:, None] * a + (r * np.sin(th))[:, None] * b
        elif e.shape == "sphere":
            d = rng.normal(size=(n, 3))
            d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
            r = e.radius if e.surface else e.radius * np.cbrt(u[:, 0])
            pos = c + d * np.reshape(r, (-1, 1))
        else:  # grid: row 0 at the top, columns left to right
            cols, rows = e.cells
            a, b = plane_basis(e.normal)
            i = np.arange(n)
            col, row = i % cols, i // cols
            x = ((col + 0.5) / cols - 0.5) * e.size[0]
            y = (0.5 - (row + 0.5) / rows) * e.size[1]
            pos = c + x[:, None] * a + y[:, None] * b
        birth = _draw(s.birth, rng, n, f"{label}: birth")
        life = np.maximum(_draw(s.lifetime, rng, n, f"{label}: lifetime"), MIN_LIFETIME)
        speed = _draw(s.velocity.speed, rng, n, f"{label}: velocity.speed")
        d0 = np.asarray(s.velocity.direction, dtype=np.float64)
        if np.linalg.norm(d0) == 0:
            dirs = np.zeros((n, 3))
        else:
            dirs = _cone(rng, d0 / np.linalg.norm(d0), s.velocity.spread, n)
        if s.velocity.radial:
            r = pos - c
            rn = np.linalg.norm(r, axis=1, keepdims=True)
            dirs = np.where(rn > 1e-9, r / np.maximum(rn, 1e-12), dirs)
        vel = dirs * speed[:, None]
        tint = np.ones((n, 4))
        if s.palette:
            pal = np.array([list(p) + [1.0] * (4 - len(p)) for p in s.palette])
            tint = pal[rng.integers(0, len(pal), n)]
        if s.color_image is not None:
            if e.shape != "grid":
                raise ParameterError(f"{label}: color_image needs a grid emitter (one pixel per particle)")
            tint = _image_tints(_resolve(s.color_image, base, label), *e.cells)
        rand = rng.random((n, 4))
        texture = None
        if s.texture is not None:
            from ..images import read_image
            texture = read_image(_resolve(s.texture, base, label))
        w = s.wave
        sim = s.simulate
        return cls(position=pos, velocity=vel, birth=birth, lifetime=life, tint=tint, random=rand,
                   gravity=tuple(s.gravity), color_stops=s.color, size_stops=s.size, loop=s.loop, render=s.render,
                   sprite=s.sprite, texture=texture, blend=s.blend, depth_write=s.depth_write,
                   noise_strength=s.noise.strength, noise_scale=s.noise.scale, noise_speed=s.noise.speed,
                   noise_seed=s.noise.seed, facing=tuple(s.facing), up=tuple(s.up),
                   wave=(w.amplitude, w.frequency, w.speed) if w else None, wave_segments=w.segments if w else 8,
                   mode=s.mode, dt=sim.dt, ground=sim.ground, restitution=sim.restitution, friction=sim.friction,
                   drag=sim.drag, name=s.name)

    # --- the CPU reference of the vertex shader (tests, bounds) -----------------------
    def ages(self, t: float) -> np.ndarray:
        """Age of every particle at time ``t`` (negative before birth; with loop, wrapped once born)."""
        age = np.float32(t) - self.birth
        if self.loop:
            age = np.where(age >= 0, np.mod(age, self.lifetime), age)
        return age

    def alive(self, t: float) -> np.ndarray:
        """Boolean mask: born (``t ≥ birth``) and not dead (``t < birth + lifetime``)."""
        a = self.ages(t)
        return (a >= 0) & (a < self.lifetime)

    def positions(self, t: float) -> np.ndarray:
        """Analytic positions ``p0 + v0·age + ½·g·age²`` (the noise term left out), (N, 3)."""
        a = np.clip(self.ages(t), 0.0, None)[:, None]
        return self.position + self.velocity * a + 0.5 * np.asarray(self.gravity, np.float32) * a * a


def _resolve(ref: str, base: Path | None, label: str) -> Path:
    from ..scene.paths import resolve_reference
    p = resolve_reference((base or Path.cwd()).resolve(), ref, label, outside_hint="")
    if not p.is_file():
        raise ParameterError(f"{label}: no such image file {ref!r}")
    return p


def _image_tints(path: Path, cols: int, rows: int) -> np.ndarray:
    """One RGBA tint per grid cell: the image averaged over each cell (row 0 = the top of the image)."""
    from PIL import Image
    from ..images import read_image
    img = read_image(path, channels=4)
    small = np.asarray(Image.fromarray(img).resize((cols, rows), Image.Resampling.BOX), dtype=np.float32) / 255.0
    return small.reshape(-1, 4)


__all__ = ["ParticleSystem", "check_distribution", "plane_basis", "DISTRIBUTIONS"]

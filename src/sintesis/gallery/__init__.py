"""The gallery: every figure, listing and exercise the toolkit reproduces.

An entry is a function returning an image (H, W, 3|4 uint8), registered with
:func:`entry`. Entries live in ``sintesis/gallery/chNN.py``, one module per
book chapter, and are discovered by :func:`entries`. ``sintesis gallery``
renders them all to PNG with an ``index.html``; the image tests compare them
with the references in ``tests/images/reference``.

Entries render small (the image tests compare them at that size, at most 600
pixels a side) with fixed time and seeds, so they are the same image on every
run. Every size an entry draws at goes through this package's helpers —
:func:`render` and :func:`renderer` for scenes, :func:`render_file` for the
example scenes, :func:`px` for any other length in pixels (a font, a gap, a
point size), :func:`magnify` for a fixed 2D image — and they read one setting,
the gallery's :class:`Quality`: ``with readable(scale=3):`` draws every entry
three times larger, with 4× MSAA, the same scene. :meth:`Entry.render_readable`
picks the scale from the small image (``sintesis gallery`` and the docs use it).
The renderer knows nothing of this: the gallery passes it sizes and samples.
"""

from __future__ import annotations

import importlib
import math
import pkgutil
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import ParameterError, SintesisError

# What a readable picture is: at least twice the small one, and at least this many pixels on its long
# side and on its short side.
READABLE_SCALE, READABLE_LONG, READABLE_SHORT = 2, 512, 256


@dataclass(frozen=True)
class Quality:
    """How large and how smooth the gallery draws: ``scale`` multiplies every size an entry draws at
    (an integer, so pixel-sized things — a fragment grid, a magnified image — stay whole pixels);
    ``samples`` (MSAA) is the least each render gets (0: each render's own)."""
    scale: int = 1
    samples: int = 0


_QUALITY: ContextVar[Quality] = ContextVar("sintesis_gallery_quality", default=Quality())


def quality() -> Quality:
    """The gallery's current :class:`Quality` (``Quality()``, scale 1 without added MSAA, unless
    inside :func:`readable`)."""
    return _QUALITY.get()


@contextmanager
def readable(scale: int = 2, samples: int = 4):
    """Inside the block, entries draw ``scale`` times larger with at least ``samples`` MSAA samples
    (fewer where the driver gives fewer). ``readable(1, 0)`` is the default, the tests' size."""
    if int(scale) != scale or scale < 1:
        raise ParameterError(f"gallery scale must be a whole number ≥ 1, got {scale}")
    if samples < 0:
        raise ParameterError(f"samples must be ≥ 0, got {samples}")
    token = _QUALITY.set(Quality(int(scale), int(samples)))
    try:
        yield quality()
    finally:
        _QUALITY.reset(token)


def px(n):
    """A length in pixels of the small picture (a font size, a gap, a point size) at the gallery's scale."""
    return n * quality().scale


def magnify(image: np.ndarray) -> np.ndarray:
    """A fixed 2D image (not drawn by the entry: a cube map's faces) enlarged to the gallery's scale,
    each pixel repeated (nearest neighbour), so it stays the same pixels."""
    k = quality().scale
    if k == 1:
        return image
    return np.repeat(np.repeat(np.asarray(image), k, axis=0), k, axis=1)


def readable_scale(shape: tuple[int, ...]) -> int:
    """The smallest whole scale that makes a small entry image of ``shape`` (height, width, …) readable:
    at least ``READABLE_SCALE`` (2), ``READABLE_LONG`` (512) pixels on its long side and ``READABLE_SHORT``
    (256) on its short side."""
    h, w = shape[:2]
    return max(READABLE_SCALE, math.ceil(READABLE_LONG / max(h, w)), math.ceil(READABLE_SHORT / min(h, w)))


def _samples(own: int) -> int:
    return max(int(own), quality().samples)


def _scaled(scene):
    """``scene`` with its pixel-sized teaching overlays (``[debug]`` label sizes and offsets, line width)
    at the gallery's scale: a copy, the scene itself untouched."""
    k = quality().scale
    d = scene.extras.get("debug")
    if k == 1 or d is None:
        return scene
    import copy
    labels = [replace(l, size=l.size * k, offset=tuple(o * k for o in l.offset)) for l in d.labels]
    out = copy.copy(scene)
    out.extras = {**scene.extras, "debug": replace(d, labels=labels, label_size=d.label_size * k,
                                                   width=d.width * k)}
    return out


def render(scene, width: int | None = None, height: int | None = None, time: float = 0.0,
           samples: int | None = None, overrides=None, fixed: bool = False) -> np.ndarray:
    """One image of ``scene`` for a gallery entry: ``width`` × ``height`` (default the scene's size) at the
    gallery's scale, with the gallery's samples at least (``samples``: the entry's own, default the
    scene's). ``fixed``: exactly that size and the entry's samples, whatever the scale — for a figure
    whose subject is the pixels themselves (the fragments of figure 1.3)."""
    from ..render import render_scene
    w, h = width or scene.size[0], height or scene.size[1]
    own = scene.samples if samples is None else samples
    if fixed:
        return render_scene(scene, w, h, samples=own, time=time, overrides=overrides)
    return render_scene(_scaled(scene), px(w), px(h), samples=_samples(own), time=time, overrides=overrides)


def renderer(width: int, height: int, samples: int = 0):
    """A :class:`~sintesis.render.Renderer` of ``width`` × ``height`` at the gallery's scale and samples,
    for entries that draw several frames (or pick) with one renderer. Draw scenes through
    :func:`scaled_scene` so their overlays scale too."""
    from ..render import Renderer
    return Renderer(px(width), px(height), _samples(samples))


def scaled_scene(scene):
    """``scene`` as :func:`render` draws it at the gallery's scale: a copy with its ``[debug]`` overlays'
    pixel sizes scaled (at scale 1, or without overlays, the scene itself)."""
    return _scaled(scene)


@dataclass
class Entry:
    """One gallery entry: a figure, listing or exercise of the book, drawn by ``func``, with its SPEC rows."""

    id: str
    title: str
    func: Callable[[], np.ndarray]
    spec: tuple[str, ...] = ()
    chapter: int = 0
    source: str = ""  # the book's listing / figure / exercise this reproduces
    tolerance: dict = field(default_factory=dict)  # overrides of the image-test tolerance

    def render(self) -> np.ndarray:
        """The entry's image at the gallery's current :class:`Quality` (small by default)."""
        img = np.asarray(self.func())
        if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] not in (3, 4):
            raise SintesisError(f"gallery entry {self.id}: returned {img.dtype} {img.shape}, expected (H, W, 3|4) uint8")
        return img

    def render_readable(self, samples: int = 4, small_shape: tuple[int, ...] | None = None) -> np.ndarray:
        """The entry's image at a size a reader can see: drawn small first to learn its size (unless
        ``small_shape`` gives it: (height, width)), then again at :func:`readable_scale` of that size with
        ``samples`` MSAA (fewer where the driver gives fewer)."""
        if small_shape is None:
            with readable(1, 0):
                small_shape = self.render().shape
        with readable(readable_scale(small_shape), samples):
            return self.render()


_REGISTRY: dict[str, Entry] = {}


def entry(id: str, title: str, spec: tuple[str, ...] | list[str] = (), chapter: int = 0, source: str = "",
          tolerance: dict | None = None) -> Callable:
    """Register a gallery entry (a decorator)."""
    def deco(func: Callable[[], np.ndarray]) -> Callable[[], np.ndarray]:
        if id in _REGISTRY and _REGISTRY[id].func.__qualname__ != func.__qualname__:
            raise SintesisError(f"gallery entry {id!r} is defined twice")
        _REGISTRY[id] = Entry(id, title, func, tuple(spec), chapter, source, dict(tolerance or {}))
        return func
    return deco


def entries() -> list[Entry]:
    """All entries, in chapter order."""
    for info in pkgutil.iter_modules(__path__):
        if info.name.startswith("ch"):
            importlib.import_module(f"{__name__}.{info.name}")
    return sorted(_REGISTRY.values(), key=lambda e: (e.chapter, e.id))


def examples_dir() -> Path:
    """The example scenes, meshes and textures: the copy installed with the package (``sintesis/examples/``,
    put in the wheel by ``setup.py``), else the ``examples/`` folder of the source tree."""
    here = Path(__file__).resolve()
    for parent in here.parents:
        cand = parent / "examples" / "scenes"
        if cand.is_dir():
            return cand.parent
    raise SintesisError("the examples/ folder was not found beside the package (run from a source checkout)")


def scene_path(name: str) -> Path:
    """The path of ``examples/scenes/NAME``."""
    return examples_dir() / "scenes" / name


def scene_table(name: str) -> dict:
    """``examples/scenes/NAME`` read as a TOML table, for an entry that changes a key before building it
    (with :func:`sintesis.scene.build_scene` and :func:`scene_path` for the folder its files are in)."""
    import tomllib
    with open(scene_path(name), "rb") as f:
        return tomllib.load(f)


def render_file(name: str, size: tuple[int, int] | None = None, sets: tuple[str, ...] = (), time: float = 0.0,
                samples: int | None = None) -> np.ndarray:
    """Render one of the example scenes (``examples/scenes/NAME``) for a gallery entry: ``size`` (default the
    scene's, reduced to 256 pixels a side) at the gallery's scale, as :func:`render` does."""
    from ..scene import load_scene
    scene = load_scene(scene_path(name), sets)
    w, h = size or scene.size
    k = min(1.0, 256 / max(w, h))
    return render(scene, max(1, int(w * k)), max(1, int(h * k)), samples=samples, time=time)

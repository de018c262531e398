"""The gallery: every figure, listing and exercise the toolkit reproduces.

An entry is a function returning an image (H, W, 3|4 uint8), registered with
:func:`entry`. Entries live in ``sintesis/gallery/chNN.py``, one module per
book chapter, and are discovered by :func:`entries`. ``sintesis gallery``
renders them all to PNG with an ``index.html``; the image tests compare them
with the references in ``tests/images/reference``.

Entries render at most 256 pixels a side with fixed time and seeds, so they
are the same image on every run.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import SintesisError


@dataclass
class Entry:
    id: str
    title: str
    func: Callable[[], np.ndarray]
    spec: tuple[str, ...] = ()
    chapter: int = 0
    source: str = ""  # the book's listing / figure / exercise this reproduces
    tolerance: dict = field(default_factory=dict)  # overrides of the image-test tolerance

    def render(self) -> np.ndarray:
        img = np.asarray(self.func())
        if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] not in (3, 4):
            raise SintesisError(f"gallery entry {self.id}: returned {img.dtype} {img.shape}, expected (H, W, 3|4) uint8")
        return img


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


def render_file(name: str, size: tuple[int, int] | None = None, sets: tuple[str, ...] = (), time: float = 0.0,
                samples: int | None = None) -> np.ndarray:
    """Render one of the example scenes (``examples/scenes/NAME``) for a gallery entry."""
    from ..render import render_scene
    from ..scene import load_scene
    scene = load_scene(scene_path(name), sets)
    w, h = size or scene.size
    k = min(1.0, 256 / max(w, h))
    return render_scene(scene, max(1, int(w * k)), max(1, int(h * k)), samples=samples, time=time)

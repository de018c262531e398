"""What a technique's scene-file key is, as plain data: its schema and how its value is read.

A :class:`Section` is the data half of a technique (the drawing half is a
:class:`~sintesis.render.technique.Technique`, which names its section). The
scene-file schema (:mod:`sintesis.scene.schema`) grows one field per section,
the loader converts each value once with :attr:`Section.convert` (files read,
textures made), and :class:`~sintesis.scene.material.Material` converts the
same way what Python code puts in ``features``, so a technique only ever sees
the typed value.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Literal

Resolve = Callable[[str], Path]  # a file reference → a path (the loader's confines it to the scene folder)


def cwd_resolve(ref: str) -> Path:
    """Python-built values resolve file names against the working directory."""
    return Path(ref).expanduser().resolve()


@dataclass(frozen=True, eq=False)
class Section:
    """One scene-file key that belongs to a technique.

    Parameters
    ----------
    key : the key: a top-level section (``place = "scene"``, kept in ``Scene.extras``)
        or an object key (``place = "object"``, kept in ``Material.features``).
    schema : the pydantic annotation the file's value is validated against.
    default : the schema field's default (an empty list for ``[[…]]`` arrays).
    convert : ``(value, resolve) -> typed value``, called once per value; must return
        an already typed value unchanged.
    check : ``(scene) -> None``, checks that need the whole scene (names it refers to).
    needs_tangents : objects with this key get per-vertex tangents when loaded.
    env : ``(value, env) -> {name: number}``, more names for expressions (keyframes).
    camera : ``(value, env, camera) -> Camera``, the frame's camera (camera paths).
    material : ``(material, env) -> Material``, the object's material at a time.
    """

    key: str
    place: Literal["scene", "object"]
    schema: Any
    default: Any = None
    convert: Callable[[Any, Resolve], Any] | None = None
    check: Callable[[Any], None] | None = None
    needs_tangents: bool = False
    env: Callable[..., dict] | None = None
    camera: Callable[..., Any] | None = None
    material: Callable[..., Any] | None = None
    doc: str = ""

    def __repr__(self) -> str:
        return f"Section({self.key!r}, {self.place!r})"

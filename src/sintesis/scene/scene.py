"""A scene: nodes, camera, lights, parameters; plain data, no GL.

:meth:`Scene.collect` flattens the hierarchy at a time and parameter values
into draw items (mesh, world matrix, material), which is all a renderer
needs. A scene knows no renderer: :func:`sintesis.render_scene` draws one,
and in a notebook :mod:`sintesis.notebook` shows it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Mapping

import numpy as np

from ..errors import SceneError
from ..geometry.mesh import Mesh
from ..transforms import transform_points
from .camera import Camera
from .gcpause import collector_paused
from .light import Light
from .material import Material
from .node import Node
from .revision import Tracked, current as revision
from .sections import OBJECT_SECTIONS, SCENE_SECTIONS

# What the techniques' sections add to a frame's values (:class:`~sintesis.scene.sections.Section`):
# more names for expressions (keyframes, paths), the frame's camera (camera paths), and a material's
# expression-valued fields (``animate``).
_ENV = tuple(s for s in SCENE_SECTIONS.values() if s.env is not None)
_CAMERA = tuple(s for s in SCENE_SECTIONS.values() if s.camera is not None)
_MATERIAL = {k: s.material for k, s in OBJECT_SECTIONS.items() if s.material is not None}


@dataclass
class Param:
    """A named scene parameter: a value, its range, and the keys that change it in the viewer."""

    value: float
    min: float | None = None
    max: float | None = None
    step: float = 1.0
    keys: tuple[str, str] | None = None  # (decrease, increase)
    label: str = ""

    def clamp(self, v: float) -> float:
        if self.min is not None:
            v = max(self.min, v)
        if self.max is not None:
            v = min(self.max, v)
        return v


@dataclass
class View:
    """One viewport of a multi-view image (Exercise 4.2): a camera and a rectangle in [0, 1]²."""

    camera: Camera
    rect: tuple[float, float, float, float] = (0.0, 0.0, 1.0, 1.0)  # x, y (from the bottom), w, h
    name: str = ""
    fit: bool = False


@dataclass(eq=False)  # compared by identity: a frame's items are checked against the last frame's
class DrawItem:
    name: str
    mesh: Mesh
    model: np.ndarray
    material: Material
    node: Node
    id: int  # 1-based, stable within a scene: the picking ID


@dataclass(eq=False)
class Scene(Tracked):
    nodes: list[Node] = field(default_factory=list)
    camera: Camera = field(default_factory=Camera)
    lights: list[Light] = field(default_factory=list)
    background: tuple[float, float, float] = (1.0, 1.0, 1.0)
    size: tuple[int, int] = (800, 600)
    params: dict[str, Param] = field(default_factory=dict)
    views: list[View] = field(default_factory=list)
    depth_test: bool = True
    samples: int = 0
    fit: bool = False  # place the camera so every object is in view
    post: list[Any] = field(default_factory=list)  # post-processing passes (chapter 9)
    output: str = "linear"  # or "srgb"
    transparency: str = "sorted"  # or "weighted": how transparent objects are composed (chapter 7)
    extras: dict[str, Any] = field(default_factory=dict)  # technique sections: mirrors, shadows, …
    source: Path | None = None
    files: list[Path] = field(default_factory=list)  # files a scene file read (itself, meshes, images, GLSL)
    menu: list[Any] = field(default_factory=list)  # viewer pop-up menu entries of the scene

    # --- parameters --------------------------------------------------------
    def env(self, time: float = 0.0, overrides: Mapping[str, float] | None = None) -> dict[str, float]:
        env = {k: p.value for k, p in self.params.items()}
        for k, v in (overrides or {}).items():
            if k not in self.params:
                raise SceneError(f"unknown parameter {k!r} (parameters: {', '.join(sorted(self.params)) or 'none'})")
            env[k] = float(v)
        env["time"] = float(time)
        for sec in _ENV:
            if sec.key in self.extras:
                env.update(sec.env(self.extras[sec.key], env))
        return env

    def camera_at(self, env: Mapping[str, float]) -> Camera:
        """The scene's camera for the values in ``env`` (moved by a camera path, if any)."""
        cam = self.camera
        for sec in _CAMERA:
            if sec.key in self.extras:
                cam = sec.camera(self.extras[sec.key], env, cam)
        return cam

    def lights_at(self, env: Mapping[str, float]) -> list[Light]:
        """The lights with their expression-valued positions and directions evaluated in ``env``."""
        return [l.at(env) for l in self.lights]

    def set_param(self, name: str, v: float) -> float:
        if name not in self.params:
            raise SceneError(f"unknown parameter {name!r} (parameters: {', '.join(sorted(self.params)) or 'none'})")
        p = self.params[name]
        p.value = p.clamp(float(v))
        return p.value

    # --- flattening --------------------------------------------------------
    def add(self, *nodes: Node) -> "Scene":
        self.nodes.extend(nodes)
        return self

    def walk(self) -> Iterator[tuple[str, Node]]:
        for n in self.nodes:
            yield from n.walk()

    def find(self, name: str) -> Node:
        for path, node in self.walk():
            if node.name == name or path == name:
                return node
        raise SceneError(f"no object named {name!r} in the scene")

    @collector_paused
    def collect(self, time: float = 0.0, overrides: Mapping[str, float] | None = None,
                env: Mapping[str, float] | None = None) -> list[DrawItem]:
        """The draw items at these parameter values, in scene order.

        A static scene (nothing depends on time or parameters) is flattened once:
        while the scene graph's revision (:mod:`sintesis.scene.revision`) stays
        the same, the same items come back, in a new list.
        """
        cached = self.__dict__.get("_collect_cache")
        if cached is not None and cached[0] == revision():
            return list(cached[1])
        env = dict(env) if env is not None else self.env(time, overrides)
        items: list[DrawItem] = []
        counter = [0]
        dynamic = [False]

        def visit(node: Node, parent: np.ndarray | None, prefix: str) -> None:
            path = f"{prefix}/{node.name}" if prefix else (node.name or f"object{counter[0] + 1}")
            local = node.local_matrix(env)
            if node.transform is not None and (node._static is None or node._static[0] is not node.transform):
                dynamic[0] = True  # an expression: evaluated again next frame
            world = local if parent is None else parent @ local
            counter[0] += 1
            ident = counter[0]
            if isinstance(node.visible, str):
                dynamic[0] = True
            if not node.is_visible(env):
                return
            if node.mesh is not None:
                mat = node.material
                if mat.features:
                    for key, at in _MATERIAL.items():
                        if key in mat.features:
                            mat = at(mat, env)
                            dynamic[0] = True
                mesh = node.mesh
                if mat.shading == "flat" and mesh.is_surface:
                    mesh = mesh.flat_shaded()  # "Plano" (section 5.3): the normal of each polygon, made once
                items.append(DrawItem(path, mesh, world if world.dtype == np.float32 else
                                      world.astype(np.float32), mat, node, ident))
            for c in node.children:
                visit(c, world, path)

        start = revision()
        for n in self.nodes:
            visit(n, None, "")
        if not dynamic[0] and revision() == start:
            self.__dict__["_collect_cache"] = (start, items)
            return list(items)
        self.__dict__.pop("_collect_cache", None)
        return items

    def bounds(self, time: float = 0.0, items: list[DrawItem] | None = None) -> tuple[np.ndarray, np.ndarray]:
        items = items if items is not None else self.collect(time)
        if not items:
            return np.full(3, -1.0), np.full(3, 1.0)
        pts = []
        for it in items:
            lo, hi = it.mesh.bounds()
            corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
            pts.append(transform_points(it.model, corners))
        p = np.concatenate(pts)
        return p.min(axis=0), p.max(axis=0)

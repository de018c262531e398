"""A scene: nodes, camera, lights, parameters; plain data, no GL.

:meth:`Scene.collect` flattens the hierarchy at a time and parameter values
into draw items (mesh, world matrix, material), which is all a renderer
needs. A scene knows no renderer: :func:`sintesis.render_scene` draws one,
:func:`sintesis.render_animation` writes a film of it, and in a notebook
:mod:`sintesis.notebook` shows it.

Defaults that show something: a scene with no lights is drawn with
:func:`default_light` (a white directional light from above, left of and behind
the camera; off when any light is given, or with ``default_light=False``),
a :class:`~sintesis.scene.node.Node` without a material gets ``Material()``
(Phong-lit light grey), a mesh without normals gets smooth normals when a lit
shading needs them, and a scene made without a camera fits the default
camera's view direction to its objects each frame (``fit``, as
:meth:`Camera.fit <sintesis.scene.camera.Camera.fit>`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Mapping

import numpy as np

from ..errors import SceneError, SintesisError
from ..geometry.mesh import Mesh, as_mesh
from ..transforms import transform_points
from .camera import Camera
from .gcpause import collector_paused
from .light import Light
from .material import Material
from .node import Node
from .arguments import checked_init
from .revision import Tracked, current as revision
from .sections import OBJECT_SECTIONS, SCENE_SECTIONS

# What the techniques' sections add to a frame's values (:class:`~sintesis.scene.sections.Section`):
# more names for expressions (keyframes, paths), the frame's camera (camera paths), and a material's
# expression-valued fields (``animate``).
_ENV = tuple(s for s in SCENE_SECTIONS.values() if s.env is not None)
_CAMERA = tuple(s for s in SCENE_SECTIONS.values() if s.camera is not None)
_MATERIAL = {k: s.material for k, s in OBJECT_SECTIONS.items() if s.material is not None}


# The light a scene without lights is drawn with, in eye space: its rays travel forward (−z), down and to
# the right, as from a lamp above, left of and behind the camera (PyVista's and Blender's key light).
DEFAULT_LIGHT_EYE_DIRECTION = (0.35, -0.5, -1.0)


def default_light(camera: Camera) -> Light:
    """The light of a scene without lights, for ``camera``: a directional light whose rays travel away from the camera,
    down and to the right (eye-space direction ``DEFAULT_LIGHT_EYE_DIRECTION``), white, ambient 0.2."""
    rotation = np.asarray(camera.view_matrix(), dtype=np.float64)[:3, :3]  # world → eye
    d = rotation.T @ np.asarray(DEFAULT_LIGHT_EYE_DIRECTION, dtype=np.float64)
    return Light(type="directional", direction=tuple(d / np.linalg.norm(d)), name="default")


@dataclass
class Param:
    """A named scene parameter: a value, its range, and the keys that change it in the viewer.

    A scene file's ``[params]`` entry: ``value``, ``min``/``max`` (None: unbounded), ``step`` (one key press
    in the viewer, one slider step in :func:`sintesis.notebook.interact`), ``keys`` (decrease, increase).
    """

    value: float
    min: float | None = None
    max: float | None = None
    step: float = 1.0
    keys: tuple[str, str] | None = None  # (decrease, increase)
    label: str = ""

    def clamp(self, v: float) -> float:
        """``v`` inside [min, max] (either bound may be absent)."""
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
    """One object to draw: its path name, mesh, world matrix, material, node and 1-based picking id."""

    name: str
    mesh: Mesh
    model: np.ndarray
    material: Material
    node: Node
    id: int  # 1-based, stable within a scene: the picking ID


@checked_init
@dataclass(eq=False)
class Scene(Tracked):
    """A scene: objects (a tree of :class:`~sintesis.scene.node.Node`), camera, lights, parameters, options.

    Parameters
    ----------
    nodes : the top-level objects.
    camera : the camera. Without one, the default :class:`~sintesis.scene.camera.Camera`'s view
        direction is fitted to the objects each frame (``fit`` becomes True).
    lights : the lights; none means :func:`default_light` (unless ``default_light=False``).
    background : the clear colour, RGB in [0, 1] (white by default, as in scene files).
    size : the image size (width, height) :func:`sintesis.render_scene` uses when given none.
    params : named parameters (:class:`Param`), used by expressions, the viewer and the notebook widget.
    fit : place the camera so that every object is in view, each frame (None: only when no camera is given).
    default_light : draw a scene that has no lights with :func:`default_light` (True by default).

    Notes
    -----
    The other fields are what a scene file's sections give (views, post-processing, techniques).
    """

    nodes: list[Node] = field(default_factory=list)
    camera: Camera = None  # type: ignore[assignment]  # None: the default camera, fitted (see fit)
    lights: list[Light] = field(default_factory=list)
    background: tuple[float, float, float] = (1.0, 1.0, 1.0)
    size: tuple[int, int] = (800, 600)
    params: dict[str, Param] = field(default_factory=dict)
    views: list[View] = field(default_factory=list)
    depth_test: bool = True
    samples: int = 0
    fit: bool | None = None  # place the camera so every object is in view (None: when no camera was given)
    post: list[Any] = field(default_factory=list)  # post-processing passes (chapter 9)
    output: str = "linear"  # or "srgb"
    transparency: str = "sorted"  # or "weighted": how transparent objects are composed (chapter 7)
    extras: dict[str, Any] = field(default_factory=dict)  # technique sections: mirrors, shadows, …
    source: Path | None = None
    files: list[Path] = field(default_factory=list)  # files a scene file read (itself, meshes, images, GLSL)
    menu: list[Any] = field(default_factory=list)  # viewer pop-up menu entries of the scene
    default_light: bool = True  # no lights: draw with default_light(camera); False: darkness (ambient 0)

    def __post_init__(self) -> None:
        if self.camera is None:
            self.camera = Camera()
            if self.fit is None:
                self.fit = True
        elif not isinstance(self.camera, Camera):
            raise SceneError(f"Scene camera: expected a sintesis Camera, got {type(self.camera).__name__}")
        if self.fit is None:
            self.fit = False
        if isinstance(self.nodes, Node) or not isinstance(self.nodes, (list, tuple)):
            raise SceneError(f"Scene nodes: expected a list of Node, got {type(self.nodes).__name__}")
        bad = [n for n in self.nodes if not isinstance(n, Node)]
        if bad:
            raise SceneError(f"Scene nodes: expected Node objects, got a {type(bad[0]).__name__} "
                             f"(wrap a mesh as Node('name', mesh))")
        if not isinstance(self.nodes, list):
            self.nodes = list(self.nodes)
        if isinstance(self.lights, Light):
            self.lights = [self.lights]
        bad = [l for l in self.lights if not isinstance(l, Light)]
        if bad:
            raise SceneError(f"Scene lights: expected Light objects, got a {type(bad[0]).__name__}")
        from .material import _rgb
        try:
            self.background = _rgb(self.background, "Scene background")
        except SintesisError as exc:
            raise SceneError(str(exc)) from None
        try:
            w, h = self.size
            ok = all(isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= 1 for v in (w, h))
        except (TypeError, ValueError):
            ok = False
        if not ok:
            raise SceneError(f"Scene size: expected (width, height), two positive integers, got {self.size!r}")
        self.size = (int(w), int(h))

    # --- parameters --------------------------------------------------------
    def env(self, time: float = 0.0, overrides: Mapping[str, float] | None = None) -> dict[str, float]:
        """The names expressions see at ``time``: every parameter's value (or its override), ``time``,
        and what the techniques add (keyframe tracks, paths)."""
        env = {k: p.value for k, p in self.params.items()}
        for k, v in (overrides or {}).items():
            if k not in self.params:
                raise SceneError(f"unknown parameter {k!r} (parameters: {', '.join(sorted(self.params)) or 'none'})")
            env[k] = float(v)
        env["time"] = float(time)
        if not math.isfinite(env["time"]):
            raise SceneError(f"time must be a finite number of seconds, got {time!r}")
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

    def lights_at(self, env: Mapping[str, float], camera: Camera | None = None) -> list[Light]:
        """The lights with their expression-valued positions and directions evaluated in ``env``.

        A scene without lights gives ``[default_light(camera)]`` (the camera at ``env`` when
        ``camera`` is None), unless ``default_light`` is False.
        """
        if not self.lights:
            if not self.default_light:
                return []
            return [default_light(camera if camera is not None else self.camera_at(env))]
        out = []
        for i, light in enumerate(self.lights):
            try:
                out.append(light.at(env))
            except SceneError as exc:  # an expression failing at this time: say which light
                raise SceneError(f"lights[{i}]: {exc}") from None
        return out

    def set_param(self, name: str, v: float) -> float:
        """Set parameter ``name`` to ``v``, clamped to its [min, max]; returns the value set.

        Raises :class:`~sintesis.errors.SceneError` for a name the scene does not declare.
        """
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or not np.isfinite(v):
            raise SceneError(f"parameter {name!r}: expected a finite number, got {v!r}")
        if name not in self.params:
            raise SceneError(f"unknown parameter {name!r} (parameters: {', '.join(sorted(self.params)) or 'none'})")
        p = self.params[name]
        p.value = p.clamp(float(v))
        return p.value

    # --- flattening --------------------------------------------------------
    def add(self, *nodes: Node) -> "Scene":
        """Append top-level objects; returns the scene (``scene.add(a, b).add(c)``)."""
        for n in nodes:
            if not isinstance(n, Node):
                raise SceneError(f"Scene.add: expected Node objects, got a {type(n).__name__} "
                                 f"(wrap a mesh as Node('name', mesh))")
        self.nodes.extend(nodes)
        return self

    def walk(self) -> Iterator[tuple[str, Node]]:
        """Every node, depth first in scene order, as ``(path, node)`` pairs.

        ``path`` is the names from the top object down joined by ``/`` (``"crane/arm/hook"``),
        the name :meth:`find` and error messages use.
        """
        for n in self.nodes:
            yield from n.walk()

    def find(self, name: str) -> Node:
        """The first node whose name or path (``"crane/arm"``) is ``name``; else a :class:`SceneError`."""
        for path, node in self.walk():
            if node.name == name or path == name:
                return node
        raise SceneError(f"no object named {name!r} in the scene")

    @collector_paused
    def collect(self, time: float = 0.0, overrides: Mapping[str, float] | None = None,
                env: Mapping[str, float] | None = None) -> list[DrawItem]:
        """The draw items at these parameter values, in scene order (what a renderer draws).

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
            try:
                _visit(node, parent, path)
            except SceneError as exc:  # an expression that fails at this time: say which object
                if getattr(exc, "object_named", False):
                    raise
                err = SceneError(f"object {path!r}: {exc}")
                err.object_named = True
                raise err from None

        def _visit(node: Node, parent: np.ndarray | None, path: str) -> None:
            local = node.local_matrix(env)
            if node.transform is not None and (node._static is None or node._static[0] is not node.transform):
                dynamic[0] = True  # an expression: evaluated again next frame
            if parent is None:
                world = local
            else:
                with np.errstate(over="ignore", invalid="ignore"):
                    world = parent @ local
                if world is not local and not np.all(np.isfinite(world)):
                    raise SceneError("transform: the matrix times its parent's overflows the float32 range")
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
                elif mat.lit and mesh.is_surface and not mesh.has("normal"):
                    mesh = mesh.smooth_shaded()  # lit without normals: smooth ones, as scene files do; made once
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

    def frames(self, frames: Any = None, fps: float | None = None) -> list[tuple[int, float]]:
        """The ``(frame, time)`` pairs of an animation of this scene: frame ``k`` is drawn at ``k / fps``.

        ``frames`` is a count (``48``: frames 0…47), a ``range``, an ``"a:b[:step]"`` string or a
        :class:`~sintesis.animation.FrameRange`; None is one second. ``fps`` defaults to the scene's
        ``[animation] fps``, else 24. Draw them with ``Renderer.render(scene, time=t)``, or let
        :func:`sintesis.render_animation` (a video or image-sequence file, with a progress bar) or
        :func:`sintesis.animation_frames` (the images, in memory) do it.
        """
        from ..animation.clock import as_frame_range, check_fps
        if fps is None:
            anim = self.extras.get("animation")
            fps = anim.fps if anim is not None and getattr(anim, "fps", None) else 24.0
        f = check_fps(fps)
        rng = as_frame_range(round(f) if frames is None else frames)
        return [(k, k / f) for k in rng]

    def bounds(self, time: float = 0.0, items: list[DrawItem] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The world-space axis-aligned box ``(lo, hi)`` around every visible object at ``time``."""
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


def evaluation_error(scene: "Scene", exc: BaseException, time: float, frame: int | None = None) -> SceneError:
    """A :class:`SceneError` raised while drawing ``scene`` at ``time``, as one line naming the scene file and
    the time (and the frame of a film): ``scene.toml: frame 12 (time 0.5 s): object 'arm': transform.rotate_z: …``.

    The message without that prefix stays in the new error's ``detail``, so a caller that knows the frame
    can say it once (:class:`~sintesis.animation.frames.FrameRenderer`).
    """
    detail = getattr(exc, "detail", None) or str(exc)
    when = f"frame {frame} (time {time:g} s)" if frame is not None else f"time {time:g} s"
    source = str(scene.source) if getattr(scene, "source", None) is not None else ""
    if source and detail.startswith(source + ": "):
        detail = detail[len(source) + 2:]
    err = SceneError(": ".join(p for p in (source, when, detail) if p))
    err.detail = detail
    return err

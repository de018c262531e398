"""The renderer: one path from a scene to pixels.

For each view: clear, then the passes in order — the scene passes of the
scene's sections (skybox, shadows, mirrors: :data:`SCENE_PASS_ORDER`), the
opaque objects, the transparent ones (sorted back to front, Listing 7.1, or
weighted blended), the late passes (particles), wireframe overlays — into
the renderer's own :class:`~sintesis.gl.target.RenderTarget` (colour + depth
+ stencil, optionally multisampled), then resolve and read back. Techniques
of later chapters are passes too: they receive a :class:`Frame` and call
:meth:`Renderer.draw_item` with the state they need; material features
(:data:`MATERIAL_FEATURES`) add ``#define`` blocks to an object's own program.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import moderngl
import numpy as np

from .. import transforms as T
from ..errors import ContextError, ParameterError
from ..gl.context import get_context
from ..gl.resources import MeshCache
from ..gl.shaders import Program, ShaderLibrary
from ..gl.state import gl_state
from ..gl.target import RenderTarget
from ..scene.camera import Camera
from ..scene.scene import DrawItem, Scene, View
from ..scene.revision import current as revision
from .lights import BLOCK_SIZE, MAX_LIGHTS, TYPES as LIGHT_TYPE_CODES, pack_lights

LIGHTS_BINDING = 0
MAX_TEXTURES = 4  # texture units one material may combine (common/texturing.glsl)
_TRIANGLE_MODES = ("triangles", "triangle_strip", "triangle_fan")


@dataclass
class Frame:
    """What a pass needs to draw one view of a scene."""

    scene: Scene
    items: list[DrawItem]
    camera: Camera
    view: np.ndarray
    projection: np.ndarray
    viewport: tuple[int, int, int, int]
    env: dict[str, float]
    time: float
    target: RenderTarget
    data: dict[str, Any] = field(default_factory=dict)  # scratch space passes share


# A pass: a callable (renderer, frame) -> None. Technique modules register
# theirs for the scene sections they handle (mirrors, shadows, …).
PassFn = Callable[["Renderer", Frame], None]
SCENE_PASSES: list[tuple[str, PassFn]] = []  # (extras key, pass), run before the opaque pass
LATE_PASSES: list[tuple[str, PassFn]] = []  # (extras key, pass), run after the transparent pass
# Scene section → module that registers its passes, imported the first time a scene has that section.
PASS_MODULES: dict[str, str] = {"particles": "sintesis.passes.particles", "skybox": "sintesis.passes.skybox",
                                "shadows": "sintesis.passes.shadows", "mirrors": "sintesis.passes.reflection"}
# The order scene passes run in, whatever order their modules were imported in (others after these):
# the environment behind everything (8.1), the light's view (shadow map) or the receivers with their
# projected shadows (7.3), then the mirrored scene inside each mirror (7.2).
SCENE_PASS_ORDER: tuple[str, ...] = ("skybox", "shadows", "mirrors")
# [render] transparency → "module:function(renderer, frame, items, **state)" drawing the transparent
# objects after the opaque ones: sorted back to front (Listing 7.1) or weighted blended (order-independent).
TRANSPARENCY_PASSES: dict[str, str] = {"sorted": "sintesis.passes.transparency:draw_sorted",
                                       "weighted": "sintesis.passes.oit:draw_weighted"}
# Material feature → module with ``defines(item) -> dict`` (#defines for the object's own material program),
# ``bind(renderer, prog, item, frame)`` (its uniforms and textures) and ``SHADINGS`` (the programs that have
# its GLSL block; an object with another shading is drawn with the Phong program). Chapter 8.
MATERIAL_FEATURES: dict[str, str] = {"lattice": "sintesis.passes.lattice",
                                     "solid_texture": "sintesis.passes.solid_texture",
                                     "bump": "sintesis.passes.bump", "displacement": "sintesis.passes.displacement",
                                     "environment": "sintesis.passes.environment"}
# Material feature → "module:function(renderer, item, frame) -> (Program, uniforms) | None": a technique
# that replaces an object's program when the draw names none (chapter 12's animated shaders, …).
FEATURE_PROGRAMS: dict[str, str] = {"animate": "sintesis.animation.shading:program_for_item"}


def _feature_program(renderer: "Renderer", item: DrawItem, frame: "Frame"):
    import importlib
    for key, spec in FEATURE_PROGRAMS.items():
        if key in item.material.features:
            mod, _, name = spec.partition(":")
            got = getattr(importlib.import_module(mod), name)(renderer, item, frame)
            if got is not None:
                return got
    return None


def _hook(spec: str):
    import importlib
    if ":" in spec:
        mod, _, name = spec.partition(":")
        return getattr(importlib.import_module(mod), name)
    return importlib.import_module(spec)


def _pass_rank(entry: tuple[str, PassFn]) -> int:
    return SCENE_PASS_ORDER.index(entry[0]) if entry[0] in SCENE_PASS_ORDER else len(SCENE_PASS_ORDER)


def _load_pass_modules(extras: Mapping[str, Any]) -> None:
    import importlib
    for key in extras:
        mod = PASS_MODULES.get(key)
        if mod:
            importlib.import_module(mod)


class Renderer:
    """Draws scenes offscreen and returns images.

    Parameters
    ----------
    width, height : image size in pixels.
    samples : multisample count requested (0 = off); :attr:`samples` is what was obtained.
    """

    def __init__(self, width: int = 800, height: int = 600, samples: int = 0,
                 ctx: moderngl.Context | None = None):
        self.ctx = ctx or get_context()
        self.shaders = ShaderLibrary(self.ctx)
        self.meshes = MeshCache(self.ctx)
        self.target = RenderTarget(self.ctx, int(width), int(height), samples)
        self.lights_ubo = self.ctx.buffer(reserve=BLOCK_SIZE)
        self.resources: dict[str, Any] = {}  # per-technique GPU objects, released with the renderer
        self._released = False

    # --- lifetime ----------------------------------------------------------
    @property
    def size(self) -> tuple[int, int]:
        return self.target.size

    @property
    def samples(self) -> int:
        return self.target.samples

    def resize(self, width: int, height: int, samples: int | None = None) -> None:
        s = self.target.requested_samples if samples is None else samples
        if (width, height) == self.target.size and s == self.target.requested_samples:
            return
        self.target.release()
        self.target = RenderTarget(self.ctx, int(width), int(height), s)

    def release(self) -> None:
        if self._released:
            return
        self._released = True
        for r in self.resources.values():
            if hasattr(r, "release"):
                r.release()
        self.resources.clear()
        self.meshes.release()
        self.shaders.release()
        self.target.release()
        self.lights_ubo.release()

    def __enter__(self) -> "Renderer":
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    # --- the frame ---------------------------------------------------------
    def render(self, scene: Scene, time: float = 0.0, overrides: Mapping[str, float] | None = None,
               camera: Camera | None = None, copy: bool = True) -> np.ndarray:
        """Draw ``scene`` at ``time`` and return RGBA uint8 (height, width, 4), first row at the top.

        ``copy=False``: a view of the renderer's readback buffer, overwritten by the next
        frame, instead of a fresh array (see :meth:`RenderTarget.read`).
        """
        try:
            self.draw(scene, time, overrides, camera)
            image = self.target.read(copy=copy)
        except moderngl.Error as exc:  # out of memory, lost context, a driver's own refusal
            raise ContextError(driver_message(exc)) from None
        if scene.post:
            from ..imaging import apply_post  # chapter 9
            image = apply_post(image, scene.post)
        return image

    def draw(self, scene: Scene, time: float = 0.0, overrides: Mapping[str, float] | None = None,
             camera: Camera | None = None, target: RenderTarget | None = None) -> list[Frame]:
        """Draw into ``target`` (the renderer's own by default) without reading back; return the frames drawn."""
        target = target or self.target
        frames = self.frames(scene, time, overrides, camera, target)
        target.clear(tuple(scene.background) + (1.0,))
        for frame in frames:
            self.draw_frame(frame)
        self.ctx.scissor = None
        return frames

    def frames(self, scene: Scene, time: float = 0.0, overrides: Mapping[str, float] | None = None,
               camera: Camera | None = None, target: RenderTarget | None = None) -> list[Frame]:
        """The frames (one per view) :meth:`draw` would draw, without drawing: cameras, matrices, viewports.

        Passes of their own (picking) use these so their transforms match the image's.
        ``target`` needs only ``size`` and ``fbo``.
        """
        target = target or self.target
        env = scene.env(time, overrides)
        items = scene.collect(env=env)
        views = [View(camera, fit=False)] if camera is not None else (scene.views or [View(scene.camera_at(env), fit=scene.fit)])
        w, h = target.size
        frames = []
        for view in views:
            x, y, vw, vh = view.rect
            vp = (int(round(x * w)), int(round(y * h)), max(1, int(round(vw * w))), max(1, int(round(vh * h))))
            aspect = vp[2] / vp[3]
            cam = view.camera
            if view.fit:
                cam = cam.fit(*scene.bounds(items=items), aspect=aspect)
            frames.append(Frame(scene, items, cam, cam.view_matrix(), cam.projection_matrix(aspect), vp, env,
                                float(time), target))
        return frames

    def draw_frame(self, frame: Frame) -> None:
        ctx = self.ctx
        frame.target.use()
        ctx.viewport = frame.viewport
        ctx.scissor = frame.viewport
        self.lights_ubo.write(pack_lights(frame.scene.lights_at(frame.env), frame.view))
        if frame.scene.extras:
            _load_pass_modules(frame.scene.extras)
        # Scene passes may draw some objects themselves (a mirror, a shadow receiver): they add their ids here.
        drawn: set[int] = frame.data.setdefault("drawn", set())
        for key, fn in sorted(SCENE_PASSES, key=_pass_rank):
            if key in frame.scene.extras:
                fn(self, frame)
        opaque, transparent, wireframes = _sorted_items(frame, drawn)
        depth = frame.scene.depth_test
        # Objects that share a mesh and a material are drawn together, instanced.
        self.draw_batched(opaque, frame, depth_test=depth)
        # Transparent objects after the opaque ones (Listing 7.1).
        self.draw_transparent(transparent, frame, depth_test=depth)
        for key, fn in LATE_PASSES:
            if key in frame.scene.extras:
                fn(self, frame)
        for it in wireframes:
            self.draw_item(it, frame, program=self.program_for("unlit"), color=it.material.wireframe,
                           depth_test=depth, wireframe=True)

    def draw_batched(self, items: list[DrawItem], frame: Frame, pre: np.ndarray | None = None, **state) -> None:
        """Draw many items: one instanced draw per (mesh, material, winding) group, single draws for the rest.

        ``pre`` multiplies every model matrix on the left (a mirror's reflection, a shadow's projection).
        """
        from .batching import draw_batched
        draw_batched(self, items, frame, pre, **state)

    def draw_transparent(self, items: list[DrawItem], frame: Frame, **state) -> None:
        """The transparent objects, as ``[render] transparency`` says: sorted (Listing 7.1) or weighted (OIT)."""
        if not items:
            return
        mode = frame.scene.extras.get("transparency", "sorted")
        if mode not in TRANSPARENCY_PASSES:
            raise ParameterError(f"transparency {mode!r}: expected one of {', '.join(TRANSPARENCY_PASSES)}")
        _hook(TRANSPARENCY_PASSES[mode])(self, frame, items, **state)

    @staticmethod
    def back_to_front(items: list[DrawItem], view: np.ndarray) -> list[DrawItem]:
        """Sort by the eye-space depth of each object's bounding-box centre, farthest first."""
        def depth(it: DrawItem) -> float:
            lo, hi = it.mesh.bounds()
            c = np.r_[(lo + hi) / 2, 1.0]
            return float((view @ it.model @ c)[2])
        return sorted(items, key=depth)

    # --- one draw ----------------------------------------------------------
    def program_for(self, shading: str, defines: Mapping[str, Any] | None = None) -> Program:
        d = dict(defines or {})
        if shading == "unlit":
            return self.shaders.get("materials/unlit", d)
        d.setdefault("MAX_LIGHTS", MAX_LIGHTS)
        if shading == "flat":
            d["FLAT"] = True
            name = "materials/gouraud"
        else:
            name = f"materials/{shading}"
        prog = self.shaders.get(name, d)
        prog.bind_block("Lights", LIGHTS_BINDING)
        return prog

    def material_program(self, item: DrawItem, defines: Mapping[str, Any] | None = None,
                         frame: Frame | None = None) -> Program:
        """The object's program: its shading, its textures, its material features, the frame's passes' defines."""
        m = item.material
        shading = m.shading if item.mesh.mode in _TRIANGLE_MODES else "unlit"
        d = dict(defines or {})
        if m.textures:
            if len(m.textures) > MAX_TEXTURES:
                raise ParameterError(f"{item.name}: {len(m.textures)} textures; at most {MAX_TEXTURES} per material")
            d["TEXTURE_COUNT"] = len(m.textures)
        if frame is not None:
            d.update(frame.data.get("defines", {}))  # frame-wide: a shadow map
            # The number of lights fixed at compile time: the loop of eq 5.7 unrolls.
            lights = frame.scene.lights[:MAX_LIGHTS]
            d.setdefault("LIGHT_COUNT", len(lights))
            if lights:
                d.setdefault("LIGHT_TYPES", ", ".join(str(LIGHT_TYPE_CODES[l.type]) for l in lights))
                d.setdefault("LIGHT_ATTENUATED", ", ".join(
                    "false" if tuple(l.attenuation) == (1.0, 0.0, 0.0) else "true" for l in lights))
            # Switches known for the whole frame become constants (common/output.glsl, common/phong.glsl).
            d.setdefault("SRGB_OUTPUT", int(frame.scene.output == "srgb"))
            d.setdefault("ORTHOGRAPHIC", int(frame.camera.projection == "ortho"))
        # The material's own switches (common/switches.glsl): unused colours and texture
        # coordinates are not passed from the vertex stage at all.
        d.setdefault("VERTEX_COLOR", int(bool(m.vertex_colors and item.mesh.has("color"))))
        d.setdefault("DOUBLE_SIDED", int(bool(m.double_sided)))
        d.setdefault("TEXCOORD", int(bool(m.textures) or any(k in m.features for k in MATERIAL_FEATURES)))
        # A shadow map darkens per fragment: a Gouraud object is drawn with the Phong program then.
        per_fragment = "SHADOW_MAP" in d and shading == "gouraud"
        if item.mesh.mode in _TRIANGLE_MODES:
            for key, mod in MATERIAL_FEATURES.items():
                if key in m.features:
                    feature = _hook(mod)
                    d.update(feature.defines(item))
                    per_fragment = per_fragment or shading not in feature.SHADINGS
        if per_fragment:
            shading = "phong"  # normals per fragment (bump, environment, …): the Phong program has them all
        return self.program_for(shading, d)

    def draw_item(self, item: DrawItem, frame: Frame, program: Program | None = None,
                  model: np.ndarray | None = None, color=None, uniforms: Mapping[str, Any] | None = None,
                  mode: int | None = None, instances: int = 1, defines: Mapping[str, Any] | None = None,
                  **state) -> None:
        """Draw one item with the frame's camera; ``state`` goes to :func:`gl_state`.

        ``defines`` are added to the item's own material program when ``program`` is not given.
        """
        if program is None and item.material.features:
            got = _feature_program(self, item, frame)  # a technique's own program (FEATURE_PROGRAMS)
            if got is not None:
                program, extra = got
                uniforms = {**extra, **(uniforms or {})}
        prog = program or self.material_program(item, defines, frame)
        model = item.model if model is None else model
        prog.set_if_present("model", model)
        prog.set_if_present("normal_matrix", T.normal_matrix(frame.view @ model))
        self.set_material_uniforms(prog, item, frame, color)
        for k, v in (uniforms or {}).items():
            prog[k] = v
        state.setdefault("cull", not item.material.double_sided and item.mesh.mode in _TRIANGLE_MODES)
        # A mirroring model matrix turns CCW faces CW (Exercise 3.1): flip what counts as front.
        state.setdefault("front_face", "cw" if np.linalg.det(model[:3, :3]) < 0 else "ccw")
        gpu = self.meshes.get(item.mesh)
        with gl_state(self.ctx, framebuffer=frame.target.fbo, **state):
            self.ctx.viewport = frame.viewport
            gpu.render(prog, mode=mode, instances=instances)

    def set_material_uniforms(self, prog: Program, item: DrawItem, frame: Frame, color=None) -> None:
        """The uniforms every material program may use: camera, colour, Phong terms, textures."""
        m = item.material
        prog.set_if_present("view", frame.view)
        prog.set_if_present("projection", frame.projection)
        c = m.color if color is None else color
        prog.set_if_present("color", (*c[:3], m.alpha))
        prog.set_if_present("alpha", m.alpha)
        prog.set_if_present("use_vertex_color", bool(m.vertex_colors and item.mesh.has("color") and color is None))
        prog.set_if_present("point_size", float(m.features.get("point_size", 4.0)))
        prog.set_if_present("srgb_output", frame.scene.output == "srgb")
        prog.set_if_present("double_sided", m.double_sided)
        prog.set_if_present("orthographic", frame.camera.projection == "ortho")
        if m.lit:
            prog.set_if_present("material.ka", m.ka)
            prog.set_if_present("material.kd", m.kd)
            prog.set_if_present("material.ks", m.ks)
            prog.set_if_present("material.shininess", float(m.shininess))
            self.lights_ubo.bind_to_uniform_block(LIGHTS_BINDING)
        if m.textures and "textures" in prog:
            self._bind_textures(prog, m)
        prog.set_if_present("texcoord_mode", {"planar": 1, "spherical": 2, "cylindrical": 3}.get(
            m.features.get("texcoords", "mesh"), 0))
        if item.mesh.mode in _TRIANGLE_MODES:
            for key, mod in MATERIAL_FEATURES.items():  # chapter 8's lattice, solid textures, bump, …
                if key in m.features:
                    _hook(mod).bind(self, prog, item, frame)
        for k, v in frame.data.get("uniforms", {}).items():  # frame-wide: a shadow map, a mirror's clip plane
            prog.set_if_present(k, v)

    def _bind_textures(self, prog: Program, m) -> None:
        from .textures import bind_material_textures  # chapter 6
        bind_material_textures(self, prog, m)


def _sorted_items(frame: Frame, drawn: set[int]) -> tuple[list, list, list]:
    """The frame's opaque and transparent items not drawn by a pass yet, and those with a wireframe overlay.

    Kept on the scene while its graph does not change (:mod:`sintesis.scene.revision`), as
    ``Scene.collect`` keeps its items: the same items sort the same way.
    """
    items = frame.items
    cached = frame.scene.__dict__.get("_sorted_items")
    if not drawn and cached is not None and cached[0] == revision() and cached[1] == items:  # identity compare
        return cached[2]
    opaque = [it for it in items if not it.material.transparent and it.id not in drawn]
    transparent = [it for it in items if it.material.transparent and it.id not in drawn]
    wireframes = [it for it in items if it.material.wireframe is not None and it.mesh.mode in _TRIANGLE_MODES]
    result = (opaque, transparent, wireframes)
    if not drawn:
        frame.scene.__dict__["_sorted_items"] = (revision(), list(items), result)
    return result


def driver_message(exc: Exception) -> str:
    """A moderngl/driver error as one line a user can act on."""
    text = " ".join(str(exc).split())
    return f"the OpenGL driver refused the frame: {text or type(exc).__name__}"


def render_scene(scene: Scene, width: int | None = None, height: int | None = None, samples: int | None = None,
                 time: float = 0.0, overrides: Mapping[str, float] | None = None) -> np.ndarray:
    """One image of a scene at its own size (or the one given)."""
    w, h = width or scene.size[0], height or scene.size[1]
    if w < 1 or h < 1:
        raise ParameterError(f"image size must be positive, got {w}x{h}")
    with Renderer(w, h, scene.samples if samples is None else samples) as r:
        return r.render(scene, time=time, overrides=overrides)

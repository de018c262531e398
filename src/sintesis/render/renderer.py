"""The renderer: one path from a scene to pixels.

For each view: clear, then the techniques stage by stage
(:mod:`sintesis.render.technique`): the background (a skybox), the passes
before the opaque objects (shadows, mirrors), the opaque objects (instanced
where they share a mesh and a material), the transparent ones (sorted back to
front, Listing 7.1, or weighted blended: the technique ``[render]
transparency`` names), the passes after them (particles) and wireframe
overlays — into the renderer's own :class:`~sintesis.gl.target.RenderTarget`
(colour + depth + stencil, optionally multisampled). Post-processing (chapter
9) runs on the resolved colour texture, and the image is read back once.

Every object's program comes from one function,
:func:`sintesis.render.programs.program_parameters`: its shading, its
material features (chapter 8, shader animation of chapter 12) and what the
frame's techniques add. The renderer takes its list of techniques
(``Renderer(techniques=...)``, :data:`sintesis.passes.TECHNIQUES` by default)
and never names one.
"""

from __future__ import annotations

import math
import threading
import weakref
from typing import Any, Mapping, Sequence

import numpy as np

from .. import transforms as T
from ..errors import ContextError, ParameterError, SceneError
from ..gl.context import Context, GLError, get_context
from ..gl.resources import MeshCache
from ..gl.resources_textures import TextureCache
from ..gl.shaders import Program, ShaderLibrary
from ..gl.state import state_of
from ..gl.target import RenderTarget, read_texture
from ..scene.camera import Camera
from ..scene.revision import current as revision
from ..scene.scene import DrawItem, Scene, View, evaluation_error
from . import technique as stages
from .batching import Batches, draw_batched
from .faces import face_state
from .frame import Frame
from .lights import BLOCK_SIZE, pack_lights
from .programs import features_of, program_parameters, shading_defines
from .user_programs import UserPrograms, bind_builtins, bind_own_uniforms

LIGHTS_BINDING = 0


def _default_techniques() -> tuple:
    from ..passes import TECHNIQUES  # the built-in list
    return TECHNIQUES


def check_size(width: Any, height: Any, what: str = "image size") -> tuple[int, int]:
    """``(width, height)`` as two positive integers, or a :class:`ParameterError` saying what was given."""
    out = []
    for v in (width, height):
        ok = not isinstance(v, bool) and isinstance(v, (int, float, np.integer, np.floating)) and \
            math.isfinite(v) and v == int(v) and v >= 1
        if not ok:
            raise ParameterError(f"{what}: expected two positive whole numbers of pixels, got {width!r}x{height!r}")
        out.append(int(v))
    return out[0], out[1]


def _check_samples(samples: Any) -> int:
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 0:
        raise ParameterError(f"samples: expected a whole number ≥ 0 (0 = no multisampling), got {samples!r}")
    return int(samples)


class Renderer:
    """Draws scenes offscreen and returns images.

    Parameters
    ----------
    width, height : image size in pixels (positive whole numbers).
    samples : multisample count requested (0 = off); :attr:`samples` is what was obtained.
    techniques : the techniques the renderer runs (:data:`sintesis.passes.TECHNIQUES` by default),
        in order within each stage.

    Notes
    -----
    Threads: a renderer (like its OpenGL context) belongs to the thread that made it. Using it
    from another thread raises a :class:`~sintesis.errors.ContextError`; make one renderer per
    thread, or hand frames to one thread that draws them all. After :meth:`release` (or the end
    of a ``with`` block) it cannot draw again.
    """

    def __init__(self, width: int = 800, height: int = 600, samples: int = 0,
                 ctx: Context | None = None, techniques: Sequence | None = None):
        self._released = True  # until it is whole: release() of a half-made renderer does nothing
        width, height = check_size(width, height, "Renderer size")
        samples = _check_samples(samples)
        self._thread = threading.get_ident()
        self.ctx = ctx or get_context()
        self.techniques = tuple(_default_techniques() if techniques is None else techniques)
        self._stages = {s: tuple(t for t in self.techniques if t.stage == s) for s in stages.STAGES}
        self.material_techniques = self._stages[stages.MATERIAL]
        self.shaders = ShaderLibrary(self.ctx)
        self.meshes = MeshCache(self.ctx)
        self.textures = TextureCache(self.ctx)
        self.batches = Batches(self.ctx)
        self.user_programs = UserPrograms(self)
        self.target = RenderTarget(self.ctx, int(width), int(height), samples)
        self.lights_ubo = self.ctx.buffer(reserve=BLOCK_SIZE)
        self.state = state_of(self.ctx)  # ``with renderer.state(...)``: nestable GL state (gl/state.py)
        self.resources: dict[Any, Any] = {}  # the renderer's own GPU objects by owner (batching, picking, …)
        self._technique_states: dict[int, Any] = {}
        self._sorted: "weakref.WeakKeyDictionary[Scene, tuple]" = weakref.WeakKeyDictionary()
        self._released = False

    def _check_usable(self, scene: Any = False, time: Any = 0.0) -> None:
        """A released renderer, another thread, or a scene that is not a Scene: one line each."""
        if self._released:
            raise ContextError("this Renderer was released (release() or the end of its with block); "
                               "make a new Renderer")
        if threading.get_ident() != self._thread:
            raise ContextError("a Renderer is used from the thread that made it (its OpenGL context is that "
                               "thread's); make one Renderer per thread")
        if not isinstance(time, (int, float, np.integer, np.floating)) or isinstance(time, bool) or \
                not math.isfinite(time):
            raise ParameterError(f"render: time must be a finite number of seconds, got {time!r}")
        if scene is not False and not isinstance(scene, Scene):
            raise ParameterError(f"render: expected a sintesis Scene (sintesis.load_scene(path) or Scene(...)), "
                                 f"got {'None' if scene is None else type(scene).__name__}")

    # --- lifetime ----------------------------------------------------------
    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the images drawn."""
        return self.target.size

    @property
    def samples(self) -> int:
        """The multisample count obtained (the driver may give fewer than asked)."""
        return self.target.samples

    def resize(self, width: int, height: int, samples: int | None = None) -> None:
        """Draw at another size (and sample count) from now on."""
        self._check_usable()
        width, height = check_size(width, height, "Renderer.resize")
        s = self.target.requested_samples if samples is None else _check_samples(samples)
        if (width, height) == self.target.size and s == self.target.requested_samples:
            return
        self.target.release()
        self.target = RenderTarget(self.ctx, int(width), int(height), s)

    def technique_state(self, technique: Any) -> Any:
        """``technique``'s GPU state for this renderer, made by its ``create_state`` on first use."""
        st = self._technique_states.get(id(technique))
        if st is None:
            st = self._technique_states[id(technique)] = technique.create_state(self)
        return st

    def release(self) -> None:
        """Free the renderer's GPU objects; it cannot draw afterwards. Releasing twice does nothing."""
        if self._released:
            return
        self._released = True
        for r in list(self._technique_states.values()) + list(self.resources.values()):
            if hasattr(r, "release"):
                r.release()
        self._technique_states.clear()
        self.resources.clear()
        self.batches.release()
        self.user_programs.release()
        self.textures.release()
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
        self._check_usable(scene, time)
        try:
            self.draw(scene, time, overrides, camera)
            post = [t for t in self._stages[stages.POST] if t.active(scene)]
            if not post:
                return self.target.read(copy=copy)
            # Post-processing on the GPU: the resolved colour texture goes through the chain, read once.
            texture = self.target.top_down_texture()
            out = texture
            for t in post:
                nxt = t.process(self, out, scene, time)
                if out is not texture and nxt is not out:
                    out.release()
                out = nxt
            try:
                return read_texture(out)  # rows already top first
            finally:
                if out is not texture:
                    out.release()
        except GLError as exc:  # out of memory, lost context, a driver's own refusal
            raise ContextError(driver_message(exc)) from None
        except SceneError as exc:  # an expression failing at this time: name the scene file and the time
            raise evaluation_error(scene, exc, time) from None

    def draw(self, scene: Scene, time: float = 0.0, overrides: Mapping[str, float] | None = None,
             camera: Camera | None = None, target: RenderTarget | None = None) -> list[Frame]:
        """Draw into ``target`` (the renderer's own by default) without reading back; return the frames drawn."""
        self._check_usable(scene, time)
        target = target or self.target
        frames = self.frames(scene, time, overrides, camera, target)
        target.clear(tuple(scene.background) + (1.0,))
        try:
            for frame in frames:
                self.draw_frame(frame)
        finally:
            self.ctx.scissor = None  # also after a failed draw (a program that does not compile)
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
        """Draw one view: the techniques' stages, the opaque, transparent and wireframe objects."""
        ctx = self.ctx
        frame.target.use()
        ctx.viewport = frame.viewport
        ctx.scissor = frame.viewport
        self.lights_ubo.write(pack_lights(frame.lights, frame.view))
        scene = frame.scene
        with self.state(depth_test=scene.depth_test, framebuffer=frame.target.fbo):
            # The environment behind everything, then the light's view or the projected shadows (7.3),
            # then the mirrored scene inside each mirror (7.2); they may draw some objects themselves.
            for stage in (stages.BACKGROUND, stages.BEFORE_OPAQUE):
                for t in self._stages[stage]:
                    if t.active(scene):
                        t.run(self, frame)
            opaque, transparent, wireframes = self._sorted_items(frame)
            # Objects that share a mesh and a material are drawn together, instanced.
            self.draw_batched(opaque, frame)
            # Transparent objects after the opaque ones (Listing 7.1).
            self.draw_transparent(transparent, frame)
            for t in self._stages[stages.AFTER]:
                if t.active(scene):
                    t.run(self, frame)
            for it in wireframes:
                self.draw_item(it, frame, program=self.program_for("unlit"), color=it.material.wireframe,
                               wireframe=True)

    def draw_batched(self, items: list[DrawItem], frame: Frame, pre: np.ndarray | None = None, **state) -> None:
        """Draw many items: one instanced draw per (mesh, material, winding) group, single draws for the rest.

        ``pre`` multiplies every model matrix on the left (a mirror's reflection, a shadow's projection).
        """
        draw_batched(self, items, frame, pre, **state)

    def draw_transparent(self, items: list[DrawItem], frame: Frame) -> None:
        """The transparent objects, with the technique ``[render] transparency`` names (sorted or weighted)."""
        if not items:
            return
        for t in self._stages[stages.TRANSPARENT]:
            if t.active(frame.scene):
                t.draw(self, frame, items)
                return
        modes = ", ".join(t.name for t in self._stages[stages.TRANSPARENT]) or "none"
        raise ParameterError(f"transparency {frame.scene.transparency!r}: expected one of {modes}")

    @staticmethod
    def back_to_front(items: list[DrawItem], view: np.ndarray) -> list[DrawItem]:
        """Sort by the eye-space depth of each object's bounding-box centre, farthest first."""
        def depth(it: DrawItem) -> float:
            lo, hi = it.mesh.bounds()
            c = np.r_[(lo + hi) / 2, 1.0]
            return float((view @ it.model @ c)[2])
        return sorted(items, key=depth)

    def _sorted_items(self, frame: Frame) -> tuple[list, list, list]:
        """The frame's opaque and transparent items not drawn by a pass yet, and those with a wireframe overlay.

        Kept per scene while its graph does not change (:mod:`sintesis.scene.revision`), as
        ``Scene.collect`` keeps its items: the same items sort the same way.
        """
        items, drawn = frame.items, frame.drawn
        cached = self._sorted.get(frame.scene)
        if not drawn and cached is not None and cached[0] == revision() and cached[1] == items:  # identity compare
            return cached[2]
        opaque = [it for it in items if not it.material.transparent and it.id not in drawn]
        transparent = [it for it in items if it.material.transparent and it.id not in drawn]
        wireframes = [it for it in items if it.material.wireframe is not None and it.mesh.is_surface]
        result = (opaque, transparent, wireframes)
        if not drawn:
            self._sorted[frame.scene] = (revision(), list(items), result)
        return result

    # --- one draw ----------------------------------------------------------
    def program_for(self, shading: str, defines: Mapping[str, Any] | None = None) -> Program:
        """The built-in program of a shading (``unlit``, ``flat``, ``gouraud``, ``phong``) with ``defines``."""
        return self._program(*shading_defines(shading, defines))

    def _program(self, name, defines: dict[str, Any]) -> Program:
        if not isinstance(name, str):  # a reader's own program
            return self.user_programs.get(name, defines)
        prog = self.shaders.get(name, defines)
        if name != "materials/unlit":
            prog.bind_block("Lights", LIGHTS_BINDING)
        return prog

    def material_program(self, item: DrawItem, defines: Mapping[str, Any] | None = None,
                         frame: Frame | None = None) -> Program:
        """The object's program (:func:`~sintesis.render.programs.program_parameters`)."""
        features = features_of(item.material, self.material_techniques)
        return self._program(*program_parameters(item, frame, features, defines))

    def depth_program(self, item: DrawItem, default: Program) -> Program:
        """The program that draws ``item``'s depth only: ``default``, or a reader's vertex stage with no colour."""
        user = item.node.program
        if user is None:
            return default
        return self.user_programs.get(user, {"MAX_LIGHTS": 16}, depth_only=True)

    def draw_item(self, item: DrawItem, frame: Frame, program: Program | None = None,
                  model: np.ndarray | None = None, color: Sequence[float] | None = None, uniforms: Mapping[str, Any] | None = None,
                  mode: int | None = None, instances: int = 1, defines: Mapping[str, Any] | None = None,
                  **state) -> None:
        """Draw one item with the frame's camera; ``state`` is this draw's own GL state (:meth:`state`).

        ``defines`` are added to the item's own material program when ``program`` is not given.
        """
        prog = program or self.material_program(item, defines, frame)
        model = item.model if model is None else model
        user = item.node.program
        if user is not None and (program is None or prog.name == user.label):
            bind_builtins(self, prog, item, frame, model)  # a reader's program: the built-in names, its uniforms
            bind_own_uniforms(self, prog, user, frame)
            for k, v in frame.uniforms.items():
                prog.set_if_present(k, v)
            if frame.defines.get("CLIP_PLANE") and not user.writes_clip_distance:
                state.setdefault("clip_distance", False)  # a program that writes no gl_ClipDistance is not clipped
        else:
            prog.set_if_present("model", model)
            prog.set_if_present("normal_matrix", T.normal_matrix(frame.view @ model))
            self.set_material_uniforms(prog, item, frame, color)
        for k, v in (uniforms or {}).items():
            prog[k] = v
        for k, v in face_state(item.material, item.mesh, np.linalg.det(model[:3, :3]) < 0).items():
            state.setdefault(k, v)
        gpu = self.meshes.get(item.mesh)
        with self.state(framebuffer=frame.target.fbo, **state):
            self.ctx.viewport = frame.viewport
            gpu.render(prog, mode=mode, instances=instances)

    def set_material_uniforms(self, prog: Program, item: DrawItem, frame: Frame, color: Sequence[float] | None = None) -> None:
        """The uniforms every material program may use: camera, colour, Phong terms, textures, techniques."""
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
        prog.set_if_present("time", frame.time)
        if m.lit:
            prog.set_if_present("material.ka", m.ka)
            prog.set_if_present("material.kd", m.kd)
            prog.set_if_present("material.ks", m.ks)
            prog.set_if_present("material.shininess", float(m.shininess))
            self.lights_ubo.bind_to_uniform_block(LIGHTS_BINDING)
        if m.textures and "textures" in prog:
            from .textures import bind_material_textures  # chapter 6
            bind_material_textures(self, prog, m)
        prog.set_if_present("texcoord_mode", {"planar": 1, "spherical": 2, "cylindrical": 3}.get(
            m.features.get("texcoords", "mesh"), 0))
        if item.mesh.is_surface:
            for technique, value in features_of(m, self.material_techniques):  # chapter 8's lattice, bump, …
                technique.bind(self, prog, item, frame, value)
        for k, v in frame.uniforms.items():  # frame-wide: a shadow map, a mirror's clip plane
            prog.set_if_present(k, v)


def driver_message(exc: Exception) -> str:
    """A moderngl/driver error as one line a user can act on."""
    text = " ".join(str(exc).split())
    return f"the OpenGL driver refused the frame: {text or type(exc).__name__}"


def render_scene(scene: Scene, width: int | None = None, height: int | None = None, samples: int | None = None,
                 time: float = 0.0, overrides: Mapping[str, float] | None = None) -> np.ndarray:
    """One image of a scene, RGBA uint8 (height, width, 4): at the scene's own ``size``, or the one given.

    A new :class:`Renderer` is made and released; to draw many images, keep one ``Renderer``.
    """
    if not isinstance(scene, Scene):
        raise ParameterError(f"render_scene: expected a sintesis Scene, got "
                             f"{'None' if scene is None else type(scene).__name__}")
    w = scene.size[0] if width is None else width
    h = scene.size[1] if height is None else height
    w, h = check_size(w, h, "render_scene size")
    with Renderer(w, h, scene.samples if samples is None else samples) as r:
        return r.render(scene, time=time, overrides=overrides)

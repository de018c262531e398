"""Picking (section 10.3, Listings 10.2 and 10.3): which object is under a pixel.

The book's method: draw the scene again into an offscreen framebuffer of the
window's size (colour + depth) with every selectable object in its own flat
colour, read the pixel under the cursor (flipping y) and turn the colour back
into the object. Here the colour is the object's 24-bit ID
(:attr:`DrawItem.id`, 1-based; 0 is the background) split into the bytes of
an RGB8 target, which is exact for IDs up to 2²⁴ − 1 because that pass has
no blending, no multisampling, no sRGB conversion and no dithering.

Beyond the book, a second (integer) attachment holds ``gl_PrimitiveID`` and
``gl_InstanceID``, so a pick also says which triangle (or line, or point) and
which instance was hit; the depth buffer gives the depth, and unprojecting
with the inverse of projection·view gives the world position of the click.

The pass is drawn only when asked (:meth:`Picker.pick`), never every frame,
and a single pick rasterises only the pixel asked for (a one-pixel scissor):
the answer is the same as for the whole buffer, at a fraction of the cost.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..errors import ParameterError
from ..gl.context import Context, set_dither, set_framebuffer_srgb
from ..gl.target import MultiTarget
from ..scene.camera import Camera
from ..scene.scene import DrawItem, Scene
from .faces import face_state
from .frame import Frame
from .renderer import Renderer

MAX_ID = (1 << 24) - 1
BACKGROUND = 0
NO_PRIMITIVE = -1
PROGRAM = "picking/id"


# --- the encoding ---------------------------------------------------------
def encode_ids(ids) -> np.ndarray:
    """IDs (any shape, 0 … 2²⁴ − 1) → (…, 3) uint8 colours: red = low byte, blue = high byte."""
    a = np.asarray(ids)
    if a.size and (a.min() < 0 or a.max() > MAX_ID):
        raise ParameterError(f"picking IDs must be in 0..{MAX_ID} (24 bits), got {a.min()}..{a.max()}")
    a = a.astype(np.uint32)
    return np.stack([a & 0xFF, (a >> 8) & 0xFF, (a >> 16) & 0xFF], axis=-1).astype(np.uint8)


def decode_ids(rgb) -> np.ndarray:
    """(…, 3 or 4) uint8 colours → uint32 IDs (alpha ignored)."""
    c = np.asarray(rgb)
    if c.dtype != np.uint8 or c.shape[-1] not in (3, 4):
        raise ParameterError(f"decode_ids: expected (..., 3|4) uint8 colours, got {c.dtype} {c.shape}")
    c = c[..., :3].astype(np.uint32)
    return c[..., 0] | (c[..., 1] << 8) | (c[..., 2] << 16)


def unproject(x: float, y: float, depth: float, view: np.ndarray, projection: np.ndarray,
              viewport: Sequence[int]) -> np.ndarray:
    """Window position (GL convention: y up, pixel centres at +0.5) and depth in [0, 1] → world point.

    Inverts the viewport (eq 4.4 in OpenGL's form), the perspective division
    and projection·view.
    """
    vx, vy, vw, vh = viewport
    ndc = np.array([2.0 * (x - vx) / vw - 1.0, 2.0 * (y - vy) / vh - 1.0, 2.0 * depth - 1.0, 1.0])
    p = np.linalg.inv(np.asarray(projection, np.float64) @ np.asarray(view, np.float64)) @ ndc
    return (p[:3] / p[3]).astype(np.float64)


# --- results --------------------------------------------------------------
@dataclass(frozen=True)
class Pick:
    """What is under one pixel.

    ``pixel`` is in window coordinates (origin top-left); ``primitive`` the
    index of the primitive within the object's draw (for a triangle mesh, the
    triangle: ``item.mesh.triangles()[primitive]``); ``instance`` the
    ``gl_InstanceID`` (0 for a plain object); ``depth`` window depth in
    [0, 1]; ``world`` the world position of the pixel's centre on the surface.
    """

    id: int
    name: str
    item: DrawItem
    pixel: tuple[int, int]
    primitive: int
    instance: int
    depth: float
    world: np.ndarray
    view: int = 0

    @property
    def triangle(self) -> np.ndarray | None:
        """Vertex indices of the triangle hit, for meshes drawn as triangles."""
        if self.item.mesh.mode != "triangles" or self.primitive < 0:
            return None
        tris = self.item.mesh.triangles()
        return tris[self.primitive] if self.primitive < len(tris) else None


@dataclass
class IdBuffer:
    """The whole picking pass read back; every array has its first row at the top of the image."""

    ids: np.ndarray        # (H, W) uint32, 0 = background
    primitive: np.ndarray  # (H, W) int32, -1 = none
    instance: np.ndarray   # (H, W) int32
    depth: np.ndarray      # (H, W) float32, window depth
    frames: list[Frame]
    items: dict[int, DrawItem]

    def at(self, x: int, y: int) -> Pick | None:
        h, w = self.ids.shape
        x, y = _check_pixel(x, y, w, h)
        i = int(self.ids[y, x])
        if i == BACKGROUND or i not in self.items:
            return None
        return _make_pick(i, self.items[i], x, y, int(self.primitive[y, x]), int(self.instance[y, x]),
                          float(self.depth[y, x]), self.frames, h)


def _check_pixel(x, y, w: int, h: int) -> tuple[int, int]:
    try:
        xi, yi = int(np.floor(float(x))), int(np.floor(float(y)))
    except (TypeError, ValueError):
        raise ParameterError(f"pixel ({x!r}, {y!r}): expected two numbers") from None
    if not (0 <= xi < w and 0 <= yi < h):
        raise ParameterError(f"pixel ({xi}, {yi}) is outside the {w}x{h} image (x in 0..{w - 1}, y in 0..{h - 1})")
    return xi, yi


def _frame_at(frames: list[Frame], gx: int, gy: int) -> int:
    """Index of the (last drawn, so topmost) view whose viewport holds GL pixel (gx, gy)."""
    for k in range(len(frames) - 1, -1, -1):
        x, y, w, h = frames[k].viewport
        if x <= gx < x + w and y <= gy < y + h:
            return k
    return -1


def _make_pick(i, item, x, y, prim, inst, depth, frames, height) -> Pick:
    gx, gy = x, height - 1 - y  # window rows count down, GL rows count up (the book's "alto - y")
    k = max(_frame_at(frames, gx, gy), 0)
    f = frames[k]
    world = unproject(gx + 0.5, gy + 0.5, depth, f.view, f.projection, f.viewport)
    return Pick(i, item.name, item, (x, y), prim, inst, depth, world, k)


# --- the pass -------------------------------------------------------------
class PickTarget(MultiTarget):
    """Listing 10.2's framebuffer: an RGB(A)8 ID colour, an integer primitive/instance buffer, depth."""

    def __init__(self, ctx: Context, width: int, height: int):
        super().__init__(ctx, (width, height), [(4, "f1"), (2, "i4")])
        self.color, self.primitive = self.textures

    def clear(self) -> None:
        super().clear((0.0, 0.0, 0.0, 0.0), depth=1.0, integers={1: (NO_PRIMITIVE, 0, 0, 0)})

    def read_pixel(self, gx: int, gy: int) -> tuple[int, int, int, float]:
        vp = (gx, gy, 1, 1)
        rgb, pi, d = self.read(0, vp)[0, 0], self.read(1, vp)[0, 0], self.read_depth(vp)[0, 0]
        return int(decode_ids(rgb[:3])), int(pi[0]), int(pi[1]), float(d)

    def read_all(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        rgb, pi, d = self.read(0), self.read(1), self.read_depth()
        return decode_ids(rgb)[::-1].copy(), pi[::-1, :, 0].copy(), pi[::-1, :, 1].copy(), d[::-1].copy()


def draw_ids(renderer: Renderer, frame: Frame, item: DrawItem, object_id: int, instances: int = 1,
             instance_step: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
    """Draw one item into the picking target in its ID colour (a hook for techniques that draw instances)."""
    if not 0 <= object_id <= MAX_ID:
        raise ParameterError(f"picking ID {object_id} does not fit in 24 bits (at most {MAX_ID} objects)")
    prog = renderer.shaders.get(PROGRAM)
    renderer.draw_item(item, frame, program=prog, instances=instances, blend=None,
                       uniforms={"object_id": int(object_id), "instance_step": tuple(float(v) for v in instance_step)})


def draw_id_pass(renderer: Renderer, frame: Frame, items: Sequence[DrawItem]) -> None:
    """Every item in its ID colour: objects that share a mesh (and culling) in one instanced draw.

    Unpickable objects still hide what is behind them: they are drawn as background.
    """
    from .batching import MIN_INSTANCES
    if not items:
        return
    models = np.stack([it.model for it in items])
    mirrored = np.linalg.det(models[:, :3, :3].astype(np.float64)) < 0
    groups: dict[tuple, list[int]] = {}
    for i, it in enumerate(items):
        m = it.material
        point_size = float(m.features.get("point_size", 4.0)) if m.features else 4.0
        key = (id(it.mesh), m.double_sided, bool(mirrored[i]), point_size)
        groups.setdefault(key, []).append(i)
    for (_, double_sided, flip, point_size), idx in groups.items():
        if len(idx) < MIN_INSTANCES:
            for i in idx:
                it = items[i]
                draw_ids(renderer, frame, it, it.id if it.node.pickable else BACKGROUND)
            continue
        _draw_ids_instanced(renderer, frame, [items[i] for i in idx], models[idx], double_sided, flip, point_size)


_ID_LAYOUT = (("in_instance_model", "16f"), ("in_instance_id", "1u"))


def _draw_ids_instanced(renderer: Renderer, frame: Frame, group: list[DrawItem], models: np.ndarray,
                        double_sided: bool, mirrored: bool, point_size: float) -> None:
    ids = np.array([it.id if it.node.pickable else BACKGROUND for it in group], dtype=np.uint32)
    if ids.max() > MAX_ID:
        raise ParameterError(f"picking ID {int(ids.max())} does not fit in 24 bits (at most {MAX_ID} objects)")
    n = len(group)
    data = np.empty((n, 17), dtype=np.float32)
    data[:, :16] = models.transpose(0, 2, 1).reshape(n, 16)  # column-major for GL
    data.view(np.uint32)[:, 16] = ids
    prog = renderer.shaders.get(PROGRAM, {"INSTANCED": True})
    first = group[0]
    buf = renderer.batches.instance_buffer(("picking", id(first.mesh)), prog, data.nbytes)
    buf.write(data.tobytes())
    prog.set_if_present("view", frame.view)
    prog.set_if_present("projection", frame.projection)
    prog.set_if_present("point_size", point_size)
    with renderer.state(framebuffer=frame.target.fbo, blend=None, **face_state(first.material, first.mesh, mirrored)):
        renderer.ctx.viewport = frame.viewport
        renderer.meshes.get(first.mesh).render_instanced(prog, buf, n, layout=_ID_LAYOUT)


def _covering(frame: Frame, scissor: tuple[int, int, int, int]) -> list[DrawItem]:
    """The items whose projected bounding box may touch the scissor rectangle (conservative).

    Skipping the others changes nothing in the pixels asked for and makes a
    pick in a scene of thousands of objects draw a handful.
    """
    items = frame.items
    if not items:
        return []
    bounds = {id(it.mesh): it.mesh for it in items}
    bounds = {k: mesh.bounds() for k, mesh in bounds.items()}  # once per mesh: many objects share one
    lo = np.array([bounds[id(it.mesh)][0] for it in items], np.float64)
    hi = np.array([bounds[id(it.mesh)][1] for it in items], np.float64)
    corners = np.stack([np.stack([np.where(k & 1, hi[:, 0], lo[:, 0]), np.where(k & 2, hi[:, 1], lo[:, 1]),
                                  np.where(k & 4, hi[:, 2], lo[:, 2]), np.ones(len(items))], -1)
                        for k in range(8)], 1)                                  # (N, 8, 4)
    models = np.array([it.model for it in items], np.float64)                  # (N, 4, 4)
    pv = frame.projection.astype(np.float64) @ frame.view.astype(np.float64)
    clip = np.einsum("ij,njk,nck->nci", pv, models, corners)                   # (N, 8, 4)
    w = clip[..., 3]
    behind = (w <= 1e-9).any(axis=1)  # a box crossing the eye plane: keep it, the bounds are unreliable
    safe_w = np.where(w > 1e-9, w, 1.0)
    vx, vy, vw, vh = frame.viewport
    px = (clip[..., 0] / safe_w + 1) / 2 * vw + vx
    py = (clip[..., 1] / safe_w + 1) / 2 * vh + vy
    sx, sy, sw, sh = scissor
    margin = 1.0 + np.array([float(it.material.features.get("point_size", 4.0)) / 2
                             if it.mesh.mode == "points" else 1.0 for it in items])
    hit = (px.min(1) - margin <= sx + sw) & (px.max(1) + margin >= sx) & \
          (py.min(1) - margin <= sy + sh) & (py.max(1) + margin >= sy)
    return [it for it, k in zip(items, hit | behind) if k]


class Picker:
    """Draws the picking pass of a scene with a renderer's programs and meshes, on demand.

    The target is the renderer's size (the window's) and is released with
    the renderer. :attr:`renders` counts the passes drawn, so a viewer can
    show (and a test can check) that picking costs nothing until asked.
    """

    def __init__(self, renderer: Renderer):
        self.renderer = renderer
        self.renders = 0

    @property
    def target(self) -> PickTarget:
        t = self.renderer.resources.get(PickTarget)
        if t is None or t.size != self.renderer.size:
            if t is not None:
                t.release()
            t = self.renderer.resources[PickTarget] = PickTarget(self.renderer.ctx, *self.renderer.size)
        return t

    def draw(self, scene: Scene, time: float = 0.0, overrides: Mapping[str, float] | None = None,
             camera: Camera | None = None, scissor: tuple[int, int, int, int] | None = None) -> list[Frame]:
        """Draw the ID pass (Listing 10.3); the same frames as the image: views, cameras, culling."""
        r, ctx, target = self.renderer, self.renderer.ctx, self.target
        frames = r.frames(scene, time, overrides, camera, target)
        if frames and frames[0].items and max(it.id for it in frames[0].items) > MAX_ID:
            raise ParameterError(f"the scene has more than {MAX_ID} objects: picking IDs are 24-bit colours")
        set_dither(False)
        set_framebuffer_srgb(False)
        ctx.scissor = scissor
        target.clear()
        try:
            for frame in frames:
                fx, fy, fw, fh = frame.viewport
                if scissor is not None:
                    sx, sy, sw, sh = scissor
                    if sx + sw <= fx or fx + fw <= sx or sy + sh <= fy or fy + fh <= sy:
                        continue  # this view cannot touch the pixel asked for
                    ctx.scissor = scissor
                else:
                    ctx.scissor = frame.viewport
                items = frame.items if scissor is None else _covering(frame, scissor)
                draw_id_pass(r, frame, items)
        finally:
            ctx.scissor = None
            set_dither(True)
        self.renders += 1
        return frames

    def pick(self, scene: Scene, x: float, y: float, time: float = 0.0,
             overrides: Mapping[str, float] | None = None, camera: Camera | None = None) -> Pick | None:
        """The object under window pixel (x, y) (origin top-left), or None for the background."""
        w, h = self.renderer.size
        x, y = _check_pixel(x, y, w, h)
        gx, gy = x, h - 1 - y
        frames = self.draw(scene, time, overrides, camera, scissor=(gx, gy, 1, 1))
        i, prim, inst, depth = self.target.read_pixel(gx, gy)
        if i == BACKGROUND or not frames:
            return None
        items = {it.id: it for it in frames[0].items}
        if i not in items:
            return None
        return _make_pick(i, items[i], x, y, prim, inst, depth, frames, h)

    def id_buffer(self, scene: Scene, time: float = 0.0, overrides: Mapping[str, float] | None = None,
                  camera: Camera | None = None) -> IdBuffer:
        """The whole pass read back (for tests, figures and rectangle selection)."""
        frames = self.draw(scene, time, overrides, camera)
        ids, prim, inst, depth = self.target.read_all()
        items = {it.id: it for it in frames[0].items} if frames else {}
        return IdBuffer(ids, prim, inst, depth, frames, items)


def picker_for(renderer: Renderer) -> Picker:
    """The renderer's picker (one per renderer)."""
    p = renderer.resources.get(Picker)
    if p is None:
        p = renderer.resources[Picker] = Picker(renderer)
    return p


def pick(scene: Scene, x: float, y: float, width: int | None = None, height: int | None = None,
         time: float = 0.0, overrides: Mapping[str, float] | None = None) -> Pick | None:
    """Headless one-off pick at the scene's size (or the one given), as ``sintesis render`` would frame it."""
    w, h = width or scene.size[0], height or scene.size[1]
    _check_pixel(x, y, w, h)
    with Renderer(w, h, samples=0) as r:
        return Picker(r).pick(scene, x, y, time=time, overrides=overrides)


def draw_selection(renderer: Renderer, frame: Frame, item: DrawItem, color=(1.0, 0.55, 0.0),
                   alpha: float = 0.35) -> None:
    """Highlight a selected object: a translucent tint where it is visible, then its edges on top."""
    ctx = renderer.ctx
    unlit = renderer.program_for("unlit")
    rgba = (float(color[0]), float(color[1]), float(color[2]), float(alpha))
    ctx.depth_func = "<="  # the tint lands exactly on the object's own depth
    try:
        renderer.draw_item(item, frame, program=unlit, uniforms={"color": rgba, "use_vertex_color": False},
                           depth_write=False, blend="alpha")
    finally:
        ctx.depth_func = "<"
    if item.mesh.is_surface:
        renderer.draw_item(item, frame, program=unlit, uniforms={"color": (*rgba[:3], 1.0), "use_vertex_color": False},
                           depth_test=False, wireframe=True, cull=False)

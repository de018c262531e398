"""Teaching overlays (C13.7): the ``[debug]`` section drawn over the finished scene.

What the overlays show is built as plain geometry in world space
(:func:`overlay`): line segments with a colour, translucent triangles (a view
volume's faces) and text labels anchored at 3D points — the world axes, local
frames, normals, view volumes, light gizmos and the N, L, R, V vectors of
figure 5.2 (see :mod:`sintesis.scene.sections.debug` for the keys). The pass
then projects it with the frame's own matrices, so an overlay lands exactly
where the scene's points do:

- segments are clipped to the near plane on the CPU (a segment that passes
  behind the eye would otherwise wrap around) and drawn as quads ``width``
  pixels wide by ``passes/debug_lines`` (an arrowhead is two more segments,
  in the plane that faces the viewer);
- faces are blended with their opacity, without writing depth
  (``passes/debug_fill``);
- labels are screen-aligned quads of the 5×7 font of
  :mod:`sintesis.textures.font` (``passes/debug_text``), always on top.

It runs in the ``after`` stage, once per view, so a scene with ``[[views]]``
shows the overlays in each (a view does not draw its own view volume).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import transforms as T
from ..errors import ParameterError
from ..render.frame import Frame
from ..render.technique import AFTER, Technique
from ..scene.sections import debug as sec
from ..textures.font import ADVANCE, CELL_H, CELL_W, glyph_atlas
from ..textures.texture import Texture2D

_ATLAS: Texture2D | None = None
_NEAR_W = 1e-6  # clip-space margin in front of the near plane


def _atlas_texture() -> Texture2D:
    global _ATLAS
    if _ATLAS is None:
        _ATLAS = Texture2D(np.array(glyph_atlas()[0]), wrap_s="clamp", wrap_t="clamp", filter="nearest",
                           name="overlay font")
    return _ATLAS


# --- what to draw, in world space ----------------------------------------------------------------

@dataclass
class Text:
    text: str
    at: np.ndarray
    color: tuple
    size: int = 2
    offset: tuple = (4, 4)
    halo: bool | tuple = True


@dataclass
class Overlay:
    """Plain geometry in world space: segments (a, b, colour), triangles (3 points, RGBA), texts."""

    starts: list = field(default_factory=list)
    ends: list = field(default_factory=list)
    colors: list = field(default_factory=list)
    triangles: list = field(default_factory=list)
    fill_colors: list = field(default_factory=list)
    texts: list[Text] = field(default_factory=list)

    def line(self, a, b, color) -> None:
        self.lines(np.asarray(a, float)[None], np.asarray(b, float)[None], color)

    def lines(self, a: np.ndarray, b: np.ndarray, color) -> None:
        """Many segments a[i] → b[i] ((n, 3) arrays) of one colour."""
        self.starts.append(np.asarray(a, float).reshape(-1, 3))
        self.ends.append(np.asarray(b, float).reshape(-1, 3))
        self.colors.append(np.tile(np.asarray(color, float), (len(self.starts[-1]), 1)))

    def arrow(self, a, b, color, towards) -> None:
        """A segment a → b with a head at b, in the plane that contains the direction to ``towards``."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        self.line(a, b, color)
        d = b - a
        length = float(np.linalg.norm(d))
        if length == 0:
            return
        u = d / length
        side = np.cross(u, np.asarray(towards, float) - b)
        if np.linalg.norm(side) < 1e-9:
            side = np.cross(u, [0.0, 1.0, 0.0]) if abs(u[1]) < 0.9 else np.cross(u, [1.0, 0.0, 0.0])
        side = side / np.linalg.norm(side)
        h = 0.12 * length
        for s in (1.0, -1.0):
            self.line(b, b - h * u + s * 0.45 * h * side, color)

    def quad(self, p0, p1, p2, p3, rgba) -> None:
        self.triangles += [(p0, p1, p2), (p0, p2, p3)]
        self.fill_colors += [rgba, rgba]

    def label(self, text, at, color, size=2, offset=(4, 4), halo=True) -> None:
        self.texts.append(Text(text, np.asarray(at, float), tuple(color), size, offset, halo))


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    n = np.linalg.norm(v)
    return v / n if n > 0 else v


def node_matrices(scene, env) -> list[tuple[str, object, np.ndarray]]:
    """(path, node, world matrix) of every visible node, paths named as :meth:`Scene.collect` names them."""
    out = []
    counter = [0]

    def visit(node, parent, prefix):
        path = f"{prefix}/{node.name}" if prefix else (node.name or f"object{counter[0] + 1}")
        world = node.local_matrix(env).astype(np.float64)
        world = world if parent is None else parent @ world
        counter[0] += 1
        if not node.is_visible(env):
            return
        out.append((path, node, world))
        for c in node.children:
            visit(c, world, path)

    for n in scene.nodes:
        visit(n, None, "")
    return out


def _named(name: str, path: str, node) -> bool:
    return node.name == name or path == name


def _vertex_normals(mesh) -> np.ndarray:
    return mesh.attributes["normal"][:, :3] if mesh.has("normal") else mesh.with_smooth_normals().attributes["normal"]


def _world_normals(model: np.ndarray, normals: np.ndarray) -> np.ndarray:
    n = np.asarray(normals, float) @ T.normal_matrix(model).astype(np.float64).T
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def _items(frame: Frame, names) -> list:
    if names is None:
        return [it for it in frame.items if it.mesh.is_surface]
    return [it for it in frame.items if it.mesh.is_surface and any(_named(n, it.name, it.node) for n in names)]


def surface_point(item, point) -> tuple[np.ndarray, np.ndarray]:
    """The world position and unit normal of ``item``'s vertex nearest ``point`` (the point N, L, R, V start at)."""
    model = np.asarray(item.model, float)
    p = T.transform_points(model, item.mesh.positions)
    i = int(np.argmin(np.linalg.norm(p - np.asarray(point, float), axis=1)))
    n = _world_normals(model, _vertex_normals(item.mesh)[i:i + 1])[0]
    return p[i], n


def phong_vectors(P, N, light, eye) -> dict[str, np.ndarray]:
    """Figure 5.2's unit vectors at P: N, L (to the light), R = 2(N·L)N − L, V (to the eye)."""
    N = _unit(N)
    L = _unit(-np.asarray(light.direction, float)) if light.type == "directional" else \
        _unit(np.asarray(light.position, float) - P)
    R = 2.0 * float(np.dot(N, L)) * N - L
    V = _unit(np.asarray(eye, float) - P)
    return {"N": N, "L": L, "R": _unit(R), "V": V}


def volume_corners(camera, aspect: float) -> np.ndarray:
    """The 8 corners of ``camera``'s view volume in world space: near face then far face, each
    (left-bottom, right-bottom, right-top, left-top): the NDC cube's corners through inverse(P·V)."""
    m = np.linalg.inv(np.asarray(camera.projection_matrix(aspect), float) @ np.asarray(camera.view_matrix(), float))
    ndc = np.array([[x, y, z] for z in (-1, 1) for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1))], float)
    return T.transform_points(m, ndc)


def _same_camera(a, b) -> bool:
    if a.projection != b.projection:
        return False
    keys = ("eye", "target", "up", "fovy", "near", "far", "left", "right", "bottom", "top",
            "ortho_height")
    return all(np.allclose(getattr(a, k), getattr(b, k)) if getattr(a, k) is not None else getattr(b, k) is None
               for k in keys)


def _volume_aspect(frame: Frame, v, view) -> float:
    if v.aspect is not None:
        return float(v.aspect)
    w, h = frame.target.size
    if view is not None:
        w, h = w * view.rect[2], h * view.rect[3]
    return float(w) / float(h)


def vector_eye(scene, env, v) -> np.ndarray:
    """Where V points: the section's ``eye``, else the scene camera's (the first view's, with views)."""
    if v.eye is not None:
        return np.asarray(v.eye, float)
    cam = scene.views[0].camera if scene.views else scene.camera_at(env)
    return np.asarray(cam.eye, float)


def frame_view_name(frame: Frame) -> str | None:
    """The name of the ``[[views]]`` entry a frame draws (its camera is that view's), or None."""
    for v in frame.scene.views:
        if v.camera is frame.camera:
            return v.name
    for v in frame.scene.views:
        if not v.fit and _same_camera(v.camera, frame.camera):
            return v.name
    return None


def overlay(d: sec.Debug, frame: Frame) -> Overlay:
    """Everything ``d`` draws in this frame, in world space."""
    o = Overlay()
    scene, env = frame.scene, frame.env
    eye = np.asarray(frame.camera.eye, float)
    if frame.camera.projection == "ortho":  # parallel rays: "towards the viewer" is along the view axis
        eye = eye + 1e6 * _unit(np.subtract(frame.camera.eye, frame.camera.target))
    size = d.label_size
    if d.axes:
        for k, name in enumerate("XYZ"):
            tip = np.zeros(3)
            tip[k] = d.axes
            o.arrow(np.zeros(3), tip, sec.AXIS_COLORS[k], eye)
            if d.auto_labels:
                o.label(name, tip, sec.AXIS_COLORS[k], size)
    if d.frames is not None:
        for path, node, world in node_matrices(scene, env):
            if d.frames.objects is not None and not any(_named(n, path, node) for n in d.frames.objects):
                continue
            origin = world[:3, 3]
            for k in range(3):
                tip = origin + d.frames.length * _unit(world[:3, k])
                o.arrow(origin, tip, sec.AXIS_COLORS[k], eye)
                if d.frames.labels:
                    o.label("xyz"[k], tip, sec.AXIS_COLORS[k], size)
    if d.normals is not None:
        nm = d.normals
        for it in _items(frame, nm.objects):
            model = np.asarray(it.model, float)
            if nm.kind == "vertex":
                p = T.transform_points(model, it.mesh.positions)
                n = _world_normals(model, _vertex_normals(it.mesh))
            else:
                tris = it.mesh.triangles()
                pos = it.mesh.positions.astype(np.float64)
                p = T.transform_points(model, pos[tris].mean(axis=1))
                n = _world_normals(model, it.mesh.face_normals())
            keep = np.linalg.norm(n, axis=1) > 0
            o.lines(p[keep], p[keep] + nm.length * n[keep], nm.color)
    if d.lights:
        lo, hi = scene.bounds(items=frame.items)
        centre, radius = (lo + hi) / 2, max(float(np.linalg.norm(hi - lo)) / 2, 1e-3)
        s = float(d.lights) if d.lights is not True else 0.08 * radius
        for light in frame.lights:
            c = sec.LIGHT_COLOR
            if light.type in ("point", "spot"):
                p = np.asarray(light.position, float)
                for k in range(3):
                    e = np.zeros(3)
                    e[k] = s
                    o.line(p - e, p + e, c)
                for dx, dy, dz in ((1, 1, 1), (1, -1, 1), (1, 1, -1), (1, -1, -1)):
                    e = 0.6 * s * np.array([dx, dy, dz], float)
                    o.line(p - e, p + e, c)
                if light.type == "spot":
                    u = _unit(light.direction)
                    o.arrow(p, p + 4 * s * u, c, eye)
                    a = _unit(np.cross(u, [0.0, 1.0, 0.0]) if abs(u[1]) < 0.9 else np.cross(u, [1.0, 0.0, 0.0]))
                    b = np.cross(u, a)
                    t = np.tan(np.radians(light.cutoff))
                    for e in (a, -a, b, -b):
                        o.line(p, p + 6 * s * (u + t * e), c)
            else:
                u = _unit(light.direction)
                o.arrow(centre - u * (radius * 1.6), centre - u * (radius * 1.15), c, eye)
            if light.name and d.auto_labels:
                o.label(light.name, light.position if light.type != "directional" else centre - u * radius * 1.6,
                        c, size)
    for v in d.view_volumes:
        cam, view = sec.volume_camera(scene, v)
        if view is not None and view.fit:
            cam = cam.fit(*scene.bounds(items=frame.items), aspect=_volume_aspect(frame, v, view))
        if _same_camera(cam, frame.camera):
            continue  # a view does not draw its own volume
        _view_volume(o, cam, _volume_aspect(frame, v, view), v, eye, size)
    for v in d.vectors:
        items = _items(frame, [v.object])
        if not items:
            continue
        P, N = surface_point(items[0], v.point)
        lights = frame.lights
        found = [l for l in lights if l.name == v.light] if isinstance(v.light, str) else \
            lights[v.light:v.light + 1] if 0 <= v.light < len(lights) else []
        if not found:
            raise ParameterError(f"debug.vectors.light: no light {v.light!r} (the scene has {len(lights)})")
        light = found[0]
        vec = phong_vectors(P, N, light, vector_eye(scene, env, v))
        for name in v.show:
            tip = P + v.length * vec[name]
            o.arrow(P, tip, sec.VECTOR_COLORS[name], eye)
            if v.labels and d.auto_labels:
                o.label(name, tip, sec.VECTOR_COLORS[name], size)
    if d.labels:
        worlds = {}
        if any(l.object is not None for l in d.labels):
            for path, node, world in node_matrices(scene, env):
                worlds.setdefault(path, world)
                worlds.setdefault(node.name, world)
        for l in d.labels:
            if l.object is not None and l.object not in worlds:
                continue  # hidden (its node is invisible)
            at = l.at if l.object is None else T.transform_points(worlds[l.object], [l.at])[0]
            o.label(l.text, at, l.color, l.size, l.offset, l.halo)
    return o


def _view_volume(o: Overlay, cam, aspect: float, v, towards, size: int) -> None:
    c = np.asarray(volume_corners(cam, aspect))
    color = v.color
    for face in (0, 4):
        for k in range(4):
            o.line(c[face + k], c[face + (k + 1) % 4], color)
    for k in range(4):
        o.line(c[k], c[4 + k], color)
    eye, target = np.asarray(cam.eye, float), np.asarray(cam.target, float)
    if cam.projection == "perspective":
        for k in range(4):
            o.line(eye, c[k], color)
    if v.fill > 0:
        rgba = (*color, float(v.fill))
        for q in ((0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)):
            o.quad(*(c[i] for i in q), rgba)
    forward = _unit(target - eye)
    up = _unit(np.cross(np.cross(forward, cam.up), forward))
    dist = float(np.linalg.norm(target - eye))
    if v.camera:
        o.line(eye, target, color)
        o.arrow(eye, eye + 0.3 * dist * up, color, towards)
    if not v.labels:
        return
    if v.camera or cam.projection == "perspective":
        o.label("eye", eye, color, size)
    if v.camera:
        o.label("target", target, color, size)
        o.label("up", eye + 0.3 * dist * up, color, size)
    if cam.projection == "perspective":  # near and far under their faces; the angle fovy from the eye
        below = (4, -4 - 9 * size)
        o.label("near", (c[0] + c[1]) / 2, color, size, below)
        o.label("far", (c[4] + c[5]) / 2, color, size, below)
        top, bottom = (c[6] + c[7]) / 2, (c[4] + c[5]) / 2
        o.line(eye, top, color)
        o.line(eye, bottom, color)
        o.label("fovy", eye + 0.6 * cam.near / cam.far * (top - eye), color, size)
    else:  # eq 4.2's six parameters: four at the near face's edges, near and far at the bottom right corners
        w = ADVANCE * size
        o.label("left", (c[0] + c[3]) / 2, color, size, (-4 * w - 4, -4 * size))
        o.label("right", (c[1] + c[2]) / 2, color, size, (4, -4 * size))
        o.label("top", (c[2] + c[3]) / 2, color, size, (-w - w // 2, 4))
        o.label("bottom", (c[0] + c[1]) / 2, color, size, (-3 * w, -4 - 9 * size))
        o.label("near", c[1], color, size, (4, -4 - 9 * size))
        o.label("far", c[5], color, size, (4, -4 - 9 * size))


# --- drawing -------------------------------------------------------------------------------------

def _clip(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segments in clip coordinates cut to the near plane (z ≥ −w); those wholly behind it dropped."""
    da = a[:, 2] + a[:, 3] - _NEAR_W
    db = b[:, 2] + b[:, 3] - _NEAR_W
    keep = (da >= 0) | (db >= 0)
    a, b, da, db = a[keep], b[keep], da[keep], db[keep]
    with np.errstate(divide="ignore", invalid="ignore"):  # only segments that cross the plane use t
        t = np.where(da < 0, da / (da - db), 0.0)[:, None]
        a2 = np.where(da[:, None] < 0, a + t * (b - a), a)
        t = np.where(db < 0, db / (db - da), 0.0)[:, None]
        b2 = np.where(db[:, None] < 0, b + t * (a - b), b)
    return a2, b2, keep


def _homogeneous(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    return np.c_[p, np.ones(len(p))] @ m.T


def line_vertices(o: Overlay, clip_from_world: np.ndarray) -> np.ndarray:
    """Six vertices (two triangles) per segment: this end, other end, side, colour (12 floats each)."""
    if not o.starts:
        return np.zeros((0, 12), np.float32)
    a = _homogeneous(clip_from_world, np.concatenate(o.starts))
    b = _homogeneous(clip_from_world, np.concatenate(o.ends))
    a, b, keep = _clip(a, b)
    col = np.concatenate(o.colors)[keep]
    n = len(a)
    v = np.zeros((n, 6, 12))
    corners = ((a, b, 1.0), (a, b, -1.0), (b, a, -1.0), (a, b, -1.0), (b, a, 1.0), (b, a, -1.0))
    for k, (this, other, side) in enumerate(corners):
        v[:, k, 0:4], v[:, k, 4:8], v[:, k, 8] = this, other, side
        v[:, k, 9:12] = col
    return v.reshape(-1, 12).astype(np.float32)


def _halo(text: Text) -> tuple[float, float, float, float]:
    if text.halo is False:
        return (0.0, 0.0, 0.0, 0.0)
    if text.halo is True:
        lum = 0.2126 * text.color[0] + 0.7152 * text.color[1] + 0.0722 * text.color[2]
        return (1.0, 1.0, 1.0, 1.0) if lum < 0.5 else (0.0, 0.0, 0.0, 1.0)
    return (*text.halo, 1.0)


def text_vertices(o: Overlay, clip_from_world: np.ndarray) -> np.ndarray:
    """Six vertices per character: anchor (clip), corner offset (pixels), atlas texel, colour, halo (15 floats)."""
    _, cells = glyph_atlas()
    rows = []
    for t in o.texts:
        anchor = _homogeneous(clip_from_world, t.at[None])[0]
        if anchor[3] <= _NEAR_W or anchor[2] < -anchor[3]:
            continue  # behind the eye
        s = int(t.size)
        ox, oy = int(round(t.offset[0])), int(round(t.offset[1]))
        halo = _halo(t)
        for k, ch in enumerate(t.text):
            if ch == " ":
                continue
            cx, cy = cells[ch]
            x0 = ox + k * ADVANCE * s - s  # the cell starts one texel left of and below the glyph
            y0 = oy - s
            x1, y1 = x0 + CELL_W * s, y0 + CELL_H * s
            quad = ((x0, y0, cx, cy + CELL_H), (x1, y0, cx + CELL_W, cy + CELL_H), (x1, y1, cx + CELL_W, cy),
                    (x0, y0, cx, cy + CELL_H), (x1, y1, cx + CELL_W, cy), (x0, y1, cx, cy))
            for px, py, u, w in quad:
                rows.append((*anchor, px, py, u, w, *t.color, *halo))
    return np.array(rows, np.float32).reshape(-1, 15)


def fill_vertices(o: Overlay, clip_from_world: np.ndarray) -> np.ndarray:
    """Three vertices per face triangle: position (clip), RGBA (8 floats). Triangles behind the eye are dropped."""
    if not o.triangles:
        return np.zeros((0, 8), np.float32)
    p = _homogeneous(clip_from_world, np.array(o.triangles, float).reshape(-1, 3)).reshape(-1, 3, 4)
    front = np.all(p[:, :, 2] + p[:, :, 3] > 0, axis=1)
    col = np.repeat(np.array(o.fill_colors, float)[:, None, :], 3, axis=1)
    return np.concatenate([p, col], axis=2)[front].reshape(-1, 8).astype(np.float32)


class DebugOverlays(Technique):
    name = "debug"
    stage = AFTER
    section = sec.DEBUG

    def run(self, renderer, frame: Frame) -> None:
        d = sec.debug(frame.scene.extras["debug"])
        if d.views is not None and frame_view_name(frame) not in d.views:
            return
        o = overlay(d, frame)
        clip_from_world = np.asarray(frame.projection, float) @ np.asarray(frame.view, float)
        vp = (float(frame.viewport[2]), float(frame.viewport[3]))
        fills = fill_vertices(o, clip_from_world)
        if len(fills):
            prog = renderer.shaders.get("passes/debug_fill")
            with renderer.state(blend="alpha", depth_write=False, cull=False,
                                depth_test=not d.on_top and frame.scene.depth_test):
                self._draw(renderer, frame, prog, fills, "4f 4f", ("in_position", "in_color"))
        lines = line_vertices(o, clip_from_world)
        if len(lines):
            prog = renderer.shaders.get("passes/debug_lines")
            prog["viewport_size"] = vp
            prog["half_width"] = d.width / 2
            with renderer.state(depth_write=False, cull=False, blend=None, polygon_offset=(-1.0, -4.0),
                                depth_test=not d.on_top and frame.scene.depth_test):
                self._draw(renderer, frame, prog, lines, "4f 4f 1f 3f", ("in_this", "in_other", "in_side", "in_color"))
        texts = text_vertices(o, clip_from_world)
        if len(texts):
            prog = renderer.shaders.get("passes/debug_text")
            prog["viewport_size"] = vp
            atlas = _atlas_texture()
            renderer.textures.get(atlas).use(location=0)
            prog["atlas"] = 0
            prog["atlas_height"] = atlas.image.shape[0]
            with renderer.state(depth_test=False, depth_write=False, cull=False, blend=None):
                self._draw(renderer, frame, prog, texts, "4f 2f 2f 3f 4f",
                           ("in_anchor", "in_offset", "in_texel", "in_color", "in_halo"))

    @staticmethod
    def _draw(renderer, frame: Frame, prog, data: np.ndarray, fmt: str, names: tuple) -> None:
        ctx = renderer.ctx
        buf = ctx.buffer(np.ascontiguousarray(data).tobytes())
        vao = ctx.vertex_array(prog.gl, [(buf, fmt, *names)])
        try:
            with renderer.state(framebuffer=frame.target.fbo):
                ctx.viewport = frame.viewport
                vao.render()
        finally:
            vao.release()
            buf.release()


DEBUG = DebugOverlays()

"""Drawing many objects fast: one instanced draw per group that shares a mesh and a material.

A scene of 2,000 cubes written as 2,000 objects is 2,000 draws for the book's
method; here objects whose mesh, material and winding (the sign of the model
matrix's determinant) are the same become one ``glDrawElementsInstanced``
call, with each object's model matrix and normal matrix as per-instance
attributes (``common/instancing.glsl``), and lit objects whose materials
differ only in their Phong terms carry those per instance too. Nothing the
scene file says changes, and each object keeps its own picking ID (the ID
pass instances the same way, ``render/picking.py``). The grouping is a plan
kept while the scene graph's revision stands (``scene/revision.py``): a
static scene costs a few numpy calls per group and frame, nothing per object.
"""

from __future__ import annotations

from collections import defaultdict
from typing import Any

import numpy as np

from ..scene.gcpause import collector_paused
from ..scene.revision import current as revision
from ..scene.scene import DrawItem
from .faces import face_state

MIN_INSTANCES = 3  # below this, single draws are as cheap


def material_key(m) -> tuple:
    """What makes two materials draw with the same program and state (the loader rebuilds them per object).

    A lit material's Phong terms (ka, kd, ks, shininess) are left out: objects that differ
    only in them share an instanced draw, each instance with its own (:func:`phong_terms`).
    """
    terms = None if m.lit else (m.color, m.ka, m.kd, m.ks, m.shininess)
    textures, features = m.textures, m.features
    return (m.shading, terms, m.alpha, m.blend, m.double_sided,
            m.vertex_colors, m.wireframe, tuple(id(t.get("texture", t)) if isinstance(t, dict) else id(t)
                                                 for t in textures) if textures else (),
            tuple((k, _feature_key(v)) for k, v in sorted(features.items())) if features else ())


def phong_terms(m) -> tuple:
    """ka, kd, ks and shininess of a lit material: 10 numbers, an instance's share of the material."""
    return (*m.ka, *m.kd, *m.ks, float(m.shininess))


def _feature_key(v):
    """Scalars and strings by value; arrays, textures and other objects by identity (never by their repr)."""
    if isinstance(v, (str, int, float, bool, type(None))):
        return v
    if isinstance(v, (tuple, list)):
        return tuple(_feature_key(x) for x in v)
    if isinstance(v, dict):
        return tuple((k, _feature_key(x)) for k, x in sorted(v.items(), key=lambda kv: str(kv[0])))
    return ("id", id(v))


def normal_matrices(mv: np.ndarray) -> np.ndarray:
    """Transpose of the adjugate of each upper 3×3 (Listing 3.1), sign of det removed: (N, 3, 3)."""
    a = mv[:, :3, :3].astype(np.float64)
    cof = np.stack([np.cross(a[:, 1], a[:, 2]), np.cross(a[:, 2], a[:, 0]), np.cross(a[:, 0], a[:, 1])], axis=1)
    det = np.einsum("ij,ij->i", a[:, 0], cof[:, 0])
    cof[det < 0] *= -1.0
    return cof


class _Group:
    """Items drawn together: one instanced draw, or single draws when there are few."""

    def __init__(self, items: list[DrawItem], idx: list[int], models: np.ndarray, mirrored: bool, single: bool):
        self.first, self.mirrored, self.single = items[idx[0]], mirrored, single
        self.items = [items[i] for i in idx]
        self.models = models[idx]
        n = len(idx)
        self.model_columns = np.ascontiguousarray(self.models.transpose(0, 2, 1).reshape(n, 16), dtype=np.float32)
        # Lit objects carry their Phong terms per instance (INSTANCE_MATERIAL), so materials that differ
        # only in them share the draw. Even when all are equal this is the faster form on llvmpipe
        # (flat inputs against the material uniforms: 13.5 against 14.5 ms a frame for W2's 2,000 cubes).
        self.material_columns = (np.array([phong_terms(it.material) for it in self.items], dtype=np.float32)
                                 if self.first.material.lit else None)
        self._view: bytes | None = None
        self._data: bytes = b""

    def instance_data(self, view: np.ndarray) -> bytes:
        """Model matrix and normal matrix (of view·model) per instance, column-major; kept while the view holds."""
        key = np.asarray(view, dtype=np.float32).tobytes()
        if key != self._view:
            n = len(self.models)
            data = np.empty((n, 25 if self.material_columns is None else 35), dtype=np.float32)
            data[:, :16] = self.model_columns
            mv = np.asarray(view, dtype=np.float64) @ self.models
            data[:, 16:25] = normal_matrices(mv).transpose(0, 2, 1).reshape(n, 9)
            if self.material_columns is not None:
                data[:, 25:] = self.material_columns
            self._view, self._data = key, data.tobytes()
        return self._data


class _Plan:
    """How a list of items is drawn: its groups, computed once while the scene graph does not change."""

    @collector_paused  # a plan of 10⁵ items: per-item keys, while millions of scene objects are alive
    def __init__(self, items: list[DrawItem], pre: np.ndarray | None):
        self.items, self.revision = items, revision()
        models = np.stack([it.model for it in items]).astype(np.float64)
        if pre is not None:
            models = np.asarray(pre, dtype=np.float64) @ models
        mirrored_at = (np.linalg.det(models[:, :3, :3]) < 0).tolist()  # Python bools, not a numpy scalar an item
        groups: dict[tuple, list[int]] = defaultdict(list)
        keys: dict[int, tuple] = {}
        for i, it in enumerate(items):
            mk = keys.get(id(it.material))
            if mk is None:
                mk = keys[id(it.material)] = material_key(it.material)
            groups[(id(it.mesh), mk, mirrored_at[i], id(it.node.program))].append(i)
        self.groups = []
        for (_, _, mirrored, _), idx in groups.items():
            # A reader's program has no instanced variant (its model matrix is a uniform): drawn one by one.
            single = len(idx) < MIN_INSTANCES or items[idx[0]].node.program is not None
            self.groups.append(_Group(items, idx, models, mirrored, single))


MAX_PLANS = 8  # lists of items kept per renderer: the frame's opaque objects, a mirror's reflection, …


class Batches:
    """A renderer's batching plans (kept while the scene graph stands) and per-(mesh, program) instance buffers."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.plans: dict[tuple, _Plan] = {}
        self.revision = -1
        self.buffers: dict[tuple, Any] = {}

    def plan_for(self, items: list[DrawItem], pre: np.ndarray | None) -> _Plan:
        """The batching plan of these items, reused while they are the same objects and the scene is unchanged."""
        now = revision()
        if self.revision != now:
            self.plans.clear()
            self.revision = now
        key = (None if pre is None else np.asarray(pre, dtype=np.float32).tobytes(), len(items))
        plan = self.plans.get(key)
        if plan is None or plan.items != items:  # DrawItems compare by identity: a C loop over the list
            if len(self.plans) >= MAX_PLANS:
                self.plans.clear()
            plan = self.plans[key] = _Plan(list(items), pre)
        return plan

    def instance_buffer(self, mesh_key: int, prog, nbytes: int):
        """A per-(mesh, program) instance buffer, grown (orphaned) when a frame needs more."""
        key = (mesh_key, id(prog.gl))
        buf = self.buffers.get(key)
        if buf is None:
            buf = self.buffers[key] = self.ctx.buffer(reserve=max(nbytes, 25 * 4 * 64), dynamic=True)
        elif buf.size < nbytes:
            buf.orphan(max(nbytes, buf.size * 2))
        return buf

    def release(self) -> None:
        self.plans.clear()
        for b in self.buffers.values():
            b.release()
        self.buffers.clear()


def plan_for(renderer, items: list[DrawItem], pre: np.ndarray | None) -> _Plan:
    """The batching plan of these items for ``renderer``."""
    return renderer.batches.plan_for(items, pre)


def draw_batched(renderer, items: list[DrawItem], frame, pre: np.ndarray | None = None, **state) -> None:
    if not items:
        return
    for g in plan_for(renderer, items, pre).groups:
        extra: dict[str, Any] = dict(state)
        if g.first.material.wireframe is not None:
            extra.setdefault("polygon_offset", (1.0, 1.0))  # the overlay's lines win the depth test
        if g.single:
            for it, model in zip(g.items, g.models):
                renderer.draw_item(it, frame, model=model.astype(np.float32), **extra)
            continue
        _draw_instanced(renderer, g, frame, extra)


def _draw_instanced(renderer, group: _Group, frame, state: dict) -> None:
    item = group.first
    defines = {"INSTANCED": True}
    if group.material_columns is not None:
        defines["INSTANCE_MATERIAL"] = True
    prog = renderer.material_program(item, defines, frame)
    data = group.instance_data(frame.view)
    gpu = renderer.meshes.get(item.mesh)
    buf = renderer.batches.instance_buffer(id(item.mesh), prog, len(data))
    buf.write(data)
    renderer.set_material_uniforms(prog, item, frame)
    for k, v in face_state(item.material, item.mesh, group.mirrored).items():
        state.setdefault(k, v)
    with renderer.state(framebuffer=frame.target.fbo, **state):
        renderer.ctx.viewport = frame.viewport
        gpu.render_instanced(prog, buf, len(group.models))

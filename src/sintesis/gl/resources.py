"""GPU meshes made lazily from plain :class:`~sintesis.geometry.Mesh` data, cached, released by their owner.

One vertex buffer per attribute and one index buffer per mesh; a vertex array
per (mesh, program) pair binds the attributes the program actually uses
(``in_<name>``). Attributes a program wants but the mesh lacks are given a
constant default, so one program serves meshes with and without colours.
"""

from __future__ import annotations

import weakref
from typing import Sequence

import moderngl
import numpy as np

from ..errors import ShaderError
from ..geometry.mesh import Mesh
from ..scene.program import ATTRIBUTES
from .shaders import Program

MODES = {
    "points": moderngl.POINTS, "lines": moderngl.LINES, "line_strip": moderngl.LINE_STRIP,
    "line_loop": moderngl.LINE_LOOP, "triangles": moderngl.TRIANGLES,
    "triangle_strip": moderngl.TRIANGLE_STRIP, "triangle_fan": moderngl.TRIANGLE_FAN,
}


class GpuMesh:
    """A :class:`~sintesis.geometry.Mesh` in buffer objects (Listing 2.2), with one VAO per program."""

    def __init__(self, ctx: moderngl.Context, mesh: Mesh):
        self.ctx, self.mode, self.restart = ctx, MODES[mesh.mode], mesh.restart
        self.buffers = {k: ctx.buffer(np.ascontiguousarray(v, dtype="f4").tobytes()) for k, v in mesh.attributes.items()}
        self.components = {k: v.shape[1] for k, v in mesh.attributes.items()}
        self.index = ctx.buffer(mesh.indices.tobytes()) if mesh.indices is not None else None
        self.count = len(mesh.indices) if mesh.indices is not None else mesh.vertex_count
        self.vaos: dict = {}

    def vao(self, program: Program) -> moderngl.VertexArray:
        """The vertex array binding this mesh's buffers to ``program``'s attributes (made once)."""
        key = id(program.gl)
        v = self.vaos.get(key)
        if v is None:
            content = []
            for attr in program.attributes:
                name = ATTRIBUTES.get(attr, attr.removeprefix("in_"))  # the book's names too (posicion, vNormal)
                if name in self.buffers:
                    content.append((self.buffers[name], f"{self.components[name]}f", attr))
                elif attr.startswith("in_instance") or attr.startswith("inst_"):
                    continue  # per-instance attributes are bound by the caller
                elif name != "position":
                    continue  # a constant default is set below
                else:
                    raise ShaderError(f"program {program.name!r} needs attribute {attr!r}, the mesh has none")
            v = self.ctx.vertex_array(program.gl, content, self.index, index_element_size=4)
            self.vaos[key] = v
        return v

    def vao_instanced(self, program: Program, instance_buffer: moderngl.Buffer,
                      layout: Sequence[tuple[str, str]] | None = None) -> moderngl.VertexArray:
        """A vertex array with per-instance attributes from one buffer.

        ``layout``: (attribute, moderngl format of one instance's share, e.g. ``"16f"``, ``"1u"``)
        in buffer order; by default the model (mat4) and normal (mat3) matrices, and with
        INSTANCE_MATERIAL the Phong terms. Attributes the program does not use are skipped over.
        """
        key = (id(program.gl), id(instance_buffer))
        v = self.vaos.get(key)
        if v is None:
            content = [(self.buffers[a.removeprefix("in_")], f"{self.components[a.removeprefix('in_')]}f", a)
                       for a in program.attributes
                       if a.removeprefix("in_") in self.buffers]
            active = set(program.attributes)
            # Per instance: model (16 floats), normal matrix (9), and with INSTANCE_MATERIAL the
            # material's ka (3), kd (3), ks and shininess (4): common/instancing.glsl.
            if layout is None:
                layout = [("in_instance_model", "16f"), ("in_instance_normal", "9f")]
                if active & {"in_instance_ka", "in_instance_kd", "in_instance_ks"}:
                    layout += [("in_instance_ka", "3f"), ("in_instance_kd", "3f"), ("in_instance_ks", "4f")]
            fmt = " ".join(f if a in active else f"{f[:-1]}x4" for a, f in layout) + "/i"
            names = [a for a, _ in layout if a in active]
            content.append((instance_buffer, fmt, *names))
            v = self.ctx.vertex_array(program.gl, content, self.index, index_element_size=4)
            self.vaos[key] = v
        return v

    def render_instanced(self, program: Program, instance_buffer: moderngl.Buffer, instances: int,
                         mode: int | None = None, layout: Sequence[tuple[str, str]] | None = None) -> None:
        """Draw ``instances`` copies with per-instance attributes from ``instance_buffer``."""
        from .state import primitive_restart
        if self.restart:
            primitive_restart(True)
        self.vao_instanced(program, instance_buffer, layout).render(mode if mode is not None else self.mode,
                                                           vertices=self.count, instances=instances)
        if self.restart:
            primitive_restart(False)

    def render(self, program: Program, mode: int | None = None, instances: int = 1) -> None:
        """Draw the mesh with ``program`` (``instances`` copies)."""
        from .state import primitive_restart
        if self.restart:
            primitive_restart(True)
        self.vao(program).render(mode if mode is not None else self.mode, vertices=self.count, instances=instances)
        if self.restart:
            primitive_restart(False)

    def release(self) -> None:
        """Free the buffers and vertex arrays."""
        for v in self.vaos.values():
            v.release()
        for b in self.buffers.values():
            b.release()
        if self.index is not None:
            self.index.release()
        self.vaos.clear()
        self.buffers.clear()


class MeshCache:
    """GPU meshes for the mesh objects a renderer has seen; freed with the renderer."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._gpu: dict[int, tuple[weakref.ref, GpuMesh]] = {}

    def get(self, mesh: Mesh) -> GpuMesh:
        """The GPU copy of ``mesh``, uploaded on first use."""
        key = id(mesh)
        hit = self._gpu.get(key)
        if hit is not None and hit[0]() is mesh:
            return hit[1]
        if hit is not None:
            hit[1].release()
        g = GpuMesh(self.ctx, mesh)
        self._gpu[key] = (weakref.ref(mesh), g)
        return g

    def prune(self) -> None:
        """Free GPU meshes whose mesh data is gone."""
        for k in [k for k, (ref, _) in self._gpu.items() if ref() is None]:
            self._gpu.pop(k)[1].release()

    def release(self) -> None:
        """Free every uploaded mesh."""
        for _, g in self._gpu.values():
            g.release()
        self._gpu.clear()

    def __len__(self) -> int:
        return len(self._gpu)

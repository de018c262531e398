"""GLSL programs from ``.glsl`` files: ``#include``, ``#define`` injection, file:line errors.

A program is named by its path under ``sintesis/shaders`` without the stage
suffix: ``"materials/unlit"`` is ``materials/unlit.vert.glsl`` +
``materials/unlit.frag.glsl`` (and ``.geom.glsl`` when present). A program
with no ``.vert.glsl`` of its own gets the shared vertex stage,
``common/fullscreen.vert.glsl`` (:data:`SHARED_VERTEX`: the full-screen
triangle of :mod:`sintesis.gl.fullscreen`), so per-pixel effects are one
fragment shader file each. Shared functions live in ``common/`` and are
pulled in with ``#include "common/x.glsl"``.

The preprocessor numbers every file it reads and emits ``#line L F`` so the
driver's messages (``0:12(3): error …`` on Mesa, ``0(12) : error …`` on NVIDIA)
can be mapped back to the original file and line: :class:`ShaderError`
messages name the ``.glsl`` file, not the assembled source.
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping

import moderngl
import numpy as np

from .._atomic import signals_held
from ..errors import ShaderError
from ..glsl import SHADER_DIR, VERSION, Source, map_log, preprocess  # the text side: includes, defines, line map

STAGES = {"vertex_shader": "vert", "fragment_shader": "frag", "geometry_shader": "geom"}
SHARED_VERTEX = "common/fullscreen"  # the vertex stage of programs without NAME.vert.glsl


def stage_paths(name: str, search: Iterable[Path] = (SHADER_DIR,),
                vertex: str | None = SHARED_VERTEX) -> dict[str, Path]:
    """The ``NAME.vert.glsl``, ``NAME.frag.glsl`` (and optional stages) files of a program, by stage.

    Without a ``NAME.vert.glsl``, the vertex stage is ``VERTEX.vert.glsl`` for
    ``vertex`` (the shared full-screen one by default); ``vertex=None``
    requires the program's own.
    """
    search = [Path(d) for d in search]

    def find(stem: str, suffix: str) -> Path | None:
        for d in search:
            p = d / f"{stem}.{suffix}.glsl"
            if p.is_file():
                return p
        return None

    stages = {}
    for key, suffix in STAGES.items():
        p = find(name, suffix)
        if p is not None:
            stages[key] = p
    if "vertex_shader" not in stages and vertex is not None:
        shared = find(vertex, "vert")
        if shared is not None:
            stages = {"vertex_shader": shared, **stages}
    if "vertex_shader" not in stages or "fragment_shader" not in stages:
        alt = f" (or {vertex}.vert.glsl)" if vertex is not None else ""
        raise ShaderError(f"shader program {name!r}: need {name}.vert.glsl{alt} and {name}.frag.glsl "
                          f"under {', '.join(str(s) for s in search)}")
    return stages


class Program:
    """A linked program with strict, by-name uniform access.

    ``prog["name"] = value`` raises :class:`ShaderError` when the program has
    no active uniform of that name (a misspelt name is not a silent no-op);
    :meth:`set_if_present` is for values a renderer offers to every program.
    Matrices in the book's row-major form are transposed once here.
    """

    def __init__(self, glprog: moderngl.Program, name: str):
        self.gl = glprog
        self.name = name
        self._members = {k: glprog[k] for k in glprog}

    def __contains__(self, key: str) -> bool:
        return key in self._members

    def __setitem__(self, key: str, value) -> None:
        if key not in self._members:
            raise ShaderError(f"shader program {self.name!r} has no active uniform {key!r} "
                              f"(active: {', '.join(sorted(k for k, m in self._members.items() if isinstance(m, moderngl.Uniform))) or 'none'})")
        _write(self._members[key], value)

    def set_if_present(self, key: str, value) -> bool:
        """Set uniform ``key`` if the program uses it; returns whether it did."""
        m = self._members.get(key)
        if m is None:
            return False
        _write(m, value)
        return True

    def size_of(self, key: str) -> int | None:
        """Components of active uniform ``key`` (3 for a vec3, 9 for a mat3), or None when it is not active."""
        m = self._members.get(key)
        return m.dimension if isinstance(m, moderngl.Uniform) else None

    def attribute(self, key: str):
        """The active vertex attribute ``key``; a ShaderError if the program has none."""
        m = self._members.get(key)
        if not isinstance(m, moderngl.Attribute):
            raise ShaderError(f"shader program {self.name!r} has no active attribute {key!r}")
        return m

    @property
    def attributes(self) -> list[str]:
        """The names of the active vertex attributes."""
        return [k for k, m in self._members.items() if isinstance(m, moderngl.Attribute)]

    def bind_block(self, block: str, binding: int) -> bool:
        """Bind uniform block ``block`` to ``binding``; returns whether the program has it."""
        m = self._members.get(block)
        if isinstance(m, moderngl.UniformBlock):
            m.binding = binding
            return True
        return False

    def release(self) -> None:
        """Free the GL program."""
        self.gl.release()


def _write(member, value) -> None:
    if isinstance(member, moderngl.Uniform):
        if isinstance(value, np.ndarray):
            a = np.asarray(value, dtype=np.float32 if member.fmt.endswith("f") or "f" in member.fmt else None)
            if a.ndim >= 2 and a.shape[-1] == a.shape[-2] and a.shape[-1] in (2, 3, 4):
                a = np.swapaxes(a, -1, -2)  # row-major numpy → column-major GL
            member.write(np.ascontiguousarray(a).tobytes())
        else:
            member.value = value
    elif isinstance(member, moderngl.UniformBlock):
        raise ShaderError(f"uniform block {member.name!r}: bind a buffer with bind_block, not a value")
    else:
        raise ShaderError(f"{member!r} is not a uniform")


class ShaderLibrary:
    """Compiles and caches programs for one context."""

    def __init__(self, ctx: moderngl.Context, search: Iterable[Path] = ()):
        self.ctx = ctx
        self.search = [SHADER_DIR, *[Path(s) for s in search]]
        self._cache: dict[tuple, Program] = {}

    def get(self, name: str, defines: Mapping[str, object] | None = None,
            varyings: tuple[str, ...] = (), vertex: str | None = SHARED_VERTEX) -> Program:
        """Program ``name``, compiled once per set of defines; ``vertex`` as in :func:`stage_paths`."""
        key = (name, tuple(sorted((defines or {}).items())), varyings, vertex)
        prog = self._cache.get(key)
        if prog is None:
            prog = self._cache[key] = self.build(name, defines, varyings, vertex)
        return prog

    def build(self, name: str, defines: Mapping[str, object] | None = None,
              varyings: tuple[str, ...] = (), vertex: str | None = SHARED_VERTEX) -> Program:
        """Preprocess, compile and link the stages of ``name`` with these ``#define``s."""
        sources = {k: preprocess(p, defines, self.search)
                   for k, p in stage_paths(name, self.search, vertex).items()}
        return compile_sources(self.ctx, sources, name, varyings)

    def release(self) -> None:
        # A program still in use is only flagged for deletion; unbind it so it really goes.
        """Free every program the library made."""
        from . import _glcalls
        _glcalls.lib().glUseProgram(0)
        for p in self._cache.values():
            p.release()
        self._cache.clear()


def compile_sources(ctx: moderngl.Context, sources: Mapping[str, Source], name: str,
                    varyings: tuple[str, ...] = (), one_per_line: bool = False) -> Program:
    """Compile and link preprocessed sources; errors become :class:`ShaderError` at the original file:line.

    ``one_per_line``: each driver message on a line of its own, ``file:line: …`` (a reader's
    program: every error they must fix is listed); otherwise one line, messages joined by `` | ``.
    """
    try:
        # The driver's compiler must not be interrupted by a signal: Mesa's segfaulted when a SIGTERM arrived
        # while it ran. Held for the compile, a Ctrl-C or SIGTERM is taken at once after it.
        with signals_held():
            glprog = ctx.program(**{k: s.text for k, s in sources.items()}, varyings=varyings or ())
    except moderngl.Error as exc:
        # moderngl: "GLSL Compiler failed\n\n<stage>\n=====\n<driver log>" (or "Linker").
        parts = str(exc).split("\n")
        kind = "link" if "Linker" in parts[0] else "compile"
        stage = parts[2].strip() if len(parts) > 2 else ""
        body = "\n".join(parts[4:]) if len(parts) > 4 else str(exc)
        src = sources.get(stage) or next(iter(sources.values()))
        label = f" in {STAGES[stage]} stage" if stage in STAGES else ""
        if one_per_line:
            raise ShaderError(map_log(body, src, "\n") or f"{name}: GLSL {kind} error{label}") from None
        raise ShaderError(f"{name}: GLSL {kind} error{label}: {map_log(body, src)}") from None
    return Program(glprog, name)

"""The reader's own fragment shader as a step of an image chain (chapter 9, Listings 9.1–9.3).

:class:`UserShader` runs a fragment shader file (or ``book:listing-9.2``) over
one or two images with the names the book uses (:mod:`.user_glsl` lists
them). Its vertex stage is sintesis's:

- ``image/user.vert.glsl``, the full-screen triangle, which gives
  ``coordenadaTextura`` / ``v_texcoord``: the shader reads the images as
  textures (Listings 9.2, 9.3);
- ``image/user_points.vert.glsl`` when the shader declares ``in vec4 color``
  (Listing 9.1, where the colour arrives as glDrawPixels gives it): one GL
  point per pixel, on the pixel's centre, whose vertex reads that pixel of
  the first image unfiltered and hands it over as ``color``. Each point makes
  exactly one fragment, so ``color`` is the pixel's value itself.

Images are read with ``filter`` (nearest by default: a texel centre gives the
texel's value) and ``wrap`` beyond the border (clamp by default, as
sintesis's convolution). What the shader writes is stored in the chain's
format (RGBA8 for uint8 images: clamped and rounded), like any effect.

The shader may read anywhere in the image, so it is never cut into tiles
(``halo = None``) nor fused with its neighbours in a chain.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ...errors import ParameterError, ShaderError
from ...gl.resources import MODES
from ...gl.sampling import FILTERS, WRAP_MODES, set_sampling
from ...gl.shaders import compile_sources
from ...glsl import SHADER_DIR, preprocess
from .core import ImageGL, Pass
from .user_glsl import BUILTINS, OFFSETS, SAMPLERS, assemble, check, inputs, neighbourhood, uniforms

VERTEX = {False: SHADER_DIR / "image" / "user.vert.glsl", True: SHADER_DIR / "image" / "user_points.vert.glsl"}
POINT_SAMPLER, POINT_SIZE = "sintesis_pixels", "sintesis_size"  # the points vertex stage's own uniforms
_WARNING = re.compile(r"(^|:\s*)warning\b", re.I)
FILTER_NAMES = tuple(f for f in FILTERS if f != "mipmap")  # a chain's images have no mipmaps


@dataclass(eq=False)
class UserShader(Pass):
    """A reader's fragment shader over one or two images.

    Parameters
    ----------
    fragment : a ``.glsl`` file, ``"book:listing-9.1"`` (…9.2, 9.3), or GLSL source text.
    uniforms : values for the shader's uniforms: numbers, sequences, arrays, or text as
        ``--set`` takes it (``"1,0.5,0"``, ``"1/9"``, ``"blur"`` for a ``float[9]``).
    wrap : what is read beyond the border: clamp, repeat, mirror.
    filter : nearest or linear.
    time : the value of ``time`` / ``tiempo`` when the shader declares them and no value is given.
    """

    fragment: Any = ""
    uniforms: dict = field(default_factory=dict)
    wrap: str = "clamp"
    filter: str = "nearest"
    time: float = 0.0
    name = "shader"
    halo = None  # it may read any pixel: never in tiles

    def __post_init__(self):
        if self.wrap not in WRAP_MODES:
            raise ParameterError(f"wrap {self.wrap!r}: expected one of {', '.join(WRAP_MODES)}")
        if self.filter not in FILTER_NAMES:
            raise ParameterError(f"filter {self.filter!r}: expected one of {', '.join(FILTER_NAMES)}")
        try:
            self.time = float(self.time)
        except (TypeError, ValueError):
            raise ParameterError(f"time must be a number of seconds, got {self.time!r}") from None
        if self.uniforms is None:
            self.uniforms = {}
        if not isinstance(self.uniforms, dict):
            raise ParameterError(f"shader uniforms: expected a table of NAME = value, got {self.uniforms!r}")
        self.source, self.label = assemble(self.fragment)
        self.declared = uniforms(self.source.text)
        ins = inputs(self.source.text)
        self.values, problems = check(self.label, self.declared, ins, self.uniforms)
        if problems:
            raise ShaderError("\n".join(problems))
        self.points = "color" in ins
        self.samplers = [n for n in SAMPLERS if n in self.declared]
        self.inputs = 1 + max((SAMPLERS[n] for n in self.samplers), default=0)

    @property
    def files(self) -> list[Path]:
        """The GLSL files the shader is made of (what a file watcher watches)."""
        return [f for f in self.source.files if f.is_file()]

    def describe(self) -> str:
        """One line naming the shader."""
        return f"shader {self.label}"

    def _program(self, gl: ImageGL):
        key = ("user", self.points, self.source.text)
        prog = gl.user_programs.get(key)
        if prog is None:
            sources = {"vertex_shader": preprocess(VERTEX[self.points]), "fragment_shader": self.source}
            try:
                prog = compile_sources(gl.ctx, sources, self.label, one_per_line=True)
            except ShaderError as exc:
                # Compile errors name file:line; a link error names nothing: say whose it is.
                names = tuple(self.source.name(i) for i in range(len(self.source.files)))
                lines = [l if l.startswith(names) else f"{self.label}: {l}" for l in str(exc).splitlines()]
                errors = [l for l in lines if not _WARNING.search(l)]
                lines = errors or lines  # the warnings of a shader that fails are noise beside its errors
                raise ShaderError("\n".join(lines)) from None
            gl.keep_user_program(key, prog)
        return prog

    def _builtin_values(self, size: tuple[int, int]) -> dict[str, Any]:
        w, h = size
        out: dict[str, Any] = {"texel_size": (1.0 / w, 1.0 / h), "image_size": (float(w), float(h)),
                               "anchoImagen": float(w), "altoImagen": float(h), "time": self.time}
        out.update(tallaTexel=out["texel_size"], tallaImagen=out["image_size"], tiempo=self.time)
        out = {k: np.asarray(v, dtype=np.float32).ravel() for k, v in out.items() if k in BUILTINS}
        for name in OFFSETS:
            u = self.declared.get(name)
            if u is not None and u.type == "vec2" and u.length > 0:
                offs = neighbourhood(u.length, size)
                if offs is not None:
                    out[name] = offs
        return out

    def apply(self, gl, sources, out, pool):
        """Run the reader's fragment shader over the source image into ``out``."""
        prog = self._program(gl)
        src = sources[0]
        size = (src.width, src.height)
        values = {**self._builtin_values(size), **self.values}
        missing = [n for n, u in self.declared.items()
                   if n in prog and not u.sampler and not u.initialized and n not in values]
        if missing:
            raise ParameterError("\n".join(
                f"{self.label}: uniform {n} ({self.declared[n].describe()}) has no value: give it one "
                f"(--set {n}=VALUE, or {n}=VALUE in Python)" for n in missing))
        for s in sources:
            set_sampling(s, self.filter, self.wrap)
        textures = [(n, sources[SAMPLERS[n]]) for n in self.samplers if n in prog]
        if self.points:
            textures.append((POINT_SAMPLER, src))
        for unit, (name, tex) in enumerate(textures):
            tex.use(unit)
            prog[name] = unit
        for name, data in values.items():
            if name in prog:
                member = prog.gl[name]
                # The compiler may keep an array only up to the last element the shader reads.
                per = data.size // max(1, self.declared[name].length)
                member.write(np.ascontiguousarray(data[:per * member.array_length]).tobytes())
        with out.drawing():
            if self.points:
                prog[POINT_SIZE] = size
                vao = gl.ctx.vertex_array(prog.gl, [])
                try:
                    vao.render(MODES["points"], vertices=size[0] * size[1])
                finally:
                    vao.release()
            else:
                gl.triangle.draw(prog)

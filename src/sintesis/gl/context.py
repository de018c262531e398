"""The shared OpenGL context: headless EGL by default, created lazily once.

Headless context creation is the most reported failure of every peer, so
:func:`get_context` tries each way in turn and, when all fail, says what was
tried, why each failed and what to install.

The moderngl types code outside this package names in its type hints and
``isinstance`` checks are re-exported here (:data:`Context`, :data:`Texture`,
:data:`GLError`, …), so that code need not import moderngl. So are the
switches of context state moderngl has no API for (clip distances, dithering,
sRGB writes, multisampling), set by direct GL calls.
"""

from __future__ import annotations

import os
import threading
import weakref

import moderngl

from ..errors import ContextError, ParameterError

# The moderngl classes under the names the rest of sintesis uses.
Context = moderngl.Context
Buffer = moderngl.Buffer
Texture = moderngl.Texture
Texture3D = moderngl.Texture3D
TextureCube = moderngl.TextureCube
Framebuffer = moderngl.Framebuffer
Renderbuffer = moderngl.Renderbuffer
VertexArray = moderngl.VertexArray
GLError = moderngl.Error

REQUIRE = 330
_lock = threading.Lock()
_context: moderngl.Context | None = None
_backend: str | None = None


def _attempts() -> list[tuple[str, dict]]:
    forced = os.environ.get("SINTESIS_GL_BACKEND")
    if forced:
        return [(forced, {"backend": forced} if forced != "default" else {})]
    tries: list[tuple[str, dict]] = [("egl device 0", {"backend": "egl", "device_index": 0})]
    # Mesa's surfaceless platform (no GPU device exposed through EGL_EXT_device_enumeration).
    tries.append(("egl surfaceless", {"backend": "egl"}))
    if os.environ.get("DISPLAY"):
        tries.append(("glx (DISPLAY)", {}))
    return tries


def get_context() -> moderngl.Context:
    """Return the process's shared headless context, creating it on first use."""
    global _context, _backend
    if _context is not None:
        return _context
    with _lock:
        if _context is not None:
            return _context
        failures = []
        for label, kwargs in _attempts():
            env_backup = os.environ.get("EGL_PLATFORM")
            if label == "egl surfaceless":
                os.environ["EGL_PLATFORM"] = "surfaceless"
            try:
                ctx = moderngl.create_standalone_context(require=REQUIRE, **kwargs)
            except Exception as exc:  # glcontext raises plain Exceptions
                failures.append(f"{label}: {str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__}")
                continue
            finally:
                if label == "egl surfaceless":
                    if env_backup is None:
                        os.environ.pop("EGL_PLATFORM", None)
                    else:
                        os.environ["EGL_PLATFORM"] = env_backup
            _context, _backend = ctx, label
            _note_limits(ctx)
            return ctx
        raise ContextError(
            "no OpenGL 3.3 context could be created (tried " + "; ".join(failures) + "); "
            "install Mesa's EGL and llvmpipe (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 "
            "libgl1-mesa-dri libopengl0) or an NVIDIA driver with EGL")


def use_context(ctx: moderngl.Context, backend: str = "external") -> None:
    """Make sintesis render with a context created elsewhere (a window's)."""
    global _context, _backend
    _context, _backend = ctx, backend
    _note_limits(ctx)


def _note_limits(ctx) -> None:
    """Tell :mod:`sintesis.limits` this GL's texture size, so images are checked from their headers."""
    from ..limits import note_driver
    try:
        note_driver("GL_MAX_TEXTURE_SIZE", ctx.info["GL_MAX_TEXTURE_SIZE"])
    except Exception:  # pragma: no cover - a context without the query: the upload still checks
        pass


def backend() -> str | None:
    """How the shared context was made (e.g. the EGL device), or None before it exists."""
    return _backend


def check_error(ctx: moderngl.Context | None = None, what: str = "") -> None:
    """Raise a :class:`ContextError` if the driver has recorded a GL error."""
    ctx = ctx or get_context()
    err = ctx.error
    if err != "GL_NO_ERROR":
        raise ContextError(f"OpenGL error {err}" + (f" after {what}" if what else ""))


def info(ctx: moderngl.Context | None = None) -> dict:
    """Vendor, renderer, versions, backend and the limits users ask about."""
    ctx = ctx or get_context()
    i = ctx.info
    return {
        "vendor": i["GL_VENDOR"],
        "renderer": i["GL_RENDERER"],
        "gl_version": i["GL_VERSION"],
        "glsl_version": i.get("GL_SHADING_LANGUAGE_VERSION", ""),
        "version_code": ctx.version_code,
        "backend": _backend,
        "max_texture_size": i["GL_MAX_TEXTURE_SIZE"],
        "max_3d_texture_size": i["GL_MAX_3D_TEXTURE_SIZE"],
        "max_texture_units": i["GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS"],
        "max_samples": i["GL_MAX_SAMPLES"],
        "max_viewport_dims": tuple(i["GL_MAX_VIEWPORT_DIMS"]),
    }


def is_llvmpipe(ctx: moderngl.Context | None = None) -> bool:
    """Whether the renderer is Mesa's llvmpipe (where reference images are compared)."""
    return "llvmpipe" in (ctx or get_context()).info["GL_RENDERER"]


# Renderer strings of GL drivers that rasterise on the CPU: Mesa's llvmpipe, softpipe and swrast,
# Google's SwiftShader, Microsoft's WARP ("Basic Render Driver"), Apple's software renderer.
SOFTWARE_RENDERERS = ("llvmpipe", "softpipe", "swrast", "swiftshader", "software rasterizer",
                      "basic render driver", "apple software renderer")


_software: "weakref.WeakKeyDictionary[moderngl.Context, bool]" = weakref.WeakKeyDictionary()


def is_software_renderer(ctx: moderngl.Context | None = None) -> bool:
    """Whether GL_RENDERER names a software rasteriser (:data:`SOFTWARE_RENDERERS`, any case).

    Asked once per context (``ctx.info`` queries every limit anew)."""
    ctx = ctx or get_context()
    if isinstance(ctx, moderngl.Context) and ctx in _software:
        return _software[ctx]
    renderer = ctx.info["GL_RENDERER"].lower()
    answer = any(name in renderer for name in SOFTWARE_RENDERERS)
    if isinstance(ctx, moderngl.Context):
        _software[ctx] = answer
    return answer


_KINDS = ("Buffer", "Texture", "Framebuffer", "Renderbuffer", "VertexArray", "Program", "Shader", "Query", "Sampler")


def count_objects(max_name: int = 4096) -> dict[str, int]:
    """How many GL objects of each kind exist now (glIs* over names 1..max_name).

    GL hands out the lowest free names, so objects that were released free
    their names and a leak shows as a growing count. For leak tests.
    """
    from . import _glcalls
    gl = _glcalls.lib()
    get_context()
    counts = {}
    for kind in _KINDS:
        fn = getattr(gl, f"glIs{kind}")
        counts[kind] = sum(1 for n in range(1, max_name + 1) if fn(n))
    return counts


# --------------------------------------------------------------------------- switches moderngl has no API for

CLIP_DISTANCE0 = 0x3000
DITHER = 0x0BD0
FRAMEBUFFER_SRGB = 0x8DB9
MULTISAMPLE = 0x809D


def _switch(cap: int, enabled: bool) -> None:
    from . import _glcalls
    gl = _glcalls.lib()
    (gl.glEnable if enabled else gl.glDisable)(cap)


def is_enabled(cap: int) -> bool:
    """``glIsEnabled(cap)`` on the current context."""
    from . import _glcalls
    return bool(_glcalls.lib().glIsEnabled(cap))


def set_clip_distance(index: int, enabled: bool) -> None:
    """Turn user clip plane ``index`` (``gl_ClipDistance[index]``, GL_CLIP_DISTANCEi) on or off."""
    if not 0 <= index < 8:  # GL 3.3 guarantees GL_MAX_CLIP_DISTANCES ≥ 8
        raise ParameterError(f"clip distance index must be in 0..7, got {index}")
    _switch(CLIP_DISTANCE0 + index, enabled)


def set_dither(enabled: bool) -> None:
    """Turn dithering on or off (off where colours carry data, e.g. picking IDs)."""
    _switch(DITHER, enabled)


def set_framebuffer_srgb(enabled: bool) -> None:
    """Turn the linear → sRGB conversion of writes to sRGB framebuffers on or off."""
    _switch(FRAMEBUFFER_SRGB, enabled)


def set_multisample(enabled: bool) -> None:
    """Turn multisampled rasterisation on or off (on by default in a core profile)."""
    _switch(MULTISAMPLE, enabled)

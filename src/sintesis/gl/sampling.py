"""How a texture is sampled: filter and wrap mode, mirrored repeat included.

moderngl has a filter property and a repeat on/off switch per axis, but no
mirrored repeat, so wrap modes are set by ``glTexParameteri`` on the texture
bound to moderngl's own scratch unit (``ctx.default_texture_unit``), as
moderngl itself does for its properties: no unit a draw uses is disturbed.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator, Mapping

import moderngl

from . import _glcalls as glc
from ..errors import ParameterError

TEXTURE0 = 0x84C0
TEXTURE_WRAP_S, TEXTURE_WRAP_T, TEXTURE_WRAP_R = 0x2802, 0x2803, 0x8072
WRAP_MODES = {"clamp": 0x812F, "repeat": 0x2901, "mirror": 0x8370}  # CLAMP_TO_EDGE, REPEAT, MIRRORED_REPEAT
FILTERS = {  # (min, mag)
    "nearest": (moderngl.NEAREST, moderngl.NEAREST),
    "linear": (moderngl.LINEAR, moderngl.LINEAR),
    "mipmap": (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR),
}


def set_wraps(ctx: moderngl.Context, target: int, glo: int, wraps: Mapping[int, str]) -> None:
    """``glTexParameteri(target, pname, mode)`` for each (pname, wrap name) on texture ``glo``."""
    gl = glc.lib()
    gl.glActiveTexture(TEXTURE0 + ctx.default_texture_unit)
    gl.glBindTexture(target, glo)
    for pname, mode in wraps.items():
        gl.glTexParameteri(target, pname, WRAP_MODES[mode])


def set_filter(texture, filter: str) -> None:
    """Minification and magnification filter by name; ``"mipmap"`` builds the mipmaps first."""
    if filter not in FILTERS:
        raise ParameterError(f"filter {filter!r}: expected one of {', '.join(FILTERS)}")
    if filter == "mipmap":
        texture.build_mipmaps()
    texture.filter = FILTERS[filter]


def set_sampling(texture: moderngl.Texture, filter: str = "nearest", wrap: str = "clamp") -> None:
    """Filter and wrap mode (both axes) a 2D ``texture`` is read with."""
    if wrap not in WRAP_MODES:
        raise ParameterError(f"wrap {wrap!r}: expected one of {', '.join(WRAP_MODES)}")
    set_filter(texture, filter)
    set_wraps(texture.ctx, glc.TEXTURE_2D, texture.glo, {TEXTURE_WRAP_S: wrap, TEXTURE_WRAP_T: wrap})


@contextmanager
def sampling_restored(texture: moderngl.Texture) -> Iterator[None]:
    """Give a caller's texture back with the filter and wrap it came with."""
    saved = texture.filter, texture.repeat_x, texture.repeat_y
    try:
        yield
    finally:
        texture.filter = saved[0]
        texture.repeat_x, texture.repeat_y = saved[1], saved[2]


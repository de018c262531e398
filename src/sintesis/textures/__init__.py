"""Textures as plain data (chapters 6 and 8): images, cube maps, noise volumes, solid textures, normal maps.

Nothing here touches GL; :mod:`sintesis.gl.resources_textures` uploads these.

- :mod:`.texture`     :class:`Texture2D`, :class:`Texture3D`, :func:`load_texture` (Listings 6.1, 6.2, 8.4)
- :mod:`.sampling`    what ``texture()`` returns, by the GL specification's wrap and filter rules
- :mod:`.procedural`  :func:`checkerboard`
- :mod:`.cubemap`     :class:`CubeMap`, :func:`load_cubemap`, :func:`cubemap_lookup`, :func:`sample_cubemap`,
  :func:`unfold_cubemap`, :func:`labelled_cubemap` (section 8.1)
- :mod:`.noise`       improved Perlin noise, fBm, turbulence, :func:`noise_texture3d` (section 8.3)
- :mod:`.solid`       :func:`wood`, :func:`marble`: numpy references of ``common/solid_textures.glsl``
- :mod:`.normalmap`   :func:`normal_map_from_height` and decoding (section 8.4)
"""

from .texture import FILTERS, WRAPS, Texture2D, Texture3D, load_texture, normalize_filter, normalize_wrap
from .sampling import mipmap_chain, sample_grid, sample_texture, sample_volume, wrap_index
from .procedural import checkerboard
from .cubemap import (FACES, CubeMap, cubemap_direction, cubemap_from_function, cubemap_lookup, face_index,
                      labelled_cubemap, load_cubemap, sample_cubemap, unfold_cubemap)
from .noise import cache_dir, fbm, noise_texture2d, noise_texture3d, perlin, turbulence
from .solid import marble, wood
from .normalmap import decode_normal_map, encode_normals, height_gradient, noise_normal_map, normal_map_from_height

__all__ = [
    "FILTERS", "WRAPS", "Texture2D", "Texture3D", "load_texture", "normalize_filter", "normalize_wrap",
    "mipmap_chain", "sample_grid", "sample_texture", "sample_volume", "wrap_index",
    "checkerboard",
    "FACES", "CubeMap", "cubemap_direction", "cubemap_from_function", "cubemap_lookup", "face_index",
    "labelled_cubemap", "load_cubemap", "sample_cubemap", "unfold_cubemap",
    "cache_dir", "fbm", "noise_texture2d", "noise_texture3d", "perlin", "turbulence",
    "marble", "wood",
    "decode_normal_map", "encode_normals", "height_gradient", "noise_normal_map", "normal_map_from_height",
]

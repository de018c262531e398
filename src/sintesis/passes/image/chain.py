"""Running image passes: chains that ping-pong between two framebuffers, and tiles.

:func:`run_chain` runs several passes (fused first, :mod:`.fusion`) with one
upload and one download, ping-ponging between two framebuffers of the same
size. Images larger than the GL limit are cut into tiles with a halo
(:func:`process`), so a filter sees the same neighbours as it would on the
whole image. :func:`texture_chain` runs a chain on a GL texture (a rendered
frame) without a download.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ...errors import ParameterError
from ...gl.context import Texture
from ...gl.sampling import sampling_restored
from .core import ImageGL, Pass, Surface, SurfacePool, image_gl, upload, work_dtype, wrap_indices
from .fusion import fuse


def run_chain(gl: ImageGL, sources: Sequence[Texture], passes: Sequence[Pass],
              pool: SurfacePool) -> Surface:
    """Run ``passes`` in order; the first reads ``sources``, each later one the previous result.

    Intermediate results are kept in the sources' format (RGBA8 for uint8),
    so a chain gives the same pixels as the effects applied one by one.
    Returns the surface holding the result, still owned by ``pool``.
    """
    if not passes:
        raise ParameterError("an image chain needs at least one effect")
    passes = fuse(passes)  # per-pixel effects merged with their neighbours: fewer passes, the same pixels
    dtype = work_dtype(sources[0])
    size = (sources[0].width, sources[0].height)
    current: Surface | None = None
    inputs = list(sources)
    for p in passes:
        if len(inputs) < p.inputs:
            raise ParameterError(f"effect {p.describe()} needs {p.inputs} images")
        size = p.output_size(size)
        if max(size) > gl.limit:
            raise ParameterError(f"effect {p.describe()}: result {size[0]}x{size[1]} exceeds this GL's "
                                 f"limit of {gl.limit} pixels a side")
        out = pool.take(size, dtype)
        p.apply(gl, inputs[:p.inputs], out, pool)
        if current is not None:
            pool.give(current)
        current = out
        inputs = [out.texture]
    return current

# --------------------------------------------------------------------------- tiles

def process(images: Sequence[np.ndarray], passes: Sequence[Pass], tile: int | None = None,
            gl: ImageGL | None = None) -> np.ndarray:
    """Run ``passes`` on numpy images: one upload, one download, tiles if they do not fit.

    ``tile`` forces a smaller tile side than the GL limit (tests use it).
    """
    gl = gl or image_gl()
    h, w = images[0].shape[:2]
    limit = min(gl.limit, tile) if tile else gl.limit
    components = max(i.shape[2] for i in images)
    if w <= limit and h <= limit:
        return _run_whole(gl, images, passes, components)
    blocked = [p for p in passes if p.halo is None]
    if blocked:
        raise ParameterError(f"image {w}x{h} exceeds the texture limit of {limit} pixels a side, and "
                             f"{blocked[0].describe()} cannot be processed in tiles")
    if len(passes) > 1:
        # Each effect meets the image's true border only if it runs on the whole intermediate image.
        out = process(images, passes[:1], tile, gl)
        for p in passes[1:]:
            out = process([out], [p], tile, gl)
        return out
    return _run_tiled(gl, images, passes[0], limit, components)


def _run_whole(gl: ImageGL, images: Sequence[np.ndarray], passes: Sequence[Pass], components: int) -> np.ndarray:
    textures = [upload(gl.ctx, im) for im in images]
    try:
        with SurfacePool(gl.ctx) as pool:
            result = run_chain(gl, textures, passes, pool)
            return result.read(components)
    finally:
        for t in textures:
            t.release()


def _run_tiled(gl: ImageGL, images: Sequence[np.ndarray], p: Pass, limit: int, components: int) -> np.ndarray:
    h, w = images[0].shape[:2]
    halo = int(p.halo or 0)
    step = limit - 2 * halo
    if step < 1:
        raise ParameterError(f"{p.describe()} reads {halo} pixels around each pixel: "
                             f"too many for tiles of {limit} pixels")
    out = np.empty((h, w, components), dtype=images[0].dtype)
    for y0 in range(0, h, step):
        y1 = min(h, y0 + step)
        rows = wrap_indices(y0 - halo, y1 + halo, h, p.wrap)
        for x0 in range(0, w, step):
            x1 = min(w, x0 + step)
            cols = wrap_indices(x0 - halo, x1 + halo, w, p.wrap)
            pieces = [np.ascontiguousarray(im[rows][:, cols]) for im in images]
            res = _run_whole(gl, pieces, [p], components)
            out[y0:y1, x0:x1] = res[halo:halo + (y1 - y0), halo:halo + (x1 - x0)]
    return out


def texture_chain(texture: Texture, passes: Sequence[Pass], gl: ImageGL | None = None) -> Texture:
    """Run ``passes`` on a GL texture (a rendered frame); return a new texture the caller releases."""
    gl = gl or image_gl()
    if texture.samples:
        raise ParameterError("post-processing needs a resolved texture, got a multisampled one "
                             "(use RenderTarget.texture())")
    with sampling_restored(texture), SurfacePool(gl.ctx) as pool:
        result = pool.keep(run_chain(gl, [texture], passes, pool))
    return result.detach()

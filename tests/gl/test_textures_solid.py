"""Wood and marble in GLSL (common/solid_textures.glsl) equal their numpy references on the same noise volume."""

import numpy as np
import pytest

from sintesis.gl.resources_textures import upload_texture, upload_texture3d
from sintesis.images import to_uint8
from sintesis.textures import Texture2D, marble, noise_texture3d, wood

from .conftest import render_fullscreen


@pytest.fixture(scope="module")
def volume():
    return noise_texture3d(32, seed=1, scale=4, octaves=3, cache=False)


def slice_points(n, which):
    u = (np.arange(n) + 0.5) / n * 2 - 1
    a, b = np.meshgrid(u, -u)
    if which == "across":     # a cut across the trunk: rings
        return np.stack([a, np.full_like(a, 0.3), b], -1).astype(np.float32)
    return np.stack([a, b, np.full_like(a, 0.35)], -1).astype(np.float32)


def render_solid(ctx, lib, volume, points, pattern, s1, s2):
    h, w = points.shape[:2]
    textures = {"points": upload_texture(ctx, Texture2D(points, filter="nearest")),
                "noise3d": upload_texture3d(ctx, volume)}  # the book's repeat + linear
    return render_fullscreen(ctx, lib.get("textures/solid"), (w, h), textures,
                             {"pattern": pattern, "s1": s1, "s2": s2})


@pytest.mark.parametrize("name, pattern, s1, s2, which", [
    ("wood", 0, 1.0, 1.0, "across"), ("wood", 0, 0.5, 2.0, "along"),
    ("marble", 1, 0.35, 2.5, "along"), ("marble", 1, 0.7, 1.0, "across"),
])
def test_glsl_matches_numpy(gl, volume, name, pattern, s1, s2, which):
    ctx, lib = gl
    pts = slice_points(48, which)
    out = render_solid(ctx, lib, volume, pts, pattern, s1, s2).astype(int)
    ref_fn = wood if name == "wood" else marble
    expected = to_uint8(ref_fn(pts.astype(np.float64), s1, s2, noise=volume)).astype(int)
    diff = np.abs(out - expected)
    # measured on llvmpipe: at most 1 level anywhere
    assert np.mean(diff > 2) <= 0.002, f"{name}: {np.mean(diff > 2):.4f} of channels off by > 2 (max {diff.max()})"
    assert diff.max() <= 8
    assert out.std() > 10                       # a pattern, not a flat colour


def test_s1_scales_the_lookup_and_s2_the_amplitude(gl, volume):
    ctx, lib = gl
    pts = slice_points(32, "across")
    base = render_solid(ctx, lib, volume, pts, 0, 1.0, 0.0)
    # with s2 = 0 the noise drops out: s1 changes nothing but the faint grain
    other = render_solid(ctx, lib, volume, pts, 0, 3.0, 0.0)
    ring_only = to_uint8(wood(pts, 1.0, 0.0, noise=lambda q: np.full(q.shape[:-1], 0.5)))
    assert np.abs(base.astype(int) - ring_only).max() <= 30
    assert np.abs(other.astype(int) - ring_only).max() <= 30
    bent = render_solid(ctx, lib, volume, pts, 0, 1.0, 2.0)
    assert np.abs(bent.astype(int) - base).mean() > 10

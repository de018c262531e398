"""Cube maps on the GPU (Listings 8.1, 8.2): texture(samplerCube, r) picks the face the GL table says."""

import numpy as np

from sintesis.gl.resources_textures import upload_cubemap, upload_texture
from sintesis.textures import (CubeMap, Texture2D, cubemap_direction, cubemap_lookup, labelled_cubemap,
                               sample_cubemap, unfold_cubemap)
from sintesis.textures.cubemap import CROSS, FACES

from .conftest import render_fullscreen

N = 15   # odd, so the face centre (s = t = ½) is a texel centre, not a texel edge


def coded_cube():
    """R = face, G = column, B = row: every texel says where it is."""
    faces = np.zeros((6, N, N, 3), np.uint8)
    for f in range(6):
        faces[f, ..., 0] = 20 + 40 * f
        faces[f, ..., 1] = np.arange(N)[None, :] * 17
        faces[f, ..., 2] = np.arange(N)[:, None] * 17
    return CubeMap(faces, filter="nearest")


def render_directions(ctx, lib, cube, directions):
    h, w = directions.shape[:2]
    textures = {"directions": upload_texture(ctx, Texture2D(directions.astype(np.float32), filter="nearest")),
                "cube": upload_cubemap(ctx, cube)}
    return render_fullscreen(ctx, lib.get("textures/sample_cube"), (w, h), textures)


def test_axis_directions_and_diagonals_select_the_gl_face(gl):
    ctx, lib = gl
    axes = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    diagonals = [[sx * 1.0, sy * 0.9, sz * 0.3] for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    diagonals += [[0.3 * sx, 1.0 * sy, 0.8 * sz] for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    diagonals += [[0.7 * sx, 0.2 * sy, 0.9 * sz] for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    d = np.array(axes + diagonals, float)
    rng = np.random.default_rng(3)
    extra = rng.normal(size=(64 - len(d), 3))
    d = np.concatenate([d, extra])
    # keep random directions off texel edges and face edges (ties are the implementation's choice)
    face, s, t = cubemap_lookup(d)
    safe = (np.abs(s * N - np.round(s * N)) > 0.05) & (np.abs(t * N - np.round(t * N)) > 0.05)
    safe[:len(axes) + len(diagonals)] = True
    d = d[safe][:48].reshape(6, 8, 3)
    cube = coded_cube()
    out = render_directions(ctx, lib, cube, d)
    expected = sample_cubemap(cube, d)
    assert np.array_equal(out, expected)
    # the six axis directions: each its own face, the centre texel (row = column = 7)
    got_faces = (out.reshape(-1, 3)[:6, 0].astype(int) - 20) // 40
    assert got_faces.tolist() == [0, 1, 2, 3, 4, 5]
    assert (out.reshape(-1, 3)[:6, 1:] == 7 * 17).all()


def test_gl_renders_the_unfolded_cross(gl):
    ctx, lib = gl
    n = 16
    cube = labelled_cubemap(n)
    cube = CubeMap(cube.faces, filter="nearest")
    # the direction of every texel centre, laid out as the cross
    c = (np.arange(n) + 0.5) / n
    s, t = np.meshgrid(c, c)
    dirs = np.zeros((3 * n, 4 * n, 3))
    dirs[...] = np.nan
    for f, (r, col) in CROSS.items():
        dirs[r * n:(r + 1) * n, col * n:(col + 1) * n] = cubemap_direction(np.full(s.shape, FACES.index(f)), s, t)
    inside = ~np.isnan(dirs[..., 0])
    dirs[~inside] = (0.0, 0.0, 1.0)
    out = render_directions(ctx, lib, cube, dirs)
    assert np.array_equal(out[inside], unfold_cubemap(cube)[inside])

"""Cube maps: the OpenGL specification's face selection (Errata: not eq 8.1), loading, sampling, unfolding."""

import numpy as np
import pytest

from sintesis.errors import ImageError, ParameterError
from sintesis.images import write_image
from sintesis.textures import (CubeMap, cubemap_direction, cubemap_from_function, cubemap_lookup, face_index,
                               labelled_cubemap, load_cubemap, sample_cubemap, unfold_cubemap)


def _lookup_scalar(rx, ry, rz):
    """OpenGL 4.5 core, Table 8.19, transcribed as a chain of ifs."""
    ax, ay, az = abs(rx), abs(ry), abs(rz)
    if ax >= ay and ax >= az:
        face, sc, tc, ma = (0, -rz, -ry, ax) if rx > 0 else (1, rz, -ry, ax)
    elif ay >= az:
        face, sc, tc, ma = (2, rx, rz, ay) if ry > 0 else (3, rx, -rz, ay)
    else:
        face, sc, tc, ma = (4, rx, -ry, az) if rz > 0 else (5, -rx, -ry, az)
    return face, (sc / ma + 1) / 2, (tc / ma + 1) / 2


def test_six_axis_directions_pick_their_faces_at_the_centre():
    axes = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float) * 3.0
    face, s, t = cubemap_lookup(axes)
    assert face.tolist() == [0, 1, 2, 3, 4, 5]
    assert np.allclose(s, 0.5) and np.allclose(t, 0.5)


def test_a_worked_example_per_face():
    # +X: s_c = −r_z, t_c = −r_y, m_a = r_x
    assert cubemap_lookup([1.0, 0.5, -0.25]) == pytest.approx((0, 0.625, 0.25))
    # −Y: s_c = r_x, t_c = −r_z
    f, s, t = cubemap_lookup([0.5, -2.0, 1.0])
    assert (int(f), float(s), float(t)) == pytest.approx((3, 0.625, 0.25))
    # −Z: s_c = −r_x, t_c = −r_y
    f, s, t = cubemap_lookup([0.5, 0.5, -1.0])
    assert (int(f), float(s), float(t)) == pytest.approx((5, 0.25, 0.25))


def test_vectorised_lookup_equals_the_table():
    d = np.random.default_rng(0).normal(size=(3000, 3))
    face, s, t = cubemap_lookup(d)
    ref = np.array([_lookup_scalar(*v) for v in d])
    assert np.array_equal(face, ref[:, 0].astype(int))
    np.testing.assert_allclose(s, ref[:, 1], atol=1e-12)
    np.testing.assert_allclose(t, ref[:, 2], atol=1e-12)
    assert s.min() >= 0 and s.max() <= 1 and t.min() >= 0 and t.max() <= 1


def test_direction_is_the_inverse_of_lookup():
    rng = np.random.default_rng(1)
    f, s, t = rng.integers(0, 6, 500), rng.uniform(0.01, 0.99, 500), rng.uniform(0.01, 0.99, 500)
    d = cubemap_direction(f, s, t)
    assert np.allclose(np.linalg.norm(d, axis=-1), 1)
    f2, s2, t2 = cubemap_lookup(d)
    assert np.array_equal(f, f2) and np.allclose(s, s2) and np.allclose(t, t2)


def test_zero_and_bad_directions():
    for bad in ([0, 0, 0], [1, 2], [np.nan, 1, 0]):
        with pytest.raises(ParameterError) as e:
            cubemap_lookup(bad)
        assert "\n" not in str(e.value)


def test_sample_cubemap_nearest():
    faces = np.zeros((6, 4, 4, 3), np.uint8)
    for f in range(6):
        faces[f, ..., 0] = f * 40
        faces[f, ..., 1] = np.arange(4)[None, :] * 60         # column
        faces[f, ..., 2] = np.arange(4)[:, None] * 60         # row
    cube = CubeMap(faces, filter="nearest")
    # +Z face, s = 0.9 -> column 3, t = 0.1 -> row 0 (t = 0 is the first row as stored)
    d = cubemap_direction(4, 0.9, 0.1)
    assert sample_cubemap(cube, d).tolist() == [160, 180, 0]
    d = cubemap_direction(np.arange(6), 0.3, 0.6)
    assert sample_cubemap(cube, d).tolist() == [[f * 40, 60, 120] for f in range(6)]


def test_unfold_is_the_cross_and_continuous_across_folds():
    n = 16
    cube = cubemap_from_function(n, lambda d: (d + 1) / 2)      # colour = direction: smooth over the sphere
    cross = unfold_cubemap(cube, background=-1)
    assert cross.shape == (3 * n, 4 * n, 3)
    assert np.array_equal(cross[n:2 * n, n:2 * n], cube.faces[4])          # +Z in the middle
    assert np.array_equal(cross[0:n, n:2 * n], cube.faces[2])              # +Y above it
    assert (cross[:n, :n] == -1).all()
    # every fold inside the cross joins faces whose edge texels face each other
    step = 2.0 / n * 0.75                                                   # < one texel of angle, generous
    folds = [cross[n:2 * n, k * n - 1] - cross[n:2 * n, k * n] for k in (1, 2, 3)]
    folds += [cross[n - 1, n:2 * n] - cross[n, n:2 * n], cross[2 * n - 1, n:2 * n] - cross[2 * n, n:2 * n]]
    for d in folds:
        assert np.abs(d).max() < step
    # and a wrong orientation would not be: −X flipped left-right breaks its fold with +Z
    bad = cross.copy()
    bad[n:2 * n, 0:n] = bad[n:2 * n, 0:n][:, ::-1]
    assert np.abs(bad[n:2 * n, n - 1] - bad[n:2 * n, n]).max() > 0.3


def _write_faces(folder, names, size=8, sizes=None):
    folder.mkdir(exist_ok=True)
    for i, name in enumerate(names):
        s = sizes[i] if sizes else (size, size)
        write_image(folder / f"{name}.png", np.full((s[1], s[0], 3), i * 40, np.uint8))


@pytest.mark.parametrize("names", [
    ["posx", "negx", "posy", "negy", "posz", "negz"],
    ["px", "nx", "py", "ny", "pz", "nz"],
    ["right", "left", "top", "bottom", "front", "back"],
    ["izquierda", "derecha", "arriba", "abajo", "delante", "detras"],     # Listing 8.2's assignment
])
def test_load_cubemap_naming_schemes(tmp_path, names):
    _write_faces(tmp_path / "cube", names)
    cube = load_cubemap(tmp_path / "cube")
    assert cube.faces.shape == (6, 8, 8, 3)
    assert [int(cube.faces[f, 0, 0, 0]) for f in range(6)] == [0, 40, 80, 120, 160, 200]


def test_load_cubemap_raw_rgb_faces(tmp_path):
    folder = tmp_path / "raw"
    folder.mkdir()
    for i, name in enumerate(["posx", "negx", "posy", "negy", "posz", "negz"]):
        write_image(folder / f"{name}.rgb", np.full((4, 4, 3), i, np.uint8))
    cube = load_cubemap(folder)
    assert cube.size == 4 and cube.faces[5, 0, 0, 0] == 5


def test_missing_face_is_named(tmp_path):
    _write_faces(tmp_path / "cube", ["posx", "negx", "posy", "negy", "posz"])
    with pytest.raises(ImageError) as e:
        load_cubemap(tmp_path / "cube")
    msg = str(e.value)
    assert "-Z" in msg and "negz" in msg and "\n" not in msg


def test_unequal_and_non_square_faces(tmp_path):
    names = ["posx", "negx", "posy", "negy", "posz", "negz"]
    _write_faces(tmp_path / "a", names, sizes=[(8, 8)] * 5 + [(16, 16)])
    with pytest.raises(ImageError) as e:
        load_cubemap(tmp_path / "a")
    assert "-Z 16×16" in str(e.value) and "+X 8×8" in str(e.value)
    _write_faces(tmp_path / "b", names, sizes=[(8, 8)] * 2 + [(8, 6)] + [(8, 8)] * 3)
    with pytest.raises(ImageError) as e:
        load_cubemap(tmp_path / "b")
    assert "+Y is 8×6" in str(e.value) and "square" in str(e.value)


def test_two_files_for_one_face_and_no_folder(tmp_path):
    _write_faces(tmp_path / "c", ["posx", "negx", "posy", "negy", "posz", "negz", "right"])
    with pytest.raises(ImageError) as e:
        load_cubemap(tmp_path / "c")
    assert "posx.png" in str(e.value) and "right.png" in str(e.value)
    with pytest.raises(ImageError):
        load_cubemap(tmp_path / "nowhere")


def test_cubemap_shape_checks_and_face_names():
    with pytest.raises(ImageError):
        CubeMap(np.zeros((5, 4, 4, 3), np.uint8))
    with pytest.raises(ImageError):
        CubeMap(np.zeros((6, 4, 3, 3), np.uint8))
    assert face_index("negy") == 3 and face_index("+Z") == 4 and face_index(5) == 5
    with pytest.raises(ParameterError):
        face_index("up-ish")


def test_labelled_cubemap_shows_colour_and_orientation():
    cube = labelled_cubemap(64)
    means = cube.faces.reshape(6, -1, 3).mean(axis=1)
    dominant = np.argmax(means, axis=1)
    assert dominant.tolist()[:1] == [0] and dominant[4] == 2          # +X reddest, +Z bluest
    assert len({tuple(np.round(m)) for m in means}) == 6              # six different faces
    white = (cube.faces.min(axis=-1) > 240)
    # the arrow points to the first row: white in the upper centre, near the top edge
    assert white[:, 4:16, 28:36].mean() > 0.2 and white[:, 48:60, 28:36].mean() < white[:, 4:16, 28:36].mean()

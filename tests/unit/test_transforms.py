"""The book's matrices against GLM (PyGLM) and the Errata."""

from pyglm import glm
import numpy as np
import pytest

from sintesis import transforms as T
from sintesis.errors import ParameterError

rng = np.random.default_rng(1234)


def g(m) -> np.ndarray:
    """A PyGLM matrix as a row-major numpy array in the book's (column-vector) form."""
    return np.array(m.to_list(), dtype=np.float64).T


def rand3(scale=5.0):
    return rng.uniform(-scale, scale, 3)


@pytest.mark.parametrize("k", range(20))
def test_translate_scale_rotate_match_glm(k):
    t, s = rand3(), rng.uniform(0.1, 3, 3)
    a = rng.uniform(-np.pi, np.pi)
    axis = rand3()
    np.testing.assert_allclose(T.translate(t), g(glm.translate(glm.vec3(*t))), atol=1e-5)
    np.testing.assert_allclose(T.scale(s), g(glm.scale(glm.vec3(*s))), atol=1e-5)
    np.testing.assert_allclose(T.rotate(a, axis), g(glm.rotate(a, glm.vec3(*axis))), atol=1e-5)
    for fn, ax in ((T.rotate_x, (1, 0, 0)), (T.rotate_y, (0, 1, 0)), (T.rotate_z, (0, 0, 1))):
        np.testing.assert_allclose(fn(a), g(glm.rotate(a, glm.vec3(*ax))), atol=1e-6)


def test_translation_has_identity_diagonal_errata_eq_3_2():
    m = T.translate([1, 2, 3])
    np.testing.assert_array_equal(np.diag(m), [1, 1, 1, 1])
    np.testing.assert_array_equal(m[:3, 3], [1, 2, 3])


@pytest.mark.parametrize("k", range(10))
def test_book_rotation_equals_rodrigues(k):
    a, axis = rng.uniform(-6, 6), rand3()
    np.testing.assert_allclose(T.rotate(a, axis), T.rotate_axis_angle(a, axis), atol=1e-6)


def test_rotate_about_coordinate_axes_and_bad_axis():
    np.testing.assert_allclose(T.rotate(0.7, [0, 0, 2]), T.rotate_z(0.7), atol=1e-6)
    with pytest.raises(ParameterError):
        T.rotate(1.0, [0, 0, 0])


@pytest.mark.parametrize("k", range(10))
def test_look_at_ortho_perspective_match_glm(k):
    eye, target = rand3(10), rand3(2)
    up = np.array([0.0, 1.0, 0.0])
    np.testing.assert_allclose(T.look_at(eye, target, up),
                               g(glm.lookAtRH(glm.vec3(*eye), glm.vec3(*target), glm.vec3(*up))), atol=1e-5)
    l, b, n = rng.uniform(-5, -1), rng.uniform(-5, -1), rng.uniform(0.1, 1)
    r, t, f = rng.uniform(1, 5), rng.uniform(1, 5), rng.uniform(5, 50)
    np.testing.assert_allclose(T.ortho(l, r, b, t, n, f), g(glm.orthoRH_NO(l, r, b, t, n, f)), atol=1e-6)
    fovy, aspect = rng.uniform(0.2, 2.5), rng.uniform(0.5, 2.5)
    np.testing.assert_allclose(T.perspective(fovy, aspect, n, f), g(glm.perspectiveRH_NO(fovy, aspect, n, f)),
                               rtol=1e-5, atol=1e-6)


def test_perspective_errata_eq_4_3():
    fovy = np.radians(60)
    m = T.perspective(fovy, 2.0, 1, 10)
    f = 1 / np.tan(fovy / 2)
    assert m[1, 1] == pytest.approx(f, rel=1e-6)
    assert m[0, 0] == pytest.approx(f / 2.0, rel=1e-6)


def test_viewport_follows_opengl_mapping_errata_eq_4_4():
    m = T.viewport(10, 20, 640, 480)
    corners = np.array([[-1, -1, -1, 1], [1, 1, 1, 1], [0, 0, 0, 1]], dtype=float)
    out = corners @ m.T
    np.testing.assert_allclose(out[0, :3], [10, 20, 0])
    np.testing.assert_allclose(out[1, :3], [650, 500, 1])
    np.testing.assert_allclose(out[2, :3], [330, 260, 0.5])


@pytest.mark.parametrize("k", range(10))
def test_normal_matrix_is_inverse_transpose_up_to_scale(k):
    m = T.translate(rand3()) @ T.rotate(rng.uniform(-3, 3), rand3()) @ T.scale(rng.uniform(0.2, 3, 3))
    n = T.normal_matrix(m).astype(np.float64)
    ref = g(glm.transpose(glm.inverse(glm.mat3(glm.mat4(*m.T.reshape(-1).tolist())))))
    det = np.linalg.det(m[:3, :3].astype(np.float64))
    np.testing.assert_allclose(n, ref * abs(det), rtol=1e-4, atol=1e-5)


def test_normal_matrix_of_a_mirror_keeps_normals_outward():
    m = T.scale([-1.0, 2.0, 1.0])
    n = T.normal_matrix(m) @ np.array([1.0, 0.0, 0.0])   # the +X face's normal
    assert n[0] < 0  # the face moved to −X; its outward normal points to −X


def test_normal_matrix_of_singular_matrix():
    # Flatten a mesh onto the XZ plane: no inverse exists, the normal matrix still does.
    m = T.scale([1.0, 0.0, 1.0])
    n = T.normal_matrix(m)
    assert np.all(np.isfinite(n))
    up = n @ np.array([0.0, 1.0, 0.0])
    np.testing.assert_allclose(up / np.linalg.norm(up), [0, 1, 0], atol=1e-7)
    side = n @ np.array([1.0, 0.0, 0.0])
    assert np.linalg.norm(side) == 0.0  # tangent-direction normals collapse, as the geometry does


def test_ts_differs_from_st_section_3_2():
    t, s = T.translate([5, 0, 0]), T.scale([5, 5, 5])
    p = np.array([1.0, 0, 0, 1])
    np.testing.assert_allclose((t @ s) @ p, [10, 0, 0, 1])
    np.testing.assert_allclose((s @ t) @ p, [30, 0, 0, 1])


def test_mirror_and_planar_shadow():
    m = T.mirror([0, 1, 0], [0, 1, 0])
    np.testing.assert_allclose(T.transform_points(m, [[2, 3, 4]]), [[2, -1, 4]], atol=1e-6)
    light = [0.0, 10.0, 0.0, 1.0]
    s = T.planar_shadow(light, [0.0, 1.0, 0.0, 0.0])  # y = 0
    p = np.array([[1.0, 5.0, 1.0]])
    # The ray from the light through p meets y = 0 at light + (p − light)·(10/5).
    np.testing.assert_allclose(T.transform_points(s, p), [[2.0, 0.0, 2.0]], atol=1e-5)


@pytest.mark.parametrize("bad", [
    lambda: T.look_at([0, 0, 0], [0, 0, 0], [0, 1, 0]),
    lambda: T.look_at([0, 0, 5], [0, 0, 0], [0, 0, 1]),
    lambda: T.perspective(1.0, 1.0, 0.0, 10.0),
    lambda: T.perspective(1.0, 1.0, 5.0, 1.0),
    lambda: T.ortho(1, 1, 0, 1, 0, 1),
    lambda: T.translate([1, 2]),
])
def test_degenerate_inputs_raise(bad):
    with pytest.raises(ParameterError):
        bad()

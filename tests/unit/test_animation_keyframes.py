"""Keyframe tracks against the interpolation formulas (and scipy for the cubic)."""

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline

from sintesis.animation.keyframes import Track, interpolate
from sintesis.errors import ParameterError

KEYS = [[0.0, 0.0], [2.0, 90.0], [5.0, 30.0]]
T = np.linspace(-1.0, 6.0, 141)


def _segments(t):
    times = np.array([k[0] for k in KEYS])
    vals = np.array([k[1] for k in KEYS])
    tc = np.clip(t, times[0], times[-1])
    i = np.clip(np.searchsorted(times, tc, side="right") - 1, 0, len(times) - 2)
    s = (tc - times[i]) / (times[i + 1] - times[i])
    return vals[i], vals[i + 1], s, i


def test_linear_matches_formula_and_numpy_interp():
    tr = Track.from_keys(KEYS, "linear")
    a, b, s, _ = _segments(T)
    np.testing.assert_allclose(tr(T), a + (b - a) * s, atol=1e-12)
    np.testing.assert_allclose(tr(T), np.interp(T, [k[0] for k in KEYS], [k[1] for k in KEYS]), atol=1e-12)


def test_step_holds_until_next_key():
    tr = Track.from_keys(KEYS, "step")
    assert tr(0.0) == 0.0 and tr(1.999) == 0.0 and tr(2.0) == 90.0 and tr(4.9) == 90.0 and tr(5.0) == 30.0
    assert tr(-3.0) == 0.0 and tr(100.0) == 30.0


def test_smooth_is_smoothstep_per_segment():
    tr = Track.from_keys(KEYS, "smooth")
    a, b, s, _ = _segments(T)
    np.testing.assert_allclose(tr(T), a + (b - a) * (3 * s ** 2 - 2 * s ** 3), atol=1e-12)
    # ease in and out: zero velocity at every key
    h = 1e-6
    for tk in (0.0 + h, 2.0, 5.0 - h):
        assert abs((tr(tk + h) - tr(tk - h)) / (2 * h)) < 1e-3


def test_cubic_is_catmull_rom_hermite_through_keys():
    tr = Track.from_keys(KEYS, "cubic")
    t = np.array([k[0] for k in KEYS])
    v = np.array([k[1] for k in KEYS])
    m = np.array([(v[1] - v[0]) / (t[1] - t[0]), (v[2] - v[0]) / (t[2] - t[0]), (v[2] - v[1]) / (t[2] - t[1])])
    ref = CubicHermiteSpline(t, v, m)
    inside = np.linspace(0, 5, 101)
    np.testing.assert_allclose(tr(inside), ref(inside), atol=1e-9)
    np.testing.assert_allclose(tr(t), v, atol=1e-12)


def test_vector_track_and_env_names():
    tr = Track.from_keys([[0, [0.0, 1.0, 2.0]], [1, [10.0, 1.0, -2.0]]], "linear", name="p")
    np.testing.assert_allclose(tr(0.25), [2.5, 1.0, 1.0])
    assert tr.env_values(0.5) == {"p.x": 5.0, "p.y": 1.0, "p.z": 0.0}
    assert Track.from_keys(KEYS, name="turn").env_values(1.0) == {"turn": 45.0}


def test_extrapolation_loop_and_pingpong():
    loop = Track.from_keys(KEYS, "linear", "loop")
    np.testing.assert_allclose(loop(np.array([6.0, 11.0, -4.0])), loop(np.array([1.0, 1.0, 1.0])))
    pp = Track.from_keys(KEYS, "linear", "pingpong")
    assert pp(6.0) == pytest.approx(pp(4.0))  # 1 s past the end = 1 s before it
    assert pp(10.0) == pytest.approx(pp(0.0))
    assert interpolate(KEYS, 7.0) == 30.0  # hold


@pytest.mark.parametrize("keys, kw, match", [
    ([[0, 1.0], [0, 2.0]], {}, "strictly increasing"),
    ([[1, 1.0], [0, 2.0]], {}, "strictly increasing"),
    ([], {}, "non-empty"),
    ([[0, 1.0, 3.0]], {}, r"\[time, value\]"),
    ([[0, "a"]], {}, "numbers"),
    ([[0, 1.0], [1, [1.0, 2.0]]], {}, "numbers"),
    ([[0, 1.0]], {"interpolation": "bezier"}, "interpolation"),
    ([[0, 1.0]], {"extrapolate": "mirror"}, "extrapolate"),
    ([[0, float("nan")]], {}, "finite"),
])
def test_bad_keys_raise_one_clear_error(keys, kw, match):
    with pytest.raises(ParameterError, match=match):
        Track.from_keys(keys, **kw)

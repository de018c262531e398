"""Normal maps from height fields (section 8.4): decoded normals equal the analytic surface normals."""

import numpy as np
import pytest

from sintesis.errors import ImageError, ParameterError
from sintesis.textures import decode_normal_map, encode_normals, noise_normal_map, normal_map_from_height


def _angle_deg(a, b):
    cos = np.clip(np.sum(a * b, axis=-1) / np.linalg.norm(a, axis=-1) / np.linalg.norm(b, axis=-1), -1, 1)
    return np.degrees(np.arccos(cos))


def test_sine_bump_matches_the_analytic_normal():
    h, w, period, amp, k = 32, 64, 32, 3.0, 1.5
    x = np.arange(w)[None, :].repeat(h, 0).astype(float)
    height = amp * np.sin(2 * np.pi * x / period)
    rgb = normal_map_from_height(height, strength=k)
    assert rgb.dtype == np.uint8 and rgb.shape == (h, w, 3)
    n = decode_normal_map(rgb)
    assert np.allclose(np.linalg.norm(n, axis=-1), 1, atol=1e-6)
    raw = rgb.astype(float) / 255 * 2 - 1                    # before renormalising: already unit to 8 bits
    assert np.abs(np.linalg.norm(raw, axis=-1) - 1).max() < 0.01
    dhdx = amp * 2 * np.pi / period * np.cos(2 * np.pi * x / period)
    analytic = np.stack([-k * dhdx, np.zeros_like(dhdx), np.ones_like(dhdx)], -1)
    assert _angle_deg(n, analytic).max() < 1.0


def test_two_dimensional_bump_and_the_up_axis():
    size = 48
    rows, cols = np.indices((size, size)).astype(float)
    y = size - 1 - rows                                     # tangent y points up, to the first row
    a = 2 * np.pi / 24
    height = np.sin(a * cols) * np.sin(a * y)
    n = normal_map_from_height(height, strength=4.0, encode=False)
    gx = a * np.cos(a * cols) * np.sin(a * y)
    gy = a * np.sin(a * cols) * np.cos(a * y)
    analytic = np.stack([-4 * gx, -4 * gy, np.ones_like(gx)], -1)
    assert _angle_deg(n, analytic).max() < 1.0


def test_slopes_tilt_normals_away_from_the_rise():
    ramp_right = np.tile(np.arange(8.0), (8, 1))
    n = normal_map_from_height(ramp_right, encode=False, wrap="clamp")
    assert (n[..., 0] < 0).all() and np.allclose(n[..., 1], 0)
    ramp_up = ramp_right.T[::-1]                            # higher towards the top row
    n = normal_map_from_height(ramp_up, encode=False, wrap="clamp")
    assert (n[..., 1] < 0).all() and np.allclose(n[..., 0], 0)
    flat = normal_map_from_height(np.zeros((4, 4)))
    assert (flat == (128, 128, 255)).all()


def test_encode_decode_round_trip():
    v = np.random.default_rng(0).normal(size=(100, 3))
    v /= np.linalg.norm(v, axis=-1, keepdims=True)
    assert _angle_deg(decode_normal_map(encode_normals(v)), v).max() < 0.7


def test_noise_normal_map_is_tileable():
    n = decode_normal_map(noise_normal_map(64, seed=3))
    interior = _angle_deg(n[:, 1:], n[:, :-1]).max()
    assert _angle_deg(n[:, :1], n[:, -1:]).max() <= 1.5 * interior + 0.5
    assert (n[..., 2] > 0).all()


def test_bad_inputs():
    for bad in (np.zeros(4), np.zeros((1, 5)), np.array([["a", "b"], ["c", "d"]]), np.full((3, 3), np.nan)):
        with pytest.raises(ImageError):
            normal_map_from_height(bad)
    with pytest.raises(ParameterError):
        normal_map_from_height(np.zeros((3, 3)), strength="much")
    with pytest.raises(ParameterError):
        normal_map_from_height(np.zeros((3, 3)), wrap="mirror")
    with pytest.raises(ImageError):
        decode_normal_map(np.zeros((2, 2, 2), np.uint8))

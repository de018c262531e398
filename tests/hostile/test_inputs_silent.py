"""Inputs that used to give silently wrong output are refused, or give the right one (issue 20)."""

from __future__ import annotations

import numpy as np
import pytest

from ._inputs import refused, repeated_prefix, scene


@pytest.fixture
def out(tmp_path):
    (tmp_path / "out").mkdir()
    return tmp_path / "out"


@pytest.mark.parametrize("key", ["far = inf", "far = nan", "near = inf", "fovy = nan",
                                 'projection = "ortho"\nfar = inf', 'projection = "ortho"\nheight = inf'])
def test_non_finite_camera_planes_are_refused(key, tmp_path, out, run_cli):
    """far = inf rendered a blank image; an infinite far plane is not supported: refused with one line."""
    path = scene(tmp_path, text=scene(tmp_path).read_text().replace("[camera]\n", f"[camera]\n{key}\n"))
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "camera", "finite"))
    assert repeated_prefix(line) is None, line  # "camera: far", not "camera: camera far"


def test_camera_api_refuses_infinite_far():
    from sintesis.errors import ParameterError
    from sintesis.scene import Camera
    with pytest.raises(ParameterError, match="far must be a finite number"):
        Camera(far=float("inf"))
    assert Camera(far=1e6).far == 1e6  # a large finite far plane is the way


@pytest.mark.parametrize("expr, at", [('"5"', "0"), ('"time * 5"', "1"), ('"-0.5"', "0"), ('"0.5 - time"', "1")])
def test_alpha_expression_out_of_range_is_refused_like_a_literal(expr, at, tmp_path, out, run_cli):
    path = scene(tmp_path, f'alpha = {expr}\nblend = "alpha"\n')
    line = refused(run_cli, out, path, "--time", at, "-o", out / "x.png", names=("scene.toml", "alpha", "0 … 1"))
    assert f"{expr.strip(chr(34))}' gives " in line and "as for a literal alpha" in line, line


def test_literal_alpha_out_of_range_is_refused_too(tmp_path, out, run_cli):
    path = scene(tmp_path, 'alpha = 5.0\nblend = "alpha"\n')
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "alpha"))
    assert "objects[0].alpha: " in line and "less than or equal to 1" in line, line  # no pydantic branch label


def test_shininess_expression_out_of_range_is_refused(tmp_path, out, run_cli):
    path = scene(tmp_path, 'material = "gold"\nanimate = { shininess = "time * 1e5" }\n')
    line = refused(run_cli, out, path, "--time", "1", "-o", out / "x.png", names=("scene.toml", "shininess"))
    assert "gives 100000; expected 0 … 10000" in line, line


def test_alpha_expression_in_range_blends(tmp_path, out, run_cli):
    """An in-range expression still draws: red at alpha 0.5 over the white background is (1, 0.5, 0.5)."""
    from sintesis.images import read_image
    path = scene(tmp_path, 'color = [1.0, 0.0, 0.0]\nalpha = "0.25 + time / 4"\nblend = "alpha"\n')
    code, _, err = run_cli("render", path, "--time", "1", "-o", out / "x.png")
    assert code == 0, err
    img = read_image(out / "x.png").astype(float) / 255.0
    expected = 0.5 * np.array([1.0, 0.0, 0.0]) + 0.5 * np.array([1.0, 1.0, 1.0])
    np.testing.assert_allclose(img[12, 16, :3], expected, atol=2 / 255)

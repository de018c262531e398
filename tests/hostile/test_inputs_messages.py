"""Errors that name the scene, the key and the frame; numpy's warnings become refused inputs (issue 20)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from ._inputs import refused, repeated_prefix, scene


@pytest.fixture
def out(tmp_path):
    (tmp_path / "out").mkdir()
    return tmp_path / "out"


def test_expression_error_at_frame_time_names_scene_key_and_frame(tmp_path, out, run_cli):
    path = scene(tmp_path, 'transform = [{ rotate_z = "1/(time - 0.5)" }]\n')
    # Frame 12 at 24 fps is t = 0.5: the expression divides by zero there, not at load (t = 0).
    line = refused(run_cli, out, path, "--frames", "0:30", "--fps", "24", "-o", out / "film.mp4",
                   names=("scene.toml", "frame 12", "time 0.5", "transform.rotate_z", "1/(time - 0.5)"))
    assert "division by zero" in line


def test_expression_error_of_a_still_names_scene_key_and_time(tmp_path, out, run_cli):
    path = scene(tmp_path, 'name = "arm"\nvisible = "1/(time - 2)"\n')
    line = refused(run_cli, out, path, "--time", "2", "-o", out / "x.png",
                   names=("scene.toml", "time 2 s", "'arm'", "visible"))
    assert line.endswith("expression '1/(time - 2)': float division by zero"), line


def test_expression_error_through_the_api(tmp_path):
    """Renderer.render says the scene file and the time too."""
    from sintesis.errors import SceneError, SintesisError
    from sintesis.render import Renderer
    from sintesis.scene import load_scene
    sc = load_scene(scene(tmp_path, 'transform = [{ translate = ["1/(time - 1)", 0, 0] }]\n'))
    r = Renderer(16, 16)
    try:
        with pytest.raises(SceneError, match=r"scene\.toml: time 1 s: object 'object1': transform\.translate"):
            r.render(sc, time=1.0)
        with pytest.raises(SintesisError, match="finite"):
            r.render(sc, time=float("inf"))
    finally:
        r.release()


HUGE = {
    "inline vertex 1e300": 'mesh = { positions = [[1e300, 0, 0], [0, 1, 0], [1, 0, 0]] }',
    "translate 1e300": 'transform = [{ translate = [1e300, 0, 0] }]',
    "scale overflowing in the product": 'transform = [{ scale = 1e30 }, { scale = 1e30 }]',
    "child × parent overflowing": 'transform = [{ scale = 1e20 }]\nchildren = [{ mesh = "cube", transform = '
                                  '[{ scale = 1e20 }], children = [{ mesh = "cube", transform = [{ scale = 1e20 }] }] }]',
}


@pytest.mark.parametrize("case", HUGE)
def test_values_beyond_float32_are_refused_without_a_warning(case, tmp_path, out, run_cli):
    text = scene(tmp_path).read_text()
    if case.startswith("inline"):
        text = text.replace('mesh = "cube"', HUGE[case])
    else:
        text += HUGE[case] + "\n"
    path = scene(tmp_path, text=text)
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "float32"))
    assert ("object1" in line or "objects[0]" in line) and repeated_prefix(line) is None, line  # named, once


def test_mesh_file_vertex_beyond_float32(tmp_path, out, run_cli):
    (tmp_path / "huge.obj").write_text("v 1e300 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\n")
    path = scene(tmp_path, text=scene(tmp_path).read_text().replace('"cube"', '"huge.obj"'))
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "huge", "float32"))
    assert "'v' coordinate" in line, line


def test_camera_path_at_infinite_time_is_refused_without_numpy_warnings(tmp_path):
    """np.mod(inf, 1) warned inside the path code: an infinite time is refused first (Scene.env)."""
    from sintesis.errors import SceneError
    from sintesis.scene import load_scene
    from ..conftest import EXAMPLES
    sc = load_scene(EXAMPLES / "scenes" / "anim_camera_path.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(SceneError, match="finite"):
            sc.camera_at(sc.env(float("inf")))
        assert np.isfinite(sc.camera_at(sc.env(1e12)).eye).all()  # large and finite is fine


def test_light_expression_error_names_the_light(tmp_path, out, run_cli):
    path = scene(tmp_path, text=scene(tmp_path).read_text() +
                 '[[lights]]\ntype = "point"\nposition = ["1/(time - 1)", 2.0, 3.0]\n')
    line = refused(run_cli, out, path, "--frames", "0:30", "-o", out / "film.mp4",
                   names=("scene.toml", "frame 24", "lights[0]", "1/(time - 1)"))
    assert line.endswith("float division by zero"), line

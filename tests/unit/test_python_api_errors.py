"""Misusing the Python API raises one-line SintesisErrors that say what form is expected (no GL needed)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import sintesis
from sintesis import Material, Node, Renderer, Scene, transforms as T
from sintesis.errors import ParameterError, SceneError, SintesisError

ROOT = Path(__file__).resolve().parents[2]
CRANE = ROOT / "examples" / "scenes" / "crane.toml"


def one_line(exc: pytest.ExceptionInfo) -> str:
    msg = str(exc.value)
    assert msg and "\n" not in msg
    return msg


@pytest.mark.parametrize("size", [(math.nan, 32), (None, None), (math.inf, 32), (32, -1), (0, 0), (2.5, 3),
                                  ("64", 64), (True, 4)])
def test_renderer_sizes_are_checked_before_any_gl(size):
    with pytest.raises(ParameterError) as info:
        Renderer(*size)
    assert "positive whole numbers" in one_line(info)


def test_renderer_samples_are_checked():
    with pytest.raises(ParameterError, match="samples"):
        Renderer(8, 8, samples=-1)


def test_node_takes_the_scene_file_transform_form():
    a = Node(transform=[{"translate": [1, 0, 0]}, {"rotate_y": 90}])
    b = Node(transform=[("translate", [1, 0, 0]), ("rotate_y", 90)])
    expected = T.translate(1, 0, 0) @ T.rotate_y(np.pi / 2)  # degrees in nodes, radians in transforms
    assert np.allclose(a.local_matrix(), expected, atol=1e-6) and np.allclose(b.local_matrix(), expected, atol=1e-6)
    assert np.allclose(Node(transform=[("translate", 1, 2, 3)]).local_matrix(), T.translate([1, 2, 3]))
    assert np.allclose(Node(transform=np.eye(4).tolist()).local_matrix(), np.eye(4))


@pytest.mark.parametrize("transform,words", [
    ([{"tranlate": [1, 0, 0]}], "unknown transform 'tranlate'"),
    ([{"translate": [1, 0]}], "translate: expected [x, y, z]"),
    ([{"translate": [1, 0, 0], "scale": 2}], "one operation"),
    ("translate", "expected a 4×4 matrix, or a list of operations"),
    ([42], "expected an operation"),
    ([{"rotate": [30, 0, "up", 0, 1]}], "rotate: expected [degrees, x, y, z]"),
])
def test_node_transform_mistakes_name_the_expected_form(transform, words):
    with pytest.raises(ParameterError) as info:
        Node("arm", transform=transform)
    msg = one_line(info)
    assert words in msg and msg.startswith("arm: transform")


def test_material_colour_names():
    assert Material(color="red").color == (1.0, 0.0, 0.0)
    assert Material(color="#ff8000").kd == (1.0, 128 / 255, 0.0)
    assert Material(kd="navy").kd == (0.0, 0.0, 128 / 255)
    with pytest.raises(ParameterError) as info:
        Material(color="redd")
    assert "unknown colour name 'redd'" in one_line(info)
    with pytest.raises(ParameterError) as info:
        Material(color=(1, 0))
    assert "3 numbers" in one_line(info)


def test_material_defaults_are_a_material_tables_and_with_follows_color():
    m = Material()
    assert m.lit and m.shading == "phong" and m.color != (1.0, 1.0, 1.0)  # not the white background
    assert Material(kd=(1, 0, 0)).shading == "phong"
    red = m.with_(color=(1, 0, 0))
    assert red.kd == (1.0, 0.0, 0.0) and red.ka == (0.2, 0.0, 0.0)
    with pytest.raises(ParameterError, match="unknown field 'colour'"):
        m.with_(colour=(1, 0, 0))
    with pytest.raises(ParameterError, match="alpha"):
        Material(alpha="0.5")


def test_scene_arguments_are_checked():
    with pytest.raises(SceneError, match="Node objects"):
        Scene(nodes=[sintesis.make_primitive("cube")])
    with pytest.raises(SceneError, match="size"):
        Scene(size=(0, 10))
    with pytest.raises(SceneError, match="Node objects"):
        Scene().add("cube")
    assert Scene().fit is True and Scene(camera=sintesis.Camera()).fit is False


def test_translate_and_scale_take_separate_numbers():
    assert np.array_equal(T.translate(1, 2, 3), T.translate([1, 2, 3]))
    assert np.array_equal(T.scale(2, 2, 2), T.scale([2, 2, 2])) and np.array_equal(T.scale(2), T.scale(2, 2, 2))
    with pytest.raises(ParameterError, match="3 numbers"):
        T.translate(1, 2)


def test_load_scene_overrides_forms():
    assert sintesis.load_scene(CRANE, overrides="crane.turn=30").params["crane.turn"].value == 30
    assert sintesis.load_scene(CRANE, overrides={"crane.turn": 40}).params["crane.turn"].value == 40
    with pytest.raises(SceneError) as info:
        sintesis.load_scene(CRANE, overrides=["crane.turn"])
    assert "KEY=VALUE" in one_line(info)
    with pytest.raises(SceneError):
        sintesis.load_scene(CRANE, overrides=3)


def test_scene_frames_and_walk():
    sc = Scene(nodes=[Node("crane", children=[Node("arm", children=[Node("hook")])])])
    assert [p for p, _ in sc.walk()] == ["crane", "crane/arm", "crane/arm/hook"]
    assert sc.find("crane/arm").name == "arm" and sc.find("hook").name == "hook"
    assert sc.frames("0:4:2", fps=10) == [(0, 0.0), (2, 0.2)]
    assert len(sc.frames()) == 24  # one second at the default 24 fps
    with pytest.raises(ParameterError):
        sc.frames(0)
    with pytest.raises(SceneError, match="finite number"):
        Scene(params={"a": sintesis.scene.Param(1.0)}).set_param("a", math.nan)


def test_every_python_api_error_here_is_a_sintesis_error():
    assert issubclass(ParameterError, SintesisError) and issubclass(SceneError, SintesisError)


@pytest.mark.parametrize("make,words", [
    (lambda: sintesis.Camera(fov=30), "unknown argument 'fov' (did you mean 'fovy'?)"),
    (lambda: Material(colour=(1, 0, 0)), "unknown argument 'colour' (did you mean 'color'?)"),
    (lambda: Node(mesh_=1), "unknown argument 'mesh_' (did you mean 'mesh'?)"),
    (lambda: sintesis.Camera().with_(fov=3), "did you mean 'fovy'?"),
    (lambda: Node(*range(12)), "12 positional arguments"),
    (lambda: sintesis.Camera(eye="abc"), "camera: eye: expected 3 finite numbers"),
    (lambda: sintesis.Camera(fovy=None), "camera: fovy: expected a finite number"),
    (lambda: Node("a", children=[1]), "a: children: expected Node objects"),
    (lambda: Scene(lights=[1]), "Scene lights: expected Light objects"),
    (lambda: Scene(background="nope"), "unknown colour name 'nope'"),
    (lambda: sintesis.load_scene(None), "expected the path of a scene file"),
])
def test_argument_mistakes_are_one_line_with_a_suggestion(make, words):
    with pytest.raises(SintesisError) as info:
        make()
    assert words in one_line(info)


def test_scene_background_takes_colour_names():
    assert Scene(background="black").background == (0.0, 0.0, 0.0)

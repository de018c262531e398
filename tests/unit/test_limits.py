"""Limits protect the machine: checked before allocating, one line, raisable by environment variable."""

import pytest

from sintesis.errors import MeshError, ParameterError, SceneError
from sintesis.geometry import make_primitive
from sintesis.limits import DEFAULTS, limit
from sintesis.scene import build_scene


def test_limits_default_and_override(monkeypatch):
    assert limit("OBJECTS") == DEFAULTS["OBJECTS"]
    monkeypatch.setenv("SINTESIS_MAX_OBJECTS", "5")
    assert limit("OBJECTS") == 5
    monkeypatch.setenv("SINTESIS_MAX_OBJECTS", "nonsense")
    assert limit("OBJECTS") == DEFAULTS["OBJECTS"]


def test_primitive_size_is_checked_before_allocating():
    with pytest.raises(MeshError, match="over the limit"):
        make_primitive("sphere", segments=4096, rings=4096)


def test_object_count_and_depth(monkeypatch):
    monkeypatch.setenv("SINTESIS_MAX_OBJECTS", "3")
    with pytest.raises(SceneError, match="more than 3 objects"):
        build_scene({"objects": [{"mesh": "cube"}] * 4})
    monkeypatch.setenv("SINTESIS_MAX_OBJECTS", "100")
    monkeypatch.setenv("SINTESIS_MAX_DEPTH", "4")
    node = {"mesh": "cube"}
    for _ in range(6):
        node = {"children": [node]}
    with pytest.raises(SceneError, match="nested deeper than 4"):
        build_scene({"objects": [node]})


def test_render_size_is_checked_before_allocating(ctx, monkeypatch):
    from sintesis.gl.target import RenderTarget
    monkeypatch.setenv("SINTESIS_MAX_RENDER_PIXELS", str(100 * 100))
    with pytest.raises(ParameterError, match="SINTESIS_MAX_RENDER_PIXELS"):
        RenderTarget(ctx, 101, 100)


def test_scene_file_size(tmp_path, monkeypatch):
    from sintesis.scene import load_scene
    p = tmp_path / "s.toml"
    p.write_text("# " + "x" * 200 + "\n")
    monkeypatch.setenv("SINTESIS_MAX_SCENE_BYTES", "100")
    with pytest.raises(SceneError, match="larger than 100 bytes"):
        load_scene(p)


def test_huge_exponent_in_an_expression_is_refused():
    with pytest.raises(SceneError, match="too large"):
        build_scene({"objects": [{"mesh": "cube", "transform": [{"scale": "9 ** 9 ** 9"}]}]})

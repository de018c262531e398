"""Scene files: validation messages, parameters, overrides, expressions, path confinement."""

import numpy as np
import pytest

from sintesis.errors import SceneError
from sintesis.scene import build_scene, load_scene
from sintesis.scene.expressions import evaluate

from ..conftest import EXAMPLES

ISSUE_EXAMPLE = '''
[render]
size = [800, 600]
background = [1.0, 1.0, 1.0]
[camera]
projection = "perspective"
eye = [4.0, 3.0, 5.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fovy = 45.0
near = 0.1
far = 100.0
[[objects]]
name = "box"
mesh = "cube"
color = [1.0, 0.0, 0.0]
transform = [ { translate = [0.0, 0.5, 0.0] }, { rotate = [45.0, 0.0, 1.0, 0.0] }, { scale = [1.0, 2.0, 1.0] } ]
children = []
'''


def write(tmp_path, text, name="scene.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_the_documented_example_is_accepted_and_multiplies_left_to_right(tmp_path):
    from sintesis import transforms as T
    sc = load_scene(write(tmp_path, ISSUE_EXAMPLE))
    (item,) = sc.collect()
    expected = T.translate([0, 0.5, 0]) @ T.rotate(np.radians(45), [0, 1, 0]) @ T.scale([1, 2, 1])
    np.testing.assert_allclose(item.model, expected, atol=1e-6)
    assert item.name == "box" and sc.size == (800, 600)


def test_hierarchy_composes_parent_then_child():
    sc = build_scene({"objects": [{"name": "a", "transform": [{"translate": [1, 0, 0]}],
                                   "children": [{"name": "b", "mesh": "cube", "transform": [{"scale": 2}]}]}]})
    (item,) = sc.collect()
    assert item.name == "a/b"
    np.testing.assert_allclose(item.model @ [1, 1, 1, 1], [3, 2, 2, 1])


def test_crane_parameters_and_overrides():
    path = EXAMPLES / "scenes" / "crane.toml"
    sc = load_scene(path, ["crane.turn=90", "crane.hoist=2"])
    assert sc.params["crane.turn"].value == 90 and sc.params["crane.hoist"].keys == ("w", "s")
    items = {it.name.split("/")[-1]: it for it in sc.collect()}
    # Turned 90° about Y, the jib (along +X before turning) now points along −Z.
    jib_centre = items["jib"].model @ [0, 0, 0, 1]
    np.testing.assert_allclose(jib_centre[[0, 2]], [0, -5.5], atol=1e-5)
    # The load hangs hoist + 0.5 below the hook.
    load = items["load"].model @ [0, 0, 0, 1]
    np.testing.assert_allclose(load[1], 10.5 - 0.3 - 2 - 0.5, atol=1e-5)
    moved = sc.collect(overrides={"crane.trolley": 9.0})
    load2 = {it.name.split("/")[-1]: it for it in moved}["load"].model @ [0, 0, 0, 1]
    np.testing.assert_allclose(np.hypot(load2[0], load2[2]), 9.0, atol=1e-5)


def test_set_a_document_key(tmp_path):
    sc = load_scene(write(tmp_path, ISSUE_EXAMPLE), ["camera.fovy=30", "render.size=[64, 32]"])
    assert sc.camera.fovy == 30 and sc.size == (64, 32)


def test_time_in_expressions():
    sc = build_scene({"objects": [{"mesh": "cube", "transform": [{"translate": ["time * 2", 0, 0]}]}]})
    np.testing.assert_allclose(sc.collect(1.5)[0].model[0, 3], 3.0)


@pytest.mark.parametrize("expr,value", [("1 + 2 * 3", 7), ("sin(pi / 2)", 1), ("-2 ** 2", -4),
                                        ("clamp(5, 0, 1)", 1), ("1 if 2 > 1 else 3", 1)])
def test_expressions(expr, value):
    assert evaluate(expr, {}) == pytest.approx(value)


@pytest.mark.parametrize("expr", ["__import__('os')", "open('x')", "[1, 2]", "x.y()", "'a'", "lambda: 1",
                                  "(1).real", "9 ** 9999", "1 / 0", "unknown + 1"])
def test_expressions_refuse_anything_else(expr):
    with pytest.raises(SceneError):
        evaluate(expr, {})


BAD = [
    ("[render]\nsize = [800]\n", "render.size"),
    ("[render]\nsize = 'big'\n", "render.size"),
    ("[camera]\nfovy = 'wide'\n", "camera.fovy"),
    ("[camra]\n", "camra: unknown key"),
    ("[[objects]]\nmesh = 'cube'\ncolour = [1, 0, 0]\n", "objects[0].colour: unknown key"),
    ("[[objects]]\nmesh = 'cube'\ncolor = [1, 0]\n", "objects[0].color"),
    ("[[objects]]\nmesh = 'dodecahedron'\n", "unknown primitive 'dodecahedron'"),
    ("[[objects]]\nmesh = 'missing.obj'\n", "no such mesh file"),
    ("[[objects]]\nmesh = 'cube'\ntransform = [ { spin = 3 } ]\n", "unknown operation 'spin'"),
    ("[[objects]]\nmesh = 'cube'\ntransform = [ { translate = [1, 2] } ]\n", "translate: expected [x, y, z]"),
    ("[[objects]]\nmesh = 'cube'\ntransform = [ { rotate_y = 'turn' } ]\n", "unknown name 'turn'"),
    ("[camera]\neye = [0, 0, 0]\ntarget = [0, 0, 0]\n", "eye and target are the same point"),
    ("[camera]\neye = [0, 5, 0]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\n", "up is parallel"),
    ("[camera]\nnear = 0.0\n", "near must be > 0"),
    ("[camera]\nnear = 10.0\nfar = 5.0\n", "near must be < far"),
    ("[[objects]]\nmesh = 'cube'\nmaterial = 'unobtainium'\n", "unknown material 'unobtainium'"),
    ("this is = not toml [", "not valid TOML"),
    ("[[lights]]\ntype = 'point'\nattenuation = [1.0, -0.5, 0.0]\n", "lights[0].attenuation"),
    ("[[lights]]\ntype = 'spot'\ncutoff = 95.0\n", "lights[0].cutoff: cutoff must be in [0, 90]"),
    ("[[lights]]\ntype = 'laser'\n", "lights[0].type"),
    ("[[objects]]\nmesh = 'quad'\ntexture = { file = 'img.rgb', width = 4, height = 4 }\n", "raw .rgb has 10 bytes"),
    ("[[objects]]\nmesh = 'quad'\ntexture = { file = 'img.rgb', wrap = 'spiral' }\n", "objects[0].texture.wrap"),
]


@pytest.mark.parametrize("text,message", BAD)
def test_bad_scene_files_give_one_clear_line(tmp_path, text, message):
    (tmp_path / "img.rgb").write_bytes(b"0123456789")
    p = write(tmp_path, text)
    with pytest.raises(SceneError) as info:
        load_scene(p)
    msg = str(info.value)
    assert message in msg and str(p) in msg and "\n" not in msg


def test_missing_scene_file(tmp_path):
    with pytest.raises(SceneError, match="no such scene file"):
        load_scene(tmp_path / "nope.toml")


def test_files_outside_the_scene_folder_are_refused(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "cube.obj").write_text((EXAMPLES / "scenes" / "meshes" / "cube.obj").read_text())
    p = write(tmp_path / "sub", "[[objects]]\nmesh = '../cube.obj'\n")
    with pytest.raises(SceneError, match="outside the scene's folder"):
        load_scene(p)
    assert load_scene(p, allow_outside=True).collect()[0].mesh.vertex_count == 8


def test_unknown_override(tmp_path):
    with pytest.raises(SceneError, match="no parameter 'turn'"):
        load_scene(write(tmp_path, ISSUE_EXAMPLE), ["turn=3"])

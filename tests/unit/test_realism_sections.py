"""Scene-file keys of chapters 7–8: parsed into plain data, files read at load, bad values one line."""

import numpy as np
import pytest

from sintesis.errors import SceneError
from sintesis.images import write_image
from sintesis.scene.sections import realism as S
from sintesis.scene import build_scene, load_scene
from sintesis.textures import CubeMap, Texture2D, labelled_cubemap


@pytest.fixture
def folder(tmp_path):
    cube = labelled_cubemap(16)
    (tmp_path / "sky").mkdir()
    for f, name in zip(cube.faces, ("right", "left", "top", "bottom", "front", "back")):
        write_image(tmp_path / "sky" / f"{name}.png", f)
    write_image(tmp_path / "height.png", np.linspace(0, 255, 64 * 64).reshape(64, 64).astype(np.uint8))
    return tmp_path


SCENE = """
[render]
transparency = "weighted"
[[lights]]
type = "point"
position = [0, 4, 0]
[skybox]
map = "sky"
[shadows]
method = "planar"
receiver = "floor"
alpha = 0.3
[[mirrors]]
object = "wall"
alpha = 0.1
[[objects]]
name = "floor"
mesh = "plane"
[[objects]]
name = "wall"
mesh = "quad"
[[objects]]
name = "ball"
mesh = "sphere"
environment = true
bump = { kind = "normal_map", repeat = [4, 2] }
[[objects]]
name = "block"
mesh = "cube"
solid_texture = { kind = "marble" }
lattice = { repeat = [6, 6], size = [0.2, 0.25] }
[[objects]]
name = "ground"
mesh = { primitive = "plane", divisions = 16 }
displacement = { map = "height.png", amount = 0.3 }
"""


def test_every_key_becomes_plain_data_with_its_files_read(folder):
    (folder / "scene.toml").write_text(SCENE)
    sc = load_scene(folder / "scene.toml")
    ex = sc.extras
    assert sc.transparency == "weighted" and "transparency" not in ex
    assert isinstance(ex["skybox"], S.Skybox) and isinstance(ex["skybox"].cube, CubeMap)
    assert ex["shadows"] == S.Shadows(method="planar", receiver="floor", alpha=0.3)
    assert ex["mirrors"] == [S.Mirror("wall", alpha=0.1)]
    nodes = {n.name: n for n in sc.nodes}
    ball = nodes["ball"].material.features
    assert ball["environment"] == S.Environment(None, "world", 1.0)          # true: the skybox's map
    assert isinstance(ball["bump"].texture, Texture2D) and ball["bump"].repeat == (4.0, 2.0)
    assert nodes["ball"].mesh.has("tangent")                                  # added for bump mapping
    block = nodes["block"].material.features
    assert block["solid_texture"] == S.SolidTexture("marble", 0.35, 2.5)     # the kind's S1, S2
    assert block["lattice"] == S.Lattice((6.0, 6.0), (0.2, 0.25))
    disp = nodes["ground"].material.features["displacement"]
    assert disp.amount == 0.3 and disp.texture.image.shape[:2] == (64, 64)
    assert not nodes["block"].mesh.has("tangent")


def test_python_scenes_may_give_the_same_tables_as_dicts():
    assert S.lattice({"repeat": [2, 3]}) == S.Lattice((2.0, 3.0), (0.3, 0.3))
    assert S.solid_texture({"kind": "wood", "s1": 2}).s2 == 1.0
    assert S.shadows({"method": "map", "size": 256}).size == 256
    env = S.environment(labelled_cubemap(16))
    assert env.cube is not None and env.space == "world"
    with pytest.raises(SceneError, match="lattice.size"):
        S.lattice({"size": [0.1]})


@pytest.mark.parametrize("raw, message", [
    ({"mirrors": [{"object": "floor", "colour": 1}]}, "mirrors[0].colour: unknown key"),
    ({"shadows": {"method": "planes"}}, "shadows.method"),
    ({"shadows": {"receiver": "floor", "plane": [0, 0, 0, 1]}}, "plane needs 4 numbers"),
    ({"objects": [{"mesh": "plane", "bump": {"kind": "noise", "map": "x.png"}}]}, "bump.map: only kind"),
    ({"objects": [{"mesh": "plane", "displacement": {"amount": "lots"}}]}, "displacement.amount"),
    ({"objects": [{"mesh": "sphere", "environment": True}]}, "needs a [skybox]"),
    ({"objects": [{"name": "floor", "mesh": "plane"}], "shadows": {"receiver": "floor"}}, "no light"),
])
def test_bad_values_are_one_line(raw, message):
    with pytest.raises(SceneError) as e:
        build_scene(raw)
    assert message in str(e.value) and "\n" not in str(e.value)


def test_environment_false_means_none():
    sc = build_scene({"objects": [{"mesh": "sphere", "environment": False}]})
    assert "environment" not in sc.nodes[0].material.features


def test_a_planar_shadow_with_an_explicit_plane_accepts_a_curved_receiver():
    sc = build_scene({"lights": [{"type": "point", "position": [0, 3, 0]}],
                      "objects": [{"name": "ground", "mesh": "sphere"}, {"name": "ball", "mesh": "cube"}],
                      "shadows": {"receiver": "ground", "plane": [0, 1, 0, -1]}})
    assert sc.extras["shadows"].plane == (0.0, 1.0, 0.0, -1.0)

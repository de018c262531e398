"""Bad input to the chapter 7–8 techniques: one clear line on stderr and exit status 2."""

import numpy as np
import pytest

from sintesis.images import write_image

FACES = ("posx", "negx", "posy", "negy", "posz", "negz")


def cube_folder(folder, sizes=None, skip=()):
    folder.mkdir()
    for i, name in enumerate(FACES):
        if name in skip:
            continue
        w, h = (sizes or {}).get(name, (16, 16))
        write_image(folder / f"{name}.png", np.full((h, w, 3), 40 * i, np.uint8))


def scene_file(tmp_path, text):
    path = tmp_path / "scene.toml"
    path.write_text('[render]\nsize = [16, 16]\n[[lights]]\ntype = "point"\nposition = [0, 3, 0]\n' + text)
    return path


def expect_one_line_error(run_cli, path, tmp_path, *contains):
    code, out, err = run_cli("render", path, "-o", tmp_path / "out.png")
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for c in contains:
        assert c in lines[0], lines[0]
    assert not (tmp_path / "out.png").exists()
    return lines[0]


def test_a_cube_map_with_a_missing_face(run_cli, tmp_path):
    cube_folder(tmp_path / "sky", skip=("negy",))
    path = scene_file(tmp_path, '[skybox]\nmap = "sky"\n')
    line = expect_one_line_error(run_cli, path, tmp_path, "scene.toml", "skybox.map", "-Y is missing")
    assert "negy" in line


def test_an_environment_cube_map_with_faces_of_unequal_size(run_cli, tmp_path):
    cube_folder(tmp_path / "env", sizes={"posz": (32, 32)})
    path = scene_file(tmp_path, '[[objects]]\nmesh = "sphere"\nenvironment = "env"\n')
    expect_one_line_error(run_cli, path, tmp_path, "objects[0]", "environment.map", "differ in size")


def test_a_cube_map_face_that_is_not_square(run_cli, tmp_path):
    cube_folder(tmp_path / "env", sizes={"posx": (16, 12)})
    path = scene_file(tmp_path, '[[objects]]\nmesh = "sphere"\nenvironment = { map = "env" }\n')
    expect_one_line_error(run_cli, path, tmp_path, "must be square")


def test_a_mirror_that_is_not_planar(run_cli, tmp_path):
    path = scene_file(tmp_path, '[[objects]]\nname = "ball"\nmesh = "sphere"\n[[mirrors]]\nobject = "ball"\n')
    expect_one_line_error(run_cli, path, tmp_path, "mirror 'ball' is not planar")


def test_a_mirror_naming_no_object(run_cli, tmp_path):
    path = scene_file(tmp_path, '[[objects]]\nname = "floor"\nmesh = "plane"\n[[mirrors]]\nobject = "flor"\n')
    expect_one_line_error(run_cli, path, tmp_path, "mirrors[0].object", "no object named 'flor'", "floor")


def test_a_3d_texture_larger_than_the_gl_allows(run_cli, tmp_path, ctx):
    limit = ctx.info["GL_MAX_3D_TEXTURE_SIZE"]
    path = scene_file(tmp_path, f'[[objects]]\nname = "block"\nmesh = "cube"\n'
                                f'solid_texture = {{ kind = "marble", size = {limit + 1} }}\n')
    expect_one_line_error(run_cli, path, tmp_path, "block", "solid_texture.size", "GL_MAX_3D_TEXTURE_SIZE")


def test_a_3d_texture_over_the_toolkit_limit(run_cli, tmp_path, monkeypatch):
    monkeypatch.setenv("SINTESIS_MAX_TEXTURE3D_SIZE", "16")
    path = scene_file(tmp_path, '[[objects]]\nname = "block"\nmesh = "cube"\n'
                                'solid_texture = { kind = "wood", size = 32 }\n')
    expect_one_line_error(run_cli, path, tmp_path, "solid_texture.size", "SINTESIS_MAX_TEXTURE3D_SIZE")


def test_a_missing_normal_map(run_cli, tmp_path):
    path = scene_file(tmp_path, '[[objects]]\nmesh = "sphere"\nbump = { kind = "normal_map", map = "bumps.png" }\n')
    expect_one_line_error(run_cli, path, tmp_path, "objects[0]", "bump.map", "bumps.png")


@pytest.mark.parametrize("text, contains", [
    ('[shadows]\nmethod = "planar"\n', "needs receiver"),
    ('[[objects]]\nname = "floor"\nmesh = "plane"\n[shadows]\nreceiver = "floor"\nlight = 3\n', "light 3"),
    ('[[objects]]\nmesh = "plane"\nlattice = { repeat = [8] }\n', "repeat"),
    ('[[objects]]\nmesh = "plane"\nsolid_texture = { kind = "granite" }\n', "granite"),
    ('[render]\n', "render"),  # a second [render] table is a TOML error, still one line
])
def test_bad_section_values(run_cli, tmp_path, text, contains):
    path = scene_file(tmp_path, text)
    expect_one_line_error(run_cli, path, tmp_path, contains)

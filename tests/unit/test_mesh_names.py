"""Built-in mesh names (the primitives and the teapot) work wherever a mesh is named (issue 17)."""

import subprocess
import sys

import pytest

from sintesis.geometry.primitives import PRIMITIVES, _load_plugins, is_primitive

_load_plugins()
NAMES = sorted(PRIMITIVES)


def test_mesh_info_teapot_in_a_fresh_process(tmp_path):
    """The teapot registers itself when first asked for: a new process has not loaded it yet."""
    r = subprocess.run([sys.executable, "-m", "sintesis.cli", "mesh", "info", "teapot"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0].split() == ["file", "teapot"] and r.stderr == ""


def test_the_teapot_is_a_built_in_name():
    assert "teapot" in NAMES
    assert is_primitive("teapot") and is_primitive("cube")
    assert not is_primitive("teapotz") and not is_primitive(None)


@pytest.mark.parametrize("name", NAMES)
def test_mesh_info_takes_every_built_in_name(run_cli, tmp_path, monkeypatch, name):
    monkeypatch.chdir(tmp_path)  # nothing here by that name: the name itself is meant
    code, out, err = run_cli("mesh", "info", name)
    assert code == 0, err
    assert out.splitlines()[0].split() == ["file", name]
    assert int(out.split("triangles")[1].split()[0]) >= 0


def test_mesh_info_teapot_is_the_scene_files_teapot(run_cli, tmp_path, monkeypatch):
    from sintesis.scene import load_scene
    scene = tmp_path / "s.toml"
    scene.write_text('[[objects]]\nmesh = "teapot"\n')
    meshes = [n.mesh for _, n in load_scene(scene).walk() if n.mesh is not None]
    assert len(meshes) == 1
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli("mesh", "info", "teapot")
    assert code == 0, err
    assert f"triangles       {meshes[0].triangle_count}" in out


@pytest.mark.parametrize("arg, message", [("teapotz", "unknown primitive 'teapotz'"),
                                          ("missing.obj", "no such mesh file")])
def test_a_bad_mesh_name_is_one_line_and_exit_2(run_cli, tmp_path, monkeypatch, arg, message):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli("mesh", "info", arg)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and message in err, err
    if arg == "teapotz":
        assert "teapot" in err.split("expected one of")[1]  # the names it could have been

"""File references a scene makes that the operating system chokes on: each one line, exit 2 (issue 20)."""

from __future__ import annotations

import os

import pytest

from ._inputs import refused, scene


@pytest.fixture
def out(tmp_path):
    (tmp_path / "out").mkdir()
    return tmp_path / "out"


def _loop(folder):
    os.symlink("loop.obj", folder / "loop.obj")  # a link to itself
    return scene(folder).read_text().replace('mesh = "cube"', 'mesh = "loop.obj"')


def _base_loop(folder):
    os.symlink("b.toml", folder / "a.toml")  # a → b → a
    os.symlink("a.toml", folder / "b.toml")
    return 'base = "a.toml"\n'


def _nul(folder):
    return scene(folder).read_text().replace('mesh = "cube"', 'mesh = "cube\\u0000.obj"')


def _long_name(folder):
    return scene(folder).read_text().replace('mesh = "cube"', f'mesh = "{"m" * 300}.obj"')


def _long_path(folder):
    return scene(folder).read_text().replace('mesh = "cube"', f'mesh = "{"d/" * 2100}m.obj"')


def _texture_loop(folder):
    os.symlink("t.png", folder / "t.png")
    return scene(folder).read_text() + 'texture = "t.png"\n'


def _base_nul(folder):
    return 'base = "a\\u0000.toml"\n'


CASES = {"mesh symlink loop": (_loop, "loop.obj"), "base a→b→a": (_base_loop, "base"),
         "NUL byte": (_nul, "NUL"), "file name over 255 bytes": (_long_name, "longer than 255"),
         "path over PATH_MAX": (_long_path, "longer than"), "texture link loop": (_texture_loop, "t.png"),
         "NUL byte in base": (_base_nul, "base")}


@pytest.mark.parametrize("case", CASES)
def test_bad_file_references_are_one_line(case, tmp_path, out, run_cli):
    make, expected = CASES[case]
    path = scene(tmp_path, text=make(tmp_path))
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", expected))
    assert "Error" not in line.split("error:", 1)[1]  # no Python exception name in the message

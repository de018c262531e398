"""Malformed command-line values: each one line naming the option or key, exit 2 (issue 20)."""

from __future__ import annotations

import pytest

from ._inputs import refused, repeated_prefix, scene

PROJECTION = 'projection = "perspective"\n'
CASES = {  # arguments after the scene file → what the line must name
    "--set into a string": (["--set", "camera.projection.x.y=1"], ("scene.toml", "camera.projection")),
    "--set into a number": (["--set", "camera.fovy.x=1"], ("scene.toml", "camera.fovy")),
    "--set into a list element": (["--set", "camera.eye.0.x=1"], ("scene.toml", "camera.eye.0")),
    "--set with no '='": (["--set", "camera.fovy"], ("--set",)),
    "--frames past the platform integer": (["--frames", "0:99999999999999999999"], ("frame range",)),
    "--frames of 5000 digits": (["--frames", "0:" + "9" * 5000], ("frame range",)),
    "--frames negative": (["--frames=-5:3"], ("frame range",)),
    "--frames empty": (["--frames", "3:3"], ("frame range",)),
    "--scheduler not a port": (["--frames", "0:2", "--scheduler", "tcp://host:notaport"], ("--scheduler",)),
    "--scheduler colons": (["--frames", "0:2", "--scheduler", "::::"], ("--scheduler",)),
    "--scheduler port 0": (["--frames", "0:2", "--scheduler", "tcp://host:0"], ("--scheduler",)),
    "--scheduler port over 65535": (["--frames", "0:2", "--scheduler", "host:70000"], ("--scheduler",)),
    "--time inf": (["--time", "inf"], ("--time",)),
    "--time nan": (["--time", "nan"], ("--time",)),
    "--size 0x0": (["--size", "0x0"], ("--size",)),
    "--size of 5000 digits": (["--size", "9" * 5000 + "x1"], ("--size",)),
    "--fps inf": (["--frames", "0:2", "--fps", "inf"], ("fps",)),
    "--set key with a NEL line break": (["--set", "0\x850=1"], ("--set", "\\x85")),
    "--set key with a line separator": (["--set", "a\u2028b=1"], ("--set", "\\u2028")),
}


@pytest.fixture
def out(tmp_path):
    (tmp_path / "out").mkdir()
    return tmp_path / "out"


@pytest.mark.parametrize("case", CASES)
def test_malformed_arguments_are_one_line(case, tmp_path, out, run_cli):
    args, names = CASES[case]
    path = scene(tmp_path, text=scene(tmp_path).read_text().replace("[camera]\n", "[camera]\n" + PROJECTION))
    target = out / ("f_%04d.png" if any(a.startswith("--frames") for a in args) else "x.png")
    line = refused(run_cli, out, path, *args, "-o", target, names=names)
    assert repeated_prefix(line) is None, line

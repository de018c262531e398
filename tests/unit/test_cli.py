"""The command line: bad input gives one line on stderr, exit status 2, and no output file."""

import numpy as np
import pytest

from sintesis.images import read_image

from ..conftest import EXAMPLES


def test_render_writes_the_image(run_cli, tmp_path):
    out = tmp_path / "cube.png"
    code, stdout, _ = run_cli("render", EXAMPLES / "scenes" / "red_cube.toml", "-o", out, "--size", "40x30")
    assert code == 0 and out.is_file()
    img = read_image(out)
    assert img.shape == (30, 40, 4)
    np.testing.assert_array_equal(img[15, 20, :3], [255, 0, 0])


def test_render_set_changes_the_picture(run_cli, tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    scene = EXAMPLES / "scenes" / "crane.toml"
    assert run_cli("render", scene, "-o", a, "--size", "80x60")[0] == 0
    assert run_cli("render", scene, "-o", b, "--size", "80x60", "--set", "crane.turn=120")[0] == 0
    assert not np.array_equal(read_image(a), read_image(b))


@pytest.mark.parametrize("make,args,message", [
    (None, ["render", "{d}/missing.toml"], "no such scene file"),
    ("[camera]\nnear = -1.0\n", ["render", "{s}"], "near must be > 0"),
    ("[[objects]]\nmesh = 'teapotz'\n", ["render", "{s}"], "unknown primitive"),
    ("[[objects]]\nmesh = 'cube'\nfoo = 1\n", ["render", "{s}"], "objects[0].foo: unknown key"),
    ("[[objects]]\nmesh = 'cube'\n", ["render", "{s}", "--size", "0x10"], "each side must be 1..16384"),
    ("[[objects]]\nmesh = 'cube'\n", ["render", "{s}", "--set", "nothing=1"], "no parameter"),
    ("[[objects]]\nmesh = 'cube'\n", ["render", "{s}", "-o", "{d}/x.unknownext"], "unknown image format"),
])
def test_bad_input_one_line_exit_2_nothing_written(run_cli, tmp_path, make, args, message):
    scene = tmp_path / "s.toml"
    if make:
        scene.write_text(make)
    argv = [a.format(d=tmp_path, s=scene) for a in args]
    if "-o" not in argv:
        argv += ["-o", str(tmp_path / "out.png")]
    code, out, err = run_cli(*argv)
    assert code == 2
    assert message in err and err.count("\n") == 1 and "Traceback" not in err
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != "s.toml"]
    assert leftovers == []


def test_info_reports_the_context(run_cli):
    code, out, _ = run_cli("info")
    assert code == 0
    for key in ("renderer", "gl_version", "max_texture_size", "max_samples", "samples_obtained", "backend"):
        assert key in out

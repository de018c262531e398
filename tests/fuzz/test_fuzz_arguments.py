"""Fuzzing the command line's arguments (``--set``, ``--frames``, ``--size``, ``--time``, output paths) and
the nesting depth of scene files.

Whatever the arguments, ``sintesis render`` must exit 0 with its one summary line, or exit 2 with one
error line and nothing written; no exception may escape ``main``. The normal suite runs a fixed-seed
sample; ``make fuzz`` the campaign (SINTESIS_FUZZ_EXAMPLES per test).
"""

from __future__ import annotations

import itertools
import warnings

import pytest
from hypothesis import given, strategies as st

from sintesis.errors import SintesisError

from .test_fuzz_loaders import CAMPAIGN, _settings

SAMPLE = 40
SCENE = """\
[render]
size = [16, 12]
[camera]
projection = "perspective"
eye = [0.0, 0.0, 5.0]
[params]
turn = { value = 10.0, min = 0.0, max = 90.0 }
[[objects]]
name = "box"
mesh = "cube"
transform = [{ rotate_y = "turn" }]
"""
_counter = itertools.count()

# --- pieces of arguments ------------------------------------------------------------------
KEYS = ["turn", "camera.fovy", "camera.eye", "camera.eye.0", "camera.eye.9", "camera.projection",
        "camera.projection.x.y", "camera.fovy.x", "objects.0.mesh", "objects.0.transform.0.rotate_y",
        "objects.5.mesh", "objects.x.mesh", "render.size", "render.size.0", "render.background", "nope",
        "params.turn.value", "a..b", "", ".", "objects.-1.color", "objects.99999999999999999999.mesh"]
TOKENS = ["1", "-1", "0", "1e308", "-1e308", "inf", "nan", "1e999", "true", '"x"', "'y'", "[]", "{}", "[1, 2, 3]",
          "[1,2]", "{ a = 1 }", '"cube"', "sphere", "99999999999999999999", "0x10", "", "=", "[", "]", "{", "}",
          "\\", '"', "\u00e9", "[[[[", "]]]]", "1:2"]


@st.composite
def nested(draw):
    """A value nested anywhere from 0 to 3000 deep, sometimes unbalanced."""
    depth = draw(st.sampled_from([0, 1, 5, 50, 199, 201, 500, 3000]))
    open_, close = draw(st.sampled_from([("[", "]"), ("{a=", "}"), ("[{a=", "}]")]))
    inner = draw(st.sampled_from(["1", "", '"s"', "[1]"]))
    tail = depth if draw(st.booleans()) else draw(st.integers(0, max(0, depth)))
    return open_ * depth + inner + close * tail


set_values = st.one_of(st.sampled_from(TOKENS), st.text(max_size=12), nested(),
                       st.lists(st.sampled_from(TOKENS), max_size=4).map(" ".join))
set_args = st.lists(st.tuples(st.sampled_from(KEYS) | st.text(max_size=8), set_values)
                    .map(lambda kv: ["--set", f"{kv[0]}={kv[1]}"]), max_size=3)
numbers = st.one_of(st.integers(-5, 40).map(str), st.sampled_from(["99999999999999999999", "9" * 40, "0", "-0",
                                                                   "+3", "1.5", "", " 2", "٣", "1e3"]))
frames = st.one_of(st.tuples(numbers, numbers).map(":".join), st.tuples(numbers, numbers, numbers).map(":".join),
                   st.text(max_size=10))
sizes = st.one_of(st.tuples(numbers, numbers).map("x".join), st.text(max_size=10),
                  st.sampled_from(["16x12", "0x0", "16384x16384", "16385x1", "99999999999999999999x1", "1x1",
                                   "8x8", "16X12", "16×12"]))
times = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.sampled_from(["inf", "-inf", "nan",
                                                                                             "1e308", "x", ""]))
fpss = st.sampled_from(["24", "0", "-1", "inf", "nan", "1e-300", "1e300", "x"])
schedulers = st.one_of(st.sampled_from(["::::", "tcp://host:notaport", "tcp://h:0", "h:70000", "tcp://", "x",
                                        "inproc://x", "tcp://[::1", "tcp://h:-1", "", "tcp://h:8786x"]))


@st.composite
def render_args(draw):
    args = [a for pair in draw(set_args) for a in pair]
    film = draw(st.booleans())
    if film:
        args += [f"--frames={draw(frames)}"]
        if draw(st.booleans()):
            args += [f"--fps={draw(fpss)}"]
        if draw(st.integers(0, 9)) == 0:
            args += [f"--scheduler={draw(schedulers)}"]
    elif draw(st.booleans()):
        args += [f"--time={draw(times)}"]
    if draw(st.booleans()):
        args += [f"--size={draw(sizes)}"]
    name = draw(st.sampled_from(["x.png", "x.jpg", "x.rgb", "x.bmp", "x", "x.unknown", ".png", "f_%04d.png",
                                 "sub/dir/x.png", "x.gif", "x.mp4"]))
    return args, name


def check_render(tmp_path, capsys, args, name):
    from sintesis.cli import main
    folder = tmp_path / f"case{next(_counter)}"
    folder.mkdir()
    scene = folder / "scene.toml"
    scene.write_text(SCENE, encoding="utf-8")
    out = folder / "out"
    out.mkdir()
    capsys.readouterr()
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # numpy's overflow warnings count as failures
        code = main(["render", str(scene), "-o", str(out / name), *args])
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code in (0, 2), (args, name, code, err)
    if code == 2:
        assert len(lines) == 1 and lines[0].startswith("sintesis render: error: "), (args, name, err)
        assert not [p for p in out.rglob("*") if p.is_file()], (args, name, "files written on failure")
    else:
        assert not lines or all("frame" in line or "render" in line for line in lines), (args, err)


@_settings(SAMPLE)
@given(render_args())
def test_render_arguments_sample(tmp_path, capsys, case):
    check_render(tmp_path, capsys, *case)


@pytest.mark.slow
@_settings(CAMPAIGN)
@given(render_args())
def test_fuzz_render_arguments(tmp_path, capsys, case):
    check_render(tmp_path, capsys, *case)


# --- bad output paths (the writer's side: a file as parent, a name too long, a folder) --------------
outputs = st.sampled_from(["{f}/scene.toml/x.png", "{f}/" + "n" * 300 + ".png", "{f}/out", "{f}/out/",
                           "{f}/out/x.png/", "{f}/none/none/x.png", "/proc/x.png", "{f}/out/" + "d" * 200 + ".png"])


def check_output(tmp_path, capsys, pattern):
    from sintesis.cli import main
    folder = tmp_path / f"out{next(_counter)}"
    folder.mkdir()
    (folder / "scene.toml").write_text(SCENE, encoding="utf-8")
    (folder / "out").mkdir()
    capsys.readouterr()
    code = main(["render", str(folder / "scene.toml"), "-o", pattern.format(f=folder)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code in (0, 2) and (code == 0 or len(err) == 1), (pattern, code, err)


@_settings(SAMPLE)
@given(outputs)
def test_output_paths_sample(tmp_path, capsys, pattern):
    check_output(tmp_path, capsys, pattern)


# --- nesting depth -------------------------------------------------------------------------
@st.composite
def deep_documents(draw):
    depth = draw(st.integers(0, 60_000))
    kind = draw(st.sampled_from(["array", "table", "mixed", "dotted", "header", "string"]))
    if kind == "array":
        value = "[" * depth + "]" * depth
    elif kind == "table":
        value = "{a = " * depth + "1" + "}" * depth
    elif kind == "mixed":
        value = "[{a = " * depth + "1" + "}]" * depth
    elif kind == "string":  # brackets inside strings do not nest
        value = '"' + "[" * depth + '"'
    else:
        value = "1"
    if kind == "dotted":
        return SCENE + "[params]\n" + ".".join(["k"] * (depth + 1)) + " = 1\n"
    if kind == "header":
        return SCENE + "[" + ".".join(["t"] * (depth + 1)) + "]\n"
    where = draw(st.sampled_from(["[params]\nx = {v}\n", "[extra]\nx = {v}\n", "[[objects]]\nmesh = {v}\n"]))
    return SCENE + where.format(v=value)


def check_deep(tmp_path, text):
    from sintesis.scene import load_scene
    p = tmp_path / f"deep{next(_counter)}.toml"
    p.write_text(text, encoding="utf-8")
    try:
        load_scene(p)
    except SintesisError as exc:
        assert "\n" not in str(exc)
    finally:
        p.unlink()


@_settings(SAMPLE // 2)
@given(deep_documents())
def test_nesting_depth_sample(tmp_path, text):
    check_deep(tmp_path, text)


@pytest.mark.slow
@_settings(CAMPAIGN // 10)
@given(deep_documents())
def test_fuzz_nesting_depth(tmp_path, text):
    check_deep(tmp_path, text)

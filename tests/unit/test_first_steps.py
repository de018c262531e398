"""A new user's first steps on the command line: typos get the closest key, ranges are enforced,
a scene adds to its base (issue: the Python API and the command line as a new user meets them)."""

from __future__ import annotations

import numpy as np
import pytest

from sintesis.errors import SceneError, did_you_mean
from sintesis.scene import load_scene

from ..conftest import EXAMPLES

CRANE = EXAMPLES / "scenes" / "crane.toml"


def _one_line_error(run_cli, *argv):
    code, out, err = run_cli(*argv)
    assert code == 2 and "Traceback" not in err, err
    assert err.count("\n") == 1, err
    return err


def test_did_you_mean_picks_the_closest_name_or_nothing():
    assert did_you_mean("fov", ["fovy", "eye", "far"]) == " (did you mean 'fovy'?)"
    assert did_you_mean("GL_REPEAT", ["repeat", "clamp", "mirror"]) == " (did you mean 'repeat'?)"
    assert did_you_mean("zzzz", ["repeat", "clamp"]) == ""


@pytest.mark.parametrize("text,key,suggestion", [
    ("[camera]\nfov = 30\n", "camera.fov: unknown key 'fov'", "did you mean 'fovy'?"),
    ("[[objects]]\nmesh = 'cube'\ncolour = [1, 0, 0]\n", "objects[0].colour: unknown key 'colour'",
     "did you mean 'color'?"),
    ("[[objects]]\nmesh = 'cube'\ntexture = { file = 'x.png', wrp = 'clamp' }\n",
     "objects[0].texture.wrp: unknown key 'wrp'", "did you mean 'wrap'?"),
    ("[[views]]\ncamera = { fovyy = 30 }\n", "views[0].camera.fovyy: unknown key", "did you mean 'fovy'?"),
    ("[rendr]\n", "rendr: unknown key 'rendr'", "did you mean 'render'?"),
])
def test_a_misspelt_key_names_the_key_and_the_closest_one(run_cli, tmp_path, text, key, suggestion):
    scene = tmp_path / "s.toml"
    scene.write_text(text)
    err = _one_line_error(run_cli, "render", scene, "-o", tmp_path / "o.png")
    assert key in err and suggestion in err


def test_a_union_key_with_a_bad_value_is_one_problem_with_a_suggestion(run_cli, tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text("[[objects]]\nmesh = 'plane'\ntexture = { file = 'x.png', wrap = 'GL_REPEAT' }\n")
    err = _one_line_error(run_cli, "render", scene, "-o", tmp_path / "o.png")
    assert "objects[0].texture.wrap: expected 'repeat', 'clamp' or 'mirror', got 'GL_REPEAT'" in err
    assert "did you mean 'repeat'?" in err and "more problem" not in err


def test_two_real_problems_are_still_counted(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text("[[mirrors]]\nfoo = 1\n")
    with pytest.raises(SceneError, match=r"\(and 1 more problem\)"):
        load_scene(scene)


def test_positional_is_the_books_word_for_a_point_light(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text("[[lights]]\ntype = 'positional'\nposition = [1, 2, 3]\n")
    (light,) = load_scene(scene).lights
    assert light.type == "point" and light.position == (1.0, 2.0, 3.0)
    from sintesis.scene import Light
    assert Light(type="positional").type == "point"


def test_set_a_misspelt_parameter_names_it_and_suggests_the_parameter(run_cli, tmp_path):
    err = _one_line_error(run_cli, "render", CRANE, "-o", tmp_path / "o.png", "--set", "crane.turnn=3")
    assert "--set crane.turnn" in err and "did you mean 'crane.turn'?" in err
    err = _one_line_error(run_cli, "render", CRANE, "-o", tmp_path / "o.png", "--set", "turn=3")
    assert "no parameter 'turn'" in err and "crane.turn" in err


def test_set_a_key_path_with_a_typo_suggests_the_key(run_cli, tmp_path):
    err = _one_line_error(run_cli, "render", CRANE, "-o", tmp_path / "o.png", "--set", "camera.fov=30")
    assert "camera.fov: unknown key 'fov' (did you mean 'fovy'?)" in err


@pytest.mark.parametrize("value", ["abc", "true", "[1, 2]"])
def test_set_a_parameter_to_a_non_number_says_a_number_is_expected(run_cli, tmp_path, value):
    err = _one_line_error(run_cli, "render", CRANE, "-o", tmp_path / "o.png", "--set", f"crane.turn={value}")
    assert "--set crane.turn=" in err and "expected a number" in err


def test_set_outside_the_declared_range_is_refused(run_cli, tmp_path):
    out = tmp_path / "o.png"
    err = _one_line_error(run_cli, "render", CRANE, "-o", out, "--set", "crane.hoist=20")
    assert "--set crane.hoist: 20 is outside the range [0.5, 9]" in err and not out.exists()
    err = _one_line_error(run_cli, "render", CRANE, "-o", out, "--set", "crane.trolley=1")
    assert "outside the range [1.5, 9.5]" in err
    # The ends themselves are in range.
    assert load_scene(CRANE, ["crane.hoist=9", "crane.trolley=1.5"]).params["crane.hoist"].value == 9.0


def test_a_file_value_outside_its_range_is_refused_and_set_param_clamps(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text("[params]\nk = { value = 12, min = 0, max = 10 }\n")
    with pytest.raises(SceneError, match=r"params\.k\.value: 12 is outside the range \[0, 10\]"):
        load_scene(scene)
    scene.write_text("[params]\nk = { value = 2, min = 0, max = 10 }\n")
    sc = load_scene(scene)
    assert sc.set_param("k", 50) == 10.0  # the viewer's keys and sliders stop at the ends


# --------------------------------------------------------------------------- composition

def test_a_scene_adds_its_light_to_the_base_crane_exercise_5_1():
    base = load_scene(CRANE)
    lit = load_scene(EXAMPLES / "scenes" / "crane_with_light.toml")
    assert [n.name for _, n in lit.walk()] == [n.name for _, n in base.walk()]  # every object of the crane
    assert len(lit.lights) == len(base.lights) + 1
    assert lit.lights[:-1] == base.lights and lit.lights[-1].type == "point"
    from sintesis.render import render_scene
    a = render_scene(base, 80, 60).astype(float)
    b = render_scene(lit, 80, 60).astype(float)
    # The warm lamp adds red more than blue to the lit ground in front of the crane.
    ground = (slice(45, 60), slice(20, 60))
    dr = (b[ground][..., 0] - a[ground][..., 0]).mean()
    db = (b[ground][..., 2] - a[ground][..., 2]).mean()
    assert dr > 10 and dr > db + 5, (dr, db)


def test_replace_makes_an_array_replace_the_bases(tmp_path):
    (tmp_path / "base.toml").write_text("[[objects]]\nname = 'a'\nmesh = 'cube'\n[[lights]]\ntype = 'point'\n")
    (tmp_path / "add.toml").write_text("base = 'base.toml'\n[[objects]]\nname = 'b'\nmesh = 'cube'\n"
                                       "[[lights]]\ntype = 'spot'\n")
    (tmp_path / "rep.toml").write_text("base = 'base.toml'\nreplace = ['objects']\n"
                                       "[[objects]]\nname = 'b'\nmesh = 'cube'\n[[lights]]\ntype = 'spot'\n")
    add, rep = load_scene(tmp_path / "add.toml"), load_scene(tmp_path / "rep.toml")
    assert [n.name for n in add.nodes] == ["a", "b"] and [l.type for l in add.lights] == ["point", "spot"]
    assert [n.name for n in rep.nodes] == ["b"] and [l.type for l in rep.lights] == ["point", "spot"]
    (tmp_path / "bad.toml").write_text("base = 'base.toml'\nreplace = ['object']\n")
    with pytest.raises(SceneError, match=r"replace: 'object' .*did you mean 'objects'\?"):
        load_scene(tmp_path / "bad.toml")


# --------------------------------------------------------------------------- missing extras

def _without(modules: list[str], *argv, cwd=None):
    """``sintesis ARGV`` in a fresh interpreter where ``modules`` cannot be imported (as if not installed)."""
    import subprocess
    import sys
    code = ("import sys\n"
            f"for m in {modules!r}: sys.modules[m] = None\n"
            "from sintesis.cli import main\n"
            f"sys.exit(main({[str(a) for a in argv]!r}))\n")
    import os
    env = dict(os.environ, PYTHONPATH=str(EXAMPLES.parent / "src"))
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=cwd, env=env)


@pytest.mark.parametrize("modules,argv,extra", [
    (["dask", "dask.distributed", "distributed"],
     ["render", CRANE, "--frames", "0:2", "--workers", "2", "--size", "16x12", "-o", "{d}/f/%04d.png"],
     "sintesis[distributed]"),
    (["imageio", "imageio.v2", "imageio.v3", "imageio_ffmpeg"],
     ["render", CRANE, "--frames", "0:2", "--size", "16x12", "-o", "{d}/film.mp4"], "sintesis[video]"),
    (["imageio", "imageio.v2", "imageio.v3", "imageio_ffmpeg"],
     ["image", "morph", EXAMPLES / "images" / "chelsea.png", EXAMPLES / "images" / "chelsea.png", "--frames", "2",
      "-o", "{d}/morph.gif"], "sintesis[video]"),
    (["glfw"], ["view", CRANE, "--max-seconds", "0.1"], "sintesis[viewer]"),
])
def test_a_missing_extra_is_one_line_naming_it_exit_2(tmp_path, modules, argv, extra):
    res = _without(modules, *[str(a).format(d=tmp_path) for a in argv])
    assert res.returncode == 2, res.stderr
    assert res.stderr.count("\n") == 1 and "Traceback" not in res.stderr, res.stderr
    assert f"pip install '{extra}'" in res.stderr and "not installed" in res.stderr
    assert not (tmp_path / "film.mp4").exists() and not (tmp_path / "morph.gif").exists()


# --------------------------------------------------------------------------- progress and summary lines

@pytest.fixture
def terminal(monkeypatch):
    """Call it in the test: stderr (the capture of the test's call) reads as a terminal, bars appear at once."""
    import sys

    from sintesis.commands import _progress
    monkeypatch.setattr(_progress, "DELAY", 0.0)
    return lambda: monkeypatch.setattr(sys.stderr, "isatty", lambda: True, raising=False)


def test_image_morph_shows_a_bar_on_a_terminal_and_a_summary(run_cli, tmp_path, terminal):
    terminal()
    img = EXAMPLES / "images" / "chelsea.png"
    code, out, err = run_cli("image", "morph", img, img, "--frames", "3", "-o", tmp_path / "m" / "%02d.png")
    assert code == 0, err
    assert "image morph" in err and "3/3" in err
    assert sorted(p.name for p in (tmp_path / "m").iterdir()) == ["00.png", "01.png", "02.png"]
    assert out.count("\n") == 1 and "3 frames" in out


def test_no_bar_off_a_terminal(run_cli, tmp_path):
    img = EXAMPLES / "images" / "chelsea.png"
    code, out, err = run_cli("image", "morph", img, img, "--frames", "2", "-o", tmp_path / "%02d.png")
    assert code == 0 and err == ""


def test_mesh_info_and_image_chain_show_bars_on_a_terminal(run_cli, tmp_path, terminal):
    terminal()
    code, out, err = run_cli("mesh", "info", "sphere")
    assert code == 0 and "mesh info" in err and "3/3" in err and "vertices" in out
    code, out, err = run_cli("image", "chain", EXAMPLES / "images" / "chelsea.png", "-o", tmp_path / "c.png",
                             "grayscale", "swirl:90")
    assert code == 0 and "image chain" in err and "3/3" in err
    assert out.strip().endswith("2 steps)")


# --------------------------------------------------------------------------- a pip user's start

def _sintesis(*argv, cwd):
    """``python -m sintesis``-free: the console entry point's main() in a fresh interpreter, run in ``cwd``."""
    return _without([], *argv, cwd=cwd)


def test_examples_copies_everything_and_a_copied_scene_renders_outside_the_repository(tmp_path):
    dest = tmp_path / "mine"
    res = _sintesis("examples", dest, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    shipped = sorted(p.relative_to(EXAMPLES).as_posix() for d in ("scenes", "textures", "images", "notebooks")
                     for p in (EXAMPLES / d).rglob("*") if p.is_file() and "__pycache__" not in p.parts)
    copied = sorted(p.relative_to(dest).as_posix() for p in dest.rglob("*") if p.is_file())
    assert copied == shipped
    assert f"copied {len(shipped)} example files into {dest}" in res.stdout
    assert "sintesis render crane.toml" in res.stdout and "sintesis view crane.toml" in res.stdout
    # From the copy, far from the checkout: a scene with a base, meshes and textures of its own folder.
    for scene in ("crane_with_light.toml", "ch8_bump.toml"):
        out = tmp_path / f"{scene}.png"
        res = _sintesis("render", scene, "-o", out, "--size", "80x60", cwd=dest / "scenes")
        assert res.returncode == 0, res.stderr
        from sintesis.images import read_image
        img = read_image(out)[..., :3].astype(float)
        assert img.std() > 5, f"{scene}: a blank image"
    # A second copy would overwrite: refused in one line, unless --force.
    res = _sintesis("examples", dest, cwd=tmp_path)
    assert res.returncode == 2 and "already there" in res.stderr and "--force" in res.stderr
    (dest / "scenes" / "crane.toml").write_text("changed")
    assert _sintesis("examples", dest, "--force", cwd=tmp_path).returncode == 0
    assert (dest / "scenes" / "crane.toml").read_bytes() == (EXAMPLES / "scenes" / "crane.toml").read_bytes()


def _mesh_stats(img):
    bg = img[0, 0, :3].astype(int)
    fg = np.abs(img[..., :3].astype(int) - bg).sum(axis=2) > 30
    return bg, fg


def test_render_a_mesh_file_directly_is_lit_framed_and_not_blank(run_cli, tmp_path):
    import trimesh
    box = trimesh.creation.box(extents=(2.0, 1.0, 3.0))
    box.apply_translation((10.0, -4.0, 7.0))  # far from the origin: the camera must find it
    box.export(tmp_path / "box.stl")
    out = tmp_path / "box.png"
    code, stdout, err = run_cli("render", tmp_path / "box.stl", "-o", out, "--size", "160x120")
    assert code == 0, err
    assert stdout == f"{out} (160x120)\n"
    from sintesis.images import read_image
    img = read_image(out)
    bg, fg = _mesh_stats(img)
    assert 0.1 < fg.mean() < 0.9, fg.mean()  # framed: the box fills a good part of the picture
    ys, xs = np.nonzero(fg)
    assert xs.min() > 0 and xs.max() < 159 and ys.min() > 0 and ys.max() < 119  # and all of it
    # Lit: its three visible faces are flat (a box is drawn faceted) and of three different brightnesses.
    grey = img[..., :3].astype(int).sum(axis=2)[fg]
    levels = np.unique(grey // 6)
    counts = np.array([(grey // 6 == v).sum() for v in levels])
    big = np.sort(levels[counts > 0.08 * fg.sum()])
    assert len(big) >= 3 and big[-1] - big[0] > 10, (levels, counts)
    assert grey.mean() > 120  # lit, not black


def test_a_mesh_file_takes_set_and_refuses_frames(run_cli, tmp_path):
    import trimesh
    trimesh.creation.icosphere(subdivisions=3).export(tmp_path / "ball.obj")
    out = tmp_path / "ball.png"
    code, _, err = run_cli("render", tmp_path / "ball.obj", "-o", out, "--size", "64x48",
                           "--set", "render.background=[0, 0, 0]")
    assert code == 0, err
    from sintesis.images import read_image
    img = read_image(out)
    assert tuple(img[0, 0, :3]) == (0, 0, 0) and img[24, 32, :3].astype(int).sum() > 150  # a smooth lit ball
    code, _, err = run_cli("render", tmp_path / "ball.obj", "-o", tmp_path / "f%02d.png", "--frames", "0:2")
    assert code == 2 and "a mesh file renders one image" in err


# --------------------------------------------------------------------------- help

def _parsers():
    from sintesis.cli import walk_parsers
    return list(walk_parsers())[1:]


def test_every_subcommand_help_ends_with_example_command_lines(monkeypatch):
    from sintesis.cli import COMMANDS
    monkeypatch.setenv("COLUMNS", "100")
    parsers = _parsers()
    assert {n.split()[1] for n, _ in parsers} == set(COMMANDS)
    for name, p in parsers:
        text = p.format_help().rstrip()
        tail = text.rsplit("examples:\n", 1)
        assert len(tail) == 2, f"{name}: no examples at the end of --help"
        lines = tail[1].splitlines()
        assert 1 <= len(lines) <= 3 and all(l.startswith("  sintesis ") or l.startswith("  cd ") for l in lines), \
            (name, lines)
        # Each example runs the command it documents (an effect's examples use that effect).
        command = " ".join(name.replace("greyscale", "grayscale").split()[:3])  # an alias shows its effect's
        assert any(command in l for l in lines), (name, lines)
        # Wrapped prose stays inside the terminal; only the example lines may be longer.
        head = tail[0]
        assert max(len(l) for l in head.splitlines()) <= 100, name


def test_examples_in_the_help_parse(monkeypatch):
    """Every example command line is accepted by the parser (the files need not exist)."""
    import shlex

    from sintesis.cli import build_parser
    for name, p in _parsers():
        for line in p.format_help().rsplit("examples:\n", 1)[1].splitlines():
            cmd = line.split("#")[0].split("&&")[-1].strip()
            if not cmd.startswith("sintesis "):
                continue
            argv = shlex.split(cmd)[1:]
            try:
                args = build_parser(argv[0]).parse_args(argv)
            except SystemExit as exc:  # pragma: no cover - the message says which
                raise AssertionError(f"{name}: example {cmd!r} does not parse") from exc
            assert hasattr(args, "func"), cmd


# --------------------------------------------------------------------------- primitive keywords

def test_primitives_share_their_keyword_names_and_an_unknown_one_lists_them(tmp_path):
    from sintesis.errors import MeshError
    from sintesis.geometry import make_primitive
    from sintesis.geometry.primitives import primitive_keywords
    for name in ("sphere", "torus", "cylinder", "cone"):
        assert "segments" in primitive_keywords(name), name
    for name in ("sphere", "torus"):
        assert "rings" in primitive_keywords(name), name
    for name in ("plane", "teapot"):
        assert "divisions" in primitive_keywords(name), name
    # The torus's rings go around the tube: (segments + 1) × (rings + 1) vertices, as a sphere's grid.
    assert make_primitive("torus", segments=8, rings=5).vertex_count == 9 * 6
    assert make_primitive("sphere", segments=8, rings=5).vertex_count == 9 * 6
    assert make_primitive("torus", segments=8, sides=5).vertex_count == 9 * 6  # the older name still works
    with pytest.raises(MeshError, match=r"unknown keyword 'segmets' \(did you mean 'segments'\?\) "
                                        r"\(it takes radius, segments, rings\)"):
        make_primitive("sphere", segmets=3)
    scene = tmp_path / "s.toml"
    scene.write_text("[[objects]]\nmesh = { primitive = 'teapot', segments = 4 }\n")
    with pytest.raises(SceneError, match=r"objects\[0\].*'teapot': unknown keyword 'segments' "
                                         r"\(it takes divisions, size, weld\)"):
        load_scene(scene)

"""``sintesis pick`` and ``sintesis view`` at the command line (no window needed)."""

from __future__ import annotations

import numpy as np
import pytest

from sintesis.render import Renderer
from sintesis.render.picking import Picker
from sintesis.scene import load_scene

from ..conftest import EXAMPLES

SCENE = EXAMPLES / "scenes" / "picking.toml"


@pytest.fixture(scope="module")
def ids():
    scene = load_scene(SCENE)
    with Renderer(96, 72) as r:
        buf = Picker(r).id_buffer(scene)
    return buf


def test_pick_prints_the_name_under_the_pixel(run_cli, ids):
    for name in ("cube", "sphere", "torus", "cone", "floor"):
        i = next(k for k, it in ids.items.items() if it.name == name)
        ys, xs = np.nonzero(ids.ids == i)
        k = len(xs) // 2
        code, out, err = run_cli("pick", SCENE, xs[k], ys[k], "--size", "96x72")
        assert (code, out.strip(), err) == (0, name, "")


def test_pick_details_and_background(run_cli, ids):
    code, out, _ = run_cli("pick", SCENE, 0, 0, "--size", "96x72")
    assert code == 1 and out == ""                        # background: nothing, status 1
    ys, xs = np.nonzero(ids.ids == next(k for k, it in ids.items.items() if it.name == "floor"))
    code, out, _ = run_cli("pick", SCENE, xs[0], ys[0], "--size", "96x72", "--details")
    name, tri, inst, depth, world = out.strip().split("\t")
    assert code == 0 and name == "floor" and tri.startswith("triangle=") and inst == "instance=0"
    y = float(world.split(",")[1])
    assert abs(y) < 1e-3                                  # the floor is the plane y = 0


def test_pick_follows_parameters(run_cli):
    # Lifting the sphere out of the way changes what is under the same pixel.
    scene = load_scene(SCENE)
    with Renderer(96, 72) as r:
        buf = Picker(r).id_buffer(scene)
    i = next(k for k, it in buf.items.items() if it.name == "sphere")
    ys, xs = np.nonzero(buf.ids == i)
    x, y = xs[np.argmax(ys)], ys.max()                    # the sphere's lowest pixel
    assert run_cli("pick", SCENE, x, y, "--size", "96x72")[1].strip() == "sphere"
    code, out, _ = run_cli("pick", SCENE, x, y, "--size", "96x72", "--set", "lift=2")
    assert out.strip() != "sphere"


@pytest.mark.parametrize("xy", [("96", "10"), ("5", "-1"), ("1000", "1000")])
def test_pick_outside_the_image_is_one_line_and_status_2(run_cli, xy):
    code, out, err = run_cli("pick", SCENE, *xy, "--size", "96x72")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1 and "outside the 96x72 image" in err


def test_view_without_a_display_says_so_in_one_line(run_cli, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    code, out, err = run_cli("view", SCENE)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "no display" in err and "sintesis render" in err


def test_view_checks_the_scene_before_the_display(run_cli, tmp_path, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    bad = tmp_path / "bad.toml"
    bad.write_text('menu = [ { label = "x", set = { nope = 1 } } ]\n[[objects]]\nmesh = "cube"\n')
    code, _, err = run_cli("view", bad)
    assert code == 2 and "menu[0].set: unknown parameter 'nope'" in err


def test_view_with_an_unreachable_display_says_glfw_failed(run_cli, monkeypatch):
    pytest.importorskip("glfw")
    monkeypatch.setenv("DISPLAY", ":4321")               # no X server there
    code, _, err = run_cli("view", SCENE)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "GLFW could not start" in err and "sintesis render" in err

"""sintesis.notebook.interact: a slider per [params] entry, the callback draws the scene again (no front end)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import sintesis
from sintesis.render.renderer import render_scene

ipywidgets = pytest.importorskip("ipywidgets")
from sintesis.notebook import interact, show_video  # noqa: E402

CRANE = Path(__file__).resolve().parents[2] / "examples" / "scenes" / "crane.toml"


def test_one_slider_per_parameter_with_the_scenes_range_and_step():
    sc = sintesis.load_scene(CRANE)
    w = interact(sc, 96, orbit=False)
    try:
        assert set(w.sliders) == set(sc.params)
        for name, p in sc.params.items():
            s = w.sliders[name]
            assert s.value == p.value and s.step == p.step
            if p.min is not None:
                assert (s.min, s.max) == (p.min, p.max)
        assert w.image.format == "png" and w.last.shape[1] == 96
    finally:
        w.close()


def test_moving_a_slider_sets_the_parameter_and_draws_the_scene_again():
    sc = sintesis.load_scene(CRANE)
    w = interact(sc, 96, orbit=False)
    try:
        before = w.image.value
        name = "crane.turn"
        new = sc.params[name].value + 90
        w.sliders[name].value = new  # traitlets call the observer, as a front end's change would
        assert sc.params[name].value == new
        assert w.image.value != before
        h, wd = w.last.shape[:2]
        expected = render_scene(sintesis.load_scene(CRANE, overrides=[f"{name}={new}"]), wd, h)
        assert np.array_equal(w.last, expected)  # the image is the scene at the new value
        # The observer itself, called as ipywidgets calls it:
        w._param_observer(name)({"name": "value", "old": new, "new": new - 45})
        assert sc.params[name].value == new - 45
    finally:
        w.close()


def test_orbit_sliders_turn_the_camera_without_drag_support():
    sc = sintesis.load_scene(CRANE)
    w = interact(sc, 64)
    try:
        if w.drag is None:
            first = w.last.copy()
            w.sliders["azimuth"].value = 90
            assert np.abs(w.last.astype(int) - first).max() > 50
            d0 = np.subtract(w._home.eye, w._home.target)
            d1 = np.subtract(sc.camera.eye, sc.camera.target)
            assert np.isclose(np.linalg.norm(d0), np.linalg.norm(d1))
            assert np.isclose(d0[1], d1[1])  # azimuth turns about the up axis: the height stays
    finally:
        w.close()


def test_show_video_embeds_an_animation(tmp_path):
    pytest.importorskip("imageio")
    sc = sintesis.Scene(nodes=[sintesis.Node("c", sintesis.make_primitive("cube"), transform=[{"rotate_y": "time*90"}])],
                        size=(32, 32))
    v = show_video(sc, frames=3, fps=3, format="gif")
    assert v.mimetype == "image/gif" and v.data[:3] == b"GIF" and "<img" in v._repr_html_()
    frames = [np.zeros((16, 16, 3), np.uint8), np.full((16, 16, 3), 255, np.uint8)]
    assert "<video" in show_video(frames, fps=2)._repr_html_()

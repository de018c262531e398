"""The ``[debug]`` overlays in the real window (Xvfb): ``sintesis view`` shows the world axes where
the scene camera projects them, in their colours, and F2 hides them and shows them again.

Skipped where Xvfb, xdotool or the viewer's packages are missing (``make system`` installs the first two).
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from sintesis.scene import load_scene
from sintesis.scene.sections.debug import AXIS_COLORS

from ..gl.test_viewer_overlays import SCENE, H, W, axis_pixels, near
from .viewer_process import viewing

pytestmark = pytest.mark.window


def test_the_window_shows_the_axes_of_debug_and_f2_toggles_them(xvfb, tmp_path):
    scene_file = tmp_path / "axes.toml"
    scene_file.write_text(SCENE, encoding="utf-8")
    scene = load_scene(scene_file)
    pixels = axis_pixels(scene, W, H)
    from sintesis.render import Renderer
    with Renderer(W, H) as r:
        headless = r.render(scene)[..., :3].astype(int)
    png = tmp_path / "window.png"
    with viewing(xvfb, scene_file, tmp_path, "--size", f"{W}x{H}", "--screenshot", png) as v:
        shown = v.shot(png, "axes")
        v.key("F2")
        time.sleep(0.3)
        hidden = v.shot(png, "no-axes")
        v.key("F2")
        time.sleep(0.3)
        again = v.shot(png, "axes-again")
    err = "\n".join(v.err.all())
    assert "Traceback" not in err and "warning" not in err, err
    assert shown.shape == (H, W, 3)
    for k, pts in pixels.items():
        for xy in pts:
            assert near(shown, xy, AXIS_COLORS[k]), ("XYZ"[k], xy, shown[xy[1], xy[0]])
            assert near(again, xy, AXIS_COLORS[k]), ("XYZ"[k], xy, again[xy[1], xy[0]])
            assert near(hidden, xy, (1.0, 1.0, 1.0), tol=2, r=0), ("XYZ"[k], xy, hidden[xy[1], xy[0]])
    # Below the status overlay the window is the headless render, overlays included.
    rows = slice(40, H)
    diff = np.abs(shown[rows] - headless[rows]).max(-1)
    assert (diff > 2).mean() < 0.001

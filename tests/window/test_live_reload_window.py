"""Live reload in the real window: Xvfb, ``sintesis view`` in a subprocess, saves from the test, F12 screenshots.

Edit the reader's fragment shader and the window shows the new colour through the camera the
user moved; break it and the window keeps running and drawing the last good picture, with the
compile error (file:line) in a box and on stderr; fix it and the picture comes back. Skipped
where Xvfb, xdotool or the viewer's packages are missing (``make system`` installs the first two).
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from ..gl.test_live_reload import SCENE, VERT, frag, save
from .viewer_process import viewing

pytestmark = pytest.mark.window
W, H = 320, 240
# A quad that leaves background around it, in the window's lower half (the overlays are at the top).
SMALL = SCENE.replace("size = 4", "size = 0.8").replace("{ rotate_x = 90 }", "{ translate = [0, -0.5, 0] }, { rotate_x = 90 }")


def test_a_save_reloads_the_window_an_error_keeps_the_picture_and_a_fix_brings_it_back(xvfb, tmp_path):
    (tmp_path / "shaders").mkdir()
    save(tmp_path / "shaders" / "flat.vert", VERT)
    shader = tmp_path / "shaders" / "colour.frag"
    save(shader, frag("1.0, 0.5, 0.25"))
    save(tmp_path / "scene.toml", SMALL)
    png = tmp_path / "window.png"
    with viewing(xvfb, "scene.toml", tmp_path, "--size", f"{W}x{H}", "--screenshot", png, max_seconds=40) as v:
        first = v.shot(png, "first")
        for _ in range(3):
            v.key("minus")                                       # zoom out: the user's camera, not the file's
        time.sleep(0.3)
        zoomed = v.shot(png, "zoomed")
        save(shader, frag("0.2, 0.4, 0.6"))
        assert v.out.wait_for("reloaded", timeout=5).startswith("reloaded scene.toml in ")
        edited = v.shot(png, "edited")
        save(shader, frag("0.2, 0.4 0.6"))                       # a syntax error on line 3
        error = v.err.wait_for("sintesis view: error:", timeout=5)
        assert "colour.frag:3:" in error, error
        time.sleep(0.2)
        broken = v.shot(png, "broken")                           # the window still answers
        save(shader, frag("0.8, 0.6, 0.4"))
        v.out.wait_for("reloaded", timeout=5)
        fixed = v.shot(png, "fixed")
    errors = v.err.all()
    assert not any("Traceback" in line or "warning" in line for line in errors), errors
    assert all(line.startswith("sintesis view: error: ") for line in errors), errors
    bg = np.zeros(3, int)

    def quad(img, colour):
        return (np.abs(img - np.array(colour)).max(-1) <= 2)

    low = slice(175, H)  # below the overlays (the status line, the error box)
    orange, blue, sand = (255, 128, 64), (51, 102, 153), (204, 153, 102)
    assert quad(first, orange).sum() > 1000
    assert quad(zoomed, orange).sum() < 0.8 * quad(first, orange).sum()   # zoomed out: a smaller quad
    # The reload: the new colour exactly where the quad was through the zoomed camera.
    assert (quad(edited, blue)[low] == quad(zoomed, orange)[low]).all() and quad(edited, blue)[low].sum() > 1000
    # The error: the window is unchanged below the overlays, and the error box covers part of the top.
    assert np.abs(broken[low] - edited[low]).max() <= 2
    top = slice(0, 175)
    assert (np.abs(broken[top] - edited[top]).max(-1) > 30).sum() > 500
    # Fixed: the picture is back, in the fixed colour, through the same camera, and the box is gone.
    assert (quad(fixed, sand) == quad(zoomed, orange)).mean() > 0.97
    assert (quad(fixed, sand)[low] == quad(zoomed, orange)[low]).all()
    assert (np.abs(fixed - bg).max(-1) <= 2).sum() > 0.3 * W * H

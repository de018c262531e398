"""Figure 10.1's menu is the window's: the pop-up drawn headless (``app/popup.py``) against the same
pop-up in ``sintesis view`` under Xvfb, opened by the right button, the cursor moved by xdotool onto
Parallel and then onto Top, where the headless layout says they are.

Skipped where Xvfb, xdotool or the viewer's packages are missing (``make system`` installs the first two).
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from ..conftest import EXAMPLES
from .viewer_process import viewing, xdo

pytestmark = pytest.mark.window
SCENE = EXAMPLES / "scenes" / "crane.toml"
W, H = 320, 240
CLICK = (60, 50)  # below the status overlay, above the parameter line


def headless_menu():
    from sintesis.app.popup import draw_open_menu
    from sintesis.app.viewer import Viewer
    from sintesis.render import Renderer
    from sintesis.scene import load_scene
    viewer = Viewer(load_scene(SCENE), W, H, out=lambda s: None)
    with Renderer(W, H) as r:
        viewer.attach_renderer(r)
        viewer.dispatch_mouse("right", "down", *CLICK)
        viewer.render()
        rows = draw_open_menu(r, viewer, hover=("Parallel", "Top"))
        image = r.target.read()[..., :3].astype(int)
    return rows, image


def test_the_headless_menu_is_the_one_the_window_shows(xvfb, tmp_path):
    rows, image = headless_menu()
    at = {r.path: tuple(int(round(c)) for c in r.center) for r in rows}
    png = tmp_path / "window.png"
    with viewing(xvfb, SCENE, tmp_path, "--size", f"{W}x{H}", "--samples", "0", "--screenshot", png) as v:
        xdo(xvfb, "mousemove", "--window", v.wid, *CLICK, "click", "3")
        time.sleep(0.4)
        xdo(xvfb, "mousemove", "--window", v.wid, *at[("Parallel",)])
        time.sleep(0.6)                                   # imgui opens a submenu the cursor rests on
        xdo(xvfb, "mousemove", "--window", v.wid, *at[("Parallel", "Top")])
        time.sleep(0.4)
        window = v.shot(png, "menu")
        v.key("Escape")                                   # closes the pop-up
        time.sleep(0.2)
    err = "\n".join(v.err.all())
    assert "Traceback" not in err and "warning" not in err, err
    # Inside each pop-up window (the menu and the open submenu), the window's pixels are the headless ones.
    for level in (0, 1):
        mine = [r for r in rows if r.level == level]
        x0, y0 = int(min(r.rect[0] for r in mine)), int(min(r.rect[1] for r in mine))
        x1, y1 = int(max(r.rect[2] for r in mine)), int(max(r.rect[3] for r in mine))
        diff = np.abs(window[y0:y1, x0:x1] - image[y0:y1, x0:x1]).max(-1)
        assert (diff > 3).mean() < 0.002, (level, (diff > 3).mean(), diff.max())

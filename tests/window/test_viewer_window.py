"""The real window end to end: Xvfb, ``sintesis view`` in a subprocess, clicks and keys from xdotool.

Checks that a click reaches GLFW, the picking pass finds the object under
it (section 10.3), the viewer reports it, the right button opens the pop-up
menu (Listing 10.1) drawn by imgui, F12 saves what the window shows and Esc
quits. Skipped, with the reason, where Xvfb, xdotool or the viewer's
packages are missing (``make system`` installs the first two).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from ..conftest import EXAMPLES
from .viewer_process import viewing, xdo

pytestmark = pytest.mark.window
SCENE = EXAMPLES / "scenes" / "picking.toml"
W, H = 320, 240


def plain_render_and_ids(w=W, h=H):
    from sintesis.render import Renderer
    from sintesis.render.picking import Picker
    from sintesis.scene import load_scene
    scene = load_scene(SCENE)
    with Renderer(w, h) as r:
        image = r.render(scene)
        buf = Picker(r).id_buffer(scene)
        scene.nodes = [n for n in scene.nodes if n.name == "sphere"]
        alone = Picker(r).id_buffer(scene).ids > 0
    # The highlight's edges are drawn on top of everything: where the whole sphere would be, 1 px wider.
    silhouette = alone.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            silhouette |= np.roll(np.roll(alone, dy, 0), dx, 1)
    return image, buf, silhouette


def test_click_selects_menu_opens_and_screenshot_shows_it(xvfb, tmp_path):
    image, buf, silhouette = plain_render_and_ids()
    sphere = next(i for i, it in buf.items.items() if it.name == "sphere")
    mask = buf.ids == sphere
    ys, xs = np.nonzero(mask)
    x, y = int(np.median(xs)), int(np.median(ys))
    assert mask[y - 2:y + 3, x - 2:x + 3].all()
    shot = tmp_path / "window.png"
    with viewing(xvfb, SCENE, tmp_path, "--size", f"{W}x{H}", "--screenshot", shot) as v:
        wid, out = v.wid, v.out
        xdo(xvfb, "mousemove", "--window", wid, x, y, "click", "1")
        assert out.wait_for("selected:") == "selected: sphere"
        xdo(xvfb, "key", "--window", wid, "F12")
        assert out.wait_for("saved:") == f"saved: {shot}"
        shutil.copy(shot, tmp_path / "window-selected.png")
        selected = np.asarray(Image.open(shot).convert("RGB"))
        # The menu: the right button opens Listing 10.1's pop-up where the cursor is.
        mx, my = 40, 150
        xdo(xvfb, "mousemove", "--window", wid, mx, my, "click", "3")
        time.sleep(0.3)
        xdo(xvfb, "key", "--window", wid, "F12")
        out.wait_for("saved:")
        shutil.copy(shot, tmp_path / "window-menu.png")
        with_menu = np.asarray(Image.open(shot).convert("RGB"))
        xdo(xvfb, "key", "--window", wid, "Escape")       # closes the pop-up
        time.sleep(0.3)
        # Resize: the image follows with the right aspect (C4.4): it is the headless render at the new size.
        xdo(xvfb, "windowsize", wid, 200, H)
        time.sleep(0.5)
        xdo(xvfb, "key", "--window", wid, "F12")
        out.wait_for("saved:")
        resized = np.asarray(Image.open(shot).convert("RGB"))
    err = "\n".join(v.err.all())
    assert "Traceback" not in err and "warning" not in err, err
    assert selected.shape == (H, W, 3)
    # The window shows the renderer's own frame: away from the overlays it is the headless image.
    rows = slice(80, 200)
    keep = ~silhouette[rows]
    diff = np.abs(selected[rows].astype(int) - image[rows, :, :3].astype(int)).max(-1)
    assert (diff[keep] > 2).mean() < 0.001
    # The selection is tinted towards orange.
    tint = selected[mask].astype(int) - image[mask][:, :3].astype(int)
    assert tint[:, 0].mean() > 30
    narrow, _, narrow_sil = plain_render_and_ids(200, H)
    assert resized.shape == (H, 200, 3)
    diff = np.abs(resized[rows].astype(int) - narrow[rows, :, :3].astype(int)).max(-1)
    assert (diff[~narrow_sil[rows]] > 2).mean() < 0.001
    # The pop-up menu is drawn at the cursor (imgui's dark popup background) and was not there before.
    box = with_menu[my + 4:my + 20, mx + 4:mx + 40].astype(int)
    assert box.mean() < 90 and selected[my + 4:my + 20, mx + 4:mx + 40].mean() > 90


PLAIN_APP = """
from sintesis.app import App, run
app = App(96, 64, title="listing 1.1")
state = {"ticks": 0, "sizes": []}
app.on_display(lambda: app.ctx.clear(1.0, 0.0, 0.0))
app.on_reshape(lambda w, h: state["sizes"].append((w, h)))

def tick(n):
    state["ticks"] += 1
    app.post_redisplay()
    if n < 3:
        app.timer(50, tick, n + 1)     # re-arm, as section 12.2 says
    else:
        app.quit()

app.timer(50, tick, 0)
rc = run(app, max_seconds=10)
print(rc, state["ticks"], app.frames_drawn >= 4, state["sizes"])
"""


def test_a_glut_style_app_runs_its_timers_in_a_window(xvfb, tmp_path):
    env = {**os.environ, "DISPLAY": xvfb}
    done = subprocess.run([sys.executable, "-c", PLAIN_APP], env=env, capture_output=True, text=True, timeout=20,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split("\n")[-2] == "0 4 True [(96, 64)]"

"""The overlays in the real window (Xvfb): every character drawn is in the font, nothing is clipped
from the first frame on (issue 17), and ``--samples`` beyond the driver's is noted, not an error.

Skipped where Xvfb, xdotool or the viewer's packages are missing (``make system`` installs the first two).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest


pytestmark = pytest.mark.window

SCENE = """
menu = [
  { label = "Giro \u221245\u00b0", add = { "angle" = -45.0 } },
  { label = "Sub\u2026", items = [ { label = "\u03b8 \u2192 0", set = { "angle" = 0.0 } } ] },
]

[render]
size = [640, 480]

[params]
angle = { value = 0.0, keys = ["a", "d"], label = "\u03b8 \u2212 giro (grados)" }

[[objects]]
mesh = "cube"
color = [0.8, 0.2, 0.1]
transform = [{ rotate_y = "angle" }]
"""

# Draws the first frames of a viewer with the help shown and then the pop-up menu open; records
# every string imgui is given to draw and, after each frame, whether an overlay clips its text.
SCRIPT = r"""
import json, sys
from pathlib import Path
from imgui_bundle import imgui
from sintesis.app.viewer import Viewer
from sintesis.app.window import Window
from sintesis.scene import load_scene

drawn, missing = [], set()

class Recording:
    def __getattr__(self, name):
        real = getattr(imgui, name)
        if name not in ("text", "text_unformatted", "menu_item_simple", "begin_menu", "begin"):
            return real
        def call(label, *a, **k):
            text = label.split("##")[0]
            drawn.append(text)
            font = imgui.get_font()
            missing.update(c for c in text if not font.is_glyph_in_font(ord(c)))
            return real(label, *a, **k)
        return call

v = Viewer(load_scene(Path(sys.argv[1])), 640, 480, screenshot="shot.png")
w = Window(v, samples=0, visible=True)
w.imgui = Recording()
v.show_help = True
frames = []
for i in range(12):
    if i == 3:
        v.dispatch_mouse("right", "down", 200, 200)   # the pop-up menu, over the next frames
    w.frame()
    state = {}
    for name in ("##status", "##params", "Keys (F1 to close)"):
        win = imgui.internal.find_window_by_name(name)
        if win is None or not win.active:
            state[name] = "not drawn"
            continue
        m, clip = win.dc.cursor_max_pos, win.inner_clip_rect
        state[name] = "ok" if (m.x <= clip.max.x + 0.01 and m.y <= clip.max.y + 0.01) else \
            f"clipped: content to ({m.x:.0f}, {m.y:.0f}), visible to ({clip.max.x:.0f}, {clip.max.y:.0f})"
    frames.append(state)
w.close()
print(json.dumps({"frames": frames, "drawn": drawn, "missing": sorted(missing)}))
"""


def test_overlay_text_is_all_in_the_font_and_unclipped_from_the_first_frame(xvfb, tmp_path):
    (tmp_path / "hud.toml").write_text(SCENE, encoding="utf-8")
    env = {**os.environ, "DISPLAY": xvfb}
    env.pop("SINTESIS_GL_BACKEND", None)
    done = subprocess.run([sys.executable, "-c", SCRIPT, "hud.toml"], env=env, capture_output=True, text=True,
                          timeout=60, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["missing"] == [], result["missing"]
    drawn = set(result["drawn"])
    assert "parallel / perspective" in drawn
    assert "theta - giro (grados) - / +" in drawn          # the scene's label, spelt in the font
    assert {"Giro -45°", "Sub...", "Perspective"} <= drawn  # the pop-up menu's labels too
    for i, state in enumerate(result["frames"]):
        assert set(state.values()) == {"ok"}, (i, state)    # drawn, whole, in the very first frame too


def test_view_with_more_samples_than_the_driver_notes_it(xvfb, tmp_path):
    (tmp_path / "hud.toml").write_text(SCENE, encoding="utf-8")
    env = {**os.environ, "DISPLAY": xvfb}
    env.pop("SINTESIS_GL_BACKEND", None)
    done = subprocess.run([sys.executable, "-m", "sintesis.cli", "view", "hud.toml", "--size", "160x120",
                           "--samples", "256", "--max-seconds", "1"], env=env, capture_output=True, text=True,
                          timeout=60, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("sintesis view: note: 256 samples asked for, this OpenGL driver gives ")
    assert "Traceback" not in done.stderr and "error" not in done.stderr

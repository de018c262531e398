"""Figure 10.1 headless: the viewer's pop-up menu (Listing 10.1) drawn into an offscreen frame.

imgui lays the menu out with the window's own drawing code (``app/popup.py``) in a context with no
window; its draw lists go through ``gl/draw_lists.py`` into the renderer's target. The image must
hold every entry of the menu model, on the row imgui laid it out on, with the entry under the
cursor highlighted, and be made with no display at all.
"""

from __future__ import annotations

import os
import struct
import subprocess
import sys

import numpy as np
import pytest

from sintesis.gl.draw_lists import DrawCommand, DrawList, DrawListRenderer
from sintesis.gl.target import RenderTarget

from ..conftest import EXAMPLES, ROOT

W, H = 256, 192
CLICK = (8, 88)


def _needs_imgui():
    pytest.importorskip("imgui_bundle", reason="the pop-up menu is laid out by imgui (the viewer extra)")


def _quad(x0, y0, x1, y1, rgba, base):
    v = b"".join(struct.pack("<4f4B", x, y, 0.5, 0.5, *rgba) for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)))
    i = struct.pack("<6I", base, base + 1, base + 2, base, base + 2, base + 3)
    return v, i


def test_draw_lists_are_top_down_clipped_and_blended(ctx):
    red, ri = _quad(10, 10, 30, 20, (255, 0, 0, 255), 0)
    green, gi = _quad(0, 0, 64, 64, (0, 255, 0, 255), 4)
    half, hi = _quad(0, 50, 20, 60, (255, 255, 255, 128), 8)
    lists = [DrawList(red + green + half, ri + gi + hi, [
        DrawCommand(1, (0, 0, 64, 64), 6, 0),
        DrawCommand(1, (40, 40, 50, 60), 6, 6),  # the full-size quad, clipped to a 10 × 20 box
        DrawCommand(1, (0, 0, 64, 64), 6, 12)])]
    with RenderTarget(ctx, 64, 64) as target, DrawListRenderer(ctx) as dl:
        target.clear((0.0, 0.0, 0.0, 1.0))
        dl.set_texture(1, np.full((2, 2, 4), 255, np.uint8))
        assert dl.draw(target.fbo, lists, (64, 64)) == 3
        img = target.read()[..., :3].astype(int)
    expect = np.zeros((64, 64, 3), int)
    expect[10:20, 10:30] = (255, 0, 0)       # row 0 is the top, as imgui lays out
    expect[40:60, 40:50] = (0, 255, 0)
    expect[50:60, 0:20] = 128                 # alpha 128 over black
    assert np.abs(img - expect).max() <= 1


def _menu_image():
    _needs_imgui()
    from sintesis.app.popup import draw_open_menu
    from sintesis.app.viewer import Viewer
    from sintesis.render import Renderer
    from sintesis.scene import load_scene
    viewer = Viewer(load_scene(EXAMPLES / "scenes" / "crane.toml"), W, H, out=lambda s: None)
    with Renderer(W, H) as r:
        viewer.attach_renderer(r)
        viewer.render()
        plain = r.target.read()[..., :3].astype(int)
        viewer.dispatch_mouse("right", "down", *CLICK)   # the right button opens the menu (glutAttachMenu)
        viewer.render()
        rows = draw_open_menu(r, viewer, hover=("Parallel", "Top"))
        image = r.target.read()[..., :3].astype(int)
    return viewer, plain, image, rows


def _text_columns(image, row):
    """The columns of the row's rectangle with text pixels (white on the dark pop-up), left cluster only."""
    x0, y0, x1, y1 = (int(round(v)) for v in row.rect)
    box = image[y0:y1, x0:x1]
    bright = box.min(-1) > 128
    cols = np.nonzero(bright.any(0))[0]
    rows = np.nonzero(bright.any(1))[0]
    if len(cols) == 0:
        return cols, rows, box, bright
    gaps = np.nonzero(np.diff(cols) > 12)[0]   # a submenu's arrow sits apart at the right
    if len(gaps):
        cols = cols[:gaps[0] + 1]
    return cols, rows, box, bright


def test_the_menu_drawn_headless_holds_every_entry_where_imgui_laid_it_out(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    from sintesis.app.window import display_problem
    assert display_problem() is not None or not sys.platform.startswith("linux")  # no window could open here
    viewer, plain, image, rows = _menu_image()

    # The rows are the menu model's: Listing 10.1's entries, a separator, the crane's own, and the
    # Parallel submenu (Front, Top, Side) opened by the cursor resting on it.
    top = [r for r in rows if r.level == 0]
    assert [r.label for r in top if r.kind != "separator"] == viewer.menu.labels
    assert sum(r.kind == "separator" for r in top) == sum(e.separator for e in viewer.menu.entries) == 1
    parallel = viewer.menu.find("Parallel")[1].submenu
    sub = [r for r in rows if r.level == 1]
    assert [r.path for r in sub] == [("Parallel", label) for label in parallel.labels]
    assert not any(r.level > 1 for r in rows)               # Load ▸ stays closed
    assert [r.path for r in rows if r.highlighted] == [("Parallel",), ("Parallel", "Top")]

    # The pop-up opens at the cursor, its rows one under the other, the submenu beside its entry.
    first = top[0].rect
    assert CLICK[0] <= first[0] <= CLICK[0] + 12 and CLICK[1] <= first[1] <= CLICK[1] + 12
    entries = [r for r in top if r.kind != "separator"]
    assert all(b.rect[1] >= a.rect[3] - 0.5 for a, b in zip(entries, entries[1:]))
    opener = next(r for r in top if r.label == "Parallel")
    assert sub[0].rect[0] >= opener.rect[2] and abs(sub[0].rect[1] - opener.rect[1]) <= 1

    # Each entry's text is in the image on its row: as wide as imgui measured it, from the row's left.
    for r in rows:
        if r.kind == "separator":
            continue
        cols, text_rows, box, bright = _text_columns(image, r)
        assert len(cols), f"no text on the row of {r.path}"
        assert 0 <= cols[0] <= 8, (r.path, cols[0])
        width = cols[-1] - cols[0] + 1  # the last glyph may be narrower than its advance (an "l")
        assert r.text_size[0] - 7 <= width <= r.text_size[0], (r.path, width, r.text_size)
        assert text_rows[0] >= 1 and text_rows[-1] <= box.shape[0] - 2, (r.path, text_rows)
        assert text_rows[-1] - text_rows[0] + 1 <= r.text_size[1]
        # The entry under the cursor is lit in imgui's hover blue; the others are the dark pop-up.
        back = box[~bright].mean(0)
        if r.path == ("Parallel", "Top"):
            assert back[2] > 150 and back[2] - back[0] > 100, back
        elif r.path == ("Parallel",):     # the open submenu's entry: imgui's fainter header blue
            assert back[2] - back[0] > 30 and back[2] < 150, back
        else:
            assert back.max() < 60 and back.max() - back.min() < 10, (r.path, back)

    # The menu only covers its windows: away from them the frame is the scene as rendered.
    right = max(r.rect[2] for r in rows) + 8
    bottom = max(r.rect[3] for r in rows) + 8
    assert (image[:, int(right):] == plain[:, int(right):]).all()
    assert (image[int(bottom):] == plain[int(bottom):]).all()
    x, y = CLICK[0] - 1, CLICK[1] - 1  # the pop-up's border straddles its corner pixel
    assert (image[:y] == plain[:y]).all() and (image[:, :x] == plain[:, :x]).all()
    assert np.abs(image - plain).max(-1).astype(bool).mean() > 0.1


def test_figure_10_1_is_made_with_no_display(tmp_path):
    _needs_imgui()
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT / "src"), env.get("PYTHONPATH")]))
    out = tmp_path / "figure.npy"
    script = ("import numpy\n"
              "try:\n"
              "    import glfw\n"
              "    def refuse(*a, **k):\n"
              "        raise SystemExit('a window was asked for')\n"
              "    glfw.init = glfw.create_window = refuse\n"
              "except ImportError:\n"
              "    pass\n"
              "from sintesis.gallery import entries\n"
              "e = next(e for e in entries() if e.id == 'figure-10.1')\n"
              f"numpy.save({str(out)!r}, e.render())\n"
              "print(e.spec, e.source)\n")
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split("\n")[-2] == "('C10.2',) Figure 10.1, Listing 10.1"
    img = np.load(out)
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[1] >= 256 and img[..., :3].std() > 2


def test_layout_scales_and_names_a_missing_entry():
    _needs_imgui()
    from sintesis.app.menus import listing_10_1
    from sintesis.app.popup import lay_out_menu
    from sintesis.errors import SceneError
    menu = listing_10_1(lambda value: None)
    one = lay_out_menu(menu, (10, 10), (W, H), hover=("Parallel",))
    two = lay_out_menu(menu, (20, 20), (2 * W, 2 * H), hover=("Parallel",), scale=2)
    assert [r.path for r in one] == [r.path for r in two] == [
        ("Perspective",), ("Parallel",), ("Parallel", "Front"), ("Parallel", "Top"), ("Parallel", "Side"), ("Exit",)]
    for a, b in zip(one, two):
        assert b.text_size == pytest.approx((2 * a.text_size[0], 2 * a.text_size[1]), abs=2)
        assert b.rect[3] - b.rect[1] == pytest.approx(2 * (a.rect[3] - a.rect[1]), abs=2)
    with pytest.raises(SceneError, match=r"Parallel has no entry 'Oblique' \(entries: Front, Top, Side\)"):
        lay_out_menu(menu, (10, 10), (W, H), hover=("Parallel", "Oblique"))

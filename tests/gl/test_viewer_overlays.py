"""The ``[debug]`` overlays in the viewer's frame: drawn by the renderer, where the scene camera puts
them, and hidden and shown again by F2 (listed in the help, reserved from the scene's keys).

``tests/window/test_overlays_window.py`` checks the same pixels in the real window.
"""

from __future__ import annotations

import numpy as np
import pytest

from sintesis.errors import SceneError
from sintesis.scene import load_scene
from sintesis.scene.sections.debug import AXIS_COLORS

W, H = 320, 240
SCENE = """
[render]
size = [320, 240]
background = [1.0, 1.0, 1.0]

[camera]
eye = [2.5, 2.0, 3.5]
target = [0.0, 0.0, 0.0]
fovy = 45.0

[[objects]]
name = "box"
mesh = "cube"
color = [0.5, 0.5, 0.5]
transform = [{ translate = [-1.6, 0.0, -1.6] }, { scale = 0.3 }]

[debug]
axes = true
width = 3.0
"""
ALONG = (0.3, 0.5, 0.7)  # where on each axis (of length 1) the pixels are checked: the shaft, not the head


def axis_pixels(scene, w: int = W, h: int = H) -> dict[int, list[tuple[int, int]]]:
    """Axis k → the (x, y) pixels (y from the top) of points along it, through the scene camera's P·V."""
    cam = scene.camera
    clip_from_world = np.asarray(cam.projection_matrix(w / h), float) @ np.asarray(cam.view_matrix(), float)
    out = {}
    for k in range(3):
        pts = []
        for t in ALONG:
            p = np.zeros(4)
            p[k], p[3] = t, 1.0
            c = clip_from_world @ p
            ndc = c[:3] / c[3]
            pts.append((int((ndc[0] + 1) / 2 * w), int((1 - ndc[1]) / 2 * h)))
        out[k] = pts
    return out


def near(image: np.ndarray, xy: tuple[int, int], color, tol: int = 40, r: int = 1) -> bool:
    """Whether a pixel within ``r`` of ``xy`` has ``color`` (0–1 floats) to within ``tol`` levels."""
    x, y = xy
    box = image[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1, :3].astype(int)
    want = np.round(np.asarray(color) * 255).astype(int)
    return bool((np.abs(box - want).max(-1) <= tol).any())


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "axes.toml"
    path.write_text(SCENE, encoding="utf-8")
    return path


def test_the_viewer_draws_the_axes_where_the_camera_puts_them_and_f2_hides_them(scene_file):
    from sintesis.app.viewer import Viewer
    from sintesis.render import Renderer
    scene = load_scene(scene_file)
    pixels = axis_pixels(scene)
    assert all(0 <= x < W and 30 <= y < H - 10 for pts in pixels.values() for x, y in pts)  # clear of the HUD
    viewer = Viewer(load_scene(scene_file), W, H, out=lambda s: None)
    with Renderer(W, H) as r:
        viewer.attach_renderer(r)
        viewer.render()
        shown = r.target.read()
        assert viewer.dispatch_special("F2", 0, 0) is not False and not viewer.show_overlays
        viewer.render()
        hidden = r.target.read()
        viewer.dispatch_special("F2", 0, 0)
        viewer.render()
        again = r.target.read()
        plain = r.render(load_scene(scene_file))  # the same frame headless: the viewer adds nothing of its own
    for k, pts in pixels.items():
        for xy in pts:
            assert near(shown, xy, AXIS_COLORS[k]), (k, xy, shown[xy[1], xy[0]])
            assert near(hidden, xy, (1.0, 1.0, 1.0), tol=2, r=0), (k, xy, hidden[xy[1], xy[0]])
    assert (again == shown).all() and (plain == shown).all()
    assert "debug" in viewer.scene.extras  # F2 hides the section for the frame, the scene keeps it


def test_f2_is_in_the_help_and_reserved_from_the_scene_keys(scene_file):
    from sintesis.app.viewer import Viewer
    help_rows = dict(Viewer(load_scene(scene_file), W, H, out=lambda s: None).help_lines())
    assert help_rows["F2"] == "overlays ([debug]) on / off"
    with pytest.raises(SceneError, match="overlays key"):
        Viewer(_with_f2_key(scene_file), W, H, out=lambda s: None)


def _with_f2_key(scene_file):
    scene_file.write_text(SCENE + '\n[params]\na = { value = 0.0, keys = ["F2", "e"] }\n', encoding="utf-8")
    return load_scene(scene_file)

"""Gallery entries show what their captions say (beyond matching their reference images)."""

import numpy as np

from sintesis.gallery import entries

ENTRIES = {e.id: e for e in entries()}


def halves(img, width):
    """The two panels of a two-panel entry (compose.tile: panels side by side, 4 pixels apart), captions off."""
    rgb = img[..., :3].astype(int)
    h = rgb.shape[0] - 17  # the caption strip under each panel (11-point text + 6)
    return rgb[:h, :width], rgb[:h, width + 4:2 * width + 4]


def test_listing_1_1_clears_the_window_to_yellow():
    img = ENTRIES["listing-1.1"].render()
    assert (img[..., :3] == (255, 255, 0)).all()  # glClearColor(1, 1, 0, 1)


def test_exercise_5_1_gouraud_and_phong_differ():
    gouraud, phong = halves(ENTRIES["exercise-5.1"].render(), 160)
    assert gouraud.shape == phong.shape == (120, 160, 3)
    differ = np.abs(gouraud - phong).max(-1) > 10
    assert differ.sum() > 1500, f"only {differ.sum()} pixels differ by more than 10 levels"


def test_the_clipping_entry_cuts_the_crane():
    full, cut = halves(ENTRIES["clipping"].render(), 160)

    def crane(p):  # the yellow mast and jib
        r, g, b = p[..., 0], p[..., 1], p[..., 2]
        return int(((r > g) & (g > b + 40) & (r > 60)).sum())

    assert crane(full) > 300
    assert 0.3 * crane(full) < crane(cut) < 0.8 * crane(full)  # cut, not gone


def test_figure_6_3_turns_the_texture_seam_away_from_the_camera():
    from sintesis.gallery.ch06 import figure_6_3_scene
    from sintesis.transforms import transform_points
    scene = figure_6_3_scene("mesh")
    item = scene.collect()[0]
    u = item.mesh.attributes["texcoord"][:, 0]
    seam = transform_points(item.model, item.mesh.positions[(u == 0) | (u == 1)])
    eye = np.asarray(scene.camera.eye, float)
    towards_eye = eye[[0, 2]] / np.linalg.norm(eye[[0, 2]])
    side = seam[:, [0, 2]]
    r = np.linalg.norm(side, axis=1, keepdims=True)
    side = (side / np.maximum(r, 1e-9))[r[:, 0] > 1e-3]  # the poles are on every meridian
    assert len(side) > 10
    assert (side @ towards_eye < -0.99).all()  # the meridian on the far side of the sphere

"""``sintesis view model.obj``: a mesh file opens in the window as ``sintesis render model.obj`` draws it."""

from __future__ import annotations

import numpy as np
import pytest

from .viewer_process import viewing

pytestmark = pytest.mark.window


def test_view_a_mesh_file_shows_it_lit_and_framed(xvfb, tmp_path):
    import trimesh
    box = trimesh.creation.box(extents=(2.0, 1.0, 3.0))
    box.apply_translation((10.0, -4.0, 7.0))
    box.export(tmp_path / "box.stl")
    shot = tmp_path / "shot.png"
    with viewing(xvfb, tmp_path / "box.stl", tmp_path, "--size", "160x120", "--screenshot", shot) as v:
        img = v.shot(shot, "mesh-file")
    bg = img[0, 0]
    fg = np.abs(img - bg).sum(axis=2) > 30
    assert 0.1 < fg.mean() < 0.9, fg.mean()  # the box, framed
    grey = img.sum(axis=2)[fg]
    assert grey.mean() > 120 and grey.max() - grey.min() > 60  # lit, faces of different brightness

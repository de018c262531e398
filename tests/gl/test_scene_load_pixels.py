"""A scene file built by the fast loader renders the same pixels as the one the plain loader builds."""

from __future__ import annotations

import numpy as np

from sintesis.render import Renderer
from tests.unit.test_scene_load_fast import SCENE, build, reference_loader


def test_fast_loader_same_pixels(tmp_path):
    fast = build(SCENE, tmp_path / "s.toml")
    with reference_loader():
        plain = build(SCENE, tmp_path / "s.toml")
    with Renderer(160, 120) as r:
        a = r.render(fast)
    with Renderer(160, 120) as r:
        b = r.render(plain)
    assert (a[..., :3] != a[0, 0, :3]).any(axis=-1).mean() > 0.05  # the objects are in the picture
    np.testing.assert_array_equal(a, b)

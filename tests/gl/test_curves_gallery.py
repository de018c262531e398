"""Chapter 11 gallery entries render through the renderer: small, not blank, the curves visible."""

import numpy as np
import pytest

from sintesis.gallery import entries

CH11 = [e for e in entries() if e.chapter == 11]


def test_chapter_11_has_its_figures():
    ids = {e.id for e in CH11}
    assert {"fig-11.1", "fig-11.2", "fig-1.1-teapot", "curves-11.2-11.4", "bspline-open-closed",
            "patches-hermite-bspline"} <= ids


@pytest.mark.parametrize("e", CH11, ids=[e.id for e in CH11])
def test_entry_renders_something(e):
    img = e.render()
    assert img.shape[0] <= 256 and img.shape[1] <= 256
    rgb = img[..., :3].astype(int)
    ink = np.any(np.abs(rgb - 255) > 40, axis=-1).mean()  # pixels far from the white background
    assert 0.02 < ink < 0.8


def test_teapot_figure_is_drawn_where_the_teapot_is():
    img = next(e for e in CH11 if e.id == "fig-1.1-teapot").render()[..., :3].astype(int)
    left = img[:124, :124]
    # The shaded (orange) teapot covers a good part of its panel and is lit (not one flat colour).
    orange = (left[..., 0] > left[..., 2] + 40)
    assert orange.mean() > 0.15
    assert left[orange][:, 0].std() > 10

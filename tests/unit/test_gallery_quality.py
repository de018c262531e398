"""The gallery's drawing scale (``sintesis.gallery.readable``) without GL: the setting, the sizes it gives,
and captions and gaps that grow with it."""

from __future__ import annotations

import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.gallery import Quality, magnify, px, quality, readable, readable_scale
from sintesis.gallery.compose import label, tile


def test_the_default_is_the_tests_size():
    assert quality() == Quality(1, 0)
    assert px(11) == 11 and px(4.0) == 4.0


def test_readable_sets_the_scale_and_samples_for_its_block_only():
    with readable(3, 4) as q:
        assert q == quality() == Quality(3, 4)
        assert px(11) == 33 and px(6.0) == 18.0
        with readable(1, 0):
            assert px(11) == 11
        assert px(11) == 33
    assert quality() == Quality(1, 0)


@pytest.mark.parametrize("scale, samples", [(0, 4), (1.5, 4), (2, -1)])
def test_readable_refuses_what_is_not_a_scale(scale, samples):
    with pytest.raises(ParameterError):
        with readable(scale, samples):
            pass


@pytest.mark.parametrize("shape, scale", [
    ((128, 128, 4), 4),   # 512 on the long side
    ((96, 128, 3), 4),
    ((192, 256, 3), 2),
    ((129, 576, 3), 2),   # long enough already: twice, at least
    ((113, 496, 3), 3),   # a strip: 256 on the short side
    ((380, 480, 4), 2),
])
def test_readable_scale(shape, scale):
    assert readable_scale(shape) == scale
    h, w = shape[:2]
    assert max(h, w) * scale >= 512 and min(h, w) * scale >= 256


def test_magnify_repeats_pixels_at_the_scale():
    img = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    assert magnify(img) is img
    with readable(3):
        big = magnify(img)
    assert big.shape == (6, 9, 3)
    assert (big[::3, ::3] == img).all() and (big[2::3, 2::3] == img).all()


def test_captions_and_gaps_scale_with_the_pictures():
    panels = [np.zeros((20, 30, 3), np.uint8), np.zeros((20, 30, 3), np.uint8)]
    small = tile(panels, ["a", "b"])
    assert small.shape == (20 + 17, 2 * 30 + 4, 3)  # 11-pixel text + 6; a 4-pixel gap
    with readable(2):
        big = tile([magnify(p) for p in panels], ["a", "b"])
        one = label(magnify(panels[0]), "a")
    assert big.shape == (2 * small.shape[0], 2 * small.shape[1], 3)
    assert one.shape == (2 * 37, 60, 3)
    assert big[:40, 60:68].min() == 255  # the gap, twice as wide

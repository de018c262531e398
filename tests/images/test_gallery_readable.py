"""Gallery entries drawn readable (``sintesis gallery``, the docs) are the pictures the image tests compare,
larger: at least 512 pixels on the long side and, averaged back down to the small size, close to the small
render (a loose tolerance: captions are set again at the larger size, edges are multisampled, textures
filtered at the new size; it shows the same scene is drawn, where another entry's picture is far off).

A few entries stand for the ways entries draw: an example scene file (``render_file``), a tile of
scene-file panels (the mirror), a tile with pixel-exact panels (figure 1.3's fragments), a scene at its
own size with ``[debug]`` overlays, one renderer for several images and picking, and image processing,
on a resized photograph and magnified pixel by pixel (the convolutions).
"""

from __future__ import annotations

import numpy as np
import pytest

from sintesis.gallery import entries, readable_scale
from sintesis.images import read_image

ENTRIES = {e.id: e for e in entries()}
CASES = ["exercise-3.2", "figure-7.2-7.3", "figure-1.3", "figure-3.3", "section-10.3-ids", "figure-9.1",
         "table-9.1"]
MEAN_LEVELS, FAR, FAR_FRACTION = 8.0, 64, 0.05


def _down(image: np.ndarray, k: int) -> np.ndarray:
    h, w = image.shape[0] // k, image.shape[1] // k
    return image[..., :3].reshape(h, k, w, k, 3).astype(np.float64).mean(axis=(1, 3))


def _distance(big: np.ndarray, small: np.ndarray, k: int) -> tuple[float, float]:
    d = np.abs(_down(big, k) - small[..., :3]).max(axis=-1)
    return float(d.mean()), float(np.mean(d > FAR))


@pytest.mark.parametrize("entry_id", CASES)
def test_a_readable_entry_is_the_small_picture_larger(entry_id):
    entry = ENTRIES[entry_id]
    small = entry.render()
    big = entry.render_readable()
    k = readable_scale(small.shape)
    assert max(big.shape[:2]) >= 512 and min(big.shape[:2]) >= 256
    assert big.shape[:2] == (small.shape[0] * k, small.shape[1] * k), "every size scaled by the same whole factor"
    assert big.shape[2] == small.shape[2]
    mean, far = _distance(big, small, k)
    assert mean <= MEAN_LEVELS and far <= FAR_FRACTION, \
        f"{entry_id}: averaged down, {mean:.2f} levels apart on average, {far:.2%} of pixels beyond {FAR}"
    assert entry.render().tobytes() == small.tobytes(), "after the readable block, the small size again"


def test_the_tolerance_tells_entries_apart():
    big, other = ENTRIES["figure-7.2-7.3"].render_readable(), ENTRIES["figure-7.1"].render()  # both 392 × 145
    k = readable_scale(other.shape)
    mean, far = _distance(big, other, k)
    assert mean > 4 * MEAN_LEVELS and far > 4 * FAR_FRACTION


def test_sintesis_gallery_writes_readable_images_and_small_ones_on_request(run_cli, tmp_path):
    code, out, err = run_cli("gallery", "--only", "exercise-3.2", "-o", tmp_path / "big")
    assert code == 0, err
    big = read_image(tmp_path / "big" / "exercise-3.2.png")
    assert max(big.shape[:2]) >= 512
    assert "576x576" in out
    code, out, err = run_cli("gallery", "--only", "exercise-3.2", "--small", "-o", tmp_path / "small")
    assert code == 0, err
    small = read_image(tmp_path / "small" / "exercise-3.2.png", channels=4)
    assert small.shape == ENTRIES["exercise-3.2"].render().shape
    assert "image-rendering:pixelated" in (tmp_path / "small" / "index.html").read_text(encoding="utf-8")

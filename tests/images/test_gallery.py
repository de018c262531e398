"""Every gallery entry against its reference image.

8-bit RGBA compared with a tolerance of 2 levels per channel and at most 0.1 %
of pixels beyond it (per-entry overrides in ``Entry.tolerance``). On failure the
actual image and a magnified difference go to ``tests/images/failures/``.
References are compared only where the renderer is llvmpipe; elsewhere the
entries just run. Regenerate with ``SINTESIS_UPDATE_REFERENCES=1 make test``
(or ``pytest tests/images``) and look at every image before committing.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from sintesis.gallery import entries
from sintesis.images import read_image, write_image

HERE = Path(__file__).resolve().parent
REFERENCES = HERE / "reference"
FAILURES = HERE / "failures"
UPDATE = os.environ.get("SINTESIS_UPDATE_REFERENCES") == "1"
ENTRIES = entries()


def test_there_are_entries_for_every_chapter_done():
    chapters = {e.chapter for e in ENTRIES}
    assert {1, 2, 3, 4, 5} <= chapters


def test_entry_ids_are_unique_and_named():
    ids = [e.id for e in ENTRIES]
    assert len(ids) == len(set(ids))
    assert all(e.title and e.spec for e in ENTRIES)


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.id for e in ENTRIES])
def test_gallery_entry_matches_reference(entry):
    from sintesis.gl.context import is_llvmpipe
    img = entry.render()
    assert max(img.shape[:2]) <= 600, "gallery entries stay small"
    rgb = img[..., :3].astype(np.int16)
    assert rgb.std() > 2.0, "the image is blank"  # a black or empty frame is a failure
    ref_path = REFERENCES / f"{entry.id}.png"
    if UPDATE:
        write_image(ref_path, img)
        return
    if not is_llvmpipe():
        pytest.skip("reference images are compared on llvmpipe only")
    assert ref_path.is_file(), f"no reference for {entry.id}: run with SINTESIS_UPDATE_REFERENCES=1 and look at it"
    ref = read_image(ref_path, channels=img.shape[2])
    assert ref.shape == img.shape, f"size changed: {img.shape} vs reference {ref.shape}"
    tol = entry.tolerance.get("levels", 2)
    frac = entry.tolerance.get("fraction", 0.001)
    diff = np.abs(img.astype(np.int16) - ref.astype(np.int16)).max(axis=-1)
    bad = float(np.mean(diff > tol))
    if bad > frac:
        FAILURES.mkdir(exist_ok=True)
        write_image(FAILURES / f"{entry.id}.actual.png", img)
        write_image(FAILURES / f"{entry.id}.diff.png", np.clip(diff * 16, 0, 255).astype(np.uint8))
        pytest.fail(f"{entry.id}: {bad:.3%} of pixels differ by more than {tol} levels "
                    f"(allowed {frac:.1%}); see {FAILURES}")

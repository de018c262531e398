"""A chain's per-pixel effects are fused into fewer passes and give the pixels of the effects run one by one."""

import numpy as np
import pytest
import scipy.ndimage as ndi

from sintesis import imaging
from sintesis.passes.image.color import Brightness, Grayscale, Negative
from sintesis.passes.image.convolution import Convolution
from sintesis.passes.image.fusion import Points, fuse
from sintesis.passes.image.geometric import Flip

RNG = np.random.default_rng(11)
IMAGE = RNG.integers(0, 256, (97, 131, 4), dtype=np.uint8)
GAUSS5 = np.outer([1, 4, 6, 4, 1], [1, 4, 6, 4, 1]) / 256.0

CHAINS = {
    "grey-edges-bright": ["grayscale", ("convolve", "edges"), ("brightness", 1.6)],
    "three points": ["negative", ("brightness", 1.3), "grayscale"],
    "bright-blur-neg-bright": [("brightness", 0.7), ("convolve", "blur"), "negative", ("brightness", 2.0)],
    "sharpen-bright": [("convolve", "sharpen"), ("brightness", 1.6)],
    "separable inside": [("brightness", 1.2), ("convolve", GAUSS5), "negative"],
    "point after flip": [("brightness", 1.5), ("flip", "vertical"), "negative", "grayscale"],
    "two negatives": ["negative", "negative"],
}


def one_by_one(image, steps):
    for s in steps:
        image = imaging.chain(image, [s])
    return image


@pytest.mark.parametrize("name", sorted(CHAINS))
@pytest.mark.parametrize("dtype", [np.uint8, np.float32])
def test_fused_chain_equals_the_effects_one_by_one(name, dtype):
    img = IMAGE if dtype == np.uint8 else IMAGE.astype(np.float32) / 255.0
    fused, single = imaging.chain(img, CHAINS[name]), one_by_one(img, CHAINS[name])
    assert fused.dtype == single.dtype == dtype
    if dtype == np.uint8:
        d = np.abs(fused.astype(np.int32) - single.astype(np.int32))
        assert d.max() <= 1 and (d > 0).mean() < 0.01, (d.max(), (d > 0).mean())  # ties may round apart
    else:
        np.testing.assert_allclose(fused, single, atol=2e-6)


def test_the_book_chain_matches_numpy_and_scipy():
    a = IMAGE
    grey = np.round(a[..., :3].astype(np.float64).mean(axis=2))
    e = np.clip(np.round(ndi.correlate(grey, imaging.PRESETS["edges"], mode="nearest")), 0, 255)
    ref = np.clip(np.round(e * 1.6), 0, 255)
    out = imaging.chain(a, CHAINS["grey-edges-bright"])
    d = np.abs(out[..., :3].astype(np.int32) - ref[..., None].astype(np.int32))
    assert d.max() <= 1 and (d > 0).mean() < 0.01
    assert np.array_equal(out[..., 3], a[..., 3])


def test_fuse_rewrites_the_chain():
    g, b, n = Grayscale(), Brightness(1.6), Negative()
    conv = Convolution("edges")
    out = fuse([g, conv, b])
    assert len(out) == 1 and isinstance(out[0], Convolution)
    assert out[0].pre == [g] and out[0].post == [b]
    assert conv.pre == [] and conv.post == []  # the pass given is not changed
    out = fuse([n, b, Flip("vertical"), g, b])
    assert [type(p) for p in out] == [Points, Flip, Points]
    assert out[0].steps == [n, b] and out[2].steps == [g, b]
    assert fuse([b]) == [b]  # a single effect runs its own shader


def test_fused_chain_is_one_pass_per_kernel(monkeypatch):
    from sintesis.passes.image import core
    draws = []
    real = core.fullscreen
    monkeypatch.setattr(core, "fullscreen", lambda *a, **k: (draws.append(a[1].name), real(*a, **k))[1])
    import sintesis.passes.image.convolution as conv_mod
    import sintesis.passes.image.fusion as fusion_mod
    monkeypatch.setattr(conv_mod, "fullscreen", core.fullscreen)
    monkeypatch.setattr(fusion_mod, "fullscreen", core.fullscreen)
    imaging.chain(IMAGE, CHAINS["grey-edges-bright"])
    assert draws == ["image/convolution"]
    draws.clear()
    imaging.chain(IMAGE, CHAINS["three points"])
    assert draws == ["image/points"]

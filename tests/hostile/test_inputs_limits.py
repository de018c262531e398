"""Limits checked from headers and file sizes, before the allocation (issue 20).

Each test makes the large read impossible to miss: the decoder, the reader or the builder is replaced
by one that fails the test, so the limit must be met before it would run.
"""

from __future__ import annotations

import io

import numpy as np
import pytest

from sintesis.limits import limit

from ._inputs import png_header, refused, scene


@pytest.fixture
def out(tmp_path):
    (tmp_path / "out").mkdir()
    return tmp_path / "out"


@pytest.fixture
def no_decoding(monkeypatch):
    """Pillow may read headers, never pixels."""
    from PIL import ImageFile

    def never(self, *a, **k):
        raise AssertionError("the image was decoded before its size was checked")
    monkeypatch.setattr(ImageFile.ImageFile, "load", never)


@pytest.mark.parametrize("size, words", [((20000, 16384), "SINTESIS_MAX_IMAGE_PIXELS"),  # 1.2× the limit
                                         ((100000, 100000), "SINTESIS_MAX_IMAGE_PIXELS"),  # over 2×
                                         ((20000, 8), "texture limit")])  # small, but wider than GL allows
def test_texture_sizes_are_checked_from_the_header(size, words, tmp_path, out, run_cli, no_decoding):
    (tmp_path / "big.png").write_bytes(png_header(*size))
    path = scene(tmp_path, 'texture = "big.png"\n')
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "big.png", words))
    w, h = size
    assert (f"{w * h:,} pixels" in line) if words.startswith("SINTESIS") else (f"{w}×{h}" in line), line


def test_image_command_checks_the_header(tmp_path, out, run_cli, no_decoding):
    (tmp_path / "big.png").write_bytes(png_header(20000, 16384))
    line = refused(run_cli, out, "negative", tmp_path / "big.png", "-o", out / "y.png", command="image",
                   names=("big.png", "SINTESIS_MAX_IMAGE_PIXELS"))
    assert f"{20000 * 16384:,} pixels" in line, line


@pytest.mark.parametrize("side", [16384, 60000])
def test_raw_rgb_size_is_checked_before_reading(side, tmp_path, out, run_cli, monkeypatch):
    raw = tmp_path / "sparse.rgb"
    with open(raw, "wb") as f:
        f.truncate(10 << 30)  # a sparse 10 GiB file: nothing on disk, MemoryError if read
    from pathlib import Path

    def never(self, *a, **k):
        raise AssertionError("the raw file was read before its size was checked")
    monkeypatch.setattr(Path, "read_bytes", never)
    path = scene(tmp_path, f'texture = {{ file = "sparse.rgb", width = {side}, height = {side} }}\n')
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "sparse.rgb"))
    # within the pixel limit the file's size on disk is against what the header says; over it, the limit
    assert (f"has {10 << 30} bytes, expected {side}×{side}×3" in line) if side * side <= limit("IMAGE_PIXELS") \
        else (f"{side}×{side} is over the image limit" in line), line


def _npy(path, shape, data=b"\0" * 64, descr="<f8"):
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": descr, "fortran_order": False, "shape": shape})
    path.write_bytes(buf.getvalue() + data)
    return path


@pytest.mark.parametrize("shape, words", [((100000, 100000, 2), "SINTESIS_MAX_ARRAY_BYTES"),  # 149 GiB
                                          ((3, 3, 2), "truncated")])
def test_npy_header_is_checked_before_loading(shape, words, tmp_path, out, run_cli, monkeypatch):
    f = _npy(tmp_path / "d.npy", shape)
    from PIL import Image
    Image.new("RGB", (16, 16), (200, 100, 50)).save(tmp_path / "a.png")

    def never(*a, **k):
        raise AssertionError("np.load ran before the header was checked")
    monkeypatch.setattr(np, "load", never)
    refused(run_cli, out, "warp", tmp_path / "a.png", "--displace", f, "--grid", "2x2", "-o", out / "w.png",
            command="image", names=("d.npy", words))


def test_npy_volume_header_is_checked(tmp_path, out, run_cli):
    """A sampler3D's .npy file goes through the same header check."""
    from sintesis.errors import SceneError
    from sintesis.scene.arrays import read_npy
    f = _npy(tmp_path / "v.npy", (4096, 4096, 4096))
    with pytest.raises(SceneError, match="SINTESIS_MAX_ARRAY_BYTES"):
        read_npy(f, "v.npy", SceneError)
    obj = tmp_path / "o.npy"
    np.save(obj, np.array([{}, 1], dtype=object), allow_pickle=True)
    with pytest.raises(SceneError, match="objects"):
        read_npy(obj, "o.npy", SceneError)
    ok = tmp_path / "ok.npy"
    np.save(ok, np.arange(24, dtype=np.float32).reshape(2, 3, 4))
    np.testing.assert_array_equal(read_npy(ok), np.arange(24, dtype=np.float32).reshape(2, 3, 4))


def test_object_count_is_checked_on_the_document(tmp_path, out, run_cli, monkeypatch):
    """Over SINTESIS_MAX_OBJECTS (children counted) is refused before one object is validated or built."""
    monkeypatch.setenv("SINTESIS_MAX_OBJECTS", "10")
    from sintesis.scene import schema

    def never(*a, **k):
        raise AssertionError("the document was validated before its objects were counted")
    monkeypatch.setattr(schema.SceneFile, "model_validate", never)
    nested = '{ mesh = "cube", children = [' + ", ".join(['{ mesh = "cube" }'] * 6) + '] }'
    path = scene(tmp_path, "children = [" + ", ".join([nested] * 2) + "]\n")  # 1 + 2 + 12 = 15 objects
    refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "SINTESIS_MAX_OBJECTS"))

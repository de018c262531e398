"""Frame outputs: sequence patterns, complete-file checks, videos read back with imageio."""

import numpy as np
import pytest

from sintesis.animation.video import (SequenceWriter, VideoWriter, check_pattern, frame_path, is_complete,
                                      output_kind, read_video, remove_stale_temporaries)
from sintesis.errors import ParameterError


def _frames(n, h=48, w=64):
    # Frame k is a flat grey of level 20·k: easy to recognise after lossy coding.
    return [np.full((h, w, 4), (20 * k, 20 * k, 20 * k, 255), np.uint8) for k in range(n)]


def test_kinds_and_patterns():
    assert output_kind("film.mp4") == "video" and output_kind("a.webm") == "video"
    assert output_kind("a.gif") == "gif"
    assert output_kind("frames/%04d.png") == "sequence"
    assert frame_path("frames/f_%04d.png", 7).name == "f_0007.png"
    assert frame_path("frames/100%%_%d.png", 3).name == "100%_3.png"
    for bad in ("frames/frame.png", "f/%d_%d.png", "%d/x.png", "f/%s.png", "film.mp4%d"):
        with pytest.raises(ParameterError):
            output_kind(bad) if not bad.endswith(".png") else check_pattern(bad)
    with pytest.raises(ParameterError, match="video"):
        output_kind("film.xyz")
    with pytest.raises(ParameterError, match="no frame number"):
        output_kind("film_%03d.mp4")


def test_sequence_writer_and_completeness(tmp_path):
    out = SequenceWriter(tmp_path / "seq" / "%03d.png")
    p = out.write(5, _frames(6)[5])
    assert p.name == "005.png" and is_complete(p)
    data = p.read_bytes()
    half = tmp_path / "seq" / "006.png"
    half.write_bytes(data[: len(data) // 2])
    assert not is_complete(half) and not is_complete(tmp_path / "seq" / "007.png")
    (tmp_path / "seq" / ".007.png.abc.png").write_bytes(b"partial")
    assert remove_stale_temporaries(tmp_path / "seq" / "007.png") == 1


@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_video_has_every_frame_in_order(tmp_path, suffix):
    path = tmp_path / f"film{suffix}"
    frames = _frames(10)
    with VideoWriter(path, fps=10) as v:
        for f in frames:
            v.append(f)
    back = read_video(path)
    assert back.shape == (10, 48, 64, 3)
    np.testing.assert_allclose(back.reshape(10, -1).mean(axis=1), [20 * k for k in range(10)], atol=3)
    assert not list(tmp_path.glob(".film*"))  # the temporary name is gone


def test_odd_size_is_padded_for_h264(tmp_path):
    path = tmp_path / "odd.mp4"
    with VideoWriter(path, fps=5) as v:
        for f in _frames(3, h=31, w=45):
            v.append(f)
    assert read_video(path).shape == (3, 32, 46, 3)


def test_failed_video_leaves_no_file(tmp_path):
    path = tmp_path / "broken.mp4"
    with pytest.raises(RuntimeError):
        with VideoWriter(path, fps=5) as v:
            v.append(_frames(1)[0])
            raise RuntimeError("render failed")
    assert not path.exists() and not list(tmp_path.iterdir())

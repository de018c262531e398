"""Ctrl-C during ``sintesis render`` leaves only complete files, and the exit status says so."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

from sintesis.images import read_image

from ..conftest import EXAMPLES


@pytest.mark.parametrize("delay", [0.6, 1.2, 2.0])
def test_sigint_leaves_no_partial_image(tmp_path, delay):
    out = tmp_path / "big.png"
    cmd = [sys.executable, "-m", "sintesis.cli", "render", str(EXAMPLES / "scenes" / "crane.toml"), "-o", str(out),
           "--size", "4096x4096"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(delay)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    files = sorted(p.name for p in tmp_path.iterdir())
    # Whatever the moment of the signal, no temporary file is left and an image there is whole.
    assert files in ([], ["big.png"]), f"left behind: {files}"
    if files:
        assert read_image(out).shape == (4096, 4096, 4)
    if proc.returncode == 0:  # it finished before the signal
        assert files == ["big.png"]
    else:
        assert proc.returncode in (130, -signal.SIGINT), err.decode()
        if proc.returncode == 130:
            assert b"interrupted" in err


def test_sigint_during_an_image_sequence_leaves_only_complete_frames(tmp_path):
    pattern = tmp_path / "frames" / "%04d.png"
    cmd = [sys.executable, "-m", "sintesis.cli", "render", str(EXAMPLES / "scenes" / "anim_crane.toml"),
           "--frames", "0:400", "--fps", "24", "-o", str(pattern), "--size", "640x480"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    folder = tmp_path / "frames"
    deadline = time.time() + 60
    while time.time() < deadline and not (folder.is_dir() and len(list(folder.glob("0*.png"))) >= 2):
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    files = sorted(folder.iterdir())
    if proc.returncode == 0:
        pytest.skip("the render finished before the signal arrived")
    assert proc.returncode in (130, -signal.SIGINT), err.decode()
    assert files and all(p.suffix == ".png" and not p.name.startswith(".") for p in files), [p.name for p in files]
    for p in files:
        assert read_image(p).shape == (480, 640, 4)  # every frame left is whole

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

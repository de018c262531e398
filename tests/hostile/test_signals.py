"""SIGTERM behaves as Ctrl-C: the half-written output (a hidden temporary frame, a partial video) is removed,
the command says "interrupted" on one line and exits 143 (SIGTERM) or 130 (SIGINT); ffmpeg is stopped too.

Each case starts ``sintesis`` as a child process, waits until it is writing (a hidden temporary file beside
the output exists), sends the signal and checks the folder: complete frames of an image sequence stay (they
are whole files and ``--resume`` skips them), nothing else does.
"""

from __future__ import annotations

import signal
import subprocess
import time

import numpy as np
import pytest

from sintesis.images import write_image

from ._outputs import CRANE, listing, spawn


def _hidden(folder):
    return [n for n in listing(folder) if n.rsplit("/", 1)[-1].startswith(".")]


def _interrupt(proc: subprocess.Popen, folder, signum: int) -> tuple[int, str]:
    deadline = time.monotonic() + 120
    while not _hidden(folder):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the command never started writing"
        time.sleep(0.02)
    proc.send_signal(signum)
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:  # pragma: no cover - a hang is the failure
        proc.kill()
        raise
    return proc.returncode, err


def _ffmpeg_children(pid: int) -> list[str]:
    r = subprocess.run(["ps", "-eo", "ppid=,comm="], capture_output=True, text=True)
    return [ln for ln in r.stdout.splitlines() if ln.split()[0] == str(pid) and "ffmpeg" in ln]


TERM, INT = (signal.SIGTERM, 143), (signal.SIGINT, 130)
SLOW = pytest.mark.slow  # the same path again through another container: in `-m slow` runs only


@pytest.mark.parametrize("sig, output", [
    (TERM, "film.mp4"), (INT, "film.mp4"), (TERM, "frames/%04d.png"), (TERM, "film.gif"),
    pytest.param(INT, "frames/%04d.png", marks=SLOW), pytest.param(INT, "film.gif", marks=SLOW),
    pytest.param(TERM, "film.webm", marks=SLOW), pytest.param(INT, "film.webm", marks=SLOW),
])
def test_render_interrupted(tmp_path, sig, output):
    signum, status = sig
    out = tmp_path / "out"
    out.mkdir()
    proc = spawn("render", CRANE, "--size", "320x240", "--frames", "0:2000", "-o", out / output)
    code, err = _interrupt(proc, out, signum)
    lines = [ln for ln in err.splitlines() if ln.strip() and ": note:" not in ln]
    assert code == status, err
    assert lines == ["sintesis render: interrupted"], err
    assert _hidden(out) == []
    left = listing(out)
    if "%" in output:  # whole frames stay, each a complete PNG
        assert all(n == "frames" or n.startswith("frames/") and n.endswith(".png") for n in left), left
    else:
        assert left == set(), left
    assert _ffmpeg_children(proc.pid) == []


@pytest.mark.parametrize("output", ["m.mp4", pytest.param("m.gif", marks=SLOW),
                                    pytest.param("m/%05d.png", marks=SLOW)])
def test_morph_interrupted_by_sigterm(tmp_path, output):
    y, x = np.mgrid[0:96, 0:128]
    write_image(tmp_path / "a.png", np.stack([x * 2, y * 2, x + y], axis=2).astype(np.uint8))
    write_image(tmp_path / "b.png", np.stack([255 - x * 2, y, x], axis=2).astype(np.uint8))
    out = tmp_path / "out"
    out.mkdir()
    proc = spawn("image", "morph", tmp_path / "a.png", tmp_path / "b.png", "--frames", "100000", "-o", out / output)
    code, err = _interrupt(proc, out, signal.SIGTERM)
    assert code == 143, err
    assert [ln for ln in err.splitlines() if ln.strip()] == ["sintesis image: interrupted"], err
    assert _hidden(out) == []
    if "%" not in output:
        assert listing(out) == set()

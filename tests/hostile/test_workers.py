"""Hostile input to ``sintesis render --workers/--scheduler``: one line on stderr, exit 2, no traceback,
no block of the engine's (dask's) logging, nothing written."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src"

SCENE = """
[render]
size = [64, 48]

[camera]
eye = [0.0, 1.5, 5.0]
target = [0.0, 0.0, 0.0]

[[objects]]
mesh = "cube"
material = "gold"
transform = [ {{ rotate_z = "{angle}" }} ]
"""

NOISE = ("Traceback", "Compute Failed", "CommClosedError", "distributed.", "KeyboardInterrupt", "Exception")


def write_scene(folder: Path, angle: str = "40 * time") -> Path:
    p = folder / "scene.toml"
    p.write_text(SCENE.format(angle=angle))
    return p


def sintesis(*args, preamble: str = "", **kw) -> subprocess.Popen:
    code = f"{preamble}\nimport sys\nfrom sintesis.cli import main\nsys.exit(main(sys.argv[1:]))"
    env = dict(os.environ, PYTHONPATH=str(SRC))
    return subprocess.Popen([sys.executable, "-c", code, *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, **kw)


def one_line(err: str) -> str:
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert not any(n in err for n in NOISE), err
    return err


@pytest.mark.parametrize("address, match", [
    ("tcp://::bad:x", "ipv6 needs brackets"),
    ("tcp://host:notaport", "not a scheduler address"),
    ("tcp://127.0.0.1:99999", "outside 1…65535"),
    ("tcp://:8786", "no host"),
    ("foo://x:1", "unknown address scheme"),
    ("tcp://[::1", "not a scheduler address"),
    ("", "empty address"),
])
def test_malformed_scheduler_address_is_one_line(tmp_path, run_cli, address, match):
    pytest.importorskip("distributed")
    scene = write_scene(tmp_path)
    code, out, err = run_cli("render", scene, "--frames", "0:4", "-o", tmp_path / "f" / "%02d.png",
                             "--scheduler", address)
    assert code == 2 and match in one_line(err) and "--scheduler" in err, err
    assert not (tmp_path / "f").exists()


def test_failing_frame_on_a_worker_names_the_scene_and_the_frame(tmp_path):
    pytest.importorskip("distributed")
    scene = write_scene(tmp_path, "1 / (time - 0.5)")  # frame 12 of 24 fps divides by zero
    with socket.socket() as busy:  # dask's default HTTP port taken: its "Port 8787 is already in use" warning
        try:
            busy.bind(("", 8787))
            busy.listen()
        except OSError:
            pass  # taken already, which is as good
        p = sintesis("render", scene, "--frames", "0:24", "--fps", "24", "-o", tmp_path / "f.mp4", "--workers", "1")
        out, err = p.communicate(timeout=180)
    assert p.returncode == 2, err
    line = one_line(err)
    assert str(scene) in line and "frame 12" in line and "1 / (time - 0.5)" in line and "division by zero" in line
    assert sorted(x.name for x in tmp_path.iterdir()) == ["scene.toml"]  # no video, no temporary


def test_ctrl_c_with_workers_says_interrupted_and_nothing_else(tmp_path):
    pytest.importorskip("distributed")
    scene = write_scene(tmp_path)
    out_dir = tmp_path / "f"
    # Ctrl-C reaches the whole foreground process group: the client and its worker processes
    p = sintesis("render", scene, "--frames", "0:100000", "-o", out_dir / "%06d.png", "--workers", "1",
                 start_new_session=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (out_dir.is_dir() and len(list(out_dir.glob("*.png"))) >= 5):
        time.sleep(0.05)
    assert p.poll() is None, p.communicate()
    os.killpg(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "interrupted" in one_line(err)
    assert not list(out_dir.glob(".*"))  # no temporary file left


def test_workers_without_dask_installed_is_one_line(tmp_path):
    scene = write_scene(tmp_path)
    block = "import sys\nfor m in ('dask', 'distributed'):\n    sys.modules[m] = None"  # import of them fails
    for flag in (["--workers", "2"], ["--scheduler", "tcp://127.0.0.1:8786"]):
        p = sintesis("render", scene, "--frames", "0:4", "-o", tmp_path / "f" / "%02d.png", *flag, preamble=block)
        out, err = p.communicate(timeout=120)
        assert p.returncode == 2, err
        assert "install the distributed extra" in one_line(err) and "sintesis[distributed]" in err
        assert not (tmp_path / "f").exists()

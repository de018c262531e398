"""``sintesis render --frames``: sequences, videos, resume after a kill, workers, bad input."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from sintesis.animation.video import is_complete, read_video
from sintesis.images import read_image

SCENE = """
[render]
size = [64, 48]
background = [0.05, 0.05, 0.1]

[camera]
eye = [0.0, 1.5, 5.0]
target = [0.0, 1.0, 0.0]

[[lights]]
type = "point"
position = ["3 * cos(time)", 3.0, "3 * sin(time)"]

[[animation.tracks]]
name = "spin"
keys = [[0, 0.0], [1, 90.0]]
interpolation = "smooth"

[[objects]]
mesh = "cube"
material = "gold"
alpha = "clamp(0.3 + time, 0, 1)"
transform = [ {{ translate = [0, 0.5, 0] }}, {{ rotate_y = "spin" }} ]

[[particles]]
count = {count}
emitter = {{ shape = "disc", radius = 0.3, center = [0, 1, 0] }}
birth = {{ distribution = "even", min = 0.0, max = 1.0 }}
lifetime = [0.5, 1.0]
loop = true
velocity = {{ direction = [0, 1, 0], speed = [0.5, 1.5], spread = 25 }}
color = [[1, 0.8, 0.3, 1], [1, 0.2, 0.0, 0]]
size = [0.2, 0.05]
noise = {{ strength = 0.2 }}
"""


def write_scene(folder, count=500):
    p = folder / "anim.toml"
    p.write_text(SCENE.format(count=count))
    return p


def sintesis_cmd(*args):
    return [sys.executable, "-m", "sintesis.cli", *map(str, args)]


def test_sequence_then_video_of_the_same_frames(tmp_path, run_cli):
    scene = write_scene(tmp_path)
    code, out, err = run_cli("render", scene, "--frames", "0:8", "--fps", "8", "-o", tmp_path / "seq" / "%03d.png")
    assert code == 0, err
    files = sorted((tmp_path / "seq").glob("*.png"))
    assert [f.name for f in files] == [f"{k:03d}.png" for k in range(8)] and all(map(is_complete, files))
    for suffix in (".mp4", ".gif"):
        code, out, err = run_cli("render", scene, "--frames", "0:8", "--fps", "8", "-o", tmp_path / f"film{suffix}")
        assert code == 0, err
        video = read_video(tmp_path / f"film{suffix}")
        assert video.shape == (8, 48, 64, 3)
        frames = np.stack([read_image(f)[..., :3] for f in files]).astype(float)
        # each video frame is the sequence frame of the same number (lossy coding aside), not another one
        err_same = np.abs(video - frames).mean(axis=(1, 2, 3))
        err_next = np.abs(video[:-1] - frames[1:]).mean(axis=(1, 2, 3))
        assert np.all(err_same[:-1] < err_next)
    code, out, err = run_cli("render", scene, "--frames", "2:8:3", "--fps", "8", "-o", tmp_path / "step" / "%d.png")
    assert code == 0 and sorted(p.name for p in (tmp_path / "step").iterdir()) == ["2.png", "5.png"]
    np.testing.assert_array_equal(read_image(tmp_path / "step" / "5.png"), read_image(tmp_path / "seq" / "005.png"))


def test_resume_after_a_killed_render(tmp_path):
    scene = write_scene(tmp_path, count=100_000)
    out = tmp_path / "frames"
    total = 24
    args = ["render", scene, "--frames", f"0:{total}", "--fps", "24", "--size", "128x96", "-o", out / "%04d.png"]
    proc = subprocess.Popen(sintesis_cmd(*args), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        if out.is_dir() and len(list(out.glob("[0-9]*.png"))) >= 4:
            break
        time.sleep(0.01)
    if proc.poll() is not None:
        pytest.skip("frames render too fast here to interrupt the render part-way")
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    done = sorted(out.glob("[0-9]*.png"))
    assert 4 <= len(done) < total
    for f in done:  # every frame file that exists is whole
        assert is_complete(f)
        read_image(f)
    stamps = {f.name: f.stat().st_mtime_ns for f in done}
    res = subprocess.run(sintesis_cmd(*args, "--resume"), capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert f"{total - len(done)} frames rendered, {len(done)} already there" in res.stdout
    after = sorted(out.glob("[0-9]*.png"))
    assert [f.name for f in after] == [f"{k:04d}.png" for k in range(total)] and all(map(is_complete, after))
    assert all(f.stat().st_mtime_ns == stamps[f.name] for f in after if f.name in stamps)  # not rendered again
    assert not list(out.glob(".*"))  # no temporary left behind


def test_one_worker_and_two_workers_give_identical_files(tmp_path, run_cli):
    scene = write_scene(tmp_path)
    outs = {}
    for name, extra in (("serial", []), ("w1", ["--workers", "1"]), ("w2", ["--workers", "2"])):
        code, out, err = run_cli("render", scene, "--frames", "0:6", "--fps", "12", "-o", tmp_path / name / "%02d.png",
                                 *extra)
        assert code == 0, err
        outs[name] = sorted((tmp_path / name).glob("*.png"))
        assert len(outs[name]) == 6
    for a, b, c in zip(outs["serial"], outs["w1"], outs["w2"]):
        assert a.read_bytes() == b.read_bytes() == c.read_bytes(), a.name


@pytest.mark.slow
def test_workers_video_in_order_and_bigger_film(tmp_path, run_cli):
    scene = write_scene(tmp_path, count=5000)
    code, _, err = run_cli("render", scene, "--frames", "0:48", "--fps", "24", "-o", tmp_path / "w.mp4", "--workers", "2")
    assert code == 0, err
    code, _, err = run_cli("render", scene, "--frames", "0:48", "--fps", "24", "-o", tmp_path / "s.mp4")
    assert code == 0, err
    a, b = read_video(tmp_path / "w.mp4"), read_video(tmp_path / "s.mp4")
    assert a.shape == b.shape == (48, 48, 64, 3) and np.array_equal(a, b)


@pytest.mark.parametrize("args, match", [
    (["--frames", "5:2", "-o", "f/%04d.png"], "a < b"),
    (["--frames", "0:x", "-o", "f/%04d.png"], "a:b or a:b:step"),
    (["--frames", "0:4:0", "-o", "f/%04d.png"], "step"),
    (["--frames", "0:4", "--fps", "0", "-o", "f/%04d.png"], "fps"),
    (["--frames", "0:4", "--fps", "-5", "-o", "f/%04d.png"], "fps"),
    (["--frames", "0:4", "-o", "f/frame.png"], "frame number"),
    (["--frames", "0:4", "-o", "film.mp4", "--resume"], "--resume"),
    (["--frames", "0:4", "-o", "f/%04d.png", "--workers", "0"], "--workers"),
    (["-o", "film.mp4"], "needs --frames"),
    (["--fps", "24", "-o", "x.png"], "needs --frames"),
    (["--frames", "0:4", "--time", "2", "-o", "f/%04d.png"], "--time"),
])
def test_bad_arguments_exit_2_with_one_line(tmp_path, run_cli, args, match):
    scene = write_scene(tmp_path)
    code, out, err = run_cli("render", scene, *[str(tmp_path / a) if a.startswith(("f/", "film")) else a
                                                for a in args])
    assert code == 2 and match in err and err.count("\n") == 1, err
    assert not (tmp_path / "f").exists()


@pytest.mark.parametrize("edit, match", [
    (lambda s: s.replace('"spin"', '"spinn"', 1).replace('rotate_y = "spin"', 'rotate_y = "spn"'), "unknown name 'spn'"),
    (lambda s: s.replace("count = 500", "count = 20000000"), "limit of 10,000,000"),
    (lambda s: s.replace('"3 * cos(time)"', '"3 * cos(tim)"'), "unknown name 'tim'"),
])
def test_bad_scene_exit_2_with_one_line(tmp_path, edit, match):
    scene = write_scene(tmp_path)
    scene.write_text(edit(scene.read_text()))
    res = subprocess.run(sintesis_cmd("render", scene, "--frames", "0:4", "-o", tmp_path / "f" / "%d.png"),
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and match in res.stderr and res.stderr.count("\n") == 1, res.stderr

"""Frames on dask workers that share no disk with the client: the scene's files go to them, frames come back.

The cluster tests start a scheduler and workers as separate processes, each worker in its own mount
namespace with a tmpfs mounted over the folder that holds the scene and the outputs, so the worker
cannot read the scene nor write a frame there (checked); they need root and ``unshare``.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from sintesis.animation.clock import FrameRange
from sintesis.animation.frames import FrameJob, render_frames
from sintesis.animation.video import read_video

pytest.importorskip("distributed")

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenes"
SRC = Path(__file__).resolve().parents[2] / "src"
DASK = Path(sys.executable).parent / "dask"

BASE = """
[render]
size = [96, 72]
background = [0.1, 0.1, 0.14]

[camera]
eye = [0.0, 0.6, 3.4]
target = [0.0, 0.0, 0.0]
fovy = 45.0

[[lights]]
type = "point"
position = ["3 * cos(time)", 3.0, 4.0]
"""

SCENE = """
base = "base.toml"

[skybox]
map = "cubemap"

[programs.wave]
vertex = "shaders/wave.vert.glsl"
fragment = "shaders/wave.frag.glsl"

[programs.wave.uniforms]
amplitude = "0.08 * (0.5 + 0.5 * sin(4 * time))"
tint = [1.0, 0.75, 0.5]
pattern = "brick.jpg"

[[objects]]
mesh = { primitive = "sphere", segments = 48, rings = 24 }
material = "gold"
program = "wave"
transform = [ { translate = [-0.7, 0, 0] }, { scale = 0.6 } ]

[[objects]]
mesh = "meshes/cube.obj"
material = "ruby"
transform = [ { translate = [0.8, 0, 0] }, { rotate_y = "90 * time" }, { scale = 0.4 } ]
"""

# the reader's fragment shader with one more #include, of a file beside it
TINT_GLSL = "vec3 tinted(vec3 c, vec3 t) { return c * t; }\n"


def write_scene(folder: Path) -> Path:
    """A scene that reads a base scene, a cube-map folder, an OBJ, an image and GLSL files with includes."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "base.toml").write_text(BASE)
    (folder / "scene.toml").write_text(SCENE)
    shutil.copytree(EXAMPLES / "cubemap", folder / "cubemap")
    (folder / "meshes").mkdir()
    shutil.copy(EXAMPLES / "meshes" / "cube.obj", folder / "meshes" / "cube.obj")
    shutil.copy(EXAMPLES / "brick.jpg", folder / "brick.jpg")
    (folder / "shaders" / "lib").mkdir(parents=True)
    shutil.copy(EXAMPLES / "shaders" / "wave.vert.glsl", folder / "shaders" / "wave.vert.glsl")
    frag = (EXAMPLES / "shaders" / "wave.frag.glsl").read_text()
    frag = frag.replace('#include "common/phong.glsl"', '#include "common/phong.glsl"\n#include "lib/tint.glsl"')
    frag = frag.replace("texture(pattern, uv).rgb * tint", "tinted(texture(pattern, uv).rgb, tint)")
    (folder / "shaders" / "wave.frag.glsl").write_text(frag)
    (folder / "shaders" / "lib" / "tint.glsl").write_text(TINT_GLSL)
    return folder / "scene.toml"


def test_the_bundle_holds_every_file_the_scene_reads(tmp_path):
    from sintesis.animation.distributed import scene_bundle
    from sintesis.scene import load_scene
    scene_file = write_scene(tmp_path / "job")
    bundle = scene_bundle(scene_file, load_scene(scene_file))
    root = (tmp_path / "job").resolve()
    names = {str(Path(n).relative_to(root)) for n in bundle["files"]}
    assert {"scene.toml", "base.toml", "brick.jpg", "meshes/cube.obj", "shaders/wave.vert.glsl",
            "shaders/wave.frag.glsl", "shaders/lib/tint.glsl"} <= names
    assert {f"cubemap/{s}{a}.png" for s in ("pos", "neg") for a in "xyz"} <= names
    assert all(bundle["files"][n] == Path(n).read_bytes() for n in bundle["files"])
    assert bundle["scene"] == (root / "scene.toml").as_posix()


def test_a_worker_task_draws_from_the_bundle_alone_byte_identical_to_serial(tmp_path):
    """The task a worker runs, run here after the scene's folder is gone: the same file bytes as a serial render."""
    from sintesis.animation import distributed
    from sintesis.scene import load_scene
    scene_file = write_scene(tmp_path / "job")
    job = FrameJob(str(scene_file), fps=12.0)
    render_frames(job, FrameRange(0, 3), tmp_path / "serial" / "%02d.png")
    bundle = distributed.scene_bundle(scene_file, load_scene(scene_file))
    shutil.rmtree(tmp_path / "job")  # what a worker without the shared disk sees: nothing
    try:
        items = distributed.render_batch_task(FrameJob(str(scene_file), size=(96, 72), fps=12.0), [0, 1, 2],
                                              ".png", bundle)
    finally:
        for fr in distributed._RENDERERS.values():
            fr.release()
        distributed._RENDERERS.clear()
        for root in distributed._MIRRORS.values():
            shutil.rmtree(root, ignore_errors=True)
        distributed._MIRRORS.clear()
    assert [k for k, *_ in items] == [0, 1, 2]
    for k, data in items:
        assert data == (tmp_path / "serial" / f"{k:02d}.png").read_bytes(), k
    from sintesis.images import read_image
    a = read_image(tmp_path / "serial" / "01.png")
    assert a[..., :3].std() > 10  # a lit scene, not a blank frame


def test_batches_cover_the_frames_in_order():
    from sintesis.animation.distributed import batches
    todo = list(range(3, 240, 2))
    for workers in (1, 2, 7, 500):
        b = batches(todo, workers)
        assert [k for batch in b for k in batch] == todo
        assert max(map(len, b)) <= 16
    assert len(batches(list(range(240)), 2)) == 15  # 16 frames a task: about four tasks a worker at least
    assert batches([], 2) == []


def test_rasterizer_threads_per_worker(monkeypatch):
    from sintesis.animation.distributed import worker_threads
    monkeypatch.delenv("LP_NUM_THREADS", raising=False)
    assert [worker_threads(n, cores=8) for n in (1, 2, 3, 8, 16)] == ["8", "4", "2", "1", "1"]
    monkeypatch.setenv("LP_NUM_THREADS", "3")
    assert worker_threads(2, cores=8) == "3"  # the user's own choice is passed on


# ------------------------------------------------------------------------------ a cluster that sees no disk

def _why_not_hidden(folder: Path) -> str | None:
    if os.geteuid() != 0:
        return "hiding folders from the workers needs root (a mount namespace and a tmpfs)"
    if not shutil.which("unshare") or not DASK.exists():
        return "needs unshare(1) and the dask command"
    r = subprocess.run(["unshare", "-m", "sh", "-c", 'mount -t tmpfs none "$1"', "sh", str(folder)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        return f"cannot mount a tmpfs in a new mount namespace here: {r.stderr.strip()}"
    return None


class HiddenCluster:
    """A scheduler and workers that cannot see ``self.job`` (a tmpfs is mounted over it in their namespace)."""

    def __init__(self, job: Path, run: Path):
        self.job, self.run = job, run
        self.env = dict(os.environ, PYTHONPATH=str(SRC), LP_NUM_THREADS="1")
        self.procs: list[subprocess.Popen] = []
        sched = run / "scheduler.json"
        self.procs.append(subprocess.Popen([str(DASK), "scheduler", "--scheduler-file", str(sched), "--port", "0",
                                            "--no-dashboard", "--host", "127.0.0.1"], env=self.env,
                                           stdout=subprocess.DEVNULL, stderr=open(run / "scheduler.log", "w")))
        deadline = time.monotonic() + 60
        while not sched.exists() or not sched.read_text().strip():
            assert time.monotonic() < deadline, (run / "scheduler.log").read_text()
            time.sleep(0.1)
        time.sleep(0.2)
        self.sched_file = sched
        self.address = json.loads(sched.read_text())["address"]

    def worker(self, name: str) -> subprocess.Popen:
        """A worker (no nanny: killed, it stays dead) in a mount namespace where ``job`` is an empty tmpfs."""
        cmd = ('mount -t tmpfs none "$1" && exec "$2" worker --scheduler-file "$3" --nthreads 1 --no-nanny '
               '--no-dashboard --name "$4"')
        p = subprocess.Popen(["unshare", "-m", "sh", "-c", cmd, "sh", str(self.job), str(DASK), str(self.sched_file),
                              name], env=self.env, stdout=subprocess.DEVNULL,
                             stderr=open(self.run / f"{name}.log", "w"))
        self.procs.append(p)
        return p

    def client(self, n: int):
        from distributed import Client
        c = Client(self.address, timeout="30s")
        c.wait_for_workers(n, timeout=90)
        return c

    def close(self) -> None:
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()


@pytest.fixture(scope="module")
def hidden(tmp_path_factory):
    job = tmp_path_factory.mktemp("job")
    why = _why_not_hidden(job)
    if why:
        pytest.skip(why)
    cluster = HiddenCluster(job, tmp_path_factory.mktemp("cluster"))
    try:
        cluster.worker("steady")
        yield cluster
    finally:
        cluster.close()


def _workers_see(client, path: Path) -> set:
    return set(client.run(os.path.exists, str(path)).values())


def test_hidden_workers_render_a_sequence_and_a_video_identical_to_serial(hidden, run_cli):
    scene = write_scene(hidden.job / "a")
    with hidden.client(1) as c:
        assert _workers_see(c, scene) == {False}  # the workers really cannot read the scene
    out = hidden.job / "a" / "remote"
    code, stdout, err = run_cli("render", scene, "--frames", "0:12", "--fps", "12", "-o", out / "%02d.png",
                                "--scheduler", hidden.address)
    assert code == 0, err
    assert "12 frames rendered" in stdout and err == ""
    code, _, err = run_cli("render", scene, "--frames", "0:12", "--fps", "12", "-o", hidden.job / "a" / "s" / "%02d.png")
    assert code == 0, err
    for k in range(12):
        assert (out / f"{k:02d}.png").read_bytes() == (hidden.job / "a" / "s" / f"{k:02d}.png").read_bytes(), k
    assert not list(out.glob(".*"))
    # --resume as today: the complete files are kept, the missing ones drawn again
    for k in (3, 7):
        (out / f"{k:02d}.png").unlink()
    code, stdout, err = run_cli("render", scene, "--frames", "0:12", "--fps", "12", "-o", out / "%02d.png",
                                "--scheduler", hidden.address, "--resume")
    assert code == 0 and "2 frames rendered, 10 already there" in stdout, err
    assert (out / "07.png").read_bytes() == (hidden.job / "a" / "s" / "07.png").read_bytes()
    # a video: frames come back and are appended here, in order
    for name, extra in (("remote.mp4", ["--scheduler", hidden.address]), ("serial.mp4", [])):
        code, _, err = run_cli("render", scene, "--frames", "0:12", "--fps", "12", "-o", hidden.job / "a" / name,
                               *extra)
        assert code == 0, err
    a, b = read_video(hidden.job / "a" / "remote.mp4"), read_video(hidden.job / "a" / "serial.mp4")
    assert a.shape == (12, 72, 96, 3) and np.array_equal(a, b)


def test_a_worker_killed_mid_run_loses_no_frame(hidden, run_cli):
    scene = write_scene(hidden.job / "b")
    text = scene.read_text().replace("size = [96, 72]", "size = [256, 192]")
    (hidden.job / "b" / "base.toml").write_text(BASE.replace("size = [96, 72]", "size = [256, 192]"))
    scene.write_text(text)
    victim = hidden.worker("victim")
    with hidden.client(2) as c:
        assert _workers_see(c, scene) == {False}
    out = hidden.job / "b" / "remote"
    total = 64
    state = {}

    def kill_when_started():
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            if out.is_dir() and any(out.glob("[0-9]*.png")):
                victim.kill()
                state["files_at_kill"] = len(list(out.glob("[0-9]*.png")))
                return
            time.sleep(0.005)

    t = threading.Thread(target=kill_when_started)
    t.start()
    code, stdout, err = run_cli("render", scene, "--frames", f"0:{total}", "--fps", "24", "-o", out / "%03d.png",
                                "--scheduler", hidden.address)
    t.join()
    assert code == 0, err
    assert victim.wait(timeout=10) != 0 and 0 < state["files_at_kill"] < total  # killed while frames were left
    assert f"{total} frames rendered" in stdout and err == ""
    code, _, err = run_cli("render", scene, "--frames", f"0:{total}", "--fps", "24", "-o",
                           hidden.job / "b" / "s" / "%03d.png")
    assert code == 0, err
    for k in range(total):
        assert (out / f"{k:03d}.png").read_bytes() == (hidden.job / "b" / "s" / f"{k:03d}.png").read_bytes(), k


def test_local_workers_get_their_share_of_cores_and_the_clients_blas_threads(monkeypatch):
    """LP_NUM_THREADS = cores // workers each; BLAS/OpenMP threads as here (dask's default of one changes
    numpy's last bits, and a frame of anim_shaders by a pixel's level), so frames match a serial render's."""
    import distributed as dd
    from sintesis.animation.distributed import BLAS_THREADS, _client, _close, _quiet_engine, environ_kept
    monkeypatch.delenv("LP_NUM_THREADS", raising=False)
    monkeypatch.setenv("MKL_NUM_THREADS", "3")
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    before = dict(os.environ)
    with _quiet_engine(), environ_kept():
        client, cluster = _client(dd, 2, None)
        try:
            env = client.run(lambda: {k: os.environ.get(k) for k in ("LP_NUM_THREADS", *BLAS_THREADS)})
        finally:
            _close(client, cluster)
    assert dict(os.environ) == before  # dask's nanny wrote its settings here; they are gone again
    cores = len(os.sched_getaffinity(0))
    assert len(env) == 2
    for e in env.values():
        assert e["LP_NUM_THREADS"] == str(max(1, cores // 2))
        assert e["MKL_NUM_THREADS"] == "3" and e["OPENBLAS_NUM_THREADS"] is None
        assert e["OMP_NUM_THREADS"] == os.environ.get("OMP_NUM_THREADS")

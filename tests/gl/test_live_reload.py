"""Live reload, headless: ``sintesis render --watch`` in a subprocess, and the viewer's reload without a window.

Edit a reader's fragment shader and the next image has the new colour; break it and the error is
reported at the file's line while the last good image stays; fix it and it renders again.
"""

from __future__ import annotations

import os
import queue
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from sintesis.images import read_image

VERT = """\
in vec3 posicion;
uniform mat4 projection, camera, transf;
void main() { gl_Position = projection * camera * transf * vec4(posicion, 1.0); }
"""
FRAG = "out vec4 c;\nvoid main() {\n    c = vec4({rgb}, 1.0);\n}\n"  # the colour on line 3
SCENE = """\
[render]
size = [32, 32]
background = [0, 0, 0]
[camera]
projection = "ortho"
eye = [0, 0, 3]
height = 1.0
[programs.p]
vertex = "shaders/flat.vert"
fragment = "shaders/colour.frag"
[[objects]]
name = "quad"
mesh = { primitive = "plane", size = 4 }
transform = [ { rotate_x = 90 } ]
program = "p"
"""


def save(path: Path, text: str) -> None:
    """Write, and move the modification time on (a save within the file system's timestamp tick still shows)."""
    before = path.stat().st_mtime_ns if path.exists() else 0
    path.write_text(text)
    t = max(path.stat().st_mtime_ns, before + 1_000_000_000)
    os.utime(path, ns=(t, t))


def frag(rgb: str) -> str:
    return FRAG.replace("{rgb}", rgb)


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "shaders").mkdir()
    save(tmp_path / "shaders" / "flat.vert", VERT)
    save(tmp_path / "shaders" / "colour.frag", frag("1.0, 0.5, 0.25"))
    save(tmp_path / "scene.toml", SCENE)
    return tmp_path


class Lines:
    """A subprocess's stdout, line by line, with waits."""

    def __init__(self, stream):
        self.q: queue.Queue[str] = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._pump, args=(stream,), daemon=True).start()

    def _pump(self, stream):
        for line in stream:
            self.q.put(line.rstrip("\n"))

    def next(self, timeout: float = 10.0) -> str:
        try:
            line = self.q.get(timeout=timeout)
        except queue.Empty:
            raise AssertionError(f"no line within {timeout} s; got {self.seen}") from None
        self.seen.append(line)
        return line


def centre(path: Path) -> tuple[int, int, int]:
    return tuple(int(v) for v in read_image(path)[16, 16, :3])


def test_render_watch_renders_on_each_save_and_keeps_the_last_good_image_on_an_error(folder):
    shader, out = folder / "shaders" / "colour.frag", folder / "out.png"
    env = {**os.environ, "SINTESIS_WATCH_MAX_RENDERS": "4", "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "sintesis.cli", "render", "scene.toml", "-o", "out.png", "--watch"],
                            cwd=folder, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        lines = Lines(proc.stdout)
        first = lines.next(timeout=60)
        assert first.startswith("rendered out.png (32×32) in ") and first.endswith(" ms"), first
        assert centre(out) == (255, 128, 64)
        t0 = time.monotonic()
        save(shader, frag("0.2, 0.4, 0.6"))                      # a new colour
        assert lines.next().startswith("rendered out.png (32×32) in ")
        assert time.monotonic() - t0 < 3.0
        assert centre(out) == (51, 102, 153)                    # round(255 · (0.2, 0.4, 0.6))
        good = out.read_bytes()
        save(shader, frag("0.2, 0.4 0.6"))                       # a syntax error on line 3
        error = lines.next()
        assert error.startswith("error: ") and "colour.frag:3:" in error, error
        assert out.read_bytes() == good                          # the last good image, byte for byte
        save(shader, frag("0.8, 0.6, 0.4"))                      # fixed
        again = lines.next()
        while again.startswith("error: "):                     # one line per compiler message
            again = lines.next()
        assert out.read_bytes() != good
        assert proc.wait(20) == 0                                # the fourth render ends the watch
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
    # One line per render: two renders, the error's lines, the render after the fix; then the end.
    assert all(line.startswith("rendered ") for line in lines.seen[:2] + lines.seen[-1:])
    assert lines.seen[2:-1] and all(line.startswith("error: ") for line in lines.seen[2:-1])
    assert centre(out) == (204, 153, 102)
    err = proc.stderr.read()
    assert "Traceback" not in err and err == "", err


def test_after_an_error_out_is_byte_identical_to_the_last_good_image(folder):
    # The same path in one process: the broken shader renders nothing and OUT is untouched.
    from types import SimpleNamespace
    from sintesis.commands.render import _render_once
    from sintesis.watch import Watcher
    args = SimpleNamespace(scene=folder / "scene.toml", set=[], allow_outside=False, size=None, samples=None,
                           time=0.0, output=folder / "out.png")
    w = Watcher([args.scene])
    _render_once(args, w)
    good = args.output.read_bytes()
    assert (folder / "shaders" / "colour.frag").resolve() in w.paths
    save(folder / "shaders" / "colour.frag", frag("0.2, 0.4 0.6"))
    _render_once(args, w)
    assert args.output.read_bytes() == good
    assert not [p for p in folder.iterdir() if p.name.startswith(".out.png")]  # no temporary file left


def test_watch_refuses_bad_input_with_one_line(folder, run_cli, monkeypatch):
    code, out, err = run_cli("render", folder / "scene.toml", "-o", folder / "f.mp4", "--watch", "--frames", "0:3")
    assert code == 2 and err.count("\n") == 1 and "--watch" in err and "--frames" in err
    code, out, err = run_cli("render", folder / "scene.toml", "-o", folder / "f.mp4", "--watch")
    assert code == 2 and "still image" in err
    code, out, err = run_cli("render", folder / "scene.toml", "-o", folder / "f.xyz", "--watch")
    assert code == 2 and "unknown image format" in err
    monkeypatch.setenv("SINTESIS_WATCH_MAX_RENDERS", "lots")
    code, out, err = run_cli("render", folder / "scene.toml", "-o", folder / "o.png", "--watch")
    assert code == 2 and "SINTESIS_WATCH_MAX_RENDERS" in err and "Traceback" not in err
    assert not (folder / "o.png").exists()


# --- the viewer, without a window --------------------------------------------------------
def viewer(folder, **kw):
    from sintesis.app import ManualClock, Viewer
    from sintesis.scene import load_scene

    def load():
        return load_scene(folder / "scene.toml")

    out, err = [], []
    clock = ManualClock()
    v = Viewer(load(), 32, 32, clock=clock, out=out.append, err=err.append, loader=load, **kw)
    return v, clock, out, err


def pixel(v) -> tuple[int, int, int]:
    v.render()
    return tuple(int(x) for x in v.renderer.target.read()[16, 16, :3])


def settle(v, clock) -> None:
    """Two polls of the watch timer: a change seen, then seen settled (the reload runs in the second)."""
    for _ in range(2):
        clock.advance(0.25)
        v.tick()


def test_the_viewer_reloads_on_a_save_keeps_the_camera_and_the_last_good_scene_on_errors(folder):
    from sintesis.render import Renderer
    shader, scene_file = folder / "shaders" / "colour.frag", folder / "scene.toml"
    v, clock, out, err = viewer(folder)
    v.attach_renderer(Renderer(32, 32))
    try:
        assert pixel(v) == (255, 128, 64)
        assert shader.resolve() in v.watcher.paths and scene_file.resolve() in v.watcher.paths
        v.control.orbit_keys("left")                           # the user moves the camera
        moved = v.camera
        save(shader, frag("0.2, 0.4, 0.6"))
        settle(v, clock)
        assert out[-1].startswith("reloaded scene.toml in ") and v.reloads == 1
        assert v.camera is moved                               # kept, not the file's camera
        assert pixel(v) == (51, 102, 153)
        # A compile error shows only when drawn: the trial draw finds it; the old scene stays.
        save(shader, frag("0.2, 0.4 0.6"))
        settle(v, clock)
        assert v.reloads == 1 and len(err) >= 1 and "colour.frag:3:" in err[0]
        lines = v.error_lines()
        assert lines[0].startswith("reload failed") and any("colour.frag:3:" in line for line in lines[1:])
        assert pixel(v) == (51, 102, 153) and v.errors        # still drawing, still saying why
        # A scene file that does not parse: the same.
        save(scene_file, SCENE.replace("[[objects]]", "[[objects]"))
        settle(v, clock)
        assert v.reloads == 1 and "scene.toml" in v.errors[0]
        assert pixel(v) == (51, 102, 153)
        # Fixed: both files at once, one reload.
        save(scene_file, SCENE)
        save(shader, frag("0.8, 0.6, 0.4"))
        settle(v, clock)
        assert v.reloads == 2 and v.errors == [] and v.error_lines() == []
        assert pixel(v) == (204, 153, 102) and v.camera is moved
        assert v.renderer.ctx.error == "GL_NO_ERROR"
    finally:
        v.renderer.release()


def test_a_viewer_opened_on_a_broken_program_shows_the_error_and_recovers(folder):
    from sintesis.render import Renderer
    shader = folder / "shaders" / "colour.frag"
    save(shader, frag("0.2, 0.4 0.6"))
    v, clock, out, err = viewer(folder)
    v.attach_renderer(Renderer(32, 32))
    try:
        assert pixel(v) == (0, 0, 0)                           # the background, no exception
        assert len(err) == 1 and "colour.frag:3:" in err[0]
        assert v.error_lines()[0] == "cannot draw the scene:"
        pixel(v)
        assert len(err) == 1                                   # reported once, not on every frame
        save(shader, frag("0.2, 0.4, 0.6"))
        settle(v, clock)
        assert v.reloads == 1 and pixel(v) == (51, 102, 153) and v.errors == []
        # The camera was not moved: it follows the file's.
        save(folder / "scene.toml", SCENE.replace("eye = [0, 0, 3]", "eye = [0, 0, -3]"))
        settle(v, clock)
        assert v.reloads == 2 and v.camera.eye[2] == -3
    finally:
        v.renderer.release()


def test_a_reload_keeps_the_parameter_values_the_user_set(folder):
    from sintesis.render import Renderer
    scene = SCENE.replace("[render]", '[params]\nk = { value = 0.5, min = 0, max = 1, step = 0.25, keys = ["q", "e"] }\n'
                          "[render]", 1)
    scene += '[programs.p.uniforms]\nk = "k"\n'
    save(folder / "scene.toml", scene)
    shader = folder / "shaders" / "colour.frag"
    save(shader, "uniform float k;\n" + frag("k, 0.0, 0.0"))
    v, clock, out, err = viewer(folder)
    v.attach_renderer(Renderer(32, 32))
    try:
        assert pixel(v)[0] == 128
        v.dispatch_key("e")                                    # k 0.5 → 0.75
        assert pixel(v)[0] == 191
        save(shader, "uniform float k;\n" + frag("k, 1.0, 0.0"))
        settle(v, clock)
        assert v.reloads == 1 and pixel(v) == (191, 255, 0)    # the key's value, not the file's 0.5
    finally:
        v.renderer.release()

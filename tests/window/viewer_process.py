"""``sintesis view`` in a subprocess on an Xvfb display, driven by xdotool: the window tests' shared steps."""

from __future__ import annotations

import os
import queue
import shutil
import subprocess
import sys
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image


class Lines:
    """A subprocess's stdout (or stderr), line by line, with waits."""

    def __init__(self, stream):
        self.q: queue.Queue[str] = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._pump, args=(stream,), daemon=True).start()

    def _pump(self, stream):
        for line in stream:
            self.q.put(line.rstrip("\n"))

    def wait_for(self, prefix: str, timeout: float = 8.0) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self.q.get(timeout=0.1)
            except queue.Empty:
                continue
            self.seen.append(line)
            if line.startswith(prefix):
                return line
        raise AssertionError(f"no line starting {prefix!r} within {timeout} s; got {self.seen}")

    def all(self) -> list[str]:
        """Every line so far (after the process has ended: all of them)."""
        time.sleep(0.1)
        while not self.q.empty():
            self.seen.append(self.q.get())
        return self.seen


def xdo(display, *args, check=True):
    return subprocess.run(["xdotool", *map(str, args)], env={**os.environ, "DISPLAY": display},
                          capture_output=True, text=True, timeout=10, check=check)


@dataclass
class Viewing:
    """A running ``sintesis view``: its process, output lines, window id and display."""

    proc: subprocess.Popen
    out: Lines
    err: Lines
    display: str
    wid: str = ""

    def key(self, *keys: str) -> None:
        xdo(self.display, "key", "--window", self.wid, *keys)

    def shot(self, path: Path, name: str) -> np.ndarray:
        """F12, then the saved image (kept beside it as window-NAME.png, to look at when a test fails)."""
        return shot(self.wid, self.display, self.out, path, name)


def shot(wid, display, out: Lines, path: Path, name: str) -> np.ndarray:
    xdo(display, "key", "--window", wid, "F12")
    assert out.wait_for("saved:") == f"saved: {path}"
    shutil.copy(path, path.with_name(f"window-{name}.png"))
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


@contextmanager
def viewing(display: str, scene, cwd: Path, *args, max_seconds: float = 30):
    """Start ``sintesis view SCENE ARGS…`` and wait for its window; on leaving, Esc quits it (exit status 0
    asserted) and a process still running is killed. ``session.err.all()`` then holds its stderr."""
    env = {**os.environ, "DISPLAY": display, "PYTHONUNBUFFERED": "1"}
    env.pop("SINTESIS_GL_BACKEND", None)
    proc = subprocess.Popen([sys.executable, "-m", "sintesis.cli", "view", str(scene), *map(str, args),
                             "--max-seconds", str(max_seconds)],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    session = Viewing(proc, Lines(proc.stdout), Lines(proc.stderr), display)
    try:
        session.out.wait_for("viewing", timeout=15)
        session.wid = xdo(display, "search", "--sync", "--name", "sintesis").stdout.split()[0]
        yield session
        xdo(display, "key", "--window", session.wid, "Escape", check=False)  # quits (gone before key-up)
        assert proc.wait(10) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)

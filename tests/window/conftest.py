"""The window tests' display: an Xvfb server per test (skipped, with the reason, where Xvfb, xdotool or
the viewer's packages are missing; ``make system`` installs the first two)."""

from __future__ import annotations

import os
import shutil
import subprocess
import time

import pytest


def _require():
    for tool in ("Xvfb", "xdotool"):
        if shutil.which(tool) is None:
            pytest.skip(f"{tool} not found (Debian/Ubuntu: apt-get install xvfb xdotool, or `make system`)")
    for mod in ("glfw", "imgui_bundle", "OpenGL"):
        pytest.importorskip(mod, reason=f"the viewer needs {mod}")


@pytest.fixture
def xvfb():
    _require()
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    try:
        number = b""
        deadline = time.monotonic() + 10
        with os.fdopen(r, "rb", buffering=0) as f:
            while not number.endswith(b"\n") and time.monotonic() < deadline:
                c = f.read(1)
                if not c:
                    break
                number += c
        if not number.strip():
            pytest.skip("Xvfb did not start")
        yield f":{number.strip().decode()}"
    finally:
        proc.terminate()
        proc.wait(5)

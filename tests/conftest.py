"""Shared fixtures: one headless GL context per test process, checked for pending GL errors."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
SHARED_DATA = ROOT.parent / "shared" / "data"


@pytest.fixture(scope="session")
def ctx():
    from sintesis.gl.context import get_context
    return get_context()


@pytest.fixture(autouse=True)
def _no_pending_gl_error(request):
    yield
    from sintesis.gl import context
    if context._context is not None:
        err = context._context.error
        assert err == "GL_NO_ERROR", f"GL error left pending by {request.node.nodeid}: {err}"


@pytest.fixture
def run_cli(tmp_path, capsys):
    """Run ``sintesis ARGS`` in-process; return (exit status, stdout, stderr)."""
    from sintesis.cli import main

    def run(*args):
        code = main([str(a) for a in args])
        out = capsys.readouterr()
        return code, out.out, out.err
    return run


def pytest_configure(config):
    os.environ.setdefault("SINTESIS_CACHE", str(ROOT / ".cache"))
    # The image tests check the GLSL passes; tests/gl/test_image_backends.py checks the CPU path against them.
    os.environ.setdefault("SINTESIS_IMAGE_BACKEND", "gl")

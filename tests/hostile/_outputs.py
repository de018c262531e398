"""Helpers of the output-side hostile tests: small tmpfs mounts (root only), folder listings, CLI runs."""

from __future__ import annotations

import os
import subprocess
import sys
from contextlib import contextmanager
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CRANE = ROOT / "examples" / "scenes" / "anim_crane.toml"


def listing(folder: Path) -> set[str]:
    """Every name under ``folder``, hidden ones included, relative to it."""
    return {str(p.relative_to(folder)) for p in Path(folder).rglob("*")}


@contextmanager
def tmpfs(where: Path, size_kb: int, read_only: bool = False, free_kb: int | None = None):
    """A tmpfs of ``size_kb`` mounted on ``where`` (root only, else the test is skipped), filled to
    leave about ``free_kb`` free; unmounted afterwards."""
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root (id -u is not 0)")
    where.mkdir(parents=True, exist_ok=True)
    opts = f"size={size_kb}k" + (",ro" if read_only else "")
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(where)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {r.stderr.strip()}")
    try:
        if free_kb is not None:
            with open(where / "fill", "wb") as fh:
                fh.write(b"\0" * ((size_kb - free_kb) * 1024))
        yield where
    finally:
        subprocess.run(["umount", "-l", str(where)], capture_output=True)


def cli(*args) -> tuple[int, str]:
    """Run ``sintesis ARGS`` in this process: (exit status, stderr)."""
    import io
    from contextlib import redirect_stderr, redirect_stdout

    from sintesis.cli import main
    err, out = io.StringIO(), io.StringIO()
    with redirect_stderr(err), redirect_stdout(out):
        code = main([str(a) for a in args])
    return code, err.getvalue()


def one_line(err: str) -> str:
    """The one error line of a failed command (asserts there is exactly one and no traceback)."""
    lines = [ln for ln in err.splitlines() if ln.strip() and ": note:" not in ln]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def spawn(*args, **kw) -> subprocess.Popen:
    """``sintesis ARGS`` as a child process whose Ctrl-C is Python's (not inherited as ignored)."""
    code = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
            "from sintesis.cli import main; sys.exit(main(sys.argv[1:]))")
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.Popen([sys.executable, "-c", code, *[str(a) for a in args]], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, **kw)

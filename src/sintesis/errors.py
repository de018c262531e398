"""The one exception family of sintesis.

Every error a user can cause (a bad file, a bad key, a bad value, no GL
context) is a :class:`SintesisError` whose message is one line a user can act
on: which file, which key, what was expected. The CLI prints that line and
exits with status 2.
"""

from __future__ import annotations


class SintesisError(Exception):
    """Base class of every error sintesis raises on purpose."""


class ContextError(SintesisError):
    """No OpenGL context could be created (headless or windowed)."""


class ShaderError(SintesisError):
    """A GLSL file failed to preprocess, compile or link, or a name is missing."""


class SceneError(SintesisError):
    """A scene file or scene object is invalid."""


class MeshError(SintesisError):
    """A mesh is malformed or a mesh file cannot be read."""


class ImageError(SintesisError):
    """An image file cannot be read or an image is not what was expected."""


class OutputError(SintesisError):
    """An output file cannot be written: a full disk, a read-only folder, a folder where a file should go."""


class Interrupted(KeyboardInterrupt):
    """SIGTERM, raised as Ctrl-C's KeyboardInterrupt is, so that the same clean-up runs (the CLI exits 143)."""

    def __init__(self, signum: int = 15):
        super().__init__(signum)
        self.signum = signum


class ParameterError(SintesisError):
    """A value passed through the API or the command line is out of range."""


class CurveError(ParameterError):
    """Control points, parameters or a patch grid do not fit the curve or surface (chapter 11)."""


def where(file: object | None, key: str | None = None) -> str:
    """Format the 'file: key: ' prefix of an error message."""
    parts = [str(p) for p in (file, key) if p not in (None, "")]
    return ": ".join(parts) + ": " if parts else ""


def did_you_mean(word: object, choices, n: int = 1) -> str:
    """`` (did you mean 'x'?)`` for the closest of ``choices`` to a misspelt ``word``, or ``""`` when none is close.

    Case is ignored when comparing (``GL_REPEAT`` finds ``repeat``); the suggestion is spelt as in ``choices``.
    """
    import difflib
    names = [str(c) for c in choices]
    lowered = {c.lower(): c for c in names}
    close = difflib.get_close_matches(str(word).lower(), list(lowered), n=n, cutoff=0.6)
    if not close:
        return ""
    return " (did you mean " + " or ".join(repr(lowered[c]) for c in close) + "?)"


class MissingExtraError(SintesisError):
    """An optional feature's package is not installed; the message names the extra that installs it."""


def require(module: str, extra: str, feature: str):
    """Import ``module`` for an optional ``feature``, or fail with one line naming the extra to install.

    ``require("dask.distributed", "distributed", "--workers")`` returns the module, or raises
    :class:`MissingExtraError`: ``--workers needs dask.distributed, which is not installed: pip install
    'sintesis[distributed]'``.
    """
    import importlib
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        missing = getattr(exc, "name", None) or module
        raise MissingExtraError(f"{feature} needs {missing}, which is not installed: "
                                f"pip install 'sintesis[{extra}]'") from None

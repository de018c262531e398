"""The ``sintesis`` command line.

Each subcommand lives in :mod:`sintesis.commands` as a module with
``add_parser(subparsers)`` and ``run(args) -> int``. Errors a user can cause
print one line on stderr and exit with status 2; an interrupt exits 130.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .errors import SintesisError

# Subcommand name → module under sintesis.commands (imported only when used).
COMMANDS = {
    "info": "info",
    "render": "render",
    "gallery": "gallery",
    "mesh": "mesh",
    "image": "image",
    "pick": "pick",
    "view": "view",
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse's own errors: one line, status 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    parser = _Parser(prog="sintesis", description="Image synthesis and animation on the programmable OpenGL pipeline.")
    from . import __version__
    parser.add_argument("--version", action="version", version=f"sintesis {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, module in COMMANDS.items():
        if only is not None and name != only:
            sub.add_parser(name, help=f"(see sintesis {name} --help)", add_help=False)
            continue
        try:
            mod = importlib.import_module(f"sintesis.commands.{module}")
        except ModuleNotFoundError as exc:
            if exc.name == f"sintesis.commands.{module}":
                continue  # not built yet
            raise
        mod.add_parser(sub)
    return parser


# Characters str.splitlines() and terminals break lines at, besides "\n": shown escaped, so a user's text
# inside a message (a --set key with \x85 in it) cannot make one error two lines.
_BREAKS = {c: repr(c)[1:-1] for c in "\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"}


def _lines(message: str) -> list[str]:
    return [line.translate(str.maketrans(_BREAKS)) for line in message.split("\n") if line.strip()]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    first = next((a for a in argv if not a.startswith("-")), None)
    parser = build_parser(first if first in COMMANDS else None)
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, or argparse's own one-line error
        return int(exc.code or 0) if not isinstance(exc.code, str) else 2
    if not getattr(args, "command", None) or not hasattr(args, "func"):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except SintesisError as exc:
        # One line per problem: a reader's shader that fails to compile lists each error (file:line).
        for line in _lines(str(exc)) or [type(exc).__name__]:
            print(f"sintesis {args.command}: error: {line}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"sintesis {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 1


if __name__ == "__main__":
    sys.exit(main())

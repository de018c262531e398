"""The ``sintesis`` command line.

Each subcommand lives in :mod:`sintesis.commands` as a module with
``add_parser(subparsers)`` and ``run(args) -> int``. Errors a user can cause
print one line on stderr and exit with status 2; Ctrl-C exits 130 and SIGTERM
143, both after removing any half-written output and saying "interrupted".
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys

from .errors import Interrupted, SintesisError

# Subcommand name → module under sintesis.commands (imported only when used).
COMMANDS = {
    "info": "info",
    "render": "render",
    "gallery": "gallery",
    "mesh": "mesh",
    "image": "image",
    "pick": "pick",
    "view": "view",
    "examples": "examples",
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse's own errors: one line, status 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def walk_parsers(parser: argparse.ArgumentParser | None = None, name: str = "sintesis"):
    """``(command line, parser)`` for ``parser`` (all of sintesis by default) and every subcommand below it,
    in order: ``("sintesis", …), ("sintesis info", …), ("sintesis image brightness", …)``."""
    parser = build_parser() if parser is None else parser
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub, sp in action.choices.items():
                yield from walk_parsers(sp, f"{name} {sub}")


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    from .commands._args import examples
    parser = _Parser(prog="sintesis", description="Image synthesis and animation on the programmable OpenGL pipeline.",
                     **examples("sintesis examples sintesis-examples   # the example scenes, to start from",
                                "sintesis render crane.toml -o crane.png --set crane.turn=30",
                                "sintesis COMMAND --help               # each command's options and examples"))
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
    previous = _catch_sigterm()
    try:
        return int(args.func(args) or 0)
    except SintesisError as exc:
        # One line per problem: a reader's shader that fails to compile lists each error (file:line).
        for line in _lines(str(exc)) or [type(exc).__name__]:
            print(f"sintesis {args.command}: error: {line}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM raised as Interrupted: temporaries are gone
        print(f"sintesis {args.command}: interrupted", file=sys.stderr)
        return 128 + exc.signum if isinstance(exc, Interrupted) else 130
    except BrokenPipeError:
        return 1
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _terminate(signum, frame):
    # Raised where the program is, as Ctrl-C's KeyboardInterrupt is: every `with` and `finally` runs, so an
    # atomic write deletes its temporary file and ffmpeg is stopped. A second SIGTERM ends at once.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    raise Interrupted(signum)


def _catch_sigterm():
    """SIGTERM behaves as Ctrl-C (clean up, say "interrupted"; exit 143): the previous handler, or None."""
    try:
        previous = signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread (an embedding program): the signal stays theirs
        return None
    # The system calls a signal interrupts are restarted (SA_RESTART), not failed with EINTR: Mesa's shader
    # compiler crashed on a SIGTERM that arrived while it ran. Python still raises at the next bytecode.
    for signum in (signal.SIGTERM, signal.SIGINT):
        signal.siginterrupt(signum, False)
    return previous


if __name__ == "__main__":
    sys.exit(main())

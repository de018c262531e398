"""Argument types shared by subcommands."""

from __future__ import annotations

import argparse
import math
import re


def size(text: str) -> tuple[int, int]:
    """``WxH`` → (W, H)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 800x600, got {text!r}")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise argparse.ArgumentTypeError(f"{w}x{h}: each side must be 1..16384")
    return w, h


class HelpFormatter(argparse.HelpFormatter):
    """argparse's help, with text that has its own line breaks (the examples, a long epilog) kept as written;
    a one-paragraph description is wrapped to the terminal as usual."""

    def _fill_text(self, text, width, indent):
        if "\n" in text:
            return "".join(indent + line for line in text.splitlines(keepends=True))
        return super()._fill_text(text, width, indent)


def examples(*lines: str) -> dict:
    """``add_parser`` keywords that end a subcommand's ``--help`` with example command lines.

    ``sub.add_parser("info", help=…, **examples("sintesis info", "sintesis info --samples 8"))``; a line
    ``"# text"`` is a comment above the next command.
    """
    body = "\n".join(f"  {line}" for line in lines)
    return {"epilog": f"examples:\n{body}", "formatter_class": HelpFormatter}


def with_examples(text: str, *lines: str) -> dict:
    """As :func:`examples`, after an epilog ``text`` of the subcommand's own."""
    kw = examples(*lines)
    kw["epilog"] = f"{text.rstrip()}\n\n{kw['epilog']}"
    return kw
def finite(text: str) -> float:
    """A finite number (``--time``): ``inf`` and ``nan`` are refused here, before any scene is drawn."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value

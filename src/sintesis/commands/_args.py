"""Argument types shared by subcommands."""

from __future__ import annotations

import argparse
import re


def size(text: str) -> tuple[int, int]:
    """``WxH`` → (W, H)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX×]\s*(\d+)\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 800x600, got {text!r}")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise argparse.ArgumentTypeError(f"size {w}x{h}: each side must be 1..16384")
    return w, h

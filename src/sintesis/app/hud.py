"""Text for the window's overlays: only characters their font can draw.

The overlays (the status box, the help, the parameter line, the error box and
the pop-up menu) are drawn by imgui with its built-in font, ProggyClean, which
has the printable ASCII characters, Latin-1 (U+00A0 to U+00FF: á, ñ, ü, °, ×,
·) and the euro sign, and nothing else: any other character comes out as "?".
:func:`hud_text` writes such characters with ones the font has (U+2212 minus as
"-", "…" as "...", "→" as "->", Greek letters by name, accents dropped from
letters outside Latin-1), so a scene's labels and an error message read as meant.
"""

from __future__ import annotations

import unicodedata

#: Every character the overlay font has a glyph for.
HUD_GLYPHS = frozenset(chr(c) for c in (*range(0x20, 0x7F), *range(0xA0, 0x100), 0x20AC))

_SPELLED = {
    "\t": " ",
    "\u2010": "-", "\u2011": "-", "\u2012": "-", "\u2013": "-", "\u2014": "-", "\u2015": "-",  # dashes
    "\u2212": "-", "\u2213": "-/+", "\u2217": "*", "\u2219": "·", "\u22c5": "·", "\u2022": "·",
    "\u2026": "...", "\u2018": "'", "\u2019": "'", "\u201a": "'", "\u201c": '"', "\u201d": '"', "\u201e": '"',
    "\u2032": "'", "\u2033": '"', "\u2039": "<", "\u203a": ">",
    "\u2190": "<-", "\u2192": "->", "\u2194": "<->", "\u21c4": "<->", "\u21c6": "<->", "\u21d0": "<=",
    "\u21d2": "=>", "\u21d4": "<=>", "\u2191": "^", "\u2193": "v",
    "\u2264": "<=", "\u2265": ">=", "\u2260": "!=", "\u2248": "~", "\u2243": "~", "\u2261": "==",
    "\u221e": "inf", "\u221a": "sqrt", "\u2211": "sum", "\u220f": "prod", "\u2202": "d", "\u2207": "grad",
    "\u0141": "L", "\u0142": "l", "\u0110": "D", "\u0111": "d", "\u0131": "i", "\u0152": "OE", "\u0153": "oe",
    "\u2208": " in ", "\u2227": " and ", "\u2228": " or ", "\u2016": "||", "\u2225": "||",
}


def _spell(ch: str) -> str:
    if ch in HUD_GLYPHS:
        return ch
    if ch in _SPELLED:
        return _SPELLED[ch]
    if ch in "\n\r":
        return " "
    name = unicodedata.name(ch, "")
    if name.startswith("GREEK SMALL LETTER ") and len(name.split()) == 4:
        return name.split()[-1].lower()
    if name.startswith("GREEK CAPITAL LETTER ") and len(name.split()) == 4:
        return name.split()[-1].capitalize()
    # Letters with marks Latin-1 lacks (ő, č, ş), ligatures, full-width and circled forms.
    plain = "".join(c for c in unicodedata.normalize("NFKD", ch) if not unicodedata.combining(c))
    if plain and all(c in HUD_GLYPHS for c in plain):
        return plain
    if unicodedata.category(ch).startswith("C"):  # control and format characters: nothing to show
        return ""
    return "?"


def hud_text(text) -> str:
    """``text`` with every character the overlay font lacks written with characters it has."""
    text = str(text)
    if all(c in HUD_GLYPHS for c in text):
        return text
    return "".join(_spell(c) for c in text)


__all__ = ["HUD_GLYPHS", "hud_text"]

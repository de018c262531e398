"""The viewer's overlay text uses only characters its font has (issue 17: U+2212 came out as "?")."""

from __future__ import annotations

import unicodedata

import pytest

from sintesis.app import ManualClock, Viewer
from sintesis.app.hud import HUD_GLYPHS, hud_text
from sintesis.scene import build_scene, load_scene

from ..conftest import EXAMPLES

VIEWER_SCENES = ["crane.toml", "picking.toml", "anim_crane.toml", "exercise_3_3.toml", "particles_fire.toml"]


def _missing(text: str) -> set[str]:
    return {c for c in text if c not in HUD_GLYPHS}


def _menu_labels(menu) -> list[str]:
    out = []
    for e in menu.entries:
        if e.separator:
            continue
        out.append(e.label)
        if e.submenu is not None:
            out += _menu_labels(e.submenu)
    return out


def _hud_strings(v: Viewer) -> list[str]:
    return [*v.status_lines(), v.param_line(), *(s for row in v.help_lines() for s in row), *v.error_lines()]


def test_the_glyph_set_is_the_overlay_fonts():
    imgui = pytest.importorskip("imgui_bundle").imgui
    imgui.create_context()
    try:
        font = imgui.get_io().fonts.add_font_default()  # the font the window's overlays use
        has = {chr(c) for c in range(0x20, 0x3000) if font.is_glyph_in_font(c)}
    finally:
        imgui.destroy_context()
    assert set(HUD_GLYPHS) <= has
    assert all(unicodedata.category(c) == "Cc" for c in has - HUD_GLYPHS)  # C1 controls: nothing to print
    assert "\u2212" not in has and "-" in has and "á" in has


@pytest.mark.parametrize("name", VIEWER_SCENES)
def test_the_viewers_own_text_needs_no_respelling(name):
    """Help, status and parameter lines as the viewer writes them: nothing outside the font."""
    v = Viewer(load_scene(EXAMPLES / "scenes" / name), 400, 300, clock=ManualClock(), out=lambda line: None)
    v.show_help = True
    for text in _hud_strings(v) + _menu_labels(v.menu):
        assert not _missing(text), (text, _missing(text))
    help_rows = dict(v.help_lines())
    assert help_rows["Insert"] == "parallel / perspective"


def test_a_parameters_minus_and_plus_keys_read_in_ascii():
    sc = build_scene({"params": {"angle": {"value": 0.0, "keys": ["a", "d"], "label": "ángulo"}},
                      "objects": [{"mesh": "cube"}]})
    v = Viewer(sc, 200, 100, clock=ManualClock(), out=lambda line: None)
    assert ("a / d", "ángulo - / +") in v.help_lines()


@pytest.mark.parametrize("text, shown", [
    ("torus spin \u2212 / +", "torus spin - / +"),
    ("θ (°) … ≥ 2 → ⇄", "theta (°) ... >= 2 -> <->"),
    ("Ω ő č ł ﬁ Ａ ① x₁", "Omega o c l fi A 1 x1"),
    ("tab\there\u200b", "tab here"),
    ("plain ASCII and Latin-1: ñ ü × ·", "plain ASCII and Latin-1: ñ ü × ·"),
])
def test_hud_text_respells_what_the_font_lacks(text, shown):
    assert hud_text(text) == shown


def test_hud_text_never_leaves_a_character_the_font_lacks():
    every = "".join(chr(c) for c in range(0, 0x3400) if not 0xD800 <= c < 0xE000)
    assert not _missing(hud_text(every))

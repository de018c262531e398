"""The documentation site builds offline in strict mode (any warning fails), and what it generates is there.

A broken link, a missing image, a missing included file, an unknown gallery
entry or an undocumented public function fails the build: shown here on
small inputs so each failure is checked on its own.
"""

from __future__ import annotations

import logging
import os
import subprocess
import sys
import textwrap
import types
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytest.importorskip("mkdocs", reason="mkdocs is in the docs extra (pip install -e '.[docs]')")
pytest.importorskip("material", reason="mkdocs-material is in the docs extra (pip install -e '.[docs]')")
pytest.importorskip("mkdocstrings_handlers.python", reason="mkdocstrings[python] is in the docs extra")

ENV = dict(os.environ, NO_MKDOCS_2_WARNING="1")


def _build(config: Path, site: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(config),
                           "-d", str(site)], capture_output=True, text=True, timeout=300, env=ENV, cwd=config.parent)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    res = _build(ROOT / "mkdocs.yml", out)
    assert res.returncode == 0, f"mkdocs build --strict failed:\n{res.stdout[-4000:]}\n{res.stderr[-6000:]}"
    return out


def test_site_has_every_generated_page(site):
    for page in ["index.html", "book-map.html", "gallery.html", "notebooks.html", "changelog.html",
                 "reference/scene-file.html", "reference/cli.html", "api/index.html", "api/transforms.html"]:
        assert (site / page).is_file(), page
    tutorial = sorted(p.name for p in (site / "tutorial").glob("[0-9][0-9]-*.html"))
    assert [t[:2] for t in tutorial] == [f"{n:02d}" for n in range(1, 13)]


def test_tutorial_pages_include_the_real_shader_files(site):
    page = (site / "tutorial" / "05-lighting.html").read_text(encoding="utf-8")
    phong = (ROOT / "src/sintesis/shaders/common/phong.glsl").read_text(encoding="utf-8")
    # A line of the real file appears (syntax-highlighted, so compare one identifier-rich line without markup).
    import html
    import re
    text = html.unescape(re.sub(r"<[^>]+>", "", page))
    line = next(l.strip() for l in phong.splitlines() if "reflect" in l or "pow(" in l)
    assert line in text, f"phong.glsl's line {line!r} is not on the chapter 5 page"


def test_every_gallery_entry_has_its_image_in_the_site(site):
    from sintesis.gallery import entries
    missing = [e.id for e in entries() if not (site / "gallery" / f"{e.id}.png").is_file()]
    assert not missing, missing


def test_references_are_generated_from_the_code(site):
    from sintesis.cli import COMMANDS
    from sintesis.scene.schema import LightSection, ObjectSection
    cli = (site / "reference" / "cli.html").read_text(encoding="utf-8")
    for cmd in COMMANDS:
        assert f"sintesis {cmd}" in cli, cmd
    scene = (site / "reference" / "scene-file.html").read_text(encoding="utf-8")
    for model in (LightSection, ObjectSection):
        for key in model.model_fields:
            assert f"<code>{key}</code>" in scene, key
    api = (site / "api" / "transforms.html").read_text(encoding="utf-8")
    assert 'id="sintesis.transforms.look_at"' in api and 'id="sintesis.transforms.perspective"' in api


def test_book_map_links_each_listing_to_its_chapter_anchor(site):
    bm = (site / "book-map.html").read_text(encoding="utf-8")
    assert 'href="tutorial/05-lighting.html#listing-5-1"' in bm
    ch5 = (site / "tutorial" / "05-lighting.html").read_text(encoding="utf-8")
    assert 'id="listing-5-1"' in ch5


# --------------------------------------------------------------------------- what makes the build fail

def _mini_site(tmp_path: Path, page: str) -> Path:
    """A one-page site with this project's validation settings (strict)."""
    import yaml
    docs = tmp_path / "docs"
    docs.mkdir()
    (docs / "index.md").write_text(page, encoding="utf-8")
    (docs / "other.md").write_text("# Other\n\n## A heading\n", encoding="utf-8")
    cfg = {"site_name": "t", "docs_dir": "docs", "strict": True, "validation": VALIDATION,
           "nav": ["index.md", "other.md"], "markdown_extensions": ["attr_list", "toc"]}
    path = tmp_path / "mkdocs.yml"
    path.write_text(yaml.safe_dump(cfg), encoding="utf-8")
    return path


def _validation() -> dict:
    import yaml
    text = (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    block = text[text.index("\nvalidation:"):text.index("\nmarkdown_extensions:")]
    return yaml.safe_load(block)["validation"]


VALIDATION = _validation()


def test_the_site_is_strict():
    assert "\nstrict: true" in (ROOT / "mkdocs.yml").read_text(encoding="utf-8")
    # Broken links, anchors and files missing from the nav are warnings, so strict mode fails on them.
    assert {VALIDATION[k] for k in ("anchors", "unrecognized_links", "omitted_files", "absolute_links")} == {"warn"}
    assert VALIDATION["nav"]["not_found"] == "warn"


@pytest.mark.parametrize("page, complaint", [
    ("# Home\n\nSee [the other page](nowhere.md).\n", "nowhere.md"),
    ("# Home\n\n![an image](gallery/no-such-image.png)\n", "no-such-image.png"),
    ("# Home\n\nSee [a section](other.md#no-such-anchor).\n", "no-such-anchor"),
], ids=["broken-link", "missing-image", "broken-anchor"])
def test_strict_build_fails_on(tmp_path, page, complaint):
    res = _build(_mini_site(tmp_path, page), tmp_path / "site")
    assert res.returncode != 0
    assert complaint in res.stderr + res.stdout


def _hooks():
    sys.path.insert(0, str(ROOT / "docs"))
    import hooks
    return hooks


@pytest.mark.parametrize("macro, complaint", [
    ('{{ source("src/sintesis/shaders/no_such.glsl") }}', "no file"),
    ('{{ gallery("no-such-entry") }}', "no gallery entry"),
    ('{{ python("sintesis.transforms:no_such_function") }}', "no_such_function"),
    ('{{ cli_help("no-such-command") }}', "no subcommand"),
    ('{{ no_such_macro(1) }}', "unknown macro"),
])
def test_a_macro_that_cannot_be_expanded_is_a_warning(caplog, macro, complaint):
    hooks = _hooks()
    with caplog.at_level(logging.WARNING, logger="mkdocs.hooks.sintesis"):
        hooks.expand(f"# Page\n\n{macro}\n", "tutorial/99-test.md")
    warnings = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING]
    assert any(complaint in w for w in warnings), warnings
    assert all(r.name.startswith("mkdocs.") for r in caplog.records)  # counted by --strict


def test_source_macro_includes_the_file_verbatim():
    hooks = _hooks()
    out = hooks.expand('{{ source("src/sintesis/shaders/image/brightness.frag.glsl") }}', "tutorial/x.md")
    text = (ROOT / "src/sintesis/shaders/image/brightness.frag.glsl").read_text(encoding="utf-8")
    assert out.startswith('```glsl title="src/sintesis/shaders/image/brightness.frag.glsl"')
    assert text.strip() in out
    one = hooks.expand('{{ source("src/sintesis/transforms.py", function="look_at") }}', "tutorial/x.md")
    assert "def look_at(" in one and "def perspective(" not in one


def test_an_undocumented_public_function_is_reported(monkeypatch):
    hooks = _hooks()
    fake = types.ModuleType("sintesis._docs_fake")
    fake.__doc__ = "A module for this test."
    fake.__all__ = ["documented", "bare"]
    exec(textwrap.dedent('''
        def documented():
            """Has one."""
        def bare():
            pass
    '''), fake.__dict__)
    for f in (fake.documented, fake.bare):
        f.__module__ = fake.__name__
    monkeypatch.setitem(sys.modules, "sintesis._docs_fake", fake)
    monkeypatch.setattr(hooks, "api_modules", lambda: ["_docs_fake"])
    assert hooks.undocumented() == ["sintesis._docs_fake.bare"]


def test_an_undocumented_public_method_or_property_is_reported(monkeypatch):
    hooks = _hooks()
    fake = types.ModuleType("sintesis._docs_fake2")
    fake.__doc__ = "A module for this test."
    fake.__all__ = ["Thing"]
    exec(textwrap.dedent('''
        class Thing:
            """Documented class."""
            def documented(self):
                """Has one."""
            def bare(self):
                pass
            @property
            def size(self):
                return 1
            def _private(self):
                pass
    '''), fake.__dict__)
    fake.Thing.__module__ = fake.__name__
    monkeypatch.setitem(sys.modules, "sintesis._docs_fake2", fake)
    monkeypatch.setattr(hooks, "api_modules", lambda: ["_docs_fake2"])
    assert hooks.undocumented() == ["sintesis._docs_fake2.Thing.bare", "sintesis._docs_fake2.Thing.size"]


def test_the_scene_methods_new_users_look_for_are_in_the_api_reference(site):
    page = (site / "api" / "scene.html").read_text(encoding="utf-8")
    for name in ("Scene.find", "Scene.add", "Scene.set_param", "Scene.walk", "Material.with_", "Camera.with_"):
        assert f'id="sintesis.scene.{name}"' in page, name
    index = (site / "api" / "index.html").read_text(encoding="utf-8")
    for name in ("render_animation", "VideoWriter", "animation_frames"):
        assert name in index, name


def test_the_notebook_pages_show_their_outputs(site):
    from sintesis.gl.context import get_context
    try:
        get_context()
    except Exception:
        pytest.skip("no GL here: the notebook pages show their cells without outputs")
    for stem in ("01-transforms-and-camera", "02-lighting", "05-animation"):
        page = (site / "notebooks" / f"{stem}.html").read_text(encoding="utf-8")
        pngs = sorted((site / "notebooks" / stem).glob("*.png"))
        assert pngs and all(p.stat().st_size > 500 for p in pngs), stem
        assert f'src="{stem}/{pngs[0].name}"' in page, stem
    assert "<video" in (site / "notebooks" / "05-animation.html").read_text(encoding="utf-8")

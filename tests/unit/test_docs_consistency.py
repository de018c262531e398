"""The documentation's data agrees with the code and the book.

- every SPEC ID that FEATURES.md marks done has a row in ``docs/book_map.toml``;
- the book map has every listing, figure, table and exercise of the book (when the book's text is
  beside the repository, as ``../shared/book``), in the book's order, each with a tutorial page;
- the reference citations in the sources are parsed as the book numbers them;
- every public name has a docstring; the scene-file and CLI references cover every key and command;
- the version lives in one place.
"""

from __future__ import annotations

import inspect
import re
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BOOK = sorted((ROOT.parent / "shared" / "book").glob("*.txt"))
sys.path.insert(0, str(ROOT / "docs"))

import gen_book_map  # noqa: E402
import gen_schema  # noqa: E402

ROWS = gen_book_map.load()


def test_every_done_spec_id_has_a_book_map_row():
    done = [sid for sid, s in gen_book_map.features_status().items() if s == "done"]
    assert len(done) > 20
    mapped = {sid for r in ROWS for sid in r["spec"]}
    missing = sorted(set(done) - mapped, key=lambda s: [int(x) for x in s[1:].split(".")])
    assert not missing, f"done in FEATURES.md but in no book-map row: {missing} (python docs/gen_book_map.py)"


def test_book_map_rows_are_well_formed_and_in_the_books_order():
    refs = [r["ref"] for r in ROWS]
    assert len(refs) == len(set(refs))
    assert {r["chapter"] for r in ROWS} == set(range(1, 13))
    for r in ROWS:
        assert r["kind"] in gen_book_map.KIND_ORDER, r
        assert r["status"] in ("done", "partial", "answered", "not implemented"), r
        assert (ROOT / "docs" / r["page"]).is_file(), f"{r['ref']}: no page {r['page']}"
        assert r["page"].startswith(f"tutorial/{r['chapter']:02d}-"), r
        if r["kind"] != "beyond":
            assert r["ref"] == f"{r['kind']}-{r['number']}" and r["number"].split(".")[0] == str(r["chapter"])
    keys = [gen_book_map._order(r) for r in ROWS]
    assert keys == sorted(keys)


def test_listing_7_2_maps_to_the_reflection_code():
    row = next(r for r in ROWS if r["ref"] == "listing-7.2")
    assert row["spec"] == ["C7.2"] and "reflejantes" in row["caption"]
    live = gen_book_map.scan_sources(ROOT)["listing-7.2"]["module"]
    assert "src/sintesis/passes/reflection.py" in live


@pytest.mark.skipif(not BOOK, reason="the book's text is not beside the repository (../shared/book)")
def test_book_map_has_every_item_of_the_book():
    text = BOOK[0].read_text(encoding="utf-8")
    body = text[re.search(r"Cap.{1,3}tulo 1\s*\n", text).start():]
    expected = {f"listing-{n}" for n in re.findall(r"Listado (\d+\.\d+):", body)}
    expected |= {f"figure-{n}" for n in re.findall(r"Figura (\d+\.\d+):", body)}
    expected |= {f"table-{n}" for n in re.findall(r"Tabla (\d+\.\d+):", body)}
    expected |= {f"exercise-{n}" for n in re.findall(r"^\s*!\s*(\d+\.\d+)\s", body, re.M)}
    assert len(expected) > 90
    missing = expected - {r["ref"] for r in ROWS}
    assert not missing, f"book items without a row: {sorted(missing)}"
    current = {it.ref for it in gen_book_map.book_items(BOOK[0])}  # nothing stale either
    assert current == {r["ref"] for r in ROWS}


@pytest.mark.parametrize("text, expected", [
    ("Listing 7.2", {"listing-7.2"}),
    ("Listings 2.1–2.4", {"listing-2.1", "listing-2.2", "listing-2.3", "listing-2.4"}),
    ("(figures 1.1, 2.2)", {"figure-1.1", "figure-2.2"}),
    ("Exercises 3.2 (three cubes, each half), 3.3 (cone placed), 3.4", {"exercise-3.2", "exercise-3.3",
                                                                         "exercise-3.4"}),
    ("Figures 12.1 (mosaic of squares) and 12.2", {"figure-12.1", "figure-12.2"}),
    ("section 9.1.3, Figure 9.2(d)", {"section-9.1.3", "figure-9.2"}),
    ("Table 5.1's materials; eqs 5.1–5.7", {"table-5.1"}),
    ("Modifica el código del listado 9.3", {"listing-9.3"}),
])
def test_citations_are_read_as_the_book_numbers_them(text, expected):
    assert gen_book_map.refs(text) == expected


def test_every_name_sintesis_exports_has_a_docstring():
    import sintesis
    bare = [n for n in sintesis.__all__ if not (inspect.getdoc(getattr(sintesis, n)) or "").strip()]
    assert not bare, f"public names without a docstring: {bare}"


def test_the_api_reference_has_no_undocumented_public_function():
    pytest.importorskip("mkdocs", reason="mkdocs is in the docs extra (pip install -e '.[docs]')")
    import hooks
    assert hooks.undocumented() == []


def test_scene_file_reference_lists_every_key_of_every_section():
    from sintesis.scene.schema import SceneFile
    page = gen_schema.generate()
    sections = gen_schema.walk(SceneFile)
    assert len(sections) >= 8
    for path, model in sections:
        assert f"{{ #{model.__name__.lower()} }}" in page, path
        for key in model.model_fields:
            assert f"| `{key}` |" in page, f"{model.__name__}.{key}"
    assert gen_schema.stale_descriptions() == []


def test_scene_snippets_on_the_pages_are_checked_against_the_schema():
    pytest.importorskip("mkdocs", reason="mkdocs is in the docs extra (pip install -e '.[docs]')")
    import hooks
    assert hooks.check_scene_block('[[objects]]\nmesh = "cube"\ncolor = [1.0, 0.0, 0.0]\n') is None
    problem = hooks.check_scene_block('[[objects]]\nmesh = "cube"\ncolour = [1.0, 0.0, 0.0]\n')
    assert problem and "colour" in problem and "unknown key" in problem
    assert "not TOML" in hooks.check_scene_block("[[objects]\n")


def test_cli_reference_has_every_subcommand():
    pytest.importorskip("mkdocs", reason="mkdocs is in the docs extra (pip install -e '.[docs]')")
    import hooks
    from sintesis.cli import COMMANDS
    page = hooks.cli_page()
    for cmd in COMMANDS:
        assert f"## `sintesis {cmd}`" in page, cmd
    assert "## `sintesis mesh info`" in page  # nested subcommands too


def test_the_version_lives_in_one_place():
    import sintesis
    with open(ROOT / "pyproject.toml", "rb") as f:
        project = tomllib.load(f)
    assert "version" in project["project"]["dynamic"] and "version" not in project["project"]
    assert project["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "sintesis.__version__"}
    assert re.fullmatch(r"\d+\.\d+\.\d+", sintesis.__version__)
    assert f"## {sintesis.__version__}" in (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")


def test_extras_are_consistent():
    with open(ROOT / "pyproject.toml", "rb") as f:
        extras = tomllib.load(f)["project"]["optional-dependencies"]
    assert set(extras["all"][0].split("[")[1].rstrip("]").split(",")) == {"viewer", "video", "distributed", "notebook",
                                                                        "cpu"}
    assert "ipywidgets" in {re.split(r"[<>=\[;]", d)[0].lower() for d in extras["notebook"]}
    assert [re.split(r"[<>=]", d)[0] for d in extras["cpu"]] == ["opencv-python-headless"]  # imaging's cpu backend
    names = {re.split(r"[<>=\[;]", d)[0].lower() for d in extras["docs"]}
    assert {"mkdocs", "mkdocs-material", "mkdocstrings", "nbclient", "ipykernel", "nbformat", "build"} <= names

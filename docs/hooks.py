"""MkDocs hooks of the sintesis site: pages generated from the code, and include macros.

Generated pages (never written into ``docs/``):

- ``gallery/<id>.png`` — every gallery entry drawn here at a readable size
  (``Entry.render_readable``: at least twice the image tests' size, 512 pixels on the long side,
  4× MSAA; the same scenes the tests compare small) when a GL context can be made; without one
  (or with ``SINTESIS_DOCS_GALLERY=references``, a quicker build) the small reference images of
  ``tests/images/reference``.
- ``gallery.md``, ``book-map.md`` — from the gallery registry, ``docs/book_map.toml``,
  the sources' own citations ("Listing 7.2") and ``FEATURES.md``.
- ``reference/scene-file.md`` (``docs/gen_schema.py``), ``reference/cli.md`` (the
  CLI's parser), ``api/*.md`` (mkdocstrings over the public modules), ``changelog.md``.
- ``notebooks/<name>.md`` — each example notebook run here (nbclient) and shown with its outputs,
  images as ``notebooks/<name>/cellNN-K.png`` (without GL or nbclient, or with
  ``SINTESIS_DOCS_NOTEBOOKS=source``, the cells alone, with a note).

Macros a page may use, ``{{ name(args) }}`` with Python literal arguments (``\\{{`` writes the braces):

- ``source("path", function=None, lines=None)`` — a repository file (or one function of it) as code.
- ``python("module:qualname")`` — the source of a Python object.
- ``gallery("id", code=False)`` — an entry's image and caption (and its code).
- ``gallery_chapter(n)``, ``book_items(n)``, ``features(n)`` — a chapter's entries, book items, SPEC rows.
- ``cli_help("render")`` — a subcommand's ``--help``.
- ``notebooks()`` — the example notebooks.
- ``names("uniforms" | "attributes" | "particle_attributes" | "particle_uniforms" | "image")`` — the
  names sintesis fills in a reader's program, from the code's tables.
- ``book_listings()`` — the book's listings shipped as GLSL files.

Problems (a missing file, an unknown entry, an undocumented public function, a
stale book-map row) are logged as warnings, so ``mkdocs build --strict`` fails.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import logging
import os
import posixpath
import re
import sys
import time
from functools import lru_cache
from pathlib import Path

from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
REFERENCES = ROOT / "tests" / "images" / "reference"
for _p in (str(DOCS), str(ROOT / "src")):
    if _p not in sys.path:
        sys.path.insert(0, _p)

import gen_book_map  # noqa: E402
import gen_schema  # noqa: E402

log = logging.getLogger("mkdocs.hooks.sintesis")  # under "mkdocs": warnings count in --strict

# Public modules beyond those ``sintesis`` re-exports, each with an API page. (``sintesis.passes``
# holds the renderer's technique plug-ins, reached through scene files: see the scene-file reference.)
EXTRA_API = ["app", "gl", "images", "errors", "notebook"]
# Submodules left out of a package's page: the gallery's chapter modules are its entries, shown as images.
SKIP_SUBMODULES = re.compile(r"^sintesis\.gallery\.ch\d\d$")
LANGS = {".py": "python", ".glsl": "glsl", ".toml": "toml", ".json": "json", ".md": "markdown", ".sh": "sh",
         ".obj": "text", ".txt": "text", ".ipynb": "json"}
CHAPTERS = {1: "OpenGL and GLSL", 2: "Polygonal modelling", 3: "Geometric transformations", 4: "Viewing in 3D",
            5: "Lighting and shading", 6: "2D textures", 7: "Visual realism", 8: "Advanced textures",
            9: "Image processing", 10: "Interaction", 11: "Curves and surfaces", 12: "Animation"}
STATUS_BADGE = {"done": "done", "partial": "partial", "answered": "answered", "not implemented": "not implemented"}


# --------------------------------------------------------------------------- data, computed once per build

@lru_cache(maxsize=None)
def gallery_entries() -> tuple:
    from sintesis.gallery import entries
    return tuple(entries())


def gallery_by_id() -> dict:
    return {e.id: e for e in gallery_entries()}


_images: dict[str, Path] = {}  # entry id → PNG on disk (rendered here, or the reference)


def _collect_images() -> None:
    """Each entry's image for the site: drawn readable here when GL can be had, else its reference."""
    _images.clear()
    entries = gallery_entries()
    refs = {e.id: REFERENCES / f"{e.id}.png" for e in entries}
    no_gl = None
    if os.environ.get("SINTESIS_DOCS_GALLERY") == "references":
        no_gl = "SINTESIS_DOCS_GALLERY=references"
    else:
        try:
            from sintesis.gl.context import get_context
            get_context()
        except Exception as exc:  # no GL here: the references, and a warning for any entry without one
            no_gl = f"no GL context ({exc})"
    if no_gl is None:
        from PIL import Image
        from sintesis.images import write_image
        out = Path(os.environ.get("SINTESIS_CACHE") or ROOT / ".cache") / "docs-gallery"
        out.mkdir(parents=True, exist_ok=True)
        t0 = time.perf_counter()
        for e in entries:
            ref = refs[e.id]
            try:
                small = None  # the small size, read from the reference rather than drawn
                if ref.is_file():
                    with Image.open(ref) as im:
                        small = (im.size[1], im.size[0])
                path = out / f"{e.id}.png"
                write_image(path, e.render_readable(small_shape=small))
                _images[e.id] = path
            except Exception as exc:
                if ref.is_file():
                    log.info(f"gallery entry {e.id!r}: drawing it readable failed ({exc}): the reference instead")
                else:
                    log.warning(f"gallery entry {e.id!r}: no reference image and rendering it failed: {exc}")
        log.info(f"gallery: {len(_images)} entries drawn readable in {time.perf_counter() - t0:.1f} s")
    for e in entries:
        if e.id in _images:
            continue
        if refs[e.id].is_file():
            _images[e.id] = refs[e.id]
        elif no_gl is not None:
            log.warning(f"gallery entry {e.id!r} has no reference image ({REFERENCES.relative_to(ROOT)}/"
                        f"{e.id}.png) and cannot be rendered here: {no_gl}")


@lru_cache(maxsize=None)
def book_rows() -> tuple:
    """The book map's rows, with what the sources cite now merged in and statuses from FEATURES.md."""
    rows = gen_book_map.load()
    live = gen_book_map.scan_sources(ROOT)
    gal = {}
    for e in gallery_entries():
        for ref in gen_book_map.refs(f"{e.source}. {e.title}"):
            gal.setdefault(ref, []).append(e.id)
    status = gen_book_map.features_status()
    known = gallery_by_id()
    refs = {r["ref"] for r in rows}
    # The map is a snapshot: what the sources cite now wins. Stale rows are noted, not fatal, so
    # renaming a file never breaks the docs; `python docs/gen_book_map.py` brings the map up to date.
    for ref in sorted(set(live) - refs):
        log.info(f"sources cite {ref} ({', '.join(sum(live[ref].values(), []))}), which is not an item of the "
                 "book (another document's numbering?)")
    for r in rows:
        for col in ("module", "shader", "scene"):
            for p in r.get(col, []):
                if not (ROOT / p).exists():
                    log.info(f"docs/book_map.toml: {r['ref']}: {col} {p} no longer exists")
            r[col] = [p for p in r.get(col, []) if (ROOT / p).exists()]
            for p in live.get(r["ref"], {}).get(col, []):
                if p not in r[col]:
                    r[col].append(p)
        for g in r.get("gallery", []):
            if g not in known:
                log.info(f"docs/book_map.toml: {r['ref']}: gallery entry {g!r} no longer exists")
        r["gallery"] = [g for g in dict.fromkeys(r.get("gallery", []) + gal.get(r["ref"], [])) if g in known]
    gen_book_map.assign_status(rows, status)
    return tuple(rows)


def anchor(ref: str) -> str:
    return ref.replace(".", "-")


def label(row: dict) -> str:
    name = gen_book_map.KIND_NAME[row["kind"]]
    return f"{name} {row['number']}".strip()


def tutorial_page(chapter: int) -> str:
    return gen_book_map.tutorial_page(chapter, ROOT)


# --------------------------------------------------------------------------- API pages

def api_modules() -> list[str]:
    import sintesis
    return sorted(sintesis._MODULES) + [m for m in EXTRA_API if m not in sintesis._MODULES]


def _public_submodules(pkg) -> list[str]:
    import pkgutil
    if not hasattr(pkg, "__path__"):
        return []
    names = [f"{pkg.__name__}.{m.name}" for m in pkgutil.iter_modules(pkg.__path__) if not m.name.startswith("_")]
    return [n for n in names if not SKIP_SUBMODULES.match(n)]


def api_page(name: str) -> str:
    mod = importlib.import_module(f"sintesis.{name}")
    lines = [f"# `sintesis.{name}`", ""]
    if hasattr(mod, "__all__") or not hasattr(mod, "__path__"):
        lines += [f"::: sintesis.{name}", ""]
    else:  # a package without __all__: its docstring, then each public submodule
        lines += [f"::: sintesis.{name}", "    options:", "      members: false", ""]
        for sub in _public_submodules(mod):
            lines += [f"::: {sub}", "    options:", "      heading_level: 2", ""]
    return "\n".join(lines)


def _home_page(name: str) -> str | None:
    """The API page (module name) that documents an exported name, if one does."""
    for m in api_modules():
        mod = importlib.import_module(f"sintesis.{m}")
        public = getattr(mod, "__all__", None)
        if public is not None and name in public:
            return m
        if public is None and not hasattr(mod, "__path__") and name in vars(mod):
            return m
    return None


def api_index() -> str:
    import sintesis
    lines = ["# API reference", "",
             "Generated from the docstrings (numpy style) of the public API. `import sintesis` is fast:",
             "the names below are imported lazily, on first use.", "",
             "::: sintesis", "    options:", "      members: false", "      show_root_heading: false", "",
             "## The names `sintesis` exports", "", "| Name | What | Documented in |", "|---|---|---|"]
    elsewhere = []
    for name in sorted(sintesis._EXPORTS):
        target = f"{sintesis._EXPORTS[name]}.{name}"
        home = _home_page(name)
        doc = (inspect.getdoc(getattr(sintesis, name)) or "").split("\n")[0]
        if home:
            lines.append(f"| [`{name}`][{target}] | {_cell(doc)} | [`sintesis.{home}`]({home}.md) |")
        else:
            lines.append(f"| [`{name}`][{target}] | {_cell(doc)} | below |")
            elsewhere.append(target)
    lines.append("")
    for target in elsewhere:  # exported names that no module page shows
        lines += [f"::: {target}", "    options:", "      heading_level: 3", "      show_root_full_path: false", ""]
    lines += ["## Modules", ""]
    for m in api_modules():
        doc = (inspect.getdoc(importlib.import_module(f"sintesis.{m}")) or "").split("\n\n")[0].replace("\n", " ")
        lines.append(f"- [`sintesis.{m}`]({m}.md) — {doc}")
    return "\n".join(lines) + "\n"


def _has_doc(obj) -> bool:
    """A docstring written for it (a dataclass's generated ``Name(field: type, …)`` is not one)."""
    doc = (getattr(obj, "__doc__", None) or "").strip()
    if inspect.isclass(obj) and doc.startswith(f"{obj.__name__}(") and "__dataclass_fields__" in vars(obj):
        return False
    return bool(doc)


def _undocumented_members(cls) -> list[str]:
    """A public class's own public methods and properties without a docstring (they would not be shown)."""
    out = []
    for k, v in vars(cls).items():
        if k.startswith("_"):
            continue
        f = v.fget if isinstance(v, property) else v.__func__ if isinstance(v, (staticmethod, classmethod)) else v
        if (inspect.isfunction(f) or isinstance(v, property)) and not (getattr(f, "__doc__", None) or "").strip():
            out.append(f"{cls.__module__}.{cls.__qualname__}.{k}")
    return out


def undocumented() -> list[str]:
    """Public names without a docstring: ``sintesis.__all__``, each API module's functions and classes,
    and the public methods and properties of those classes (mkdocstrings leaves undocumented ones out)."""
    import sintesis
    missing = []
    for name in sintesis.__all__:
        obj = getattr(sintesis, name)
        if not _has_doc(obj):
            missing.append(f"sintesis.{name}")
        if inspect.isclass(obj):
            missing += _undocumented_members(obj)
    for m in api_modules():
        mod = importlib.import_module(f"sintesis.{m}")
        mods = [mod] + ([] if hasattr(mod, "__all__") or not hasattr(mod, "__path__") else
                        [importlib.import_module(s) for s in _public_submodules(mod)])
        for sub in mods:
            if not (sub.__doc__ or "").strip():
                missing.append(f"{sub.__name__} (module)")
            names = getattr(sub, "__all__", None)
            if names is None:
                names = [n for n, o in vars(sub).items() if not n.startswith("_")
                         and getattr(o, "__module__", None) == sub.__name__]
            for n in names:
                obj = getattr(sub, n, None)
                if (inspect.isfunction(obj) or inspect.isclass(obj)) and not _has_doc(obj):
                    missing.append(f"{sub.__name__}.{n}")
                if inspect.isclass(obj):
                    missing += _undocumented_members(obj)
    return sorted(set(missing))


# --------------------------------------------------------------------------- the CLI reference

def _cli_parsers():
    os.environ["COLUMNS"] = "100"  # argparse wraps to the terminal: fix it so the page is the same everywhere
    from sintesis.cli import walk_parsers
    return list(walk_parsers())


def _cli_options(p) -> list[str]:
    """A subcommand's arguments as a Markdown table: the argument as typed, and what it does."""
    import argparse
    rows = []
    for a in p._actions:
        if a.help == argparse.SUPPRESS or isinstance(a, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        if a.option_strings:
            flags = ", ".join(a.option_strings)
            takes = a.nargs != 0 and not isinstance(a, (argparse._StoreTrueAction, argparse._StoreFalseAction,
                                                        argparse._VersionAction))
            metavar = a.metavar or (a.dest.upper() if takes else "")
            if a.choices and not a.metavar:
                metavar = "{" + ",".join(map(str, a.choices)) + "}"
            arg = f"`{flags} {metavar}`" if takes else f"`{flags}`"
        else:
            arg = f"`{a.metavar or a.dest}`"
        text = (a.help or "").replace("%%", "%").replace("|", "\\|")
        if "%(default)" in text:
            text = text.replace("%(default)s", str(a.default))
        if a.required and a.option_strings:
            text = f"**required**; {text}"
        rows.append(f"| {arg} | {text} |")
    return ["| Argument | What it does |", "|---|---|", *rows] if rows else []


def _cli_section(name: str, p, summary: str) -> list[str]:
    import re
    lines = [f"## `{name}`", ""]
    if summary:
        lines += [summary[0].upper() + summary[1:] + ("" if summary.endswith(".") else "."), ""]
    if p.description and p.description != summary:
        lines += [p.description, ""]
    lines += ["```text", p.format_usage().rstrip(), "```", ""]  # wrapped by argparse at 100 columns
    lines += _cli_options(p) + [""]
    epilog = p.epilog or ""
    text, _, examples = epilog.rpartition("examples:\n") if "examples:\n" in epilog else (epilog, "", "")
    if text.strip():
        lines += ["```text", text.strip(), "```", ""]
    if examples.strip():
        lines += ["Examples:", "", "```sh", *[re.sub(r"^  ", "", l) for l in examples.splitlines()], "```", ""]
    return lines


def cli_page() -> str:
    import argparse
    from sintesis.cli import COMMANDS
    lines = ["# Command line", "",
             "Generated from the CLI's own parser (`sintesis.cli.build_parser()`) at every docs build: each "
             "command's purpose, its usage, a table of its arguments and examples to copy. "
             "`sintesis COMMAND --help` prints the same in a terminal.", "",
             "Errors a user can cause print one line on stderr and exit with status 2 (an interrupt: 130). "
             "Commands that take more than about a second show a progress bar when stderr is a terminal, "
             "and each prints one summary line on success.", ""]
    parsers = _cli_parsers()
    found = {n.split()[1] for n, _ in parsers if len(n.split()) > 1}
    for cmd in COMMANDS:
        if cmd not in found:
            log.warning(f"sintesis {cmd}: listed in sintesis.cli.COMMANDS but its module did not load")
    summaries = {}
    for name, p in parsers:
        for a in p._actions:
            if isinstance(a, argparse._SubParsersAction):
                for choice in a._choices_actions:
                    summaries[f"{name} {choice.dest}"] = choice.help or ""
    lines += ["| Command | What it does |", "|---|---|"]
    for name, _ in parsers[1:]:
        if len(name.split()) == 2:
            lines.append(f"| [`{name}`](#{name.replace(' ', '-')}) | {summaries.get(name, '')} |")
    lines.append("")
    for name, p in parsers[1:]:
        lines += _cli_section(name, p, summaries.get(name, ""))
    return "\n".join(lines)


# --------------------------------------------------------------------------- the gallery and book map pages

def _figure(e, rel, code=False) -> str:
    if e.id not in _images:
        return f"!!! warning \"{e.id}\"\n    No image for this entry yet ({e.title}).\n"
    spec = ", ".join(e.spec)
    out = [f"<figure markdown=\"span\" id=\"gallery-{e.id.replace('.', '-')}\">",
           f"  ![{e.title}]({rel(f'gallery/{e.id}.png')})",
           f"  <figcaption><b>{e.id}</b> — {e.title}<br><small>{e.source} · {spec}</small></figcaption>",
           "</figure>", ""]
    if code:
        out += _collapsed(f"The code of {e.id}: {_obj_path(e.func)}", _code_of_object(e.func), "python")
    return "\n".join(out)


def gallery_page() -> str:
    lines = ["# Gallery", "",
             "Every figure, listing and exercise the toolkit reproduces, as `sintesis gallery -o out/` renders",
             "them: drawn at a readable size (at least twice the image tests' size and 512 pixels on the long",
             "side, with 4× MSAA). The image tests compare the same scenes drawn small with their reference",
             "images (`tests/images/reference/`; `sintesis gallery --small` writes those).", ""]
    rel = _rel_from("gallery.md")
    for ch in sorted({e.chapter for e in gallery_entries()}):
        page = tutorial_page(ch)
        lines += [f"## Chapter {ch}: {CHAPTERS.get(ch, '')}", ""]
        if page:
            lines += [f"Explained in [the tutorial's chapter {ch}]({page}).", ""]
        for e in gallery_entries():
            if e.chapter == ch:
                lines.append(_figure(e, rel))
    return "\n".join(lines)


def book_map_page() -> str:
    rows = book_rows()
    counts = {}
    for r in rows:
        counts.setdefault(r["kind"], {}).setdefault(r["status"], 0)
        counts[r["kind"]][r["status"]] += 1
    lines = ["# Book map", "",
             "Every listing, figure, table, exercise and section of *Síntesis de imagen y animación*, with the",
             "page that explains it, the SPEC IDs it belongs to, the files that implement it (the sources cite",
             "the book's numbers in their comments) and its gallery image. Click an item to see its code.",
             "Captions are the book's own (Spanish). Data: `docs/book_map.toml`, regenerated by",
             "`python docs/gen_book_map.py`; the docs build adds files that cite an item since then.", "",
             "| Kind | " + " | ".join(STATUS_BADGE.values()) + " |", "|---|" + "---|" * len(STATUS_BADGE)]
    for kind in gen_book_map.KIND_ORDER:
        if kind in counts:
            lines.append(f"| {gen_book_map.KIND_NAME[kind]} | "
                         + " | ".join(str(counts[kind].get(s, 0)) for s in STATUS_BADGE) + " |")
    lines.append("")
    rel = _rel_from("book-map.md")
    for ch in sorted({r["chapter"] for r in rows}):
        page = tutorial_page(ch)
        lines += [f"## Chapter {ch}: {CHAPTERS.get(ch, '')}", "",
                  "| Item | SPEC | Code | Gallery | Status |", "|---|---|---|---|---|"]
        for r in rows:
            if r["chapter"] != ch:
                continue
            if page and r["kind"] != "section":
                item = f"[{label(r)}]({page}#{anchor(r['ref'])})"
            elif page:
                item = f"[{label(r)}]({page})"
            else:
                item = label(r)
            code = "<br>".join(f"`{_short(p)}`" for p in r["shader"] + r["module"] + r["scene"]) or "—"
            gal = ", ".join(f"[{g}]({rel(f'gallery/{g}.png')})" for g in r["gallery"] if g in _images) or "—"
            lines.append(f"| {item}<br><small>{_cell(r['caption'])}</small> | {', '.join(r['spec']) or '—'} | "
                         f"{code} | {gal} | {r['status']} |")
        lines.append("")
    return "\n".join(lines)


def _short(p: str) -> str:
    return p.removeprefix("src/sintesis/")


def _cell(text: str) -> str:
    return text.replace("|", r"\|")


# --------------------------------------------------------------------------- macros

def _rel_from(src_uri: str):
    base = posixpath.dirname(src_uri)
    return lambda target: posixpath.relpath(target, base or ".")


def _fence(text: str, lang: str, title: str = "", indent: str = "") -> list[str]:
    ticks = "````" if "```" in text else "```"
    head = f'{ticks}{lang} title="{title}"' if title else f"{ticks}{lang}"
    return [indent + head] + [indent + line if line else "" for line in text.rstrip("\n").split("\n")] + [
        indent + ticks]


def _collapsed(title: str, text: str, lang: str) -> list[str]:
    return [f'??? example "{title}"', ""] + _fence(text, lang, indent="    ") + [""]


def _obj_path(obj) -> str:
    path = Path(inspect.getsourcefile(obj)).resolve()
    try:
        rel = path.relative_to(ROOT).as_posix()
    except ValueError:
        rel = path.name
    return f"{rel}:{inspect.getsourcelines(obj)[1]}"


def _code_of_object(obj) -> str:
    return "".join(inspect.getsourcelines(obj)[0])


def _function_source(path: Path, name: str) -> str:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    text = path.read_text(encoding="utf-8").splitlines()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and node.name == name:
            start = min([node.lineno] + [d.lineno for d in node.decorator_list])
            return "\n".join(text[start - 1:node.end_lineno])
    raise LookupError(f"{path.relative_to(ROOT)} has no function or class {name!r}")


def m_source(ctx, path: str, function: str | None = None, lines: str | None = None, title: str | None = None):
    p = ROOT / path
    if not p.is_file():
        raise LookupError(f"no file {path}")
    if function:
        text = _function_source(p, function)
    else:
        text = p.read_text(encoding="utf-8")
        if lines:
            a, _, b = lines.partition("-")
            text = "\n".join(text.splitlines()[int(a) - 1:int(b or a)])
    lang = LANGS.get(p.suffix, "text")
    return "\n".join(_fence(text, lang, title or (f"{path} · {function}" if function else path))) + "\n"


def m_python(ctx, target: str):
    mod, _, qual = target.partition(":")
    obj = importlib.import_module(mod)
    for part in qual.split(".") if qual else []:
        obj = getattr(obj, part)
    return "\n".join(_fence(_code_of_object(obj), "python", _obj_path(obj))) + "\n"


def m_gallery(ctx, id: str, code: bool = False):
    e = gallery_by_id().get(id)
    if e is None:
        raise LookupError(f"no gallery entry {id!r}")
    if e.id not in _images:
        raise LookupError(f"gallery entry {id!r} has no image")
    return _figure(e, ctx["rel"], code)


def m_gallery_chapter(ctx, chapter: int, code: bool = False):
    es = [e for e in gallery_entries() if e.chapter == chapter]
    if not es:
        return "*No gallery entries for this chapter yet.*\n"
    return "\n".join(_figure(e, ctx["rel"], code) for e in es)


def m_book_items(ctx, chapter: int):
    rel = ctx["rel"]
    out = []
    for r in book_rows():
        if r["chapter"] != chapter or r["kind"] == "section":
            continue
        out += [f"### {label(r)} {{ #{anchor(r['ref'])} }}", "",
                f"*{_cell(r['caption'])}*" + (f" (book line {r['book_line']})" if r.get("book_line") else ""), ""]
        facts = [f"Status: **{r['status']}**" + (f" ({r['note']})" if r.get("note") else "")]
        if r["spec"]:
            facts.append("SPEC " + ", ".join(r["spec"]))
        if r["module"]:
            facts.append("Python: " + ", ".join(f"`{_short(p)}`" for p in r["module"]))
        if r["scene"]:
            facts.append("Scenes: " + ", ".join(f"`{p}`" for p in r["scene"]))
        if r["gallery"]:
            facts.append("Gallery: " + ", ".join(f"[{g}]({rel(f'gallery/{g}.png')})"
                                                 for g in r["gallery"] if g in _images))
        out += [" · ".join(facts), ""]
        for p in r["shader"] + [s for s in r["scene"]]:
            out += _collapsed(p, (ROOT / p).read_text(encoding="utf-8"), LANGS.get(Path(p).suffix, "text"))
    return "\n".join(out) + "\n"


def m_features(ctx, chapter: int):
    rows = gen_book_map.features_rows()
    mine = [c for sid, c in rows.items() if sid.startswith(f"C{chapter}.")]
    if not mine:
        return f"*FEATURES.md has no rows for chapter {chapter} yet.*\n"
    out = ["| SPEC ID | What | Module | Test | Gallery | Status |", "|---|---|---|---|---|---|"]
    for c in mine:
        c = (c + [""] * 6)[:6]
        out.append("| " + " | ".join(_cell(x) for x in c) + " |")
    return "\n".join(out) + "\n"


def m_cli_help(ctx, command: str):
    for name, p in _cli_parsers():
        if name == f"sintesis {command}":
            return "\n".join(_fence(p.format_help().rstrip(), "text")) + "\n"
    raise LookupError(f"no subcommand {command!r}")


def notebook_paths() -> list[Path]:
    return sorted((ROOT / "examples" / "notebooks").glob("*.ipynb"))


def _notebook_title(nb, path: Path) -> tuple[str, str]:
    first = next((c.source for c in nb.cells if c.cell_type == "markdown"), "")
    title = first.splitlines()[0].lstrip("# ").strip() if first else path.stem
    return title, " ".join(first.splitlines()[1:]).strip()


def m_notebooks(ctx):
    import nbformat
    out = []
    for nb_path in notebook_paths():
        nb = nbformat.read(nb_path, as_version=4)
        title, body = _notebook_title(nb, nb_path)
        out += [f"## [{title}]({ctx['rel'](f'notebooks/{nb_path.stem}.md')})", "",
                f"`examples/notebooks/{nb_path.name}` — {len(nb.cells)} cells, shown with their outputs.", "",
                body, ""]
    if not out:
        raise LookupError("no notebooks in examples/notebooks/")
    return "\n".join(out)


def _run_notebook(path: Path):
    """The notebook executed here (its outputs filled in), or (the notebook as stored, why not)."""
    import nbformat
    nb = nbformat.read(path, as_version=4)
    if os.environ.get("SINTESIS_DOCS_NOTEBOOKS") == "source":
        return nb, "SINTESIS_DOCS_NOTEBOOKS=source"
    try:
        import nbclient
        from sintesis.gl.context import get_context
        get_context()
    except Exception as exc:  # no nbclient or no GL: the cells without their outputs
        return nb, f"cannot run notebooks here ({exc})"
    # Run once per version of the notebook and of the sources: a rebuild reuses the outputs.
    import hashlib
    h = hashlib.sha256(path.read_bytes())
    for f in sorted((ROOT / "src" / "sintesis").rglob("*")):
        if f.suffix in (".py", ".glsl") or f.parent.name == "data":
            h.update(f.relative_to(ROOT).as_posix().encode() + f.read_bytes())
    for f in sorted((ROOT / "examples" / "scenes").rglob("*.toml")):
        h.update(f.read_bytes())
    cache = Path(os.environ.get("SINTESIS_CACHE") or ROOT / ".cache") / "docs-notebooks"
    cached = cache / f"{path.stem}-{h.hexdigest()[:16]}.ipynb"
    if cached.is_file():
        return nbformat.read(cached, as_version=4), None
    try:
        nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}}).execute()
    except Exception as exc:
        log.warning(f"examples/notebooks/{path.name}: running it for the docs failed: "
                    f"{str(exc).strip().splitlines()[-1] if str(exc).strip() else type(exc).__name__}")
        return nb, "it failed to run"
    cache.mkdir(parents=True, exist_ok=True)
    for old in cache.glob(f"{path.stem}-*.ipynb"):
        old.unlink()
    nbformat.write(nb, cached)
    return nb, None


def notebook_page(path: Path) -> tuple[str, dict[str, bytes]]:
    """A notebook as a page with its outputs (images as files beside it): (markdown, {uri: png bytes})."""
    import base64
    nb, why = _run_notebook(path)
    title, _ = _notebook_title(nb, path)
    images: dict[str, bytes] = {}
    lines = []
    if why:
        log.info(f"examples/notebooks/{path.name}: shown without outputs ({why})")
        lines += ['!!! note "Outputs"', f"    This build could not run the notebook ({why}): its cells are shown "
                  "without their outputs.", ""]
    lines += [f"`examples/notebooks/{path.name}` — run it with `jupyter lab examples/notebooks/` "
              "(see [Notebooks](../notebooks.md)).", ""]
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            lines += [cell.source, ""]
            continue
        if cell.cell_type != "code":
            continue
        lines += ["```python", cell.source.rstrip(), "```", ""]
        for k, out in enumerate(cell.get("outputs", [])):
            kind = out.get("output_type")
            data = out.get("data", {})
            if kind == "stream" and out.get("text", "").strip():
                lines += ["```text", out["text"].rstrip(), "```", ""]
            elif kind in ("execute_result", "display_data"):
                if "image/png" in data:
                    uri = f"notebooks/{path.stem}/cell{i:02d}-{k}.png"
                    images[uri] = base64.b64decode(data["image/png"])
                    lines += [f"![output of cell {i}]({path.stem}/cell{i:02d}-{k}.png)", ""]
                elif "text/html" in data and "<video" in data["text/html"]:
                    lines += [data["text/html"], ""]
                elif "text/plain" in data:
                    lines += ["```text", data["text/plain"].rstrip(), "```", ""]
            elif kind == "error":
                lines += ["```text", f"{out.get('ename')}: {out.get('evalue')}", "```", ""]
    text = "\n".join(lines)
    if not text.lstrip().startswith("#"):
        text = f"# {title}\n\n" + text
    return text, images


def _table(header: tuple[str, ...], rows) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(_cell(str(c)) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def m_names(ctx, which: str):
    """The names sintesis fills in a reader's program, from the code's own tables (``which``: ``uniforms``,
    ``attributes``, ``particle_attributes``, ``particle_uniforms``, ``image``)."""
    if which == "uniforms":
        from sintesis.scene.program import BUILTIN_UNIFORMS
        return _table(("name", "type", "what it holds"),
                      ((f"`{n}`", " or ".join(t), w) for n, (t, w) in BUILTIN_UNIFORMS.items()))
    if which == "attributes":
        from sintesis.scene.program import ATTRIBUTES
        types = {"position": "vec3 (vec4: w = 1)", "normal": "vec3", "texcoord": "vec2", "color": "vec3 or vec4",
                 "tangent": "vec4 (w: the bitangent's sign)"}
        by_attr: dict[str, list[str]] = {}
        for name, attr in ATTRIBUTES.items():
            by_attr.setdefault(attr, []).append(f"`{name}`")
        return _table(("names", "type", "the mesh's"), ((", ".join(v), types[a], a) for a, v in by_attr.items()))
    if which == "particle_attributes":
        from sintesis.scene.sections.animation import PARTICLE_ATTRIBUTES
        return _table(("name", "type", "what it holds"), ((f"`{n}`", t, w) for n, (t, w) in PARTICLE_ATTRIBUTES.items()))
    if which == "particle_uniforms":
        from sintesis.scene.sections.animation import PARTICLE_UNIFORMS
        return _table(("name", "type", "what it holds"),
                      ((f"`{n}`", f"{t}[{k}]" if k else t, w) for n, (t, k, w) in PARTICLE_UNIFORMS.items()))
    if which == "image":
        from sintesis.passes.image.user_glsl import BUILTINS, INPUTS, OFFSETS, SAMPLERS
        rows = [(f"`{n}`", "sampler2D", "the first input image" if i == 0 else "the second input image")
                for n, i in SAMPLERS.items()]
        rows += [(f"`{n}`", f"in {t}", "this pixel's centre in [0, 1]² (t = 0 the top row)" if t == "vec2"
                  else "this pixel of the first image (Listing 9.1)") for n, t in INPUTS.items()]
        rows += [(f"`{n}`", t, w) for n, (t, w) in BUILTINS.items()]
        rows += [(f"`{n}`", "vec2[k·k]", "the k×k neighbourhood's offsets in texture units, row by row (Listing 9.3)")
                 for n in OFFSETS]
        return _table(("name", "type", "what it holds"), rows)
    raise ValueError(f"names: unknown table {which!r}")


def m_book_listings(ctx):
    """The book's listings shipped under shaders/book/: file, what it is (its first comment line)."""
    folder = ROOT / "src/sintesis/shaders/book"
    rows = []
    for f in sorted(folder.glob("*.glsl"), key=lambda p: [int(x) if x.isdigit() else x
                                                          for x in re.split(r"(\d+)", p.name)]):
        head = []
        for line in f.read_text(encoding="utf-8").splitlines():
            if not line.strip().startswith("//"):
                break
            head.append(line.strip().lstrip("/ ").strip())
        text = " ".join(h for h in head if h)
        first = re.split(r"(?<=\.)\s", text, maxsplit=1)[0] if text else ""  # its first sentence
        rows.append((f"`{f.name}`", first))
    return _table(("file (src/sintesis/shaders/book/)", "what it is"), rows)


MACROS = {"source": m_source, "python": m_python, "gallery": m_gallery, "gallery_chapter": m_gallery_chapter,
          "book_items": m_book_items, "features": m_features, "cli_help": m_cli_help, "notebooks": m_notebooks,
          "names": m_names, "book_listings": m_book_listings}
MACRO_RE = re.compile(r"(?<!\\)\{\{\s*(\w+)\((.*?)\)\s*\}\}")  # \{{ … }} writes the braces themselves
SCENE_BLOCK_RE = re.compile(r"^```toml scene\n(.*?)^```", re.S | re.M)


def check_scene_block(text: str) -> str | None:
    """Why a scene-file snippet written on a page is not valid (None if it is): the loader's own message."""
    import tomllib
    from pydantic import ValidationError
    from sintesis.scene.loader import format_validation
    from sintesis.scene.schema import SceneFile
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        return f"not TOML: {exc}"
    raw.pop("base", None)  # merged by the loader before validation
    try:
        SceneFile.model_validate(raw)
    except ValidationError as exc:
        return format_validation(exc, "snippet")
    return None


def expand(markdown: str, src_uri: str) -> str:
    """Expand the macros of a page, and check its ```` ```toml scene ```` snippets against the schema."""
    ctx = {"rel": _rel_from(src_uri), "page": src_uri}

    def scene_block(m):
        problem = check_scene_block(m.group(1))
        if problem:
            log.warning(f"{src_uri}: a scene-file snippet is not valid: {problem}")
        return f"```toml\n{m.group(1)}```"
    markdown = SCENE_BLOCK_RE.sub(scene_block, markdown)

    def one(m):
        name, args = m.group(1), m.group(2)
        if name not in MACROS:
            log.warning(f"{src_uri}: unknown macro {name!r} (known: {', '.join(MACROS)})")
            return m.group(0)
        try:
            call = ast.parse(f"f({args})", mode="eval").body
            pos = [ast.literal_eval(a) for a in call.args]
            kw = {k.arg: ast.literal_eval(k.value) for k in call.keywords}
            return MACROS[name](ctx, *pos, **kw)
        except Exception as exc:
            log.warning(f"{src_uri}: {{{{ {name}({args}) }}}}: {exc}")
            return f"**(missing: {name}({args}))**"
    return MACRO_RE.sub(one, markdown).replace("\\{{", "{{")


# --------------------------------------------------------------------------- mkdocs events

def on_config(config):
    nav = config.get("nav") or []
    for i, section in enumerate(nav):
        if isinstance(section, dict) and section.get("Notebooks") == "notebooks.md":
            import nbformat
            pages = []
            for p in notebook_paths():
                title, _ = _notebook_title(nbformat.read(p, as_version=4), p)
                pages.append({title: f"notebooks/{p.stem}.md"})
            nav[i] = {"Notebooks": ["notebooks.md"] + pages}
    for section in nav:
        if isinstance(section, dict) and "Reference" in section:
            for i, item in enumerate(section["Reference"]):
                if isinstance(item, dict) and item.get("API reference") == "api/index.md":
                    section["Reference"][i] = {"API reference": ["api/index.md"] + [
                        {f"sintesis.{m}": f"api/{m}.md"} for m in api_modules()]}
    return config


def on_files(files: Files, config) -> Files:
    gallery_entries.cache_clear()
    book_rows.cache_clear()
    _collect_images()
    generated = {
        "gallery.md": gallery_page(),
        "book-map.md": book_map_page(),
        "reference/scene-file.md": gen_schema.generate(),
        "reference/cli.md": cli_page(),
        "api/index.md": api_index(),
        "changelog.md": (ROOT / "CHANGELOG.md").read_text(encoding="utf-8"),
    }
    for m in api_modules():
        generated[f"api/{m}.md"] = api_page(m)
    notebook_images: dict[str, bytes] = {}
    for p in notebook_paths():
        generated[f"notebooks/{p.stem}.md"], found = notebook_page(p)
        notebook_images.update(found)
    for uri, text in generated.items():
        if files.get_file_from_path(uri) is not None:
            log.warning(f"docs/{uri} is generated at build time: remove the file from docs/")
            files.remove(files.get_file_from_path(uri))
        files.append(File.generated(config, uri, content=text))
    for eid, path in _images.items():
        files.append(File.generated(config, f"gallery/{eid}.png", abs_src_path=str(path)))
    for uri, data in notebook_images.items():
        files.append(File.generated(config, uri, content=data))
    for name in undocumented():
        log.warning(f"public API without a docstring: {name}")
    for key in gen_schema.stale_descriptions():
        log.warning(f"docs/gen_schema.py: DESCRIPTIONS[{key!r}] names no key of the scene schema")
    chapters = {int(p.name[:2]) for p in (DOCS / "tutorial").glob("[0-9][0-9]-*.md")}
    for ch in CHAPTERS:
        if ch not in chapters:
            log.warning(f"docs/tutorial/: no page for chapter {ch}")
    return files


def on_page_markdown(markdown: str, page, config, files) -> str:
    return expand(markdown, page.file.src_uri)


# Docstrings are numpy style with Sphinx roles (":func:`rotate`", ":class:`~sintesis.scene.Scene`"), which
# Markdown renders literally: show the name as code (the short name for "~"), as Sphinx would.
_ROLE_RE = re.compile(r":(?:py:)?(?:func|class|mod|meth|attr|data|exc|obj|const):<code>(~?)([^<]+)</code>")


def on_page_content(html: str, page, config, files) -> str:
    return _ROLE_RE.sub(lambda m: f"<code>{m.group(2).rsplit('.', 1)[-1] if m.group(1) else m.group(2)}</code>", html)

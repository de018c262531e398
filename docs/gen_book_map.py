"""Generate ``docs/book_map.toml``: every listing, figure, table, exercise and section of the book, mapped to the code.

Run it again after adding a technique (``make book-map``); it reads

- the book's text (``../shared/book/*.txt`` or ``--book``): the items and their captions;
- ``SPEC.md`` (``--spec``): which SPEC IDs cite which items;
- the source tree: every ``.py``, ``.glsl`` and scene file that cites an item in a
  comment or docstring ("Listing 7.2", "figures 1.1, 2.2", "section 9.1.3");
- the gallery registry: the entries whose ``source`` or title cites an item;
- ``FEATURES.md``: the status of each SPEC ID.

The same reference scanner runs at every docs build (``docs/hooks.py``), so
files that cite an item after this was run still show on the pages.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BOOK_MAP = ROOT / "docs" / "book_map.toml"
KIND_ORDER = {"listing": 0, "figure": 1, "table": 2, "exercise": 3, "section": 4, "beyond": 5}
KIND_NAME = {"listing": "Listing", "figure": "Figure", "table": "Table", "exercise": "Exercise",
             "section": "Section", "beyond": "Beyond the book"}

# SPEC IDs whose text cites no listing, figure or exercise: the book section that teaches them.
SPEC_SECTIONS = {
    "C1.1": ["1.1", "1.2", "1.3", "1.3.2", "1.4"], "C1.2": ["1.3.1", "1.4"], "C1.4": ["1.6"], "C1.5": ["1.5"],
    "C2.1": ["2.2.2", "2.2.3"], "C2.2": ["2.2.1"], "C2.3": ["2.1"], "C2.4": ["2.1"], "C2.6": ["2.1"],
    "C3.1": ["1.3.3", "3.1", "3.1.1", "3.1.2", "3.1.3"], "C3.2": ["3.2"], "C3.3": ["3.3", "3.5"], "C3.4": ["3.4"],
    "C4.1": ["4.1", "4.2", "4.2.1", "4.2.2", "4.3"], "C4.2": ["4.4"], "C4.3": ["4.3"], "C4.4": ["4.5"],
    "C5.1": ["5.1", "5.1.1", "5.1.2", "5.1.3", "5.1.5"], "C5.2": ["5.1.4"], "C5.3": ["5.2"], "C5.4": ["5.3"],
    "C6.1": ["6.1", "6.2.1"], "C6.2": ["6.2", "6.2.2", "6.3"], "C6.3": ["6.4", "6.5"],
    "C7.1": ["7.1"], "C7.2": ["7.2"], "C7.3": ["7.3"],
    "C8.1": ["8.1"], "C8.2": ["8.2"], "C8.3": ["8.3"], "C8.4": ["8.4"], "C8.5": ["8.5"],
    "C9.1": ["9.1", "9.1.1", "9.1.2", "9.1.3", "9.1.4"], "C9.2": ["9.2"], "C9.3": ["9.3"], "C9.4": ["9.4"], "C9.5": ["9.5"],
    "C10.1": ["10.1"], "C10.2": ["10.2"], "C10.3": ["10.3"],
    "C11.1": ["11.1.1"], "C11.2": ["11.1.2"], "C11.3": ["11.2"], "C11.4": ["11.3"], "C11.5": ["11.4"],
    "C11.6": ["11.5", "11.6", "11.7", "11.8"], "C11.7": ["11.1"],
    "C12.1": ["12.1"], "C12.2": ["12.2"], "C12.3": ["12.3"],
}
# SPEC IDs that go beyond the book: a row of their own.
BEYOND = {
    "C1.6": ("beyond-notebooks", 1, "Notebooks: scenes, frames and images shown inline in Jupyter"),
    "C13.8": ("beyond-mesh-files", 2, "Mesh files bring their materials, textures and node hierarchy "
                                     "(OBJ+MTL, glTF/GLB)"),
    "C13.6": ("beyond-live-reload", 1, "Live reload: the viewer and render --watch reload on save, errors shown, "
                                       "the last good picture kept"),
}

# Exercises that are questions to think about, answered in the text of the chapter's tutorial page.
ANSWERED = {
    "exercise-1.1": "installing drivers and libraries: `make demo` installs everything, `sintesis info` shows the driver",
    "exercise-1.2": "reading the GLUT and OpenGL guides: the chapter's page maps each call to the code",
    "exercise-4.1": "the pipeline's stages in order: answered on the chapter's page",
    "exercise-9.3": "buffers and multisampling: answered on the chapter's page",
    "exercise-11.5": "continuity a camera path needs, C1 and G1: answered on the chapter's page",
    "exercise-11.6": "G1 between Hermite segments, transforming a Hermite curve: answered on the chapter's page",
    "exercise-11.7": "how many segments a B-spline point influences: answered on the chapter's page",
    "exercise-11.8": "G1 between Hermite patches: answered on the chapter's page",
}

# --------------------------------------------------------------------------- references in any text

_KINDS = r"listings?|figures?|figs?\.|exercises?|tables?|sections?|listados?|figuras?|tablas?|ejercicios?"
_NUM = r"\d+(?:\.\d+)+"
REF_RE = re.compile(
    rf"\b({_KINDS})\s+({_NUM}(?:\s*(?:\([^()\n]{{0,60}}\))?\s*(?:,|and|y|&|–|—|-|to)\s*{_NUM})*)", re.I)
_KIND_OF = {"listing": "listing", "listado": "listing", "figure": "figure", "fig.": "figure", "figura": "figure",
            "exercise": "exercise", "ejercicio": "exercise", "table": "table", "tabla": "table",
            "section": "section"}


def refs(text: str) -> set[str]:
    """The book items a text cites, as ids like ``"listing-7.2"`` (ranges ``2.1–2.4`` expanded)."""
    out: set[str] = set()
    for m in REF_RE.finditer(text):
        word = m.group(1).lower()
        kind = _KIND_OF.get(word) or _KIND_OF.get(word.rstrip("s")) or _KIND_OF[word[:-1]]
        body = re.sub(r"\([^()]*\)", " ", m.group(2))
        tokens = re.findall(rf"{_NUM}|[–—-]|\bto\b", body)
        prev = None
        i = 0
        while i < len(tokens):
            t = tokens[i]
            if t in "–—-to" and prev is not None and i + 1 < len(tokens):
                end = tokens[i + 1]
                a, b = prev.split("."), end.split(".")
                if a[:-1] == b[:-1] and int(b[-1]) >= int(a[-1]):
                    for k in range(int(a[-1]) + 1, int(b[-1]) + 1):
                        out.add(f"{kind}-{'.'.join(a[:-1] + [str(k)])}")
                else:
                    out.add(f"{kind}-{end}")
                prev = end
                i += 2
                continue
            if t not in "–—-to":
                out.add(f"{kind}-{t}")
                prev = t
            i += 1
    return out


def scan_sources(root: Path = ROOT) -> dict[str, dict[str, list[str]]]:
    """``{item id: {"module": [...], "shader": [...], "scene": [...]}}`` for every file that cites an item.

    Python modules under ``src/sintesis`` (the gallery and the CLI commands are
    left out: the gallery has its own column), GLSL files, and example scenes.
    """
    found: dict[str, dict[str, list[str]]] = {}
    src = root / "src" / "sintesis"
    groups = [("module", p) for p in sorted(src.rglob("*.py"))
              if "gallery" not in p.parts and "commands" not in p.parts]
    groups += [("shader", p) for p in sorted(src.rglob("*.glsl"))]
    groups += [("scene", p) for p in sorted((root / "examples" / "scenes").rglob("*.toml"))]
    for col, path in groups:
        rel = path.relative_to(root).as_posix()
        for ref in refs(path.read_text(encoding="utf-8", errors="replace")):
            found.setdefault(ref, {}).setdefault(col, []).append(rel)
    return found


def gallery_refs() -> dict[str, list[str]]:
    """``{item id: [gallery entry ids]}`` from each entry's ``source`` and title."""
    sys.path.insert(0, str(ROOT / "src"))
    from sintesis.gallery import entries
    out: dict[str, list[str]] = {}
    for e in entries():
        for ref in refs(f"{e.source}. {e.title}"):
            out.setdefault(ref, []).append(e.id)
    return out


def features_rows(path: Path = ROOT / "FEATURES.md") -> dict[str, list[str]]:
    """``{SPEC ID: [cells]}``: FEATURES.md's table (SPEC ID, what, module, test, gallery image, status)."""
    rows = {}
    if not path.is_file():
        return rows
    for line in path.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and re.fullmatch(r"C\d+\.\d+", cells[0]):
            rows[cells[0]] = cells
    return rows


def feature_files(cell: str, root: Path = ROOT) -> list[str]:
    """Existing files named in a FEATURES.md module cell (relative to ``src/sintesis`` unless rooted)."""
    out = []
    for token in re.findall(r"`([^`]+)`", cell):
        if "/" not in token and not re.search(r"\.(py|glsl|toml)$", token):
            continue  # a function name, not a file
        rel = token if token.startswith(("examples/", "src/", "tests/")) else f"src/sintesis/{token}"
        hits = sorted(root.glob(rel)) if any(c in rel for c in "*?[") else [root / rel]
        out += [h.relative_to(root).as_posix() + ("/" if h.is_dir() else "") for h in hits if h.exists()]
    return out


def features_status(path: Path = ROOT / "FEATURES.md") -> dict[str, str]:
    """``{SPEC ID: "done" | "partial" | "missing"}`` from FEATURES.md's table."""
    status = {}
    for sid, cells in features_rows(path).items():
        word = cells[-1].split()[0].lower() if cells[-1] else "missing"
        status[sid] = word if word in ("done", "partial", "missing") else "missing"
    return status


# --------------------------------------------------------------------------- the book's items

@dataclass
class Item:
    ref: str
    kind: str
    number: str
    chapter: int
    caption: str
    line: int
    spec: list[str] = field(default_factory=list)


def _caption(lines: list[str], i: int, head: str) -> str:
    text = lines[i].strip()[len(head):].strip(" :")
    if len(lines[i].strip()) >= 85 and i + 1 < len(lines) and lines[i + 1].strip():
        nxt = lines[i + 1].strip()
        text = text[:-1] + nxt if text.endswith("-") else f"{text} {nxt}"
    return re.sub(r"\s+", " ", text.replace("ı́", "í"))


def book_items(book: Path) -> list[Item]:
    """Every listing, figure, table, exercise and numbered section of the book, in the book's order."""
    lines = book.read_text(encoding="utf-8").splitlines()
    items: dict[str, Item] = {}
    cap = re.compile(r"^\s*(Listado|Figura|Tabla) (\d+)\.(\d+):")
    exe = re.compile(r"^\s*!\s*(\d+)\.(\d+)\s+(\S.*)")
    sec = re.compile(r"^\s*(\d+)\.(\d+)((?:\.\d+)?)\.\s+([A-ZÁÉÍÓÚ].{2,80})$")
    kinds = {"Listado": "listing", "Figura": "figure", "Tabla": "table"}
    body_started = False
    for i, line in enumerate(lines):
        if re.match(r"^\s*Cap.{1,3}tulo 1\s*$", line):
            body_started = True
        if not body_started:
            continue  # the front matter's lists of listings repeat the captions
        m = cap.match(line)
        if m:
            kind, ch, k = kinds[m.group(1)], int(m.group(2)), m.group(3)
            ref = f"{kind}-{ch}.{k}"
            if ref not in items:
                head = line.strip()[:line.strip().index(":") + 1]
                items[ref] = Item(ref, kind, f"{ch}.{k}", ch, _caption(lines, i, head), i + 1)
            continue
        m = exe.match(line)
        if m:
            ch, k = int(m.group(1)), m.group(2)
            ref = f"exercise-{ch}.{k}"
            text = m.group(3).strip()
            for nxt in lines[i + 1:i + 5]:  # the paragraph, up to its first sentence
                if not nxt.strip() or re.search(r"[.?:]\s", text + " "):
                    break
                text = text[:-1] + nxt.strip() if text.endswith("-") else f"{text} {nxt.strip()}"
            first = re.split(r"(?<=[.?:])\s", text)[0]
            first = first if len(first) <= 220 else first[:217].rsplit(" ", 1)[0] + " …"
            items.setdefault(ref, Item(ref, "exercise", f"{ch}.{k}", ch, first.replace("ı́", "í"), i + 1))
            continue
        m = sec.match(line)
        if m and not line.rstrip().endswith(","):
            number = f"{m.group(1)}.{m.group(2)}{m.group(3)}"
            ref = f"section-{number}"
            items.setdefault(ref, Item(ref, "section", number, int(m.group(1)),
                                       m.group(4).strip().replace("ı́", "í"), i + 1))
    for ref, (row, ch, caption) in BEYOND.items():
        items[row] = Item(row, "beyond", "", ch, caption, 0, [ref])
    return sorted(items.values(), key=_order)


def _order(it) -> tuple:
    kind, number, chapter = (it.kind, it.number, it.chapter) if isinstance(it, Item) else (
        it["kind"], it["number"], it["chapter"])
    return (chapter, KIND_ORDER[kind], [int(x) for x in number.split(".")] if number else [])


def spec_refs(spec: Path) -> dict[str, set[str]]:
    """``{SPEC ID: item ids}`` from SPEC.md (its own citations plus :data:`SPEC_SECTIONS`)."""
    out: dict[str, set[str]] = {}
    current = None
    for line in spec.read_text(encoding="utf-8").splitlines():
        m = re.match(r"^- (C\d+\.\d+)\b", line)
        if m:
            current = m.group(1)
            out[current] = set()
        elif not line.startswith("  "):
            current = None
        if current:
            out[current] |= refs(line)
    for sid, sections in SPEC_SECTIONS.items():
        out.setdefault(sid, set()).update(f"section-{s}" for s in sections)
    return out


def tutorial_page(chapter: int, root: Path = ROOT) -> str:
    """The tutorial page of a chapter, relative to ``docs/``."""
    pages = sorted((root / "docs" / "tutorial").glob(f"{chapter:02d}-*.md"))
    return pages[0].relative_to(root / "docs").as_posix() if pages else ""


def build(book: Path, spec: Path) -> list[dict]:
    """The rows of the book map."""
    items = book_items(book)
    by_ref = {it.ref: it for it in items}
    for sid, cited in spec_refs(spec).items():
        for ref in cited:
            if ref in by_ref and sid not in by_ref[ref].spec:
                by_ref[ref].spec.append(sid)
    sources = scan_sources()
    gallery = gallery_refs()
    sys.path.insert(0, str(ROOT / "src"))
    from sintesis.gallery import entries
    for e in entries():  # an entry's SPEC IDs belong to the items it reproduces
        for ref in refs(f"{e.source}. {e.title}"):
            if ref in by_ref:
                by_ref[ref].spec.extend(s for s in e.spec if s not in by_ref[ref].spec)
    status = features_status()
    feature_cells = features_rows()
    rows = []
    for it in items:
        found = {k: list(v) for k, v in sources.get(it.ref, {}).items()}
        fallback: dict[str, list[str]] = {}
        for sid in it.spec:  # FEATURES.md names the module of each SPEC ID: used where no file cites the item
            for f in feature_files(feature_cells.get(sid, ["", "", ""])[2]):
                col = "shader" if f.endswith(".glsl") else "scene" if f.endswith(".toml") else "module"
                if f not in fallback.setdefault(col, []):
                    fallback[col].append(f)
        for col, files in fallback.items():
            if not found.get(col):
                found[col] = files
        row = {"ref": it.ref, "kind": it.kind, "number": it.number, "chapter": it.chapter,
               "caption": it.caption, "book_line": it.line, "page": tutorial_page(it.chapter),
               "spec": sorted(it.spec, key=lambda s: [int(x) for x in s[1:].split(".")]),
               "module": found.get("module", []), "shader": found.get("shader", []),
               "scene": found.get("scene", []), "gallery": gallery.get(it.ref, [])}
        rows.append(row)
    for row in rows:
        if row["ref"] in ANSWERED:
            row["note"] = ANSWERED[row["ref"]]
    assign_status(rows, status)
    return rows


def assign_status(rows: list[dict], status: dict[str, str]) -> None:
    """Set each row's ``status``: *done* when FEATURES.md marks all its SPEC IDs done; *partial* when some
    are done or partial, or the item's SPEC IDs are under way (some item carrying them is cited by a file or
    the gallery); an item without SPEC IDs is *done* when cited; else *answered* (a question answered on its
    page) or *not implemented*."""
    def cited(r):
        return bool(r["module"] or r["shader"] or r["scene"] or r["gallery"])
    started = {sid for r in rows if cited(r) for sid in r["spec"]}
    for r in rows:
        states = [status.get(s, "missing") for s in r["spec"]]
        if r["spec"] and all(s == "done" for s in states):
            r["status"] = "done"
        elif r["spec"] and (any(s in ("done", "partial") for s in states) or set(r["spec"]) & started):
            r["status"] = "partial"
        elif not r["spec"] and cited(r):
            r["status"] = "done"
        else:
            r["status"] = "answered" if r.get("note") else "not implemented"


def dump(rows: list[dict]) -> str:
    """TOML text of the rows (only strings, integers and lists of strings)."""
    out = ["# Every listing, figure, table, exercise and section of the book, mapped to the code.",
           "# Generated by docs/gen_book_map.py (make book-map) from the book, SPEC.md, FEATURES.md,",
           "# the sources' own citations and the gallery. The docs build adds files that cite an",
           "# item after this was generated; tests/unit/test_docs_consistency.py checks it.", ""]
    for row in rows:
        out.append("[[item]]")
        for k, v in row.items():
            if isinstance(v, list):
                out.append(f"{k} = [{', '.join(json.dumps(x, ensure_ascii=False) for x in v)}]")
            elif isinstance(v, int):
                out.append(f"{k} = {v}")
            else:
                out.append(f"{k} = {json.dumps(v, ensure_ascii=False)}")
        out.append("")
    return "\n".join(out)


def load(path: Path = BOOK_MAP) -> list[dict]:
    """The committed book map's rows."""
    with open(path, "rb") as f:
        return tomllib.load(f)["item"]


def main(argv: list[str] | None = None) -> int:
    shared = ROOT.parent / "shared"
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--book", type=Path, default=next(iter(sorted((shared / "book").glob("*.txt"))), None))
    p.add_argument("--spec", type=Path, default=shared / "SPEC.md")
    p.add_argument("-o", "--output", type=Path, default=BOOK_MAP)
    args = p.parse_args(argv)
    if not args.book or not args.book.is_file() or not args.spec.is_file():
        print("gen_book_map: the book text and SPEC.md are needed (--book, --spec)", file=sys.stderr)
        return 2
    rows = build(args.book, args.spec)
    covered = {s for r in rows for s in r["spec"]}
    missing = sorted(set(spec_refs(args.spec)) - covered)
    if missing:
        print(f"gen_book_map: SPEC IDs with no row: {', '.join(missing)}", file=sys.stderr)
        return 1
    args.output.write_text(dump(rows), encoding="utf-8")
    counts = {k: sum(r["kind"] == k for r in rows) for k in KIND_ORDER}
    print(f"{args.output}: {len(rows)} rows ({', '.join(f'{v} {k}s' for k, v in counts.items())})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

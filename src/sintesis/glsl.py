"""GLSL source text: ``#include``, ``#define`` injection, the line map, declarations (no GL).

The preprocessor numbers every file it reads and emits ``#line L F`` so the
driver's messages (``0:12(3): error …`` on Mesa, ``0(12) : error …`` on NVIDIA)
can be mapped back to the original file and line (:func:`map_log`). It puts
``#version 330 core`` first (a file may omit it) and the defines right after.
Includes resolve beside the including file, then in sintesis's own shader
folder (``common/phong.glsl``, ``common/noise.glsl``, …), never outside the
folders it is given; a file over ``GLSL_BYTES`` or an include cycle is one
error line. :func:`declarations` reads a stage's uniforms and inputs from the
assembled text, so a scene's values for a reader's program are checked
against what the program declares before anything is compiled;
:func:`active_text` first drops the ``#ifdef``/``#if`` branches the
program's defines leave out, so only what the compiler sees is checked.

:mod:`sintesis.gl.shaders` compiles what this module assembles.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

from .errors import ShaderError
from .limits import limit

SHADER_DIR = Path(__file__).resolve().parent / "shaders"
VERSION = "#version 330 core"
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*(?://.*|/\*.*)?$')  # a comment may follow
_VERSION = re.compile(r"^\s*#\s*version\b")
MAX_INCLUDE_DEPTH = 16


@dataclass
class Source:
    """Assembled GLSL text and the files its ``#line`` numbers refer to."""

    text: str
    files: list[Path] = field(default_factory=list)

    def name(self, index: int) -> str:
        if 0 <= index < len(self.files):
            f = self.files[index]
            try:
                return str(f.relative_to(SHADER_DIR))
            except ValueError:
                return str(f)
        return f"<string {index}>"


def _resolve(name: str, including: Path | None, search: Iterable[Path]) -> Path:
    candidates = []
    if including is not None:
        candidates.append(including.parent / name)
    candidates += [Path(d) / name for d in search]
    for c in candidates:
        c = c.resolve()
        allowed = [Path(d).resolve() for d in search]
        if c.is_file() and any(c.is_relative_to(a) for a in allowed):
            return c
    where = f"{including}: " if including else ""
    raise ShaderError(f"{where}#include \"{name}\": no such shader file (searched {', '.join(str(s) for s in search)})")


def preprocess(path: Path, defines: Mapping[str, object] | None = None,
               search: Iterable[Path] = (SHADER_DIR,)) -> Source:
    """Assemble ``path`` with its includes; defines go right after ``#version``."""
    return _assemble(Path(path).resolve(), None, defines, search)


def preprocess_text(text: str, label: str, defines: Mapping[str, object] | None = None,
                    search: Iterable[Path] = (SHADER_DIR,)) -> Source:
    """Assemble GLSL given as a string (errors name it ``label``); its includes resolve in ``search``."""
    if len(text.encode("utf-8")) > limit("GLSL_BYTES"):
        raise ShaderError(f"{label}: GLSL source larger than {limit('GLSL_BYTES')} bytes (SINTESIS_MAX_GLSL_BYTES)")
    return _assemble(Path(label), text, defines, search)


def _assemble(path: Path, text: str | None, defines, search) -> Source:
    search = [Path(s) for s in search]
    src = Source("", [])
    out: list[str] = [VERSION]
    for k, v in (defines or {}).items():
        if not re.fullmatch(r"[A-Za-z_]\w*", str(k)):
            raise ShaderError(f"{path}: bad #define name {k!r}")
        out.append(f"#define {k} {'' if v is True else v}".rstrip())
    seen_stack: list[Path] = []

    def emit(p: Path, depth: int, given: str | None = None) -> None:
        if depth > MAX_INCLUDE_DEPTH or p in seen_stack:
            raise ShaderError(f"{p}: #include cycle or nesting deeper than {MAX_INCLUDE_DEPTH}")
        if p not in src.files:
            src.files.append(p)
        idx = src.files.index(p)
        seen_stack.append(p)
        if given is not None:
            lines = given.splitlines()
        else:
            try:
                if p.stat().st_size > limit("GLSL_BYTES"):
                    raise ShaderError(f"{p}: GLSL file larger than {limit('GLSL_BYTES')} bytes (SINTESIS_MAX_GLSL_BYTES)")
                lines = p.read_text(encoding="utf-8").splitlines()
            except (OSError, UnicodeDecodeError) as exc:
                raise ShaderError(f"{p}: cannot read shader file ({exc.__class__.__name__})") from None
        out.append(f"#line 1 {idx}")
        for n, line in enumerate(lines, start=1):
            if _VERSION.match(line):
                out.append("")  # the version comes first, once, from us
                continue
            m = _INCLUDE.match(line)
            if m:
                emit(_resolve(m.group(1), None if given is not None else p, search), depth + 1)
                out.append(f"#line {n + 1} {idx}")
                continue
            out.append(line)
        seen_stack.pop()

    emit(path, 0, text)
    src.text = "\n".join(out) + "\n"
    return src


_MESSAGE = [re.compile(r"(?P<file>\d+):(?P<line>\d+)\((?P<col>\d+)\)"),   # Mesa
            re.compile(r"(?P<file>\d+)\((?P<line>\d+)\)"),                 # NVIDIA
            re.compile(r"ERROR: (?P<file>\d+):(?P<line>\d+)")]              # AMD / others


def map_log(log: str, src: Source, sep: str = " | ") -> str:
    """Rewrite driver messages so they name the original file and line; ``sep`` joins them."""
    lines = []
    for raw in log.strip().splitlines():
        for pat in _MESSAGE:
            m = pat.search(raw)
            if m:
                raw = raw[:m.start()] + f"{src.name(int(m.group('file')))}:{m.group('line')}" + raw[m.end():]
                break
        lines.append(raw.strip())
    return sep.join(l for l in lines if l)


_DIRECTIVE = re.compile(r"^\s*#\s*(\w+)\s*(.*?)\s*$")
_DEFINED = re.compile(r"\bdefined\s*(?:\(\s*(\w+)\s*\)|(\w+))")


def _condition(expr: str, defines: Mapping[str, str]) -> bool | None:
    """An ``#if``/``#elif`` condition: True/False, or None when it is more than this reader follows."""
    import ast
    text = _DEFINED.sub(lambda m: "1" if (m.group(1) or m.group(2)) in defines else "0", expr)

    def ident(m):
        v = defines.get(m.group(0), "0")  # the C preprocessor reads an unknown name as 0
        return v.strip() if re.fullmatch(r"\d+", v.strip()) else "x"  # not an integer macro: give up
    text = re.sub(r"\b[A-Za-z_]\w*\b", ident, text)
    text = text.replace("&&", " and ").replace("||", " or ")
    text = re.sub(r"!(?!=)", " not ", text)
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        return None
    allowed = (ast.Expression, ast.BoolOp, ast.UnaryOp, ast.BinOp, ast.Compare, ast.Constant, ast.And, ast.Or,
               ast.Not, ast.USub, ast.UAdd, ast.Add, ast.Sub, ast.Mult, ast.Mod, ast.FloorDiv, ast.Eq, ast.NotEq,
               ast.Lt, ast.LtE, ast.Gt, ast.GtE)
    if not all(isinstance(n, allowed) and (not isinstance(n, ast.Constant) or type(n.value) is int)
               for n in ast.walk(tree)):
        return None
    try:
        return bool(eval(compile(tree, "<#if>", "eval"), {"__builtins__": {}}, {}))
    except ArithmeticError:
        return None


def active_text(text: str) -> str:
    """``text`` with the lines that ``#ifdef``/``#ifndef``/``#if``/``#elif``/``#else`` leave out blanked.

    The defines are those the text itself makes (``#define``, ``#undef``; the preprocessor puts the
    program's defines right after ``#version``). A condition this reader cannot evaluate keeps every
    branch of its group, so :func:`declarations` of the result never misses a declaration the
    compiler sees.
    """
    defines: dict[str, str] = {}
    # one entry per open group: [enclosing group active, a branch taken, this branch active, undecidable]
    stack: list[list] = []
    out = []
    for line in text.splitlines():
        on = not stack or stack[-1][2]
        m = _DIRECTIVE.match(line)
        word, rest = (m.group(1), re.sub(r"//.*|/\*.*?\*/", " ", m.group(2)).strip()) if m else ("", "")
        if word in ("ifdef", "ifndef", "if"):
            if word == "if":
                c = _condition(rest, defines)
            else:
                c = (rest.split()[0] in defines if rest.split() else None)
                c = c if word == "ifdef" or c is None else not c
            stack.append([on, bool(c), on and c is not False, c is None])
            out.append("")
            continue
        if word in ("elif", "else", "endif") and stack:
            g = stack[-1]
            if word == "endif":
                stack.pop()
            elif g[3]:
                g[2] = g[0]  # an undecidable group: every branch counts
            else:
                c = True if word == "else" else _condition(rest, defines)
                if c is None:
                    g[3], g[2] = True, g[0]
                else:
                    g[2] = g[0] and not g[1] and c
                    g[1] = g[1] or c
            out.append("")
            continue
        if not on:
            out.append("")
            continue
        if word == "define" and rest:
            d = re.match(r"([A-Za-z_]\w*)(\()?\s*(.*)", rest)
            if d:
                defines[d.group(1)] = "x" if d.group(2) else d.group(3)  # a function-like macro: no value
        elif word == "undef" and rest:
            defines.pop(rest.split()[0], None)
        out.append(line)
    return "\n".join(out) + "\n"


_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_DECL = re.compile(r"(?:^|(?<=[;}]))\s*(?:layout\s*\([^)]*\)\s*)?(?:(?:flat|smooth|noperspective|highp|mediump|lowp)\s+)*"
                   r"(uniform|in|out)\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+([^;{}]+);", re.M)
_CONST = re.compile(r"\bconst\s+(?:(?:highp|mediump|lowp)\s+)?u?int\s+(\w+)\s*=\s*(\d+)[uU]?\s*;")
_DEFINE_NUMBER = re.compile(r"^\s*#\s*define\s+(\w+)\s+(\d+)[uU]?\s*$", re.M)


@dataclass(frozen=True)
class Variable:
    """A declared variable: its GLSL type, array length (0: not an array; −1: sized by a name this
    reader cannot resolve) and whether the declaration gives it a value (``uniform float k = 2.0``)."""

    type: str
    length: int = 0
    initialized: bool = False


def _split_top(text: str) -> list[str]:
    """``a = vec2(1, 2), b`` → ``["a = vec2(1, 2)", "b"]``: commas outside brackets."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def variables(text: str, kind: str = "uniform") -> dict[str, Variable]:
    """The ``uniform`` (or ``in``/``out``) variables ``text`` declares, by name.

    Comments are ignored; ``uniform vec4 Ka, Kd, Ks;`` declares three; an array may be sized by a
    number, a ``const int`` or a ``#define`` of the text (Listing 9.3's ``const int tallaFiltro =
    9``). Blocks (``uniform Lights { … }``) are not variables and are left out.
    """
    text = _COMMENTS.sub(" ", text)
    consts = {m.group(1): int(m.group(2)) for m in _DEFINE_NUMBER.finditer(text)}
    consts.update({m.group(1): int(m.group(2)) for m in _CONST.finditer(text)})
    out: dict[str, Variable] = {}
    for m in _DECL.finditer(text):
        if m.group(1) != kind:
            continue
        for part in _split_top(m.group(3)):
            name, eq, _ = part.partition("=")
            a = re.fullmatch(r"(\w+)\s*(?:\[\s*(\w*)\s*\])?", name.strip())
            if not a:
                continue
            size = a.group(2)
            length = int(size) if size and size.isdigit() else consts.get(size, -1) if size else 0
            out[a.group(1)] = Variable(m.group(2), length, bool(eq))
    return out


def declarations(text: str, kind: str = "uniform") -> dict[str, tuple[str, int]]:
    """``{name: (type, array length or 0)}``: :func:`variables` without the initializers."""
    return {name: (v.type, v.length) for name, v in variables(text, kind).items()}

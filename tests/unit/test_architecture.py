"""The import rules of docs/architecture.md, checked on the source: layers import downwards only, no
import circles, and only ``sintesis.gl`` touches moderngl or raw GL.

Every import counts, module level or inside a function (a lazy import is still a dependency),
except those under ``if TYPE_CHECKING:``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src" / "sintesis"

# Lower numbers are lower layers; a module may import its own layer and those below it.
FOUNDATION, DATA, GL, RENDERING, TOP = range(5)
LAYER_NAMES = {FOUNDATION: "foundation", DATA: "data", GL: "gl", RENDERING: "rendering", TOP: "top"}
LAYERS = {  # module name prefix → layer; the longest prefix wins
    "sintesis": TOP,  # the package itself: lazy public re-exports
    "sintesis.errors": FOUNDATION, "sintesis.limits": FOUNDATION, "sintesis._atomic": FOUNDATION,
    "sintesis.images": FOUNDATION,
    "sintesis.transforms": DATA, "sintesis.scene": DATA, "sintesis.geometry": DATA, "sintesis.curves": DATA,
    "sintesis.textures": DATA, "sintesis.animation": DATA, "sintesis.glsl": DATA,
    "sintesis.watch": DATA,  # live reload: which files a scene reads, polled (no GL)
    "sintesis.gl": GL,
    "sintesis.render": RENDERING, "sintesis.passes": RENDERING, "sintesis.imaging": RENDERING,
    "sintesis.cli": TOP, "sintesis.commands": TOP, "sintesis.app": TOP, "sintesis.notebook": TOP,
    "sintesis.gallery": TOP,
    # chapter 12's frame loop renders: it sits on top, beside the commands that use it
    "sintesis.animation.frames": TOP, "sintesis.animation.video": TOP, "sintesis.animation.distributed": TOP,
}


def layer_of(module: str) -> int:
    parts = module.split(".")
    for n in range(len(parts), 0, -1):
        key = ".".join(parts[:n])
        if key in LAYERS:
            return LAYERS[key]
    raise KeyError(module)


def module_name(path: Path) -> str:
    rel = path.relative_to(SRC.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def all_modules() -> dict[str, Path]:
    return {module_name(p): p for p in SRC.rglob("*.py")}


def _is_type_checking(node: ast.If) -> bool:
    t = node.test
    return (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING") or \
        (isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING")


def imports_of(name: str, path: Path, modules: dict) -> list[tuple[str, int]]:
    """(imported module, line) for every import in the file, resolved to modules of this package or not."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out: list[tuple[str, int]] = []

    def visit(node):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                for sub in child.orelse:
                    visit(sub)
                continue
            if isinstance(child, ast.Import):
                out.extend((a.name, child.lineno) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = package.split(".")
                    base = base[:len(base) - (child.level - 1)]
                    target = ".".join(base + ([child.module] if child.module else []))
                else:
                    target = child.module or ""
                for a in child.names:  # ``from pkg import sub`` imports the submodule when there is one
                    sub = f"{target}.{a.name}"
                    out.append((sub if sub in modules else target, child.lineno))
            visit(child)

    visit(tree)
    return out


@pytest.fixture(scope="module")
def graph() -> dict[str, list[tuple[str, int]]]:
    modules = all_modules()
    return {name: imports_of(name, path, modules) for name, path in modules.items()}


def test_every_module_has_a_layer():
    missing = [m for m in all_modules() if not any(m == k or m.startswith(k + ".") for k in LAYERS)]
    assert not missing


def test_layers_import_downwards_only(graph):
    upward = []
    for mod, imports in graph.items():
        for target, line in imports:
            if target.startswith("sintesis") and layer_of(target) > layer_of(mod):
                upward.append(f"{mod}:{line} ({LAYER_NAMES[layer_of(mod)]}) imports {target} "
                              f"({LAYER_NAMES[layer_of(target)]})")
    assert not upward, "\n".join(upward)


def test_only_the_gl_layer_imports_moderngl_or_raw_gl(graph):
    leaks = [f"{mod}:{line} imports {target}" for mod, imports in graph.items() for target, line in imports
             if (target.split(".")[0] in ("moderngl", "glcontext", "OpenGL") or target == "sintesis.gl._glcalls")
             and not mod.startswith("sintesis.gl")]
    assert not leaks, "\n".join(leaks)


def test_no_import_circles(graph):
    # Tarjan's strongly connected components over the package's own modules.
    edges = {m: sorted({t for t, _ in imps if t in graph and t != m}) for m, imps in graph.items()}
    index, low, stack, on, circles = {}, {}, [], set(), []
    counter = [0]

    def connect(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                circles.append(sorted(comp))

    import sys
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10000))
    for v in edges:
        if v not in index:
            connect(v)
    assert not circles, "\n".join(" ↔ ".join(c) for c in circles)


def test_the_checker_sees_a_violation(tmp_path):
    # The rules above are only as good as the parser: a lazy upward import inside a function is found.
    f = tmp_path / "mod.py"
    f.write_text("def f():\n    from ..render.renderer import Renderer\n    import moderngl\n")
    got = imports_of("sintesis.scene.mod", f, {"sintesis.render.renderer": None})
    assert ("sintesis.render.renderer", 2) in got and ("moderngl", 3) in got
    assert layer_of("sintesis.render.renderer") > layer_of("sintesis.scene.mod")

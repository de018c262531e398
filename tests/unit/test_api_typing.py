"""The public functions and methods are typed (PEP 561: the package ships ``py.typed``)."""

from __future__ import annotations

import importlib
import inspect
from pathlib import Path

import sintesis

MODULES = ["scene", "render", "notebook", "transforms", "geometry", "textures", "animation", "images", "errors"]


def _public_objects():
    objs = [(f"sintesis.{n}", getattr(sintesis, n)) for n in sintesis._EXPORTS]
    for m in MODULES:
        mod = importlib.import_module(f"sintesis.{m}")
        objs += [(f"sintesis.{m}.{n}", getattr(mod, n)) for n in getattr(mod, "__all__", [])]
    return objs


def _untyped(qual: str, f) -> list[str]:
    try:
        sig = inspect.signature(f)
    except (TypeError, ValueError):
        return []
    out = [f"{qual}({n})" for n, p in sig.parameters.items()
           if n not in ("self", "cls") and p.annotation is inspect.Parameter.empty
           and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    if sig.return_annotation is inspect.Signature.empty and f.__name__ != "__init__":
        out.append(f"{qual} -> ?")
    return out


def test_public_functions_and_methods_have_annotations():
    missing, seen = [], set()
    for qual, obj in _public_objects():
        if id(obj) in seen:
            continue
        seen.add(id(obj))
        if inspect.isfunction(obj):
            missing += _untyped(qual, obj)
        elif inspect.isclass(obj):
            for k, v in vars(obj).items():
                if inspect.isfunction(v) and (not k.startswith("_") or k == "__init__"):
                    missing += _untyped(f"{qual}.{k}", v)
    assert not missing, ", ".join(missing)


def test_the_package_is_marked_typed():
    root = Path(sintesis.__file__).parent
    assert (root / "py.typed").is_file()
    text = (root.parent.parent / "pyproject.toml").read_text(encoding="utf-8")
    assert '"py.typed"' in text

"""Pop-up menus (section 10.2, Listing 10.1): entries, submenus, attached to a mouse button.

As in GLUT, a menu has a callback that receives the value of the entry chosen
(``glutCreateMenu(callback)``, ``glutAddMenuEntry(label, value)``,
``glutAddSubMenu(label, submenu)``, ``glutAttachMenu(button)``); an entry may
instead carry its own ``action``. The window draws menus with imgui; the
model here is plain data, so a test can choose ``"Parallel", "Top"`` without one.

Scene files add their own entries with a top-level ``menu`` list::

    menu = [
      { label = "Load up",   set = { "crane.hoist" = 1.0 } },      # set parameters
      { label = "Turn +45°", add = { "crane.turn" = 45.0 } },      # add to parameters
      { label = "Top view",  view = "top" },                       # perspective | front | top | side
      { separator = true },
      { label = "Trolley", items = [                               # a submenu
          { label = "In",  set = { "crane.trolley" = 2.0 } },
          { label = "Out", set = { "crane.trolley" = 9.0 } } ] },
    ]

An entry has a ``label`` and exactly one of ``set``/``add`` (both may be
given together), ``view`` or ``items``; or is ``{ separator = true }``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Mapping

from ..errors import SceneError

# Listing 10.1's values (the book's menu callback switches on them).
PERSPECTIVE, FRONT, TOP, SIDE, EXIT = 1, 2, 3, 4, 0
VIEWS = ("perspective", "front", "top", "side")
MAX_DEPTH = 8


@dataclass
class MenuEntry:
    """One entry of a pop-up menu: a label, the value reported, an action, or a submenu (or a separator)."""

    label: str
    value: Any = None
    action: Callable[[], object] | None = None
    submenu: "Menu | None" = None
    separator: bool = False


class Menu:
    """A pop-up menu: entries in the order added (glutAddMenuEntry), submenus (glutAddSubMenu)."""

    def __init__(self, callback: Callable[[Any], object] | None = None, title: str = ""):
        self.callback = callback
        self.title = title
        self.entries: list[MenuEntry] = []

    def add_entry(self, label: str, value: Any = None, action: Callable[[], object] | None = None) -> MenuEntry:
        """Append an entry (``glutAddMenuEntry``): a label, the value reported, an optional action."""
        e = MenuEntry(str(label), value, action)
        self.entries.append(e)
        return e

    def add_submenu(self, label: str, menu: "Menu") -> MenuEntry:
        """Append a submenu under ``label`` (``glutAddSubMenu``)."""
        if menu is self:
            raise SceneError(f"menu {label!r} cannot contain itself")
        e = MenuEntry(str(label), submenu=menu)
        self.entries.append(e)
        return e

    def add_separator(self) -> MenuEntry:
        """Append a separator line."""
        e = MenuEntry("", separator=True)
        self.entries.append(e)
        return e

    @property
    def labels(self) -> list[str]:
        """The labels of the entries (separators left out)."""
        return [e.label for e in self.entries if not e.separator]

    def find(self, *labels: str) -> tuple["Menu", MenuEntry]:
        """The entry reached by following ``labels`` through submenus, and the menu that holds it."""
        if not labels:
            raise SceneError("menu: no entry named")
        menu: Menu = self
        for depth, label in enumerate(labels):
            entry = next((e for e in menu.entries if not e.separator and e.label == label), None)
            if entry is None:
                where = " ▸ ".join(labels[:depth]) or "the menu"
                raise SceneError(f"menu: {where} has no entry {label!r} (entries: {', '.join(menu.labels) or 'none'})")
            if depth == len(labels) - 1:
                return menu, entry
            if entry.submenu is None:
                raise SceneError(f"menu: {label!r} is not a submenu")
            menu = entry.submenu
        raise AssertionError("unreachable")

    def activate(self, entry: MenuEntry) -> object:
        """Run what choosing ``entry`` does: its own action, else this menu's callback with its value."""
        if entry.separator or entry.submenu is not None:
            return None
        if entry.action is not None:
            return entry.action()
        if self.callback is not None:
            return self.callback(entry.value)
        return None

    def choose(self, *labels: str) -> object:
        """Choose the entry at this label path, as a click would; returns its value."""
        menu, entry = self.find(*labels)
        if entry.submenu is not None:
            raise SceneError(f"menu: {' ▸ '.join(labels)} is a submenu, not an entry")
        return menu.activate(entry)

    def walk(self, prefix: tuple[str, ...] = ()) -> Iterable[tuple[tuple[str, ...], MenuEntry]]:
        """Every entry, submenus included, as (label path, entry)."""
        for e in self.entries:
            if e.separator:
                continue
            yield prefix + (e.label,), e
            if e.submenu is not None:
                yield from e.submenu.walk(prefix + (e.label,))


def listing_10_1(callback: Callable[[Any], object]) -> Menu:
    """The book's menu: Perspective; Parallel ▸ Front / Top / Side (Alzado, Planta, Perfil); Exit."""
    sub = Menu(callback, "Parallel")
    sub.add_entry("Front", FRONT)
    sub.add_entry("Top", TOP)
    sub.add_entry("Side", SIDE)
    menu = Menu(callback)
    menu.add_entry("Perspective", PERSPECTIVE)
    menu.add_submenu("Parallel", sub)
    menu.add_entry("Exit", EXIT)
    return menu


# --- scene-file menus -------------------------------------------------------
@dataclass(frozen=True)
class SceneAction:
    """What a scene menu entry does: set and/or add parameter values, or switch the view."""

    set: Mapping[str, float] = field(default_factory=dict)
    add: Mapping[str, float] = field(default_factory=dict)
    view: str | None = None


def _flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    out = {}
    for k, v in table.items():
        if isinstance(v, Mapping):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def _values(raw: Any, where: str, params: Iterable[str]) -> dict[str, float]:
    if not isinstance(raw, Mapping) or not raw:
        raise SceneError(f"{where}: expected a table of parameter = number")
    known = set(params)
    out = {}
    for name, v in _flatten(raw).items():
        if name not in known:
            raise SceneError(f"{where}: unknown parameter {name!r} (parameters: {', '.join(sorted(known)) or 'none'})")
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise SceneError(f"{where}.{name}: expected a number, got {v!r}")
        out[name] = float(v)
    return out


def scene_menu(entries: list[Any], callback: Callable[[Any], object], params: Iterable[str] = (),
               source: object = "<scene>", menu: Menu | None = None, _where: str = "menu",
               _depth: int = 0) -> Menu:
    """Build (or extend ``menu`` with) a scene file's ``menu`` list; entries' values are :class:`SceneAction`."""
    params = list(params)
    menu = menu if menu is not None else Menu(callback)
    if _depth > MAX_DEPTH:
        raise SceneError(f"{source}: {_where}: submenus nested deeper than {MAX_DEPTH}")
    if not isinstance(entries, list):
        raise SceneError(f"{source}: {_where}: expected a list of entries")
    for i, raw in enumerate(entries):
        where = f"{_where}[{i}]"
        if not isinstance(raw, Mapping):
            raise SceneError(f"{source}: {where}: expected a table such as {{ label = \"…\", set = {{ … }} }}")
        extra = set(raw) - {"label", "set", "add", "view", "items", "separator"}
        if extra:
            raise SceneError(f"{source}: {where}: unknown key {sorted(extra)[0]!r} "
                             f"(expected label, set, add, view, items or separator)")
        if raw.get("separator"):
            if set(raw) - {"separator"}:
                raise SceneError(f"{source}: {where}: a separator takes no other keys")
            menu.add_separator()
            continue
        label = raw.get("label")
        if not isinstance(label, str) or not label.strip():
            raise SceneError(f"{source}: {where}.label: expected a non-empty string")
        kinds = [k for k in ("items", "view") if k in raw] + (["set/add"] if "set" in raw or "add" in raw else [])
        if len(kinds) != 1:
            raise SceneError(f"{source}: {where}: expected exactly one of set/add, view or items, "
                             f"got {', '.join(kinds) or 'none'}")
        try:
            if "items" in raw:
                sub = scene_menu(raw["items"], callback, params, source, Menu(callback, label), f"{where}.items",
                                 _depth + 1)
                menu.add_submenu(label, sub)
            elif "view" in raw:
                if raw["view"] not in VIEWS:
                    raise SceneError(f"{where}.view: expected one of {', '.join(VIEWS)}, got {raw['view']!r}")
                menu.add_entry(label, SceneAction(view=raw["view"]))
            else:
                s = _values(raw["set"], f"{where}.set", params) if "set" in raw else {}
                a = _values(raw["add"], f"{where}.add", params) if "add" in raw else {}
                menu.add_entry(label, SceneAction(set=s, add=a))
        except SceneError as exc:
            msg = str(exc)
            raise SceneError(msg if msg.startswith(f"{source}:") else f"{source}: {msg}") from None
    return menu

"""One counter that every change to a scene graph advances, so per-frame work can be reused.

A static scene (no expression in a transform or a visibility, no animated
material) gives the same draw items every frame; :meth:`Scene.collect` and the
renderer's batching (``render/batching.py``) keep what they computed and reuse
it while :func:`current` has not moved. Assigning a field of a
:class:`~sintesis.scene.node.Node`, a :class:`~sintesis.scene.material.Material`
or a :class:`~sintesis.scene.scene.Scene`, creating one, or changing a
``Scene.nodes``, ``Node.children``, ``Material.textures`` or
``Material.features`` container in place advances it (``Scene.files``, which no
frame reads, does not).

Not seen, as with :meth:`Node.local_matrix`'s cache: writing into a numpy
array in place, or editing the operation list of a transform in place.
Assign a new value instead.
"""

from __future__ import annotations

import dataclasses
from typing import Any

_counter = [0]
_DEFAULTS: dict[type, tuple] = {}  # Tracked._create: each dataclass's fields and defaults


def current() -> int:
    """The scene graph's revision: equal values mean nothing a frame reads has changed."""
    return _counter[0]


def advance() -> None:
    _counter[0] += 1


# What Scene keeps between frames under a revision number: meaningless in another process
# (another counter), so never pickled or copied. (Renderers keep their own caches themselves.)
_CACHES = ("_collect_cache",)


class Tracked:
    """Dataclass mixin: assigning any public field advances the revision."""

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        for k in _CACHES:
            state.pop(k, None)
        return state

    @classmethod
    def _create(cls, **values: Any):
        """What ``cls(**values)`` makes, the other fields at their defaults, with one revision step instead
        of one per field: for classes without ``__post_init__`` (the loader makes a node per object).
        ``values`` holds field names only."""
        spec = _DEFAULTS.get(cls)
        if spec is None:
            fields = dataclasses.fields(cls)
            # every field in order (so the instance's dict is ordered as cls(...) orders it), the
            # factories' fields and the containers apart
            template = {f.name: f.default for f in fields}
            factories = [(f.name, f.default_factory) for f in fields if f.default_factory is not dataclasses.MISSING]
            spec = _DEFAULTS[cls] = (template, factories, [f.name for f in fields if f.name in _CONTAINERS])
        template, factories, containers = spec
        obj = object.__new__(cls)
        d = obj.__dict__
        d.update(template)
        for name, factory in factories:
            if name not in values:
                d[name] = factory()
        d.update(values)  # the fields given (the loader's own calls: field names only)
        for name in containers:
            value = d[name]
            if isinstance(value, list) and not isinstance(value, TrackedList):
                d[name] = TrackedList(value)
            elif isinstance(value, dict) and not isinstance(value, TrackedDict):
                d[name] = TrackedDict(value)
        _counter[0] += 1
        return obj

    def __setattr__(self, name: str, value: Any) -> None:
        if name[0] != "_" and name not in _UNTRACKED:
            _counter[0] += 1
            if isinstance(value, list) and not isinstance(value, TrackedList) and name in _CONTAINERS:
                value = TrackedList(value)
            elif isinstance(value, dict) and not isinstance(value, TrackedDict) and name in _CONTAINERS:
                value = TrackedDict(value)
        object.__setattr__(self, name, value)


_CONTAINERS = frozenset({"nodes", "children", "textures", "features"})
# Fields no frame reads: ``Scene.files`` lists the files a scene file read (for a watcher), so setting it
# after the load's check of every expression does not throw away the flattening that check made.
_UNTRACKED = frozenset({"files"})


def _advancing(method):
    def wrapper(self, *args, **kwargs):
        _counter[0] += 1
        return method(self, *args, **kwargs)
    wrapper.__name__ = method.__name__
    wrapper.__doc__ = method.__doc__
    return wrapper


class TrackedList(list):
    """A list whose in-place changes advance the revision."""

    __slots__ = ()
    for _name in ("append", "extend", "insert", "remove", "pop", "clear", "sort", "reverse",
                  "__setitem__", "__delitem__", "__iadd__", "__imul__"):
        locals()[_name] = _advancing(getattr(list, _name))
    del _name


class TrackedDict(dict):
    """A dict whose in-place changes advance the revision."""

    __slots__ = ()
    for _name in ("__setitem__", "__delitem__", "pop", "popitem", "clear", "update", "setdefault", "__ior__"):
        locals()[_name] = _advancing(getattr(dict, _name))
    del _name

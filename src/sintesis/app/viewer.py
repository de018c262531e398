"""The scene viewer: an :class:`~sintesis.app.app.App` that shows a scene and lets the user move around it.

Controls (F1 shows them in the window):

- left drag: orbit about the target; left click: select the object under
  the cursor (section 10.3); middle drag: pan; wheel, ``+``/``-``, page up /
  page down: zoom;
- arrows: orbit in 5° steps; Home: back to the scene's camera; End: fit the
  whole scene; Insert: parallel ⇄ perspective keeping the camera (Exercise 4.3);
- right button: the pop-up menu of Listing 10.1 (Perspective; Parallel ▸
  Front / Top / Side; Exit) followed by the scene's own ``menu`` entries;
- the keys a scene binds to its parameters (``keys = ["q", "e"]``:
  decrease, increase by ``step``); Space: pause / run the scene's time;
- F1: help; F2: the teaching overlays of the scene's ``[debug]`` section on / off
  (drawn by the renderer, as in headless images); F12: save a screenshot; Esc: quit.

A scene with several ``views`` is shown through its main camera (one
interactive view). Everything here is headless: the window feeds events in
and draws with :meth:`Viewer.render`; tests inject the same events.

Live reload: given a ``loader`` (how the scene was loaded: the same file,
overrides and ``allow_outside``), the viewer polls the scene's files
(:class:`sintesis.watch.Watcher`, from a timer) and on a save loads the scene
again, draws it once with a fresh renderer to find compile errors, and only
then swaps it in, keeping the camera the user moved and the parameter values
set with keys or the menu. A scene that fails to
load or to draw leaves the last good one on screen; its error lines are
shown (:meth:`Viewer.error_lines`, the window's overlay) and reported, until
a later save loads and draws.
"""

from __future__ import annotations

import collections
import os
import re
import sys
import time as _time
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..errors import SceneError
from ..scene.camera import Camera
from ..scene.scene import Scene
from ..scene.sections.debug import DEBUG
from . import events as ev
from .app import App
from .camera_control import CameraControl
from .menus import EXIT, FRONT, PERSPECTIVE, SIDE, TOP, Menu, SceneAction, listing_10_1, scene_menu
from .timers import Clock

WATCH_MS = 250.0  # how often the scene's files are polled (a save shows within about half a second)

CLICK_SLOP = 3  # pixels a press may move and still be a click (a selection), not a drag
FRAME_MS = 1000.0 / 60.0
RESERVED = {ev.ESCAPE: "quit", "F1": "help", "F2": "overlays", "F12": "screenshot"}
OVERLAYS = DEBUG.key  # the scene-file section the F2 key hides and shows
_VIEW_OF_VALUE = {FRONT: "front", TOP: "top", SIDE: "side"}


class FpsCounter:
    """Frames per second over the last second of frames drawn."""

    def __init__(self, clock: Clock, window: float = 1.0):
        self.clock, self.window = clock, window
        self.times: collections.deque[float] = collections.deque()
        self.frame_ms = 0.0

    def frame(self, render_seconds: float | None = None) -> None:
        now = self.clock()
        self.times.append(now)
        while self.times and now - self.times[0] > self.window:
            self.times.popleft()
        if render_seconds is not None:
            self.frame_ms = render_seconds * 1000.0

    @property
    def fps(self) -> float:
        if len(self.times) < 2:
            return 0.0
        span = self.times[-1] - self.times[0]
        return (len(self.times) - 1) / span if span > 0 else 0.0


def uses_time(scene: Scene) -> bool:
    """Whether any expression of the scene reads ``time`` (then the viewer animates it)."""
    pat = re.compile(r"\btime\b")

    def look(v: Any) -> bool:
        if isinstance(v, str):
            return bool(pat.search(v))
        if isinstance(v, dict):
            return any(look(x) for x in v.values())
        if isinstance(v, (list, tuple)):
            return any(look(x) for x in v)
        return False

    for _, node in scene.walk():
        if look(node.transform if not isinstance(node.transform, np.ndarray) else None) or look(node.visible) \
                or look(node.features) or look(node.material.features):
            return True
    return look(scene.extras)


def key_bindings(scene: Scene) -> dict[str, tuple[str, float]]:
    """Key → (parameter, signed step) from the scene's ``keys = [decrease, increase]``."""
    out: dict[str, tuple[str, float]] = {}
    src = scene.source or "<scene>"
    for name, p in scene.params.items():
        if not p.keys:
            continue
        for key, sign in zip(p.keys, (-1.0, 1.0)):
            if len(key) != 1 and key not in ev.SPECIAL_KEYS:
                raise SceneError(f"{src}: params.{name}.keys: {key!r} is neither one character nor a special key "
                                 f"({', '.join(ev.SPECIAL_KEYS)})")
            if key in RESERVED:
                raise SceneError(f"{src}: params.{name}.keys: {ev.describe_char(key)!r} is the viewer's "
                                 f"{RESERVED[key]} key")
            if key in out:
                raise SceneError(f"{src}: params.{name}.keys: {key!r} is already bound to {out[key][0]}")
            out[key] = (name, sign * p.step)
    return out


class Viewer(App):
    """A scene in a (possibly absent) window, with the controls listed in the module docstring."""

    def __init__(self, scene: Scene, width: int | None = None, height: int | None = None,
                 clock: Clock | None = None, out: Callable[[str], None] | None = None,
                 screenshot: str | Path = "sintesis-view.png", loader: Callable[[], Scene] | None = None,
                 err: Callable[[str], None] | None = None):
        w, h = width or scene.size[0], height or scene.size[1]
        name = Path(scene.source).name if scene.source else "scene"
        super().__init__(w, h, title=f"sintesis — {name}", clock=clock)
        self.scene = scene
        self.name = name
        # Scene time: runs from the start while animating, frozen while paused.
        self._time = 0.0
        self._time_origin = self.clock()
        self.animating = False
        self._anim_timer = None
        self.out = out or (lambda s: print(s, flush=True, file=sys.stdout))
        self.err = err or (lambda s: print(f"error: {s}", flush=True, file=sys.stderr))
        self.renderer = None
        self.picker = None
        self.selection = None  # a sintesis.render.picking.Pick, or None
        self.show_help = False
        self.show_overlays = True  # the scene's [debug] overlays (F2)
        self.screenshot_path = Path(screenshot)
        self.screenshot_requested = False
        self.fps = FpsCounter(self.clock)
        self.bindings = key_bindings(scene)
        camera = scene.camera
        if scene.fit:
            camera = camera.fit(*self.bounds(), aspect=self.aspect)
        self.control = CameraControl(camera)
        self.menu = listing_10_1(self._menu_value)
        if scene.menu:
            self.menu.add_separator()
            scene_menu(scene.menu, self._menu_value, scene.params, scene.source or "<scene>", menu=self.menu)
        self.attach_menu(ev.RIGHT_BUTTON, self.menu)
        self._drag: dict | None = None
        for kind, fn in (("keyboard", self._keyboard), ("special", self._special), ("mouse", self._mouse),
                         ("motion", self._motion), ("wheel", self._wheel), ("reshape", self._reshape)):
            self.callbacks.add(kind, fn)
        if uses_time(scene):
            self.set_animating(True)
        # Live reload (module docstring): what is watched, the error shown, whether the scene draws.
        self.loader = loader
        self.errors: list[str] = []
        self.reloads = 0
        self._touched: set[str] = set()  # parameters the user set (keys, menu): a reload keeps their values
        self._broken = False  # the current scene failed to draw: show the error, not a half-drawn frame
        self.watcher = None
        if loader is not None:
            from ..watch import Watcher, watched_files
            self.watcher = Watcher(watched_files(scene.files))
            self._watch_timer = self.timer(WATCH_MS, self._watch, 0)

    # --- state --------------------------------------------------------------
    @property
    def camera(self) -> Camera:
        """The camera as the user has moved it."""
        return self.control.camera

    @property
    def time(self) -> float:
        """The scene time drawn now, in seconds."""
        return self.clock() - self._time_origin if self.animating else self._time

    def bounds(self):
        """The scene's bounding box at the viewer's time."""
        return self.scene.bounds(items=self.scene.collect(time=self.time))

    def projection_matrix(self) -> np.ndarray:
        """The projection of the current camera at the window's aspect."""
        return self.camera.projection_matrix(self.aspect)

    def view_matrix(self) -> np.ndarray:
        """The view matrix of the current camera (eq 4.1)."""
        return self.camera.view_matrix()

    def set_animating(self, on: bool) -> None:
        """Start or pause the scene's clock."""
        if on == self.animating:
            return
        if on:
            self._time_origin = self.clock() - self._time
            self.animating = True
            self._anim_timer = self.timer(FRAME_MS, self._animate, 0)
        else:
            self._time = self.time
            self.animating = False
            if self._anim_timer is not None:
                self._anim_timer.cancel()
                self._anim_timer = None
        self.post_redisplay()

    def _animate(self, value: int) -> None:
        # Section 12.2: the callback re-arms itself to run again one frame later.
        if not self.animating:
            return
        self.post_redisplay()
        self._anim_timer = self.timer(FRAME_MS, self._animate, value + 1)

    def set_param(self, name: str, value: float) -> float:
        """Set a scene parameter (clamped to its range) and redraw; returns the value set."""
        v = self.scene.set_param(name, value)
        self._touched.add(name)
        self._broken = False  # the new value may draw
        self.post_redisplay()
        return v

    # --- live reload -----------------------------------------------------------
    def _watch(self, value: int) -> None:
        """The watch timer: poll the files, reload on a settled change, re-arm."""
        try:
            if self.watcher.poll():
                self.reload()
        finally:
            self._watch_timer = self.timer(WATCH_MS, self._watch, value + 1)

    def reload(self) -> bool:
        """Load the scene again and swap it in; True when the new scene is shown.

        The camera the user moved stays (one not moved follows the file's), and so do the values of
        parameters the user set with keys or the menu; Home goes to the file's camera.

        On failure (the file does not load, its keys or menu are wrong, a program does not compile
        or link) the current scene stays, :attr:`errors` holds the message lines and each is
        reported with ``err``; the files stay watched, so the next save tries again.
        """
        if self.loader is None:
            return False
        from ..watch import watched_files
        t0 = _time.perf_counter()
        self.watcher.mark()  # an edit made while this loads and draws is a change afterwards
        try:
            scene = self.loader()
        except Exception as exc:  # whatever the file holds, the window goes on
            # What the broken file would read is unknown: watch what was read before, and the folder,
            # so that adding a missing file (not only editing a known one) reloads too.
            folder = [Path(self.scene.source).resolve().parent] if self.scene.source else []
            self._reload_failed(exc, [*self.watcher.paths, *folder])
            return False
        files = watched_files(scene.files)
        self.watcher.watch([*self.watcher.paths, *files])  # the new files from now, the old ones too until it draws
        try:
            for name in self._touched & set(scene.params) & set(self.scene.params):  # the user's values stay
                scene.set_param(name, self.scene.params[name].value)
            bindings = key_bindings(scene)
            menu = listing_10_1(self._menu_value)
            if scene.menu:
                menu.add_separator()
                scene_menu(scene.menu, self._menu_value, scene.params, scene.source or "<scene>", menu=menu)
            home = scene.camera
            if scene.fit:
                home = home.fit(*scene.bounds(items=scene.collect(time=self.time)), aspect=self.aspect)
            moved = self.control.camera is not self.control.home
            control = self.control if moved else CameraControl(home)
            renderer = self._trial_draw(scene, control.camera)
        except Exception as exc:
            self._reload_failed(exc)
            return False
        # It loads and draws: swap it in.
        if renderer is not None:
            old = self.renderer
            self.attach_renderer(renderer)
            old.release()
        control.home = home  # Home goes to the edited file's camera; the camera the user moved stays
        self.control = control
        self.scene = scene
        self.bindings = bindings
        self.menu = menu
        self.close_menu()
        self.attach_menu(ev.RIGHT_BUTTON, menu)
        if self.selection is not None:
            self.selection = None  # its item belongs to the old scene
        self.set_animating(uses_time(scene))
        self.errors = []
        self._broken = False
        self.reloads += 1
        self.watcher.watch(files)
        self.post_redisplay()
        self.out(f"reloaded {self.name} in {(_time.perf_counter() - t0) * 1000.0:.0f} ms")
        return True

    def _trial_draw(self, scene: Scene, camera: Camera):
        """Draw ``scene`` once with a fresh renderer like the current one (None without one); it raises
        what drawing raises (a compile error shows only now), leaving the current renderer untouched."""
        old = self.renderer
        if old is None:
            return None
        from ..render import Renderer
        r = Renderer(*self.size, samples=old.target.requested_samples, ctx=old.ctx)
        try:
            r.draw(scene, time=self.time, camera=camera)
            r.target.resolve()
        except BaseException:
            r.release()
            raise
        return r

    def _reload_failed(self, exc: BaseException, paths=None) -> None:
        if paths is not None:
            self.watcher.watch(paths)
        self._show_error(exc)
        self.post_redisplay()

    def _show_error(self, exc: BaseException) -> None:
        from ..watch import error_lines
        self.errors = error_lines(exc)
        for line in self.errors:
            self.err(line)

    def error_lines(self) -> list[str]:
        """The overlay's error box: what failed and why, one line per error (empty: none).

        Paths under the current folder are shown relative to it (the box is small; ``err`` gets them whole).
        """
        if not self.errors:
            return []
        head = "cannot draw the scene:" if self._broken else "reload failed; showing the last good scene:"
        here = str(Path.cwd()).rstrip("/\\") + os.sep
        return [head, *(line.replace(here, "") for line in self.errors)]

    # --- built-in handlers ---------------------------------------------------
    def _keyboard(self, char: str, x: int, y: int) -> bool | None:
        if char in self.bindings:
            name, step = self.bindings[char]
            self.set_param(name, self.scene.params[name].value + step)
            return True
        if char == ev.ESCAPE:
            self.quit()
        elif char in "+=":
            self.control.zoom(1)
        elif char == "-":
            self.control.zoom(-1)
        elif char == " ":
            self.set_animating(not self.animating)
        else:
            return None
        self.post_redisplay()
        return True

    def _special(self, key: str, x: int, y: int) -> bool | None:
        if key in self.bindings:
            name, step = self.bindings[key]
            self.set_param(name, self.scene.params[name].value + step)
            return True
        c = self.control
        if key == "F1":
            self.show_help = not self.show_help
        elif key == "F2":
            self.show_overlays = not self.show_overlays
        elif key == "F12":
            self.screenshot_requested = True
        elif key in ("left", "right", "up", "down"):
            c.orbit_keys(key)
        elif key == "page_up":
            c.zoom(1)
        elif key == "page_down":
            c.zoom(-1)
        elif key == "home":
            c.reset()
        elif key == "end":
            c.fit(*self.bounds(), aspect=self.aspect)
        elif key == "insert":
            c.toggle_projection()
        else:
            return None
        self.post_redisplay()
        return True

    def _mouse(self, button: str, state: str, x: int, y: int) -> None:
        if state == ev.DOWN and button in (ev.LEFT_BUTTON, ev.MIDDLE_BUTTON):
            self._drag = {"button": button, "start": (x, y), "last": (x, y), "moved": False}
            return
        if state == ev.UP and self._drag is not None and self._drag["button"] == button:
            drag, self._drag = self._drag, None
            if button == ev.LEFT_BUTTON and not drag["moved"]:
                self.select_at(x, y)

    def _motion(self, x: int, y: int) -> None:
        d = self._drag
        if d is None:
            return
        sx, sy = d["start"]
        if not d["moved"] and max(abs(x - sx), abs(y - sy)) <= CLICK_SLOP:
            return
        lx, ly = d["last"] if d["moved"] else d["start"]
        d["moved"] = True
        d["last"] = (x, y)
        if d["button"] == ev.LEFT_BUTTON:
            self.control.orbit_pixels(x - lx, y - ly)
        else:
            self.control.pan(x - lx, y - ly, self.size[1])
        self.post_redisplay()

    def _wheel(self, delta: float, x: int, y: int) -> None:
        self.control.zoom(delta)
        self.post_redisplay()

    def _reshape(self, w: int, h: int) -> None:
        self.control.reshape(*self.bounds(), aspect=self.aspect)

    def activate(self, menu: Menu, entry) -> object:
        """Run a menu entry (and note its label on the viewer's output)."""
        self.out(f"menu: {entry.label}")
        return super().activate(menu, entry)

    def _menu_value(self, value: Any) -> None:
        c = self.control
        if isinstance(value, SceneAction):
            for k, v in value.set.items():
                self.scene.set_param(k, v)
            for k, v in value.add.items():
                self.scene.set_param(k, self.scene.params[k].value + v)
            self._touched.update(value.set, value.add)
            self._broken = False
            if value.view:
                c.view(value.view, *self.bounds(), aspect=self.aspect)
        elif value == PERSPECTIVE:  # Listing 10.1's callback: a switch on the entry's value
            c.view("perspective", *self.bounds(), aspect=self.aspect)
        elif value in _VIEW_OF_VALUE:
            c.view(_VIEW_OF_VALUE[value], *self.bounds(), aspect=self.aspect)
        elif value == EXIT:
            self.quit()
        self.post_redisplay()

    # --- picking and drawing (need a renderer) -------------------------------
    def attach_renderer(self, renderer) -> None:
        """Use ``renderer`` for drawing and picking."""
        from ..render.picking import picker_for
        self.renderer = renderer
        self.picker = picker_for(renderer)

    def select_at(self, x: int, y: int):
        """Pick the object under window pixel (x, y) and make it the selection (None: clear it)."""
        if self.picker is None:
            return self.selection
        if self.renderer.size != self.size:
            self.renderer.resize(*self.size)
        w, h = self.size
        if not (0 <= x < w and 0 <= y < h):
            return self.selection
        if self._broken:
            return self.selection
        try:
            hit = self.picker.pick(self.scene, x, y, time=self.time, camera=self.camera)
        except Exception as exc:  # a scene that cannot be drawn cannot be picked either
            self._show_error(exc)
            return self.selection
        changed = (hit is None) != (self.selection is None) or (hit is not None and hit.id != self.selection.id)
        self.selection = hit
        if changed:
            self.out(f"selected: {hit.name if hit else 'none'}")
        self.post_redisplay()
        return hit

    @property
    def window_title(self) -> str:
        """The window's title, with the selected object's name."""
        sel = f" — selected: {self.selection.name}" if self.selection else ""
        return f"{self.title}{sel}"

    def render(self):
        """Draw the scene and the selection highlight into the renderer's target; return the frames.

        A scene that fails to draw (say a program that does not compile, in the scene the viewer
        was opened with) is reported once and shows its background until a reload or a new
        parameter value draws.
        """
        from ..render.picking import draw_selection
        r = self.renderer
        if r.size != self.size:
            r.resize(*self.size)
        frames = []
        if not self._broken:
            # F2 off: the frame is drawn without the [debug] section (its technique runs only when present).
            hidden = {} if self.show_overlays or OVERLAYS not in self.scene.extras else \
                {OVERLAYS: self.scene.extras.pop(OVERLAYS)}
            try:
                frames = r.draw(self.scene, time=self.time, camera=self.camera)
                if self.selection is not None and frames:
                    item = next((it for it in frames[0].items if it.id == self.selection.id), None)
                    if item is not None:
                        draw_selection(r, frames[0], item)
            except Exception as exc:  # the window goes on and says why
                self._broken = True
                self._show_error(exc)
                frames = []
            finally:
                self.scene.extras.update(hidden)
        if self._broken:
            r.target.clear(tuple(self.scene.background) + (1.0,))
        r.target.resolve()
        return frames

    # --- text for the overlay --------------------------------------------------
    def status_lines(self) -> list[str]:
        """The overlay's text: frames per second, the view, the time, the selection."""
        lines = [f"{self.fps.fps:.0f} fps ({self.fps.frame_ms:.1f} ms)  {self.control.mode}"]
        if self.animating or self._time:
            lines.append(f"time {self.time:.2f} s{'' if self.animating else ' (paused)'}")
        if self.selection is not None:
            s = self.selection
            lines.append(f"selected: {s.name}")
            lines.append(f"  triangle {s.primitive} at ({s.world[0]:.2f}, {s.world[1]:.2f}, {s.world[2]:.2f})")
        return lines

    def param_line(self) -> str:
        """The scene's parameters with their keys, in one line (the overlay's bottom)."""
        keys = {name: [] for name in self.scene.params}
        for key, (name, _) in self.bindings.items():
            keys[name].append(ev.describe_char(key))
        return "   ".join(f"{name.rsplit('.', 1)[-1]} {p.value:g}" + (f" [{'/'.join(keys[name])}]" if keys[name] else "")
                           for name, p in self.scene.params.items())

    def help_lines(self) -> list[tuple[str, str]]:
        """The help overlay's rows: (input, what it does)."""
        rows = [("left drag", "orbit"), ("left click", "select"), ("middle drag", "pan"),
                ("wheel, + / -, PgUp / PgDn", "zoom"), ("arrows", "orbit in steps"),
                ("Home", "scene camera"), ("End", "fit the whole scene"), ("Insert", "parallel / perspective"),
                ("right button", "menu"), ("Space", "pause / run time"), ("F1", "this help"),
                ("F2", "overlays ([debug]) on / off"), ("F12", f"save {self.screenshot_path}"), ("Esc", "quit")]
        by_param: dict[str, list[str]] = {}
        for key, (name, _) in self.bindings.items():
            by_param.setdefault(name, []).append(ev.describe_char(key))
        for name, keys in by_param.items():
            label = self.scene.params[name].label or name
            rows.append((" / ".join(keys), f"{label} - / +"))  # ASCII: the overlay font has no U+2212
        return rows

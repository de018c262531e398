"""The application object: GLUT's event model in Python (chapter 10), without a window.

An :class:`App` holds callbacks, timers, menus attached to buttons, the
window size and a redisplay flag. A window (:mod:`sintesis.app.window`)
turns real input into ``dispatch_*`` calls and draws when
:attr:`App.needs_redisplay` is set; a test makes the same calls itself::

    app = App(400, 300, clock=ManualClock())

    @app.on_keyboard
    def key(char, x, y):
        if char == "q":
            app.quit()

    app.timer(100, tick, 0)           # glutTimerFunc(100, tick, 0)
    app.dispatch_key("q", 10, 20)
    app.tick()                        # fire the timers that are due

Coordinates are window pixels with the origin at the top left, as GLUT's.
"""

from __future__ import annotations

import time as _time
from typing import Any, Callable

from ..errors import ParameterError
from . import events as ev
from .menus import Menu, MenuEntry
from .timers import Clock, Timer, TimerQueue


class App:
    """Callbacks, timers and menus of one window; headless and testable."""

    def __init__(self, width: int = 800, height: int = 600, title: str = "sintesis", clock: Clock | None = None):
        self.size = (1, 1)
        self._set_size(width, height)
        self.title = title
        self.clock: Clock = clock or _time.monotonic
        self.timers = TimerQueue(self.clock)
        self.callbacks = ev.Callbacks()
        self.menus: dict[str, Menu] = {}
        self.open_menu: tuple[Menu, int, int] | None = None  # (menu, x, y) while a pop-up is showing
        self.menu_button: str | None = None  # the button that opened it
        self.needs_redisplay = True
        self.should_close = False
        self.buttons: set[str] = set()
        self.cursor = (0, 0)
        self.frames_drawn = 0
        self.ctx = None  # the window's moderngl context, set when a window runs the app

    def _set_size(self, width, height) -> None:
        try:
            w, h = int(width), int(height)
        except (TypeError, ValueError):
            raise ParameterError(f"window size must be two integers, got {width!r}x{height!r}") from None
        self.size = (max(1, w), max(1, h))  # a minimised window reports 0: keep a valid aspect

    @property
    def aspect(self) -> float:
        """The window's width / height."""
        return self.size[0] / self.size[1]

    # --- registration (decorators; each returns the function) ---------------
    def on_keyboard(self, fn):
        """glutKeyboardFunc: ``fn(char, x, y)``."""
        return self.callbacks.add("keyboard", fn)

    def on_special(self, fn):
        """glutSpecialFunc: ``fn(key, x, y)`` with key in :data:`~sintesis.app.events.SPECIAL_KEYS`."""
        return self.callbacks.add("special", fn)

    def on_mouse(self, fn):
        """glutMouseFunc: ``fn(button, state, x, y)``."""
        return self.callbacks.add("mouse", fn)

    def on_motion(self, fn):
        """glutMotionFunc: ``fn(x, y)`` while a button is held."""
        return self.callbacks.add("motion", fn)

    def on_passive_motion(self, fn):
        """glutPassiveMotionFunc: ``fn(x, y)`` with no button held."""
        return self.callbacks.add("passive_motion", fn)

    def on_wheel(self, fn):
        """``fn(delta, x, y)``: wheel clicks, positive away from the user."""
        return self.callbacks.add("wheel", fn)

    def on_reshape(self, fn):
        """glutReshapeFunc: ``fn(width, height)``."""
        return self.callbacks.add("reshape", fn)

    def on_display(self, fn):
        """glutDisplayFunc: ``fn()`` when the window is redrawn."""
        return self.callbacks.add("display", fn)

    def on_close(self, fn):
        """Register ``fn`` to run when the window closes (usable as a decorator)."""
        return self.callbacks.add("close", fn)

    # --- GLUT's requests -------------------------------------------------------
    def timer(self, ms: float, fn: Callable[[Any], object], value: Any = 0) -> Timer:
        """glutTimerFunc: call ``fn(value)`` once after ``ms`` milliseconds; re-arm from ``fn`` to repeat."""
        return self.timers.add(ms, fn, value)

    def post_redisplay(self) -> None:
        """glutPostRedisplay: draw again as soon as possible."""
        self.needs_redisplay = True

    def attach_menu(self, button: str, menu: Menu) -> Menu:
        """glutAttachMenu: pressing ``button`` opens ``menu`` instead of reaching the mouse callbacks."""
        self.menus[ev.check_button(button)] = menu
        return menu

    def detach_menu(self, button: str) -> None:
        """Remove the pop-up menu attached to a mouse button (``glutDetachMenu``)."""
        self.menus.pop(ev.check_button(button), None)

    def quit(self) -> None:
        """Close the window: the close callbacks run and the main loop ends."""
        self.should_close = True
        self.callbacks.call("close")

    # --- dispatch (from a window, or from tests) -------------------------------
    def dispatch_key(self, char: str, x: int = 0, y: int = 0) -> bool:
        """Deliver a key press to the keyboard callback (``glutKeyboardFunc``); returns whether one ran."""
        self.cursor = (int(x), int(y))
        return self.callbacks.call("keyboard", ev.check_char(char), int(x), int(y))

    def dispatch_special(self, key: str, x: int = 0, y: int = 0) -> bool:
        """Deliver a special key (arrows, F1…, ``glutSpecialFunc``)."""
        self.cursor = (int(x), int(y))
        return self.callbacks.call("special", ev.check_special(key), int(x), int(y))

    def dispatch_mouse(self, button: str, state: str, x: int, y: int) -> bool:
        """Deliver a mouse button event (``glutMouseFunc``): opens an attached menu, else calls the callback."""
        ev.check_button(button)
        ev.check_state(state)
        self.cursor = (int(x), int(y))
        if state == ev.DOWN:
            if button in self.menus:
                self.open_menu = (self.menus[button], int(x), int(y))
                self.menu_button = button
                self.post_redisplay()
                return True
            self.buttons.add(button)
        else:
            if button in self.menus and button not in self.buttons:
                return True  # the release of the press that opened the menu
            self.buttons.discard(button)
        return self.callbacks.call("mouse", button, state, int(x), int(y))

    def dispatch_motion(self, x: int, y: int) -> bool:
        """Deliver mouse motion: the motion callback with a button held, else the passive one."""
        self.cursor = (int(x), int(y))
        kind = "motion" if self.buttons else "passive_motion"
        return self.callbacks.call(kind, int(x), int(y))

    def dispatch_wheel(self, delta: float, x: int = 0, y: int = 0) -> bool:
        """Deliver a mouse-wheel turn of ``delta`` clicks."""
        self.cursor = (int(x), int(y))
        return self.callbacks.call("wheel", float(delta), int(x), int(y))

    def dispatch_reshape(self, width: int, height: int) -> bool:
        """Deliver a window resize (``glutReshapeFunc``) and ask for a redraw."""
        self._set_size(width, height)
        self.post_redisplay()
        return self.callbacks.call("reshape", *self.size)

    def choose(self, *labels: str, button: str = ev.RIGHT_BUTTON) -> object:
        """Choose a menu entry by its labels, e.g. ``choose("Parallel", "Top")`` (what a click in the pop-up does)."""
        menu = self.open_menu[0] if self.open_menu else self.menus.get(button)
        if menu is None:
            raise ParameterError(f"no menu is attached to the {button} button")
        self.open_menu = None
        self.post_redisplay()
        return menu.choose(*labels)

    def activate(self, menu: Menu, entry: MenuEntry) -> object:
        """Run a menu entry the window's pop-up reported as chosen."""
        self.open_menu = None
        self.post_redisplay()
        return menu.activate(entry)

    def close_menu(self) -> None:
        """Close the open pop-up menu, if any."""
        self.open_menu = None
        self.post_redisplay()

    def tick(self, now: float | None = None) -> int:
        """Fire the timers that are due; return how many fired."""
        return self.timers.run_due(now)

    def seconds_to_next_timer(self) -> float | None:
        """Seconds until the next timer is due (0 if overdue), or None with no timer."""
        due = self.timers.next_due()
        return None if due is None else max(0.0, due - self.clock())

    def display(self) -> None:
        """Run the display callbacks and clear the redisplay flag (the window calls this before drawing)."""
        self.needs_redisplay = False
        self.callbacks.call("display")
        self.frames_drawn += 1

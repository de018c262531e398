"""Interaction (chapter 10) and timers (section 12.2): events, menus, picking in a window.

- :class:`App` — GLUT's callbacks in Python (keyboard, special keys, mouse,
  motion, wheel, reshape, display), ``timer(ms, fn, value)``,
  ``post_redisplay()``, menus attached to buttons; headless, driven by
  ``dispatch_*`` calls and an injectable clock.
- :class:`Viewer` — an App showing a scene: orbit, zoom, pan, Listing 10.1's
  menu plus the scene's, parameter keys, selection by picking.
- :class:`Menu`, :func:`listing_10_1`, :func:`scene_menu` — pop-up menus.
- :class:`TimerQueue`, :class:`ManualClock` — timers and a test clock.
- :mod:`.camera_control` — orbit / zoom / pan / parallel views, plain maths.
- :func:`run` (in :mod:`.window`) — open a GLFW window for an App.
"""

from .app import App
from .camera_control import CameraControl, orbit, pan, parallel_view, zoom
from .events import BUTTONS, DOWN, SPECIAL_KEYS, UP
from .menus import Menu, MenuEntry, SceneAction, listing_10_1, scene_menu
from .timers import ManualClock, TimerQueue
from .viewer import Viewer


def run(app: App, samples: int = 0, max_seconds: float | None = None) -> int:
    """Open a GLFW window for ``app`` and run its event loop (glutMainLoop)."""
    from .window import run as _run
    return _run(app, samples=samples, max_seconds=max_seconds)


__all__ = ["App", "Viewer", "Menu", "MenuEntry", "SceneAction", "listing_10_1", "scene_menu", "TimerQueue",
           "ManualClock", "CameraControl", "orbit", "pan", "zoom", "parallel_view", "BUTTONS", "SPECIAL_KEYS",
           "DOWN", "UP", "run"]

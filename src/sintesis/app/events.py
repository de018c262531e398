"""Event names and callback registries (section 10.1): GLUT's callbacks, in Python style.

GLUT gives one callback per kind of event; here each kind holds a list,
called in the order registered, so a viewer's own controls and a user's
handlers can coexist. A handler that returns ``True`` consumes the event:
the handlers registered after it are not called.

Names are plain strings so a test can write ``app.dispatch_special("F1", 0, 0)``:

- mouse buttons: ``"left"``, ``"middle"``, ``"right"``; states ``"down"``, ``"up"``
  (GLUT_LEFT_BUTTON …, GLUT_DOWN / GLUT_UP);
- special keys (glutSpecialFunc): ``"F1"`` … ``"F12"``, ``"left"``, ``"right"``,
  ``"up"``, ``"down"``, ``"page_up"``, ``"page_down"``, ``"home"``, ``"end"``,
  ``"insert"``;
- keyboard characters (glutKeyboardFunc) are one-character strings, with
  GLUT's control characters: Esc ``"\\x1b"``, Enter ``"\\r"``, Tab ``"\\t"``,
  Backspace ``"\\b"``, Delete ``"\\x7f"``.
"""

from __future__ import annotations

from typing import Callable

from ..errors import ParameterError

LEFT_BUTTON, MIDDLE_BUTTON, RIGHT_BUTTON = "left", "middle", "right"
BUTTONS = (LEFT_BUTTON, MIDDLE_BUTTON, RIGHT_BUTTON)
DOWN, UP = "down", "up"
STATES = (DOWN, UP)

FUNCTION_KEYS = tuple(f"F{i}" for i in range(1, 13))
KEY_LEFT, KEY_RIGHT, KEY_UP, KEY_DOWN = "left", "right", "up", "down"
KEY_PAGE_UP, KEY_PAGE_DOWN, KEY_HOME, KEY_END, KEY_INSERT = "page_up", "page_down", "home", "end", "insert"
SPECIAL_KEYS = FUNCTION_KEYS + (KEY_LEFT, KEY_RIGHT, KEY_UP, KEY_DOWN, KEY_PAGE_UP, KEY_PAGE_DOWN,
                                KEY_HOME, KEY_END, KEY_INSERT)
ESCAPE, ENTER, TAB, BACKSPACE, DELETE = "\x1b", "\r", "\t", "\b", "\x7f"

# Event kinds and the arguments their handlers receive.
KINDS = {
    "keyboard": "(char, x, y)",
    "special": "(key, x, y)",
    "mouse": "(button, state, x, y)",
    "motion": "(x, y)  — the cursor moved with a button held",
    "passive_motion": "(x, y)  — the cursor moved with no button held",
    "wheel": "(delta, x, y)  — wheel clicks, positive away from the user",
    "reshape": "(width, height)",
    "display": "()",
    "close": "()",
}

Handler = Callable[..., object]


def check_button(button: str) -> str:
    if button not in BUTTONS:
        raise ParameterError(f"mouse button {button!r}: expected one of {', '.join(BUTTONS)}")
    return button


def check_state(state: str) -> str:
    if state not in STATES:
        raise ParameterError(f"mouse button state {state!r}: expected 'down' or 'up'")
    return state


def check_special(key: str) -> str:
    if key not in SPECIAL_KEYS:
        raise ParameterError(f"special key {key!r}: expected one of {', '.join(SPECIAL_KEYS)}")
    return key


def check_char(char: str) -> str:
    if not isinstance(char, str) or len(char) != 1:
        raise ParameterError(f"keyboard event: expected one character, got {char!r}")
    return char


def describe_char(char: str) -> str:
    """A key as a user reads it in the help: ``q``, ``Esc``, ``Space``."""
    return {ESCAPE: "Esc", ENTER: "Enter", TAB: "Tab", BACKSPACE: "Backspace", DELETE: "Delete",
            " ": "Space"}.get(char, char)


class Callbacks:
    """Handlers for each kind of event, called in registration order until one returns ``True``."""

    def __init__(self):
        self._handlers: dict[str, list[Handler]] = {k: [] for k in KINDS}

    def add(self, kind: str, fn: Handler, first: bool = False) -> Handler:
        if kind not in self._handlers:
            raise ParameterError(f"unknown event kind {kind!r}: expected one of {', '.join(KINDS)}")
        if not callable(fn):
            raise ParameterError(f"{kind} handler must be callable, got {fn!r}")
        if first:
            self._handlers[kind].insert(0, fn)
        else:
            self._handlers[kind].append(fn)
        return fn

    def remove(self, kind: str, fn: Handler) -> None:
        if fn in self._handlers.get(kind, []):
            self._handlers[kind].remove(fn)

    def call(self, kind: str, *args) -> bool:
        """Call the handlers of ``kind``; True when one consumed the event."""
        for fn in list(self._handlers[kind]):
            if fn(*args) is True:
                return True
        return False

    def count(self, kind: str) -> int:
        return len(self._handlers[kind])

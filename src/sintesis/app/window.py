"""The window (C1.1, C1.2): GLFW for the window and input, imgui for menus and overlays.

The window's OpenGL 3.3 core context is wrapped and made the context
sintesis renders with (:func:`sintesis.gl.window_context.create_window_context`), so
the viewer draws with the same :class:`~sintesis.render.Renderer` as
headless rendering, into the renderer's own framebuffer, which is then
copied to the window's default framebuffer (the book's double-buffered
display, Listing 1.1); imgui draws the overlay and the pop-up menu on top.

GLFW's callbacks become the application's ``dispatch_*`` calls, in
framebuffer pixels with the origin at the top left. The loop sleeps until
an event or the next timer unless something asked for a redisplay.

The renderer is the application's (``app.renderer``): a viewer that reloads
its scene swaps in a new one, and the window draws and releases whichever
is current. An application's ``error_lines()`` are shown in a red box under
the status overlay (a failed live reload: file:line and message).
"""

from __future__ import annotations

import math
import os
import sys
import time as _time
from typing import Any

from ..errors import ContextError
from . import events as ev
from .app import App
from .hud import hud_text
from .menus import Menu
from .popup import POPUP, menu_items

HELP_HINT = "use `sintesis render` to render images without a display"
HELP_TITLE = "Keys (F1 to close)"


def _glfw():
    from ..errors import require
    return require("glfw", "viewer", f"the viewer ({HELP_HINT})")


def display_problem() -> str | None:
    """Why no window can be opened here (None when a display looks available)."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return "no display (DISPLAY is not set)"
    return None


def _special_map(glfw) -> dict[int, str]:
    m = {getattr(glfw, f"KEY_F{i}"): f"F{i}" for i in range(1, 13)}
    m.update({glfw.KEY_LEFT: "left", glfw.KEY_RIGHT: "right", glfw.KEY_UP: "up", glfw.KEY_DOWN: "down",
              glfw.KEY_PAGE_UP: "page_up", glfw.KEY_PAGE_DOWN: "page_down", glfw.KEY_HOME: "home",
              glfw.KEY_END: "end", glfw.KEY_INSERT: "insert"})
    return m


def _control_map(glfw) -> dict[int, str]:
    # GLUT delivers these as keyboard characters, not special keys.
    return {glfw.KEY_ESCAPE: ev.ESCAPE, glfw.KEY_ENTER: ev.ENTER, glfw.KEY_KP_ENTER: ev.ENTER,
            glfw.KEY_TAB: ev.TAB, glfw.KEY_BACKSPACE: ev.BACKSPACE, glfw.KEY_DELETE: ev.DELETE}


class Window:
    """A GLFW window running an :class:`App` (a :class:`~sintesis.app.viewer.Viewer` draws its scene)."""

    def __init__(self, app: App, samples: int = 0, vsync: bool = True, visible: bool = True):
        glfw = self.glfw = _glfw()  # a missing package first: installing it is the first thing to do
        problem = display_problem()
        if problem:
            raise ContextError(f"cannot open a window: {problem}; {HELP_HINT}")
        self.app = app
        errors: list[str] = []
        glfw.ERROR_REPORTING = "ignore"
        glfw.set_error_callback(lambda code, msg: errors.append(msg.decode() if isinstance(msg, bytes) else str(msg)))
        if not glfw.init():
            raise ContextError(f"cannot open a window: GLFW could not start ({'; '.join(errors) or 'no reason given'}); "
                               + HELP_HINT)
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
        glfw.window_hint(glfw.DOUBLEBUFFER, True)
        glfw.window_hint(glfw.VISIBLE, visible)
        w, h = app.size
        self.win = glfw.create_window(w, h, getattr(app, "window_title", app.title), None, None)
        if not self.win:
            glfw.terminate()
            raise ContextError(f"cannot open a window: no OpenGL 3.3 core context ({'; '.join(errors) or 'unknown'}); "
                               + HELP_HINT)
        glfw.make_context_current(self.win)
        glfw.swap_interval(1 if vsync else 0)
        from ..gl.window_context import create_window_context
        self.ctx = create_window_context("glfw")
        app.ctx = self.ctx  # display callbacks of a plain App draw with it
        self._title = None
        self._settle = 2  # imgui needs a frame or two after input to lay itself out
        self._draws_with_renderer = False
        if hasattr(app, "attach_renderer"):
            from ..render import Renderer
            fw, fh = glfw.get_framebuffer_size(self.win)
            app.attach_renderer(Renderer(fw, fh, samples=samples, ctx=self.ctx))
            self._draws_with_renderer = True
        self._init_imgui()
        self._install_callbacks()
        fw, fh = glfw.get_framebuffer_size(self.win)
        app.dispatch_reshape(fw, fh)

    @property
    def renderer(self):
        """The application's current renderer (a reload may have replaced it), or None."""
        return getattr(self.app, "renderer", None) if self._draws_with_renderer else None

    # --- imgui -------------------------------------------------------------
    def _init_imgui(self) -> None:
        from ..errors import require
        imgui = require("imgui_bundle", "viewer", "the viewer's menus and overlays").imgui
        from imgui_bundle.python_backends.glfw_backend import GlfwRenderer
        self.imgui = imgui
        imgui.create_context()
        imgui.get_io().set_ini_filename("")  # no imgui.ini left in the user's folder
        self.gui = GlfwRenderer(self.win, attach_callbacks=False)
        self._menu_opened = False

    # --- input -------------------------------------------------------------
    def _scale(self, x: float, y: float) -> tuple[int, int]:
        """Window coordinates → framebuffer pixels (they differ on high-DPI screens)."""
        ww, wh = self.glfw.get_window_size(self.win)
        fw, fh = self.glfw.get_framebuffer_size(self.win)
        return int(x * fw / max(1, ww)), int(y * fh / max(1, wh))

    def _gui_has_input(self) -> bool:
        return self.app.open_menu is not None

    def _install_callbacks(self) -> None:
        glfw, app, gui = self.glfw, self.app, self.gui
        special, control = _special_map(glfw), _control_map(glfw)
        buttons = {glfw.MOUSE_BUTTON_LEFT: ev.LEFT_BUTTON, glfw.MOUSE_BUTTON_RIGHT: ev.RIGHT_BUTTON,
                   glfw.MOUSE_BUTTON_MIDDLE: ev.MIDDLE_BUTTON}

        def wake():
            self._settle = 2

        def on_key(win, key, scancode, action, mods):
            gui.keyboard_callback(win, key, scancode, action, mods)
            wake()
            if action == glfw.RELEASE:
                return
            x, y = self._scale(*glfw.get_cursor_pos(win))
            if key == glfw.KEY_ESCAPE and self._gui_has_input():
                app.close_menu()  # Esc closes the pop-up first, as GLUT's menus do
                return
            if key in special and (special[key] == "F12" or not self._gui_has_input()):
                app.dispatch_special(special[key], x, y)
            elif key in control and not self._gui_has_input():
                app.dispatch_key(control[key], x, y)

        def on_char(win, codepoint):
            gui.char_callback(win, codepoint)
            wake()
            if self._gui_has_input():
                return
            x, y = self._scale(*glfw.get_cursor_pos(win))
            ch = chr(codepoint)
            if len(ch) == 1:
                app.dispatch_key(ch, x, y)

        def on_button(win, button, action, mods):
            gui.mouse_button_callback(win, button, action, mods)
            wake()
            if button not in buttons:
                return
            if self._gui_has_input():
                return  # a click in (or outside) the pop-up belongs to it
            x, y = self._scale(*glfw.get_cursor_pos(win))
            app.dispatch_mouse(buttons[button], ev.DOWN if action == glfw.PRESS else ev.UP, x, y)

        def on_cursor(win, x, y):
            gui.mouse_callback(win, x, y)
            if self._gui_has_input():
                wake()
                return
            app.dispatch_motion(*self._scale(x, y))

        def on_scroll(win, dx, dy):
            gui.scroll_callback(win, dx, dy)
            wake()
            if not self._gui_has_input():
                x, y = self._scale(*glfw.get_cursor_pos(win))
                app.dispatch_wheel(dy, x, y)

        def on_fb_size(win, w, h):
            wake()
            if w > 0 and h > 0:
                app.dispatch_reshape(w, h)

        def on_close(win):
            app.quit()

        def on_refresh(win):
            app.post_redisplay()

        # Keep references: GLFW holds only weak pointers to ctypes callbacks.
        self._callbacks = (on_key, on_char, on_button, on_cursor, on_scroll, on_fb_size, on_close, on_refresh)
        glfw.set_key_callback(self.win, on_key)
        glfw.set_char_callback(self.win, on_char)
        glfw.set_mouse_button_callback(self.win, on_button)
        glfw.set_cursor_pos_callback(self.win, on_cursor)
        glfw.set_scroll_callback(self.win, on_scroll)
        glfw.set_framebuffer_size_callback(self.win, on_fb_size)
        glfw.set_window_close_callback(self.win, on_close)
        glfw.set_window_refresh_callback(self.win, on_refresh)

    # --- drawing -------------------------------------------------------------
    def _blit_to_screen(self) -> None:
        from ..gl.window_context import blit_to_window
        blit_to_window(self.renderer.target.resolve_fbo, self.renderer.size,
                       self.glfw.get_framebuffer_size(self.win))

    def _bind_screen(self) -> tuple[int, int]:
        fw, fh = self.glfw.get_framebuffer_size(self.win)
        self.ctx.screen.use()
        self.ctx.viewport = (0, 0, fw, fh)
        return fw, fh

    def frame(self) -> None:
        app, imgui = self.app, self.imgui
        t0 = _time.perf_counter()
        if self.renderer is not None:
            app.needs_redisplay = False
            app.render()
            self._blit_to_screen()
            self._bind_screen()
            app.display()
        else:
            self._bind_screen()
            app.display()
        render_s = _time.perf_counter() - t0
        self._bind_screen()
        self._drain_errors()
        self.gui.process_inputs()
        imgui.new_frame()
        self._draw_gui()
        imgui.render()
        self.gui.render(imgui.get_draw_data())
        if getattr(app, "screenshot_requested", False):
            self._save_screenshot()
        self.glfw.swap_buffers(self.win)
        if hasattr(app, "fps"):
            app.fps.frame(render_s)
        title = getattr(app, "window_title", app.title)
        if title != self._title:
            self.glfw.set_window_title(self.win, title)
            self._title = title

    def _drain_errors(self) -> None:
        """Report (once) and clear errors left by our drawing, so the overlay's GL calls do not trip on them."""
        for _ in range(8):
            err = self.ctx.error
            if err == "GL_NO_ERROR":
                return
            if not getattr(self, "_warned", False):
                print(f"sintesis view: warning: OpenGL error {err} while drawing the frame", file=sys.stderr)
                self._warned = True

    def _save_screenshot(self) -> None:
        from ..images import write_image
        app = self.app
        app.screenshot_requested = False
        from ..gl.window_context import read_window
        fw, fh = self._bind_screen()
        write_image(app.screenshot_path, read_window((fw, fh)))
        app.out(f"saved: {app.screenshot_path}")

    # The overlays are sized from the text they show in this very frame (imgui's auto-resize
    # sizes a window from the previous frame's content: a line that has just grown, such as a
    # frame rate that gained a digit, was clipped, and stayed clipped while the window idled),
    # and every string goes through hud_text, so no character is one the font lacks.
    def _text_sizes(self, lines: list[str], wrap: float = -1.0) -> list[tuple[float, float]]:
        out = []
        for line in lines:
            size = self.imgui.calc_text_size(line, False, wrap)
            out.append((float(size.x), float(size.y)))
        return out

    def _begin_fitted(self, name: str, content: tuple[float, float], pos: tuple[float, float],
                      pivot: tuple[float, float], alpha: float, flags: int, title: bool = False) -> None:
        """Begin an overlay window exactly as big as ``content`` (width, height of what it will show).

        ``title``: the window has a title bar, and ``name`` is its title.
        """
        imgui = self.imgui
        style = imgui.get_style()
        w = content[0] + 2.0 * style.window_padding.x
        h = content[1] + 2.0 * style.window_padding.y
        if title:  # a title bar: one frame height, and the title's own width
            h += imgui.get_frame_height()
            w = max(w, self._text_sizes([name])[0][0] + 2.0 * style.frame_padding.x)
        imgui.set_next_window_pos(imgui.ImVec2(*pos), 0, imgui.ImVec2(*pivot))
        imgui.set_next_window_size(imgui.ImVec2(float(math.ceil(w)) + 1.0, float(math.ceil(h)) + 1.0))
        imgui.set_next_window_bg_alpha(alpha)
        # always_auto_resize too: the size set here wins, and the window may be smaller than
        # style.window_min_size (a one-line box keeps its padding even all round).
        imgui.begin(name, None, flags | imgui.WindowFlags_.always_auto_resize)

    def _lines_height(self, sizes: list[tuple[float, float]]) -> float:
        return sum(h for _, h in sizes) + max(0, len(sizes) - 1) * self.imgui.get_style().item_spacing.y

    def _draw_gui(self) -> None:
        imgui, app = self.imgui, self.app
        overlay = imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.no_inputs | \
            imgui.WindowFlags_.no_saved_settings | imgui.WindowFlags_.no_focus_on_appearing | \
            imgui.WindowFlags_.no_nav
        fw, fh = self.glfw.get_framebuffer_size(self.win)
        below = 6.0  # the top of the error box: under the status overlay
        lines = [hud_text(line) for line in app.status_lines()] if hasattr(app, "status_lines") else []
        if lines:
            sizes = self._text_sizes(lines)
            self._begin_fitted("##status", (max(w for w, _ in sizes), self._lines_height(sizes)), (6, 6), (0, 0),
                               0.55, overlay)
            for line in lines:
                imgui.text_unformatted(line)
            below = imgui.get_window_pos().y + imgui.get_window_size().y + 4
            imgui.end()
        errors = [hud_text(line) for line in app.error_lines()] if hasattr(app, "error_lines") else []
        if errors:
            wrap_at = max(60.0, fw - 24.0)  # long lines wrap inside the window
            sizes = self._text_sizes(errors, wrap_at - imgui.get_style().window_padding.x)
            self._begin_fitted("##errors", (max(w for w, _ in sizes), self._lines_height(sizes)), (6, below), (0, 0),
                               0.8, overlay)
            imgui.push_text_wrap_pos(wrap_at)
            for i, line in enumerate(errors):  # unformatted: a message's own % signs stay text
                imgui.push_style_color(imgui.Col_.text, imgui.ImVec4(1.0, 0.85, 0.4, 1.0) if i == 0 else
                                       imgui.ImVec4(1.0, 0.45, 0.4, 1.0))
                imgui.text_unformatted(line)
                imgui.pop_style_color()
            imgui.pop_text_wrap_pos()
            imgui.end()
        line = hud_text(app.param_line()) if hasattr(app, "param_line") else ""
        if line:
            sizes = self._text_sizes([line])
            self._begin_fitted("##params", sizes[0], (6, fh - 6), (0.0, 1.0), 0.55, overlay)
            imgui.text_unformatted(line)
            imgui.end()
        if getattr(app, "show_help", False):
            rows = [(hud_text(k), hud_text(what)) for k, what in app.help_lines()]
            keys, whats = self._text_sizes([k for k, _ in rows]), self._text_sizes([w for _, w in rows])
            gap = 2.0 * imgui.get_style().item_spacing.x
            key_w = max((w for w, _ in keys), default=0.0)
            what_w = max((w for w, _ in whats), default=0.0)
            self._begin_fitted(HELP_TITLE, (key_w + gap + what_w, self._lines_height(keys)), (fw / 2, fh / 2),
                               (0.5, 0.5), 0.85,
                               imgui.WindowFlags_.no_inputs | imgui.WindowFlags_.no_saved_settings |
                               imgui.WindowFlags_.no_collapse | imgui.WindowFlags_.no_resize |
                               imgui.WindowFlags_.no_scrollbar, title=True)
            column = imgui.get_style().window_padding.x + key_w + gap
            for k, what in rows:
                imgui.text_unformatted(k)
                imgui.same_line(column)
                imgui.text_unformatted(what)
            imgui.end()
        self._draw_menu()

    def _draw_menu(self) -> None:
        imgui, app = self.imgui, self.app
        if app.open_menu is None:
            if self._menu_opened and imgui.begin_popup(POPUP):
                imgui.close_current_popup()  # closed by the application (Esc, or a choice made elsewhere)
                imgui.end_popup()
            self._menu_opened = False
            return
        menu, x, y = app.open_menu
        if not self._menu_opened:
            # imgui closes pop-ups on a click outside them, and it may see the press that opened
            # this one a frame late (it spreads a move and a press over two frames): open the
            # pop-up only once imgui has seen that press, or after a few frames if none comes.
            b = {ev.LEFT_BUTTON: 0, ev.RIGHT_BUTTON: 1, ev.MIDDLE_BUTTON: 2}.get(app.menu_button, 1)
            self._menu_wait = getattr(self, "_menu_wait", 0) + 1
            if not (imgui.is_mouse_down(b) or imgui.is_mouse_released(b) or self._menu_wait > 4):
                return
            self._menu_wait = 0
            ww, _ = self.glfw.get_window_size(self.win)
            fw, _ = self.glfw.get_framebuffer_size(self.win)
            k = ww / max(1, fw)  # the app's framebuffer pixels → imgui's window coordinates
            imgui.set_next_window_pos(imgui.ImVec2(x * k, y * k))
            imgui.open_popup(POPUP)
            self._menu_opened = True
        if imgui.begin_popup(POPUP):
            chosen = self._menu_items(menu)
            imgui.end_popup()
            if chosen is not None:
                app.activate(*chosen)
                self._menu_opened = False
        else:
            app.close_menu()  # closed by a click outside or Esc
            self._menu_opened = False

    def _menu_items(self, menu: Menu) -> tuple[Menu, Any] | None:
        # The same drawing makes the headless image of the menu (app/popup.py, figure 10.1).
        return menu_items(self.imgui, menu)

    # --- the loop ------------------------------------------------------------
    def run(self, max_seconds: float | None = None) -> int:
        glfw, app = self.glfw, self.app
        start = _time.monotonic()
        try:
            while not app.should_close:
                if glfw.window_should_close(self.win):
                    app.quit()
                    break
                busy = app.needs_redisplay or app.open_menu is not None or self._settle > 0
                if busy:
                    glfw.poll_events()
                else:
                    wait = app.seconds_to_next_timer()
                    glfw.wait_events_timeout(0.25 if wait is None else min(max(wait, 0.001), 0.25))
                app.tick()
                if app.should_close:
                    break
                if app.needs_redisplay or app.open_menu is not None or self._settle > 0:
                    self.frame()
                    self._settle = max(0, self._settle - 1)
                if max_seconds is not None and _time.monotonic() - start > max_seconds:
                    break
        finally:
            self.close()
        return 0

    def close(self) -> None:
        if getattr(self, "win", None) is None:
            return
        try:
            self.gui.shutdown()
        except Exception:
            pass  # the context is going away with the window anyway
        r = self.renderer
        if r is not None:
            r.release()
            self._draws_with_renderer = False
        self.glfw.destroy_window(self.win)
        self.win = None
        self.glfw.terminate()


def run(app: App, samples: int = 0, max_seconds: float | None = None) -> int:
    """Open a window for ``app`` and run its event loop until it quits (glutMainLoop)."""
    return Window(app, samples=samples).run(max_seconds=max_seconds)

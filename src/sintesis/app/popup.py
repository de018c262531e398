"""The pop-up menu drawn with imgui: in the window, and headless into an image (figure 10.1).

:func:`menu_items` is how the window draws a :class:`~sintesis.app.menus.Menu` (Listing 10.1's
entries and a scene's own) inside imgui's pop-up: an entry is a menu item, a submenu a nested
menu, a separator a line. :func:`draw_open_menu` runs the same function in an imgui context of
its own, with no window: the display is the renderer's image, the pop-up opens where the
application's ``open_menu`` says (the cursor, as GLUT opens it), the cursor then rests on the
entries named by ``hover`` (a submenu opens when the cursor rests on it, and the last entry
named is highlighted), and imgui's draw lists are drawn over the rendered frame by
:class:`sintesis.gl.draw_lists.DrawListRenderer`. So the image is the viewer's menu as the
window shows it — the same entries, font and style — made without a display.

The layout comes back as :class:`MenuRow` s (each entry's rectangle in pixels, its submenu
level, whether it is highlighted), for a caller to point at an entry or a test to check one.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..errors import ContextError, SceneError
from .hud import hud_text
from .menus import Menu

POPUP = "##menu"  # imgui's name for the viewer's pop-up
SETTLE_FRAMES = 3  # frames for imgui to lay a window out and show a highlight
HOVER_FRAMES = 40  # frames (at 60 a second) the cursor rests on a submenu: imgui opens it after a delay


@dataclass(frozen=True)
class MenuRow:
    """One line of a drawn menu: its labels from the top menu, kind, rectangle (x0, y0, x1, y1) in
    pixels from the top left, submenu level (0: the menu itself), whether it is highlighted (the
    entry under the cursor, or a submenu that is open) and the size of its text in pixels."""

    path: tuple[str, ...]
    kind: str  # "entry", "submenu" or "separator"
    rect: tuple[float, float, float, float]
    level: int
    highlighted: bool = False
    text_size: tuple[float, float] = (0.0, 0.0)

    @property
    def label(self) -> str:
        return self.path[-1] if self.path else ""

    @property
    def center(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.rect
        return (x0 + x1) / 2, (y0 + y1) / 2


def menu_items(imgui, menu: Menu, rows: list[MenuRow] | None = None, _path: tuple[str, ...] = (),
               _level: int = 0) -> tuple[Menu, Any] | None:
    """Draw ``menu``'s entries inside the current imgui pop-up; return (menu, entry) of the one chosen.

    ``rows``: a list that receives every line drawn (see :class:`MenuRow`), an open submenu's
    lines right after the line that opened it.
    """
    chosen = None
    for e in menu.entries:
        if e.separator:
            imgui.separator()
            if rows is not None:
                rows.append(_row(imgui, _path + ("",), "separator", _level, False))
        elif e.submenu is not None:
            here = len(rows) if rows is not None else 0
            opened = imgui.begin_menu(hud_text(e.label))
            if opened:
                sub = menu_items(imgui, e.submenu, rows, _path + (e.label,), _level + 1)
                chosen = chosen or sub
                imgui.end_menu()
            if rows is not None:  # after end_menu, the last item is this entry again; open, it is lit
                rows.insert(here, _row(imgui, _path + (e.label,), "submenu", _level, opened))
        else:
            if imgui.menu_item_simple(hud_text(e.label)):
                chosen = (menu, e)
            if rows is not None:
                rows.append(_row(imgui, _path + (e.label,), "entry", _level, imgui.is_item_hovered()))
    return chosen


def _row(imgui, path, kind, level, highlighted) -> MenuRow:
    a, b = imgui.get_item_rect_min(), imgui.get_item_rect_max()
    t = imgui.calc_text_size(hud_text(path[-1])) if path[-1] else imgui.ImVec2(0.0, 0.0)
    return MenuRow(tuple(path), kind, (float(a.x), float(a.y), float(b.x), float(b.y)), level, bool(highlighted),
                   (float(t.x), float(t.y)))


class _Headless:
    """An imgui context of its own, sized to an image, fed a cursor position frame by frame."""

    def __init__(self, imgui, size: tuple[int, int], scale: float = 1.0):
        self.imgui = imgui
        self.previous = imgui.get_current_context()
        self.context = imgui.create_context()
        imgui.set_current_context(self.context)
        io = self.io = imgui.get_io()
        io.set_ini_filename("")
        io.display_size = imgui.ImVec2(float(size[0]), float(size[1]))
        io.delta_time = 1.0 / 60.0
        io.backend_flags |= imgui.BackendFlags_.renderer_has_textures  # textures come back in the draw data
        if scale != 1.0:  # as a high-DPI window does: every size and the font, scaled
            style = imgui.get_style()
            style.scale_all_sizes(scale)
            style.font_scale_dpi = scale
        pio = imgui.get_platform_io()
        pio.renderer_texture_max_width = pio.renderer_texture_max_height = 4096
        self.textures: dict[int, np.ndarray] = {}
        self.mouse = (float(size[0]) * 2, float(size[1]) * 2)  # off the display until told

    def frame(self, draw) -> Any:
        imgui = self.imgui
        self.io.add_mouse_pos_event(*self.mouse)
        imgui.new_frame()
        result = draw()
        imgui.render()
        self._textures()
        return result

    def _textures(self) -> None:
        imgui = self.imgui
        status = imgui.ImTextureStatus
        for tex in imgui.get_platform_io().textures:
            if tex.status in (status.want_create, status.want_updates):
                pixels = np.array(tex.get_pixels_array(), dtype=np.uint8).reshape(tex.height, tex.width, 4)
                self.textures[tex.unique_id] = pixels
                tex.set_tex_id(tex.unique_id)
                tex.status = status.ok
            elif tex.status == status.want_destroy:
                self.textures.pop(tex.unique_id, None)
                tex.set_tex_id(0)
                tex.status = status.destroyed

    def draw_lists(self):
        from ..gl.draw_lists import VERTEX_SIZE, DrawCommand, DrawList
        imgui = self.imgui
        if imgui.VERTEX_SIZE != VERTEX_SIZE:
            raise SceneError(f"imgui's vertices are {imgui.VERTEX_SIZE} bytes, expected {VERTEX_SIZE}")
        data = imgui.get_draw_data()
        ox, oy = float(data.display_pos.x), float(data.display_pos.y)
        out = []
        for cl in data.cmd_lists:
            vertices = ctypes.string_at(cl.vtx_buffer.data_address(), cl.vtx_buffer.size() * imgui.VERTEX_SIZE)
            indices = ctypes.string_at(cl.idx_buffer.data_address(), cl.idx_buffer.size() * imgui.INDEX_SIZE)
            commands = []
            for c in cl.cmd_buffer:
                x0, y0, x1, y1 = c.clip_rect
                if c.vtx_offset:  # only with ImGuiBackendFlags_RendererHasVtxOffset, which is not set here
                    raise SceneError("imgui gave a draw command with a vertex offset")
                commands.append(DrawCommand(int(c.tex_ref.get_tex_id()), (x0 - ox, y0 - oy, x1 - ox, y1 - oy),
                                            int(c.elem_count), int(c.idx_offset)))
            out.append(DrawList(vertices, indices, commands))
        return out, imgui.INDEX_SIZE

    def close(self) -> None:
        imgui = self.imgui
        for tex in imgui.get_platform_io().textures:
            tex.set_tex_id(0)
            tex.status = imgui.ImTextureStatus.destroyed
        self.io.backend_flags &= ~imgui.BackendFlags_.renderer_has_textures
        imgui.destroy_context(self.context)
        if self.previous is not None:
            imgui.set_current_context(self.previous)


def _imgui():
    from ..errors import require
    imgui = require("imgui_bundle", "viewer", "the pop-up menu (laid out by imgui)").imgui
    if not hasattr(imgui, "ImTextureStatus"):  # textures in the draw data: imgui 1.92 (imgui-bundle 1.92)
        raise ContextError(f"drawing the pop-up menu without a window needs imgui-bundle 1.92 or later "
                           f"(this is imgui {imgui.get_version()})")
    return imgui


def lay_out_menu(menu: Menu, at: tuple[float, float], size: tuple[int, int], hover: Sequence[str] = (),
                 scale: float = 1.0, _draw=None) -> list[MenuRow]:
    """The rows of ``menu`` popped up at pixel ``at`` on a ``size`` display, the cursor resting on
    the entries ``hover`` names in turn (e.g. ``("Parallel", "Top")``); :func:`draw_open_menu` draws it.
    ``scale`` enlarges the menu (its font, padding and borders), as on a high-DPI screen."""
    if scale <= 0:
        raise SceneError(f"menu scale must be positive, got {scale}")
    imgui = _imgui()
    gui = _Headless(imgui, size, float(scale))
    try:
        rows: list[MenuRow] = []

        def draw(first: bool = False):
            if first:  # as the window opens it (Window._draw_menu): at the cursor, in window pixels
                imgui.set_next_window_pos(imgui.ImVec2(float(at[0]), float(at[1])))
                imgui.open_popup(POPUP)
            rows.clear()
            if imgui.begin_popup(POPUP):
                menu_items(imgui, menu, rows)
                imgui.end_popup()
            return list(rows)

        gui.mouse = (float(at[0]), float(at[1]))
        gui.frame(lambda: draw(True))
        for _ in range(SETTLE_FRAMES):
            laid = gui.frame(draw)
        if not laid:
            raise SceneError("menu: the pop-up did not open")
        path: tuple[str, ...] = ()
        for label in hover:
            path = path + (label,)
            row = next((r for r in laid if r.path == path and r.kind != "separator"), None)
            if row is None:
                here = [r.label for r in laid if r.path[:-1] == path[:-1] and r.kind != "separator"]
                raise SceneError(f"menu: {' ▸ '.join(path[:-1]) or 'the menu'} has no entry {label!r} "
                                 f"(entries: {', '.join(here) or 'none'})")
            gui.mouse = row.center
            for _ in range(HOVER_FRAMES if row.kind == "submenu" else SETTLE_FRAMES):
                laid = gui.frame(draw)
        if _draw is not None:
            _draw(*gui.draw_lists(), gui.textures)
        return laid
    finally:
        gui.close()


def draw_open_menu(renderer, app=None, hover: Sequence[str] = (), menu: Menu | None = None,
                   at: tuple[float, float] | None = None, scale: float = 1.0) -> list[MenuRow]:
    """Draw the pop-up menu over the frame in ``renderer``'s target; return its rows (:class:`MenuRow`).

    The menu and its place are ``app.open_menu`` (an :class:`~sintesis.app.app.App` after a press
    of the button its menu is attached to), or ``menu`` at ``at``. ``hover``: the labels the
    cursor rests on in turn (submenus open; the last is highlighted); ``scale`` as in
    :func:`lay_out_menu`. No window or display is used.
    """
    from ..gl.draw_lists import DrawListRenderer
    if menu is None:
        if app is None or app.open_menu is None:
            raise SceneError("draw_open_menu: no menu is open (press the menu's button first, or give menu=)")
        menu, x, y = app.open_menu
        at = (x, y) if at is None else at
    if at is None:
        raise SceneError("draw_open_menu: where the menu opens (at=) is needed with menu=")
    target = renderer.target
    w, h = target.size

    def draw(lists, index_size, textures):
        dl = DrawListRenderer(renderer.ctx, renderer.shaders)
        try:
            for key, pixels in textures.items():
                dl.set_texture(key, pixels)
            dl.draw(target.fbo, lists, (w, h), index_size=index_size)
            target.resolve()
        finally:
            dl.release()

    return lay_out_menu(menu, at, (w, h), hover, scale, _draw=draw)


__all__ = ["MenuRow", "POPUP", "draw_open_menu", "lay_out_menu", "menu_items"]

"""Chapter 10 events without a window: keys, special keys, mouse, reshape, menus, redisplay."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from sintesis.app import App, ManualClock, Viewer
from sintesis.app.camera_control import box_corners
from sintesis.errors import ParameterError, SceneError
from sintesis.scene import build_scene, load_scene

from ..conftest import EXAMPLES

CRANE = EXAMPLES / "scenes" / "crane.toml"


@pytest.fixture
def crane_viewer():
    messages: list[str] = []
    v = Viewer(load_scene(CRANE), 400, 300, clock=ManualClock(), out=messages.append)
    v.messages = messages
    return v


def load_centre(scene) -> np.ndarray:
    item = next(it for it in scene.collect() if it.name.endswith("/load"))
    return item.model[:3, 3].astype(np.float64)


def expected_load_centre(turn_deg, trolley, hoist) -> np.ndarray:
    # Exercise 3.5 by hand: top at y = 10.5 turned by rotate_y(turn); hook at (trolley, -0.3, 0);
    # load centre hoist + 0.5 below the hook.
    local = np.array([trolley, -0.3 - hoist - 0.5, 0.0])
    return np.array([0.0, 10.5, 0.0]) + Rotation.from_euler("y", turn_deg, degrees=True).apply(local)


# --- keyboard -----------------------------------------------------------------
def test_scene_keys_turn_move_and_raise_the_crane(crane_viewer):
    v, p = crane_viewer, crane_viewer.scene.params
    turn, trolley, hoist = p["crane.turn"].value, p["crane.trolley"].value, p["crane.hoist"].value
    v.dispatch_key("e", 10, 10)                      # turn + step
    v.dispatch_key("e", 10, 10)
    v.dispatch_key("a", 10, 10)                      # trolley − step
    v.dispatch_key("s", 10, 10)                      # hoist + step (longer cable)
    assert p["crane.turn"].value == pytest.approx(turn + 2 * p["crane.turn"].step)
    assert p["crane.trolley"].value == pytest.approx(trolley - p["crane.trolley"].step)
    assert p["crane.hoist"].value == pytest.approx(hoist + p["crane.hoist"].step)
    np.testing.assert_allclose(load_centre(v.scene),
                               expected_load_centre(p["crane.turn"].value, p["crane.trolley"].value,
                                                    p["crane.hoist"].value), atol=1e-5)
    assert v.needs_redisplay


def test_scene_keys_clamp_to_the_parameter_range(crane_viewer):
    v, p = crane_viewer, crane_viewer.scene.params["crane.hoist"]
    for _ in range(200):
        v.dispatch_key("w")
    assert p.value == p.min


def test_keyboard_callback_gets_char_and_cursor_and_can_consume(crane_viewer):
    seen = []

    @crane_viewer.on_keyboard
    def key(ch, x, y):
        seen.append((ch, x, y))

    crane_viewer.callbacks.add("keyboard", lambda ch, x, y: True if ch == "e" else None, first=True)
    turn = crane_viewer.scene.params["crane.turn"].value
    crane_viewer.dispatch_key("e", 3, 4)             # consumed before the viewer's own binding
    crane_viewer.dispatch_key("k", 5, 6)             # unbound: reaches the user handler
    assert crane_viewer.scene.params["crane.turn"].value == turn
    assert seen == [("k", 5, 6)]


def test_escape_quits(crane_viewer):
    closed = []
    crane_viewer.on_close(lambda: closed.append(True))
    crane_viewer.dispatch_key("\x1b")
    assert crane_viewer.should_close and closed == [True]


def test_bad_events_are_one_line_errors(crane_viewer):
    with pytest.raises(ParameterError, match="special key 'F13'"):
        crane_viewer.dispatch_special("F13")
    with pytest.raises(ParameterError, match="mouse button 'fourth'"):
        crane_viewer.dispatch_mouse("fourth", "down", 0, 0)
    with pytest.raises(ParameterError, match="one character"):
        crane_viewer.dispatch_key("ab")


def test_scene_key_conflicts_are_reported():
    raw = {"params": {"a": {"value": 0, "keys": ["q", "e"]}, "b": {"value": 0, "keys": ["e", "r"]}}}
    with pytest.raises(SceneError, match="already bound"):
        Viewer(build_scene(raw), 64, 64, clock=ManualClock())
    raw = {"params": {"a": {"value": 0, "keys": ["F1", "e"]}}}
    with pytest.raises(SceneError, match="help key"):
        Viewer(build_scene(raw), 64, 64, clock=ManualClock())
    raw = {"params": {"a": {"value": 0, "keys": ["page_up", "page_down"], "step": 2.0}}}
    v = Viewer(build_scene(raw), 64, 64, clock=ManualClock())
    v.dispatch_special("page_up")                    # a scene may bind special keys too
    assert v.scene.params["a"].value == -2.0


# --- special keys -----------------------------------------------------------------
def test_arrows_orbit_about_the_target_in_steps(crane_viewer):
    v = crane_viewer
    c0 = v.camera
    v.dispatch_special("left", 0, 0)
    c1 = v.camera
    # The eye turned −5° about the world's up (Y) through the target; distance kept.
    expected = Rotation.from_euler("y", -5, degrees=True).apply(np.subtract(c0.eye, c0.target)) + c0.target
    np.testing.assert_allclose(c1.eye, expected, atol=1e-9)
    assert c1.target == c0.target
    v.dispatch_special("up", 0, 0)
    d0 = np.subtract(c1.eye, c1.target)
    d1 = np.subtract(v.camera.eye, v.camera.target)
    elev = lambda d: math.degrees(math.asin(d[1] / np.linalg.norm(d)))
    assert elev(d1) == pytest.approx(elev(d0) + 5.0)
    assert np.linalg.norm(d1) == pytest.approx(np.linalg.norm(d0))


def test_page_keys_zoom_and_home_resets(crane_viewer):
    v = crane_viewer
    d0 = v.camera.distance
    v.dispatch_special("page_up")
    assert v.camera.distance == pytest.approx(d0 * 0.9)
    v.dispatch_special("page_down")
    v.dispatch_special("page_down")
    assert v.camera.distance == pytest.approx(d0 / 0.9)
    v.dispatch_special("home")
    assert v.camera == v.control.home


def test_end_fits_and_insert_switches_projection_keeping_the_camera(crane_viewer):
    v = crane_viewer
    v.dispatch_special("end")
    lo, hi = v.bounds()
    ndc = project(v, box_corners(lo, hi))
    assert np.all(np.abs(ndc[:, :2]) <= 1.0 + 1e-6)
    before = v.camera
    v.dispatch_special("insert")
    assert v.camera.projection == "ortho"
    np.testing.assert_allclose(v.view_matrix(), before.view_matrix())   # Exercise 4.3: same lookAt
    v.dispatch_special("insert")
    assert v.camera.projection == "perspective"


def test_f1_toggles_help_listing_the_scene_keys(crane_viewer):
    v = crane_viewer
    v.dispatch_special("F1")
    assert v.show_help
    keys = dict(v.help_lines())
    assert "q / e" in keys and "turn" in keys["q / e"]
    v.dispatch_special("F1")
    assert not v.show_help


# --- mouse ---------------------------------------------------------------------
def test_left_drag_orbits_without_selecting(crane_viewer):
    v = crane_viewer
    c0 = v.camera
    v.dispatch_mouse("left", "down", 100, 100)
    v.dispatch_motion(130, 100)
    v.dispatch_motion(150, 100)
    v.dispatch_mouse("left", "up", 150, 100)
    angle = -50 * v.control.orbit_speed               # 50 px to the right turns the eye clockwise
    expected = Rotation.from_rotvec([0, angle, 0]).apply(np.subtract(c0.eye, c0.target)) + c0.target
    np.testing.assert_allclose(v.camera.eye, expected, atol=1e-9)
    assert v.selection is None and v.messages == []


def test_small_moves_stay_a_click(crane_viewer):
    v = crane_viewer
    c0 = v.camera
    v.dispatch_mouse("left", "down", 100, 100)
    v.dispatch_motion(102, 101)
    v.dispatch_mouse("left", "up", 102, 101)
    assert v.camera == c0


def test_middle_drag_pans_and_wheel_zooms(crane_viewer):
    v = crane_viewer
    c0 = v.camera
    v.dispatch_mouse("middle", "down", 200, 150)
    v.dispatch_motion(240, 130)
    v.dispatch_mouse("middle", "up", 240, 130)
    # What was at the old target now sits 40 px right and 20 px up on screen.
    x, y = window_xy(v, c0.target)
    assert (x, y) == pytest.approx((200 + 40, 150 - 20), abs=1e-4)
    d = v.camera.distance
    v.dispatch_wheel(2.0, 0, 0)
    assert v.camera.distance == pytest.approx(d * 0.81)


def test_motion_callbacks_split_by_button(crane_viewer):
    v = crane_viewer
    held, passive = [], []
    v.on_motion(lambda x, y: held.append((x, y)))
    v.on_passive_motion(lambda x, y: passive.append((x, y)))
    v.dispatch_motion(1, 2)
    v.dispatch_mouse("left", "down", 1, 2)
    v.dispatch_motion(3, 4)
    v.dispatch_mouse("left", "up", 3, 4)
    assert passive == [(1, 2)] and held == [(3, 4)]


def test_mouse_callback_gets_button_state_and_position():
    app = App(100, 100, clock=ManualClock())
    got = []
    app.on_mouse(lambda b, s, x, y: got.append((b, s, x, y)))
    app.dispatch_mouse("middle", "down", 5, 6)
    app.dispatch_mouse("middle", "up", 7, 8)
    assert got == [("middle", "down", 5, 6), ("middle", "up", 7, 8)]


# --- reshape ---------------------------------------------------------------------
def project(v, points) -> np.ndarray:
    m = v.projection_matrix().astype(np.float64) @ v.view_matrix().astype(np.float64)
    p = np.c_[points, np.ones(len(points))] @ m.T
    return p[:, :3] / p[:, 3:]


def window_xy(v, point) -> tuple[float, float]:
    n = project(v, np.asarray([point], float))[0]
    w, h = v.size
    return (n[0] + 1) / 2 * w, (1 - n[1]) / 2 * h


@pytest.mark.parametrize("size", [(400, 200), (150, 600), (333, 333)])
def test_reshape_keeps_the_projection_aspect_equal_to_the_window(crane_viewer, size):
    v = crane_viewer
    reshaped = []
    v.on_reshape(lambda w, h: reshaped.append((w, h)))
    v.dispatch_reshape(*size)
    p = v.projection_matrix()
    assert p[1, 1] / p[0, 0] == pytest.approx(size[0] / size[1], rel=1e-6)
    assert reshaped == [size] and v.needs_redisplay


@pytest.mark.parametrize("view", ["Front", "Top", "Side"])
@pytest.mark.parametrize("size", [(400, 200), (150, 600)])
def test_parallel_views_keep_the_whole_scene_after_reshape(crane_viewer, view, size):
    v = crane_viewer
    v.choose("Parallel", view)
    v.dispatch_reshape(*size)
    p = v.projection_matrix()
    assert p[1, 1] / p[0, 0] == pytest.approx(size[0] / size[1], rel=1e-6)
    ndc = project(v, box_corners(*v.bounds()))
    assert np.all(np.abs(ndc[:, :2]) <= 1.0 + 1e-6)          # whole
    assert np.abs(ndc[:, :2]).max() > 0.85                   # and fitted, not tiny


def test_zero_size_reshape_keeps_a_valid_aspect():
    app = App(10, 10, clock=ManualClock())
    app.dispatch_reshape(0, 0)
    assert app.size == (1, 1) and app.aspect == 1.0


# --- menus -----------------------------------------------------------------------
def test_right_button_opens_listing_10_1(crane_viewer):
    v = crane_viewer
    clicks = []
    v.on_mouse(lambda *a: clicks.append(a))
    v.dispatch_mouse("right", "down", 50, 60)
    v.dispatch_mouse("right", "up", 50, 60)
    assert v.open_menu is not None and v.open_menu[1:] == (50, 60)
    assert clicks == []                              # an attached button does not reach the mouse callbacks
    menu = v.open_menu[0]
    assert menu.labels[:3] == ["Perspective", "Parallel", "Exit"]
    assert menu.find("Parallel")[1].submenu.labels == ["Front", "Top", "Side"]


@pytest.mark.parametrize("view, forward, up", [("Front", (0, 0, -1), (0, 1, 0)), ("Top", (0, -1, 0), (0, 0, -1)),
                                                ("Side", (-1, 0, 0), (0, 1, 0))])
def test_menu_switches_to_parallel_views_and_back(crane_viewer, view, forward, up):
    v = crane_viewer
    persp = v.camera
    v.dispatch_mouse("right", "down", 10, 10)
    v.choose("Parallel", view)
    c = v.camera
    assert c.projection == "ortho" and v.open_menu is None and v.control.mode == view.lower()
    np.testing.assert_allclose(np.subtract(c.target, c.eye) / c.distance, forward, atol=1e-9)
    np.testing.assert_allclose(c.up, up, atol=1e-9)
    v.choose("Perspective")
    assert v.camera == persp


def test_menu_exit_quits(crane_viewer):
    crane_viewer.choose("Exit")
    assert crane_viewer.should_close


SCENE_WITH_MENU = {
    "params": {"arm": {"turn": {"value": 0.0, "min": -90, "max": 90}, "lift": 1.0}},
    "menu": [
        {"label": "Raise", "set": {"arm.lift": 3.0}},
        {"label": "Turn", "items": [{"label": "+30", "add": {"arm.turn": 30.0}},
                                    {"label": "both", "set": {"arm": {"lift": 0.5}}, "add": {"arm.turn": -10}}]},
        {"separator": True},
        {"label": "Plan", "view": "top"},
    ],
    "objects": [{"name": "box", "mesh": "cube"}],
}


def test_scene_menu_entries_follow_listing_10_1():
    v = Viewer(build_scene(SCENE_WITH_MENU), 64, 64, clock=ManualClock())
    assert v.menu.labels == ["Perspective", "Parallel", "Exit", "Raise", "Turn", "Plan"]
    v.choose("Raise")
    assert v.scene.params["arm.lift"].value == 3.0
    v.choose("Turn", "+30")
    v.choose("Turn", "+30")
    v.choose("Turn", "both")
    assert v.scene.params["arm.turn"].value == 50.0 and v.scene.params["arm.lift"].value == 0.5
    v.choose("Turn", "+30")
    assert v.scene.params["arm.turn"].value == 80.0
    v.choose("Turn", "+30")
    assert v.scene.params["arm.turn"].value == 90.0   # clamped to the parameter's max
    v.choose("Plan")
    assert v.control.mode == "top" and v.camera.projection == "ortho"


@pytest.mark.parametrize("menu, message", [
    ([{"label": "x", "set": {"nope": 1}}], r"menu\[0\]\.set: unknown parameter 'nope'"),
    ([{"label": "x", "view": "top", "items": []}], "exactly one of"),
    ([{"label": "x", "colour": 1}], "unknown key 'colour'"),
    ([{"set": {"arm.lift": 1}}], r"menu\[0\]\.label"),
    ([{"label": "s", "items": [{"label": "t", "view": "diagonal"}]}], r"menu\[0\]\.items\[0\]\.view"),
    ([{"label": "x", "add": {"arm.lift": "up"}}], "expected a number"),
])
def test_bad_scene_menus_name_the_entry(menu, message):
    raw = dict(SCENE_WITH_MENU, menu=menu)
    with pytest.raises(SceneError, match=message):
        Viewer(build_scene(raw, "menus.toml"), 64, 64, clock=ManualClock())


def test_choosing_a_missing_entry_says_what_exists(crane_viewer):
    with pytest.raises(SceneError, match="entries: Front, Top, Side"):
        crane_viewer.choose("Parallel", "Diagonal")


# --- redisplay ------------------------------------------------------------------
def test_redisplay_flag_is_set_by_requests_and_cleared_by_display(crane_viewer):
    v = crane_viewer
    drawn = []
    v.on_display(lambda: drawn.append(v.frames_drawn))
    v.display()
    assert not v.needs_redisplay and drawn == [0]
    v.post_redisplay()
    assert v.needs_redisplay
    v.display()
    v.dispatch_key("k")                                # unbound key: nothing changed, no redraw asked
    assert not v.needs_redisplay
    v.dispatch_special("right")
    assert v.needs_redisplay


def test_animated_scene_redisplays_from_a_re_arming_timer():
    raw = {"objects": [{"name": "spin", "mesh": "cube", "transform": [{"rotate_y": "time * 90"}]}]}
    clock = ManualClock()
    v = Viewer(build_scene(raw), 64, 64, clock=clock)
    assert v.animating
    frames = 0
    for _ in range(10):
        v.display()
        clock.advance_ms(17)
        v.tick()
        frames += v.needs_redisplay
    assert frames == 10 and v.time == pytest.approx(0.17)
    v.dispatch_key(" ")                                # pause: time stops, the timer is gone
    clock.advance(1.0)
    assert v.time == pytest.approx(0.17) and len(v.timers) == 0

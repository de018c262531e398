"""Scene files with time: tracks and paths as names, fades, animated lights, the camera on a path."""

import math

import numpy as np
import pytest

from sintesis.errors import SceneError
from sintesis.scene import build_scene

BASE = {
    "params": {"turn": 10.0},
    "lights": [{"type": "point", "position": ["4 * cos(time)", 3.0, "4 * sin(time)"],
                "direction": [0.0, -1.0, "-time"]}],
    "animation": {
        "fps": 30,
        "tracks": [{"name": "turn", "keys": [[0, 0.0], [2, 90.0]], "interpolation": "linear"},
                   {"name": "lift", "keys": [[0, [0.0, 0.0, 0.0]], [1, [0.0, 2.0, 0.0]]]}],
        "paths": [{"name": "fly", "points": [[5, 1, 0], [0, 1, 5], [-5, 1, 0], [0, 1, -5]], "closed": True,
                   "duration": 4.0, "extrapolate": "loop"}],
        "camera": {"path": "fly", "target": [0, 0, 0]},
    },
    "objects": [
        {"name": "box", "mesh": "cube", "transform": [{"translate": ["fly.x", "lift.y", "fly.z"]},
                                                      {"rotate_y": "turn"}]},
        {"name": "ghost", "mesh": "cube", "alpha": "clamp(time / 2, 0, 1)"},
        {"name": "glow", "mesh": "sphere", "material": {"color": [1, 1, 1]},
         "animate": {"color": ["0.5 + 0.5 * sin(time)", 0.2, 0.1], "shininess": "10 * time"}},
    ],
}


def test_tracks_override_params_and_paths_give_names():
    s = build_scene(BASE)
    env = s.env(1.0)
    assert env["turn"] == pytest.approx(45.0)  # the track wins over [params]
    assert env["lift.y"] == pytest.approx(2.0)
    box = s.collect(1.0)[0]
    path = s.extras["animation"].paths[0].build()
    np.testing.assert_allclose(box.model[:3, 3], [path.position(1.0)[0], 2.0, path.position(1.0)[2]], atol=1e-5)
    np.testing.assert_allclose(box.model[:3, :3] @ [1, 0, 0], [math.cos(math.radians(45)), 0,
                                                               -math.sin(math.radians(45))], atol=1e-6)


def test_fade_and_material_expressions():
    s = build_scene(BASE)
    for t, a in ((0.0, 0.0), (1.0, 0.5), (3.0, 1.0)):
        ghost = s.collect(t)[1]
        assert ghost.material.alpha == pytest.approx(a)
        assert ghost.material.transparent == (a < 1.0)
    glow = s.collect(0.5)[2].material
    assert glow.kd == pytest.approx((0.5 + 0.5 * math.sin(0.5), 0.2, 0.1))
    assert glow.shininess == pytest.approx(5.0)


def test_lights_and_camera_follow_time():
    s = build_scene(BASE)
    l = s.lights_at(s.env(0.5))[0]
    assert l.position == pytest.approx((4 * math.cos(0.5), 3.0, 4 * math.sin(0.5)))
    assert l.direction == pytest.approx((0.0, -1.0, -0.5))
    cam = s.camera_at(s.env(1.0))
    np.testing.assert_allclose(cam.eye, s.extras["animation"].paths[0].build().position(1.0))
    assert cam.target == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("change, match", [
    (lambda d: d["objects"][0]["transform"].__setitem__(1, {"rotate_y": "turnn"}), "unknown name 'turnn'"),
    (lambda d: d["lights"][0].__setitem__("position", ["cos(tme)", 0, 0]), "unknown name 'tme'"),
    (lambda d: d["objects"][1].__setitem__("alpha", "time +"), "does not parse"),
    (lambda d: d["animation"]["camera"].__setitem__("path", "nope"), "no path named 'nope'"),
    (lambda d: d["animation"]["tracks"][0].__setitem__("keys", [[1, 0.0], [0, 1.0]]), "strictly increasing"),
    (lambda d: d["objects"][2]["animate"].__setitem__("wobbel", {}), "unknown key"),
])
def test_bad_scene_input_is_one_line(change, match):
    import copy
    d = copy.deepcopy(BASE)
    change(d)
    with pytest.raises(SceneError, match=match) as e:
        build_scene(d)
    assert "\n" not in str(e.value)

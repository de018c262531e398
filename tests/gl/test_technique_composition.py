"""One program-composition path: an animated object gets what the frame's techniques add, like any other.

Shader animation (section 12.1) is a material feature; an object with a no-op animation
(``wobble`` of amplitude 0) must come out exactly like the same object without it under a
shadow map, inside a mirror (clipped to the mirror's plane) and under weighted transparency.
"""

from __future__ import annotations

import copy
import sys

import numpy as np

from sintesis.geometry import make_primitive
from sintesis.render import Renderer
from sintesis.scene import Light, Material, Node, Scene, build_scene
from sintesis.scene.sections import realism

from ..conftest import EXAMPLES

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

NOOP = {"wobble": {"amplitude": 0.0}}


def render(raw: dict, n: int = 96) -> np.ndarray:
    with Renderer(n, n) as r:
        return r.render(build_scene(copy.deepcopy(raw)))[..., :3].astype(int)


def animated(raw: dict, *names: str) -> dict:
    raw = copy.deepcopy(raw)
    for o in raw["objects"]:
        if o.get("name") in names:
            o["animate"] = NOOP
    return raw


def test_an_animated_receiver_keeps_its_shadow_map_shadow():
    raw = tomllib.loads((EXAMPLES / "scenes" / "ch7_shadow_map.toml").read_text())
    plain, moving = render(raw), render(animated(raw, "ground", "ball"))
    unshadowed = render({k: v for k, v in raw.items() if k != "shadows"})
    shadow = (unshadowed - plain).max(axis=-1) > 20
    assert shadow.sum() > 150  # the ball's shadow on the ground is there ...
    assert np.abs(moving - plain).max() <= 2  # ... and on the animated ground too


MIRROR_SCENE = {
    "render": {"background": [1, 1, 1]},
    "camera": {"eye": [0.3, 1.4, 2.4], "target": [0, 0, 0], "fovy": 45},
    "objects": [
        {"name": "mirror", "mesh": {"primitive": "plane", "size": [2.4, 2.4]}, "color": [0, 1, 0]},
        {"name": "above", "mesh": "cube", "color": [1, 0, 0],
         "transform": [{"translate": [-0.4, 0.45, 0]}, {"scale": 0.5}]},
        # Below the mirror: hidden by it, and its reflection must be clipped away (only what is in
        # front of the mirror is reflected).
        {"name": "below", "mesh": "cube", "color": [0, 0, 1],
         "transform": [{"translate": [0.5, -0.5, 0.2]}, {"scale": 0.5}]},
    ],
    "mirrors": [{"object": "mirror", "alpha": 0.3}],
}


def test_an_animated_object_is_reflected_and_clipped_in_a_mirror():
    plain = render(MIRROR_SCENE)
    moving = render(animated(MIRROR_SCENE, "above", "below"))
    assert np.abs(moving - plain).max() <= 2
    blue = (plain[..., 2] > 150) & (plain[..., 0] < 80) & (plain[..., 1] < 200)
    assert not blue.any()  # the cube below the mirror is neither seen nor reflected
    no_mirror = render({k: v for k, v in MIRROR_SCENE.items() if k != "mirrors"})
    assert (np.abs(no_mirror - plain).max(axis=-1) > 40).sum() > 50  # the red cube's reflection shows


OIT_SCENE = {
    "render": {"background": [1, 1, 1], "transparency": "weighted"},
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "fovy": 40},
    "objects": [
        {"name": "back", "mesh": {"primitive": "plane", "size": 1.2}, "color": [0, 0, 1], "alpha": 0.6,
         "transform": [{"translate": [0.2, 0, -0.3]}, {"rotate_x": 90}]},
        {"name": "front", "mesh": {"primitive": "plane", "size": 1.2}, "color": [1, 0, 0], "alpha": 0.5,
         "transform": [{"translate": [-0.2, 0, 0.3]}, {"rotate_x": 90}]},
    ],
}


def test_an_animated_object_composes_under_weighted_transparency():
    plain = render(OIT_SCENE)
    moving = render(animated(OIT_SCENE, "front"))
    assert np.abs(moving - plain).max() <= 2
    # Where both overlap the weighted average of the two colours shows (neither pure red nor pure blue).
    overlap = plain[48, 48]
    assert overlap[0] > 60 and overlap[2] > 60 and overlap[1] < 120


def test_a_python_feature_dict_is_converted_once_and_the_texture_cache_stays_the_same_size():
    mat = Material(shading="phong", kd=(0.8, 0.8, 0.8), features={"bump": {"kind": "noise", "strength": 2.0}})
    assert isinstance(mat.features["bump"], realism.Bump)  # the scene file's typed value, made once
    noise = mat.features["bump"].texture
    scene = Scene(nodes=[Node("ball", make_primitive("sphere").with_tangents(), mat)],
                  lights=[Light(type="directional", direction=(-1.0, -1.0, -1.0))])
    with Renderer(48, 48) as r:
        first = r.render(scene)
        size = len(r.textures)
        for i in range(100):
            r.render(scene, time=i / 30)
        assert len(r.textures) == size
        assert mat.features["bump"].texture is noise
        plain = Scene(nodes=[Node("ball", make_primitive("sphere").with_tangents(),
                                  Material(shading="phong", kd=(0.8, 0.8, 0.8)))], lights=scene.lights)
        assert np.abs(r.render(plain).astype(int) - first).max() > 10  # the bump is drawn


def test_a_renderer_runs_only_the_techniques_it_is_given():
    from sintesis.passes import TECHNIQUES
    raw = tomllib.loads((EXAMPLES / "scenes" / "ch7_shadow_map.toml").read_text())
    scene = build_scene(raw)
    without_shadows = tuple(t for t in TECHNIQUES if t.name != "shadows")
    with Renderer(96, 96, techniques=without_shadows) as r:
        got = r.render(scene)[..., :3].astype(int)
    unshadowed = render({k: v for k, v in raw.items() if k != "shadows"})
    assert np.abs(got - unshadowed).max() <= 2


POST_SCENE = {
    "render": {"background": [0.9, 0.9, 1.0]},
    "camera": {"eye": [1.5, 1.2, 2.5], "target": [0, 0, 0], "fovy": 45},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
    "objects": [{"mesh": "torus", "material": "gold"},
                {"mesh": "cube", "color": [0.1, 0.6, 0.2], "transform": [{"translate": [0.9, 0.3, 0]},
                                                                        {"scale": 0.4}]}],
}


def test_post_processing_on_the_frames_texture_equals_the_chain_on_the_read_back_image():
    from sintesis import imaging
    post = ["negative", {"effect": "convolve", "kernel": "blur"}, {"effect": "flip", "horizontal": "vertical"},
            {"effect": "swirl", "angle": 90, "radius": 0.4}, "fxaa", {"effect": "scale", "factor": 0.5}]
    with Renderer(80, 64) as r:
        plain = r.render(build_scene(copy.deepcopy(POST_SCENE)))
        raw = copy.deepcopy(POST_SCENE)
        raw["render"]["post"] = post
        on_gpu = r.render(build_scene(raw))
    expected = imaging.apply_post(plain, post)  # the same effects on the numpy image
    assert on_gpu.shape == expected.shape == (32, 40, 4)
    assert np.abs(on_gpu.astype(int) - expected).max() <= 1
    assert np.abs(on_gpu.astype(int) - plain[::2, ::2]).mean() > 20  # the effects did something

"""Chapter 12: animation — shader animation (section 12.1) and GPU particle systems (section 12.3).

Animations are shown as contact sheets: a few frames of the same scene at
fixed times (frame k is drawn at t = k / fps, so the same time is the same
image everywhere).
"""

from __future__ import annotations

import numpy as np

from . import entry, renderer, scaled_scene, scene_path
from .compose import tile


def _frames(name: str, times, size, cols=2, fmt="t = {:g} s") -> np.ndarray:
    from ..scene import load_scene
    scene = scaled_scene(load_scene(scene_path(name)))
    with renderer(*size) as r:
        images = [r.render(scene, time=t) for t in times]
    return tile(images, [fmt.format(t) for t in times], cols=cols)


@entry("figure-12.1", "A mosaic as a particle system: tiles born, alive and gone at random times (figure 12.1)",
       spec=("C12.3",), chapter=12, source="Figure 12.1")
def figure_12_1() -> np.ndarray:
    return _frames("particles_mosaic.toml", (0.6, 1.6, 3.0, 5.0), (124, 93))


@entry("figure-12.2", "Flags in a stadium as a particle system, waving by a noise texture (figure 12.2)",
       spec=("C12.3",), chapter=12, source="Figure 12.2")
def figure_12_2() -> np.ndarray:
    return _frames("particles_flags.toml", (0.5, 1.5, 2.2, 5.0), (124, 84))


@entry("particles-fire-spray", "Particle systems: fire and smoke (analytic), a bouncing spray (simulated)",
       spec=("C12.3",), chapter=12, source="Section 12.3")
def particles_fire_spray() -> np.ndarray:
    from ..scene import load_scene
    fire, spray = load_scene(scene_path("particles_fire.toml")), load_scene(scene_path("particles_fountain.toml"))
    with renderer(82, 110) as r:
        images = [r.render(fire, time=5.0), r.render(spray, time=0.8), r.render(spray, time=4.0)]
    return tile(images, ["fire, smoke", "spray 0.8 s", "spray 4 s"], cols=3)


@entry("listing-12.1", "Shader animation: noise displacement (Listing 12.1), wobble, moving 3D texture, fade, "
       "moving light", spec=("C12.1",), chapter=12, source="Listing 12.1")
def listing_12_1() -> np.ndarray:
    return _frames("anim_shaders.toml", (0.0, 1.0, 2.0, 3.0), (124, 93))


@entry("crane-animated", "The crane animated by keyframe tracks: turning, trolley out and back, load lowered",
       spec=("C12.1", "C3.7"), chapter=12, source="Exercise 3.5, section 12.1")
def crane_animated() -> np.ndarray:
    return _frames("anim_crane.toml", (0.0, 2.0, 4.0, 6.0), (124, 93))


@entry("camera-path", "The camera on a Catmull-Rom path, a cone on a B-spline, both at constant speed",
       spec=("C12.1", "C11.5"), chapter=12, source="Sections 11.4, 12.1")
def camera_path() -> np.ndarray:
    return _frames("anim_camera_path.toml", (0.0, 2.5, 5.0, 7.5), (124, 93))


@entry("listing-12.1-program", "Listing 12.1 as a program file (book:listing-12.1) beside the built-in noise "
       "displacement, at two times", spec=("C13.5", "C12.1"), chapter=12, source="Listing 12.1")
def listing_12_1_program() -> np.ndarray:
    from ..passes.animate import NOISE2D_SIZE
    from ..scene import build_scene
    from ..textures.noise import noise_texture2d
    # ruido: the noise image the built-in animation reads (seed 0), given to the listing as an image.
    ruido = noise_texture2d(NOISE2D_SIZE, seed=0, scale=4, octaves=3, tileable=True)
    s1, s2 = 1.0, 0.35
    ball = {"mesh": {"primitive": "sphere", "segments": 96, "rings": 48},
            "material": {"color": [0.85, 0.25, 0.12], "ks": [0.3, 0.3, 0.3], "shininess": 20.0}}
    base = {"render": {"background": [0.12, 0.13, 0.18]},
            "camera": {"eye": [0.0, 0.5, 3.6], "target": [0.15, 0.15, 0.0], "fovy": 45.0},
            "lights": [{"type": "point", "position": [2.0, 3.0, 4.0], "La": [0.3, 0.3, 0.3]}]}
    # The listing adds tiempo to both noise coordinates and moves the vertex by the texel's (r, g, b)·S2,
    # that is along (1, 1, 1) for a grey noise; the built-in moves it along the normal by the same noise,
    # read at the same coordinates.
    book = build_scene({**base, "programs": {"ondas": {"vertex": "book:listing-12.1", "fragment": "book:listing-12.1",
                                                       "uniforms": {"ruido": ruido, "S1": s1, "S2": s2}}},
                        "objects": [{**ball, "program": "ondas"}]})
    builtin = build_scene({**base, "objects": [{**ball, "animate": {"displace_noise": {"s1": s1, "s2": s2}}}]})
    times = (0.0, 0.25)
    with renderer(124, 100) as r:
        images = [r.render(book, time=t) for t in times] + [r.render(builtin, time=t) for t in times]
    return tile(images, [f"listing 12.1, {t:g} s" for t in times] + [f"built-in, {t:g} s" for t in times],
                cols=2)


@entry("particles-program", "The particle program of section 12.3 (book:particles: the vertex shader decides unborn, "
       "alive or dead from tiempo) beside the built-in one, same particles, at two times",
       spec=("C13.5", "C13.4"), chapter=12, source="Section 12.3")
def particles_program() -> np.ndarray:
    from ..scene import build_scene
    sparks = {"count": 900, "seed": 4, "emitter": {"shape": "disc", "radius": 0.15, "normal": [0, 1, 0]},
              "birth": {"distribution": "even", "min": 0.0, "max": 1.6}, "lifetime": [1.2, 2.0], "loop": True,
              "velocity": {"direction": [0, 1, 0], "speed": [1.6, 2.6], "spread": 18}, "gravity": [0, -2.4, 0],
              "color": [[1.0, 0.9, 0.55, 0.7], [1.0, 0.45, 0.1, 0.5], [0.5, 0.1, 0.05, 0.0]],
              "size": [0.09, 0.04], "sprite": "soft", "noise": {"strength": 0.15, "speed": 0.5},
              "render": "point", "blend": "additive"}
    base = {"render": {"background": [0.03, 0.03, 0.06]}, "camera": {"eye": [0.0, 1.0, 2.9], "target": [0.0, 0.8, 0.0],
                                                                     "fovy": 45.0}}
    book = build_scene({**base, "particles": [{**sparks, "vertex": "book:particles", "fragment": "book:particles"}]})
    builtin = build_scene({**base, "particles": [sparks]})
    times = (0.6, 2.4)
    with renderer(110, 124) as r:
        images = [r.render(book, time=t) for t in times] + [r.render(builtin, time=t) for t in times]
    return tile(images, [f"book, {t:g} s" for t in times] + [f"built-in, {t:g} s" for t in times],
                cols=2)

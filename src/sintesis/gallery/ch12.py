"""Chapter 12: animation — shader animation (section 12.1) and GPU particle systems (section 12.3).

Animations are shown as contact sheets: a few frames of the same scene at
fixed times (frame k is drawn at t = k / fps, so the same time is the same
image everywhere).
"""

from __future__ import annotations

import numpy as np

from . import entry, scene_path
from .compose import tile


def _frames(name: str, times, size, cols=2, fmt="t = {:g} s") -> np.ndarray:
    from ..render import Renderer
    from ..scene import load_scene
    scene = load_scene(scene_path(name))
    with Renderer(*size) as r:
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
    from ..render import Renderer
    from ..scene import load_scene
    fire, spray = load_scene(scene_path("particles_fire.toml")), load_scene(scene_path("particles_fountain.toml"))
    with Renderer(82, 110) as r:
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

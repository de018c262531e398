"""Chapter 1: OpenGL and GLSL — the first program and the minimal shaders."""

from __future__ import annotations

import numpy as np

from . import entry, render_file


@entry("listing-1.2", "Minimal shaders: pass-through vertex, constant red (Listing 1.2)", spec=("C1.3", "C1.5"),
       chapter=1, source="Listing 1.2")
def listing_1_2() -> np.ndarray:
    return render_file("listing_1_2.toml", (128, 128))


@entry("listing-1.1", "First program: a cleared, reshaped viewport (Listing 1.1)", spec=("C1.1", "C1.2"),
       chapter=1, source="Listing 1.1")
def listing_1_1() -> np.ndarray:
    from ..render import render_scene
    from ..scene import Scene
    # The first program only clears the window to a colour: an empty scene.
    return render_scene(Scene(background=(0.2, 0.3, 0.5)), 128, 96)

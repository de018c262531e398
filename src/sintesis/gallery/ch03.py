"""Chapter 3: geometric transformations — the exercises, concatenation order, negative scale, the crane."""

from __future__ import annotations

import numpy as np

from . import entry, render_file


@entry("exercise-3.1", "Negative scale keeps the right faces in front (Exercise 3.1)", spec=("C3.5",), chapter=3,
       source="Exercise 3.1")
def exercise_3_1() -> np.ndarray:
    return render_file("exercise_3_1.toml")


@entry("exercise-3.2", "Three stacked cubes, each half the last (Exercise 3.2)", spec=("C3.6",), chapter=3,
       source="Exercise 3.2")
def exercise_3_2() -> np.ndarray:
    return render_file("exercise_3_2.toml", (192, 192))


@entry("exercise-3.3", "A cone placed by T·R·S (Exercise 3.3)", spec=("C3.6",), chapter=3, source="Exercise 3.3")
def exercise_3_3() -> np.ndarray:
    return render_file("exercise_3_3.toml", (192, 192))


@entry("exercise-3.4", "A scaled sphere from the origin to the line x = y = z (Exercise 3.4)",
       spec=("C3.4", "C3.6"), chapter=3, source="Exercise 3.4")
def exercise_3_4() -> np.ndarray:
    return render_file("exercise_3_4.toml", (192, 192))


@entry("section-3.2-order", "T·S (red) versus S·T (blue): the order of a product matters", spec=("C3.2",),
       chapter=3, source="Section 3.2")
def ts_vs_st() -> np.ndarray:
    return render_file("ts_vs_st.toml")


@entry("exercise-3.5", "The tower crane from unit cubes (Exercise 3.5), three poses", spec=("C3.7",), chapter=3,
       source="Exercise 3.5")
def exercise_3_5() -> np.ndarray:
    from .compose import tile
    poses = [(), ("crane.turn=-30", "crane.trolley=3", "crane.hoist=7"), ("crane.turn=100", "crane.hoist=1")]
    imgs = [render_file("crane.toml", (160, 120), sets) for sets in poses]
    return tile(imgs, ["turn 30, load at 7", "turn −30, trolley 3, lowered", "turn 100, raised"])


def listing_3_1_scene(program: str | None = None):
    """A cube and a squashed sphere, turned and scaled by their model matrices, side by side in the clip cube.

    Listing 3.1 has no camera: M alone takes a vertex to clip coordinates. The ortho view of −1..1 from +Z
    maps x and y to themselves, so the built-in programs, drawn through it, put every vertex at the same
    pixel. The two objects do not overlap: with M alone, clip z is the object's z, not its negation, so
    where convex shapes overlapped the farther one would win the depth test.
    """
    from ..scene import build_scene
    objects = [{"mesh": "cube", "color": [0.3, 0.5, 0.8],
                "transform": [{"translate": [-0.48, 0.0, 0.0]}, {"rotate_x": 25}, {"rotate_y": 35},
                              {"scale": [0.62, 0.46, 0.54]}]},
               {"mesh": {"primitive": "sphere", "segments": 48, "rings": 24}, "color": [0.8, 0.5, 0.3],
                "transform": [{"translate": [0.5, 0.0, 0.0]}, {"rotate_z": 30}, {"scale": [0.42, 0.22, 0.3]}]}]
    for o in objects:
        o["material"] = {"shading": "unlit"}
        if program is not None:
            o["program"] = program
    return build_scene({"render": {"background": [1.0, 1.0, 1.0]},
                        "camera": {"projection": "ortho", "eye": [0.0, 0.0, 2.0], "target": [0.0, 0.0, 0.0],
                                   "left": -1.0, "right": 1.0, "bottom": -1.0, "top": 1.0, "near": 0.5,
                                   "far": 3.5},
                        "objects": objects})


@entry("listing-3.1-program", "Listing 3.1 as a program file (book:listing-3.1): positions by M, normals by N, "
       "beside the built-in unlit program", spec=("C13.5", "C3.3"), chapter=3, source="Listing 3.1")
def listing_3_1_program() -> np.ndarray:
    from ..render import render_scene
    from .compose import tile
    imgs = [render_scene(listing_3_1_scene("book:listing-3.1"), 160, 160), render_scene(listing_3_1_scene(), 160, 160)]
    return tile(imgs, ["book:listing-3.1", "built-in unlit"])


@entry("figure-3.2", "Objects made by transforming primitives: a table and a snowman (figure 3.2)",
       spec=("C3.1", "C3.6"), chapter=3, source="Figure 3.2")
def figure_3_2() -> np.ndarray:
    return render_file("transformed_objects.toml", (256, 192), samples=4)


@entry("figure-3.3", "The crane's scheme (figure 3.3): each node's local frame and name drawn by the teaching "
       "overlays", spec=("C13.7", "C3.7"), chapter=3, source="Figure 3.3")
def figure_3_3() -> np.ndarray:
    """examples/scenes/debug_crane_frames.toml: the crane of Exercise 3.5 with ``[debug]`` frames and labels,
    at its own size (the labels need the pixels)."""
    from ..render import render_scene
    from ..scene import load_scene
    from . import scene_path
    return render_scene(load_scene(scene_path("debug_crane_frames.toml")))

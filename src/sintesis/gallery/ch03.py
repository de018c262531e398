"""Chapter 3: geometric transformations — the exercises, concatenation order, negative scale, the crane."""

from __future__ import annotations

import numpy as np

from . import entry, render, render_file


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
    from .compose import tile
    imgs = [render(listing_3_1_scene("book:listing-3.1"), 160, 160), render(listing_3_1_scene(), 160, 160)]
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
    from ..scene import load_scene
    from . import scene_path
    return render(load_scene(scene_path("debug_crane_frames.toml")))


@entry("figure-3.1", "A polygon and its normal n; after a non-uniform scale, M·n is no longer perpendicular and "
       "the normal matrix's N·n is (figure 3.1, section 3.3)", spec=("C3.3", "C13.7"), chapter=3,
       source="Figure 3.1")
def figure_3_1() -> np.ndarray:
    from .. import transforms as T
    from ..scene import build_scene
    from .compose import tile
    # A triangle in a plane that contains the view axis, tilted 30° in XY: seen almost edge-on, like
    # the book's drawing, with its normal n = (−sin 30°, cos 30°, 0) in the picture's plane. The right
    # panel scales it by M = S(2, 0.5, 1): the polygon flattens, M·n leans over with it (grey), and
    # the normal matrix N = (M⁻¹)ᵀ keeps the drawn normal perpendicular (magenta, [debug] normals).
    a = np.radians(30.0)
    d = np.array([np.cos(a), np.sin(a), 0.0])
    tri = np.array([0.7 * d + [0, 0, -0.4], -0.7 * d + [0, 0, -0.4], [0.0, 0.0, 0.6]])  # wound so n faces up
    n = np.array([-np.sin(a), np.cos(a), 0.0])
    length = 0.7

    def panel(M, wrong: bool):
        centre = M[:3, :3] @ tri.mean(axis=0)
        good = T.normal_matrix(M) @ n
        tip = centre + length * good / np.linalg.norm(good)
        objects = [{"name": "polygon", "mesh": {"positions": tri.tolist()}, "double_sided": True,
                    "material": {"color": [0.55, 0.7, 0.95], "shading": "unlit"},
                    "transform": [{"scale": [float(M[0, 0]), float(M[1, 1]), float(M[2, 2])]}]}]
        labels = [{"text": "N·n" if wrong else "n", "at": tip.tolist(), "color": [0.85, 0.0, 0.85]}]
        if wrong:  # the normal transformed like a position
            bad = M[:3, :3] @ n
            end = centre + length * bad / np.linalg.norm(bad)
            objects.append({"name": "M·n", "mesh": {"positions": [centre.tolist(), end.tolist()], "mode": "lines"},
                            "material": {"color": [0.15, 0.15, 0.15], "shading": "unlit"}})
            labels.append({"text": "M·n", "at": end.tolist(), "color": [0.3, 0.3, 0.3]})
        scene = {"render": {"background": [1.0, 1.0, 1.0]},
                 "camera": {"projection": "ortho", "eye": [0.6, 0.5, 5.0], "target": [0.0, 0.0, 0.0],
                            "height": 1.2},
                 "objects": objects,
                 "debug": {"normals": {"objects": ["polygon"], "kind": "face", "length": length},
                           "labels": labels, "width": 3.0}}
        return render(build_scene(scene), 224, 224)

    S = np.diag([2.0, 0.5, 1.0, 1.0])
    return tile([panel(np.eye(4), False), panel(S, True)],
                ["a polygon and its normal n", "scaled by (2, 0.5, 1): N·n and M·n"])

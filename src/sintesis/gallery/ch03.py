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

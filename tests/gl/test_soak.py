"""GL resources are owned and released: many frames and many scenes leave no GL objects and little memory.

The normal suite runs a reduced soak; ``make soak`` runs the full one
(10,000 frames, 1,000 scenes; SINTESIS_SOAK_FRAMES / SINTESIS_SOAK_SCENES).
"""

from __future__ import annotations

import gc
import os
import resource

import pytest

from sintesis.gl.context import count_objects
from sintesis.render import Renderer
from sintesis.scene import load_scene

from ..conftest import EXAMPLES

SCENES = ["crane.toml", "exercise_2_1.toml", "exercise_3_4.toml", "depth_test.toml", "ts_vs_st.toml"]


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2 ** 20


def soak_frames(n):
    scene = load_scene(EXAMPLES / "scenes" / "crane.toml")
    with Renderer(64, 48) as r:
        for k in range(20):  # warm up: programs, buffers, allocator pools
            r.render(scene, time=k / 24)
        gc.collect()
        before_rss, before_gl = rss_mb(), count_objects()
        for k in range(n):
            r.render(scene, time=k / 24)
        gc.collect()
        after_rss, after_gl = rss_mb(), count_objects()
    return after_rss - before_rss, before_gl, after_gl


def soak_scenes(n):
    base = count_objects()
    for k in range(3):  # warm up
        with Renderer(32, 24) as r:
            r.render(load_scene(EXAMPLES / "scenes" / SCENES[k % len(SCENES)]))
    gc.collect()
    before = rss_mb()
    for k in range(n):
        scene = load_scene(EXAMPLES / "scenes" / SCENES[k % len(SCENES)])
        with Renderer(32, 24) as r:
            r.render(scene)
        del scene
    gc.collect()
    return rss_mb() - before, base, count_objects()


def test_frames_do_not_leak():
    grown, before, after = soak_frames(int(os.environ.get("SINTESIS_SOAK_FRAMES_QUICK", "300")))
    assert after == before, f"GL objects changed over the frames: {before} → {after}"
    assert grown < 5.0, f"resident memory grew {grown:.1f} MB"


def test_scenes_leave_no_gl_objects_behind():
    grown, base, after = soak_scenes(int(os.environ.get("SINTESIS_SOAK_SCENES_QUICK", "25")))
    assert after == base, f"GL objects left behind: {base} → {after}"
    assert grown < 5.0, f"resident memory grew {grown:.1f} MB"


@pytest.mark.slow
def test_soak_10000_frames():
    grown, before, after = soak_frames(int(os.environ.get("SINTESIS_SOAK_FRAMES", "10000")))
    assert after == before
    assert grown < 5.0, f"resident memory grew {grown:.1f} MB"


@pytest.mark.slow
def test_soak_1000_scenes():
    grown, base, after = soak_scenes(int(os.environ.get("SINTESIS_SOAK_SCENES", "1000")))
    assert after == base
    assert grown < 5.0, f"resident memory grew {grown:.1f} MB"


def test_object_count_sees_a_leak(ctx):
    before = count_objects()
    buf = ctx.buffer(reserve=64)
    tex = ctx.texture((4, 4), 4)
    during = count_objects()
    buf.release()
    tex.release()
    assert during["Buffer"] == before["Buffer"] + 1 and during["Texture"] == before["Texture"] + 1
    assert count_objects() == before

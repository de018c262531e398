"""GPU particles (section 12.3): born / alive / dead decided in the vertex shader, counted in pixels.

An 8×8 grid of particles, each a 4×4-pixel white square in its own 8×8-pixel
cell (orthographic camera, 64×64 image), particle i born at 0.1·i and living
L seconds: the lit pixels at time t must be 16 × #{i : 0.1·i ≤ t < 0.1·i + L},
and each cell must be lit exactly when its particle is alive.
"""

import numpy as np
import pytest

from sintesis.animation.particles import ParticleSystem
from sintesis.render import Renderer
from sintesis.passes.particles import PARTICLES
from sintesis.scene import build_scene

N, L = 64, 1.0
TIMES = [0.05, 0.35, 2.05, 5.55, 6.95, 7.45, 9.0]


def grid_scene(**particles):
    p = {"count": N, "emitter": {"shape": "grid", "cells": [8, 8], "size": [8, 8, 0], "normal": [0, 0, 1]},
         "birth": {"distribution": "even", "min": 0.0, "max": 6.4}, "lifetime": L, "velocity": {"speed": 0.0},
         "color": [[1, 1, 1, 1]], "size": [0.5], "sprite": "square", "blend": "additive"}
    p.update(particles)
    return build_scene({
        "render": {"size": [64, 64], "background": [0, 0, 0]},
        "camera": {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -4, "right": 4,
                   "bottom": -4, "top": 4, "near": 0.1, "far": 10},
        "particles": [p],
    })


def lit(img):
    return img[..., :3].max(axis=2) > 127


def cell_lit(img):
    # the centre pixel of particle i's square: column 8c + 4, row 8r + 4 (row 0 at the top)
    m = lit(img)
    return np.array([m[8 * (i // 8) + 4, 8 * (i % 8) + 4] for i in range(N)])


def expected(t, loop=False):
    birth = np.arange(N) * 0.1
    age = t - birth
    if loop:
        age = np.where(age >= 0, np.mod(age, L), age)
    return (age >= 0) & (age < L)


@pytest.mark.parametrize("render", ["billboard", "point", "quad"])
def test_born_alive_dead_by_lit_pixels(render):
    scene = grid_scene(render=render)
    with Renderer(64, 64) as r:
        for t in TIMES:
            img = r.render(scene, time=t)
            alive = expected(t)
            assert lit(img).sum() == 16 * alive.sum(), f"t={t}"
            np.testing.assert_array_equal(cell_lit(img), alive)


def test_loop_rebirth_and_simulate_mode_agree_with_the_analytic_count():
    with Renderer(64, 64) as r:
        looped = grid_scene(loop=True)
        for t in (0.35, 3.05, 8.15, 20.05):
            np.testing.assert_array_equal(cell_lit(r.render(looped, time=t)), expected(t, loop=True))
        sim = grid_scene(mode="simulate")
        for t in (2.05, 0.35, 5.55):  # out of order on purpose: the simulation restarts
            img = r.render(sim, time=t)
            assert lit(img).sum() == 16 * expected(t).sum()


def test_motion_follows_velocity_and_gravity():
    # One particle thrown along +x under gravity: its square's centre lands on p0 + v·t + ½·g·t².
    scene = grid_scene(count=1, emitter={"shape": "point", "center": [-3, 2, 0]}, birth=0.0, lifetime=10.0,
                       velocity={"direction": [1, 0, 0], "speed": 2.0}, gravity=[0, -2, 0], size=[0.25])
    with Renderer(64, 64) as r:
        for t in (0.5, 1.0, 1.5):
            ys, xs = np.nonzero(lit(r.render(scene, time=t)))
            x, y = -3 + 2 * t, 2 - t * t
            assert xs.mean() + 0.5 == pytest.approx((x + 4) * 8, abs=0.51)
            assert ys.mean() + 0.5 == pytest.approx((4 - y) * 8, abs=0.51)


def test_simulated_particles_bounce_on_the_ground():
    # Fired downwards from y = 2 onto the ground y = −1: no particle ever below it, some resting on it.
    scene = grid_scene(count=200, mode="simulate", emitter={"shape": "box", "center": [0, 2, 0], "size": [6, 1, 0]},
                       birth=[0.0, 0.5], lifetime=20.0, velocity={"direction": [0, -1, 0], "speed": [1.0, 4.0]},
                       gravity=[0, -9.8, 0], simulate={"ground": -1.0, "restitution": 0.3, "dt": 1 / 240}, size=[0.25])
    ground_row = int((4 - (-1)) * 8)  # pixel row of y = −1
    with Renderer(64, 64) as r:
        for t in (0.9, 2.5, 4.0):
            m = lit(r.render(scene, time=t))
            assert not m[ground_row + 1:].any(), f"a particle fell through the ground at t={t}"
        assert m[ground_row - 2:ground_row + 1].sum() > 50  # at rest on the ground by now


def test_particles_are_uploaded_once_and_frames_only_set_uniforms(monkeypatch):
    calls = []
    orig = ParticleSystem.from_section.__func__

    def counting(cls, *a, **k):
        calls.append(1)
        return orig(cls, *a, **k)
    monkeypatch.setattr(ParticleSystem, "from_section", classmethod(counting))
    scene = grid_scene()
    with Renderer(64, 64) as r:
        r.render(scene, time=0.5)
        gpu = next(iter(r.technique_state(PARTICLES).systems.values()))
        buffers = dict(gpu.buffers)
        writes = []
        for b in buffers.values():
            monkeypatch.setattr(b, "write", lambda *a, **k: writes.append(1), raising=False)
        for t in (1.0, 2.0, 3.0):
            r.render(scene, time=t)
        assert len(calls) == 1 and gpu.buffers == buffers and not writes


def test_python_particle_system_in_extras():
    from sintesis.scene import Camera, Scene
    ps = ParticleSystem(position=[[0, 0, 0], [1, 1, 0]], velocity=np.zeros((2, 3)), birth=[0.0, 1.0],
                        lifetime=[5.0, 5.0], size_stops=[0.5], sprite="square", render="point")
    scene = Scene(camera=Camera(projection="ortho", eye=(0, 0, 5), target=(0, 0, 0), left=-4, right=4, bottom=-4,
                                top=4), background=(0, 0, 0), extras={"particles": [ps]})
    with Renderer(64, 64) as r:
        assert lit(r.render(scene, time=0.5)).sum() == 16
        assert lit(r.render(scene, time=1.5)).sum() == 32


def test_sprite_texture_shapes_each_particle(tmp_path):
    from sintesis.images import write_image
    tex = np.zeros((4, 4, 4), np.uint8)
    tex[:, 2:] = 255  # right half opaque white, left half transparent
    write_image(tmp_path / "half.png", tex)
    raw = {"render": {"size": [64, 64], "background": [0, 0, 0]},
           "camera": {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -4, "right": 4,
                      "bottom": -4, "top": 4},
           "particles": [{"count": 64, "emitter": {"shape": "grid", "cells": [8, 8], "size": [8, 8, 0],
                                                    "normal": [0, 0, 1]}, "birth": 0.0, "lifetime": 10.0,
                          "velocity": {"speed": 0.0}, "size": [0.5], "sprite": "square", "texture": "half.png",
                          "blend": "alpha"}]}
    sc = build_scene(raw, tmp_path / "scene.toml")
    with Renderer(64, 64) as r:
        m = lit(r.render(sc, time=1.0))
    assert m.sum() == 64 * 8
    assert m[4, 4:6].all() and not m[4, 2:4].any()  # first square: pixels 2..5, right half lit


def test_noise_texture_moves_living_particles_within_its_strength():
    strength = 0.5
    scene = grid_scene(count=1, emitter={"shape": "point", "center": [0, 0, 0]}, birth=0.0, lifetime=10.0,
                       size=[0.25], noise={"strength": strength, "speed": 0.7})
    with Renderer(64, 64) as r:
        offsets = []
        for t in (0.0, 1.5, 2.5, 3.5):
            ys, xs = np.nonzero(lit(r.render(scene, time=t)))
            offsets.append(((xs.mean() + 0.5) / 8 - 4, 4 - (ys.mean() + 0.5) / 8))
    offsets = np.array(offsets)
    np.testing.assert_allclose(offsets[0], 0.0, atol=1 / 16)  # age 0: at the emitter
    assert np.all(np.abs(offsets[1:]) <= strength + 1 / 16)
    assert np.linalg.norm(offsets[1:] - offsets[1], axis=1).max() > 0.05  # and it keeps moving with time

"""Particle data made once on the CPU: emitters, distributions, births and deaths (section 12.3)."""

import numpy as np
import pytest
from pydantic import ValidationError

from sintesis.animation.particles import ParticleSystem, plane_basis
from sintesis.scene.sections.animation import MAX_PARTICLES, ParticleSection
from sintesis.errors import ParameterError


def make(**kw):
    return ParticleSystem.from_section(ParticleSection(**kw))


def test_same_seed_same_particles_other_seed_other():
    a, b = make(count=500, seed=3, emitter={"shape": "sphere"}), make(count=500, seed=3, emitter={"shape": "sphere"})
    c = make(count=500, seed=4, emitter={"shape": "sphere"})
    np.testing.assert_array_equal(a.position, b.position)
    np.testing.assert_array_equal(a.birth, b.birth)
    assert not np.allclose(a.position, c.position)


def test_emitter_shapes_stay_inside():
    c = np.array([1.0, 2.0, 3.0])
    d = make(count=4000, emitter={"shape": "disc", "center": list(c), "radius": 2.0, "normal": [0, 0, 1]})
    r = d.position - c
    assert np.all(np.abs(r[:, 2]) < 1e-6) and np.linalg.norm(r, axis=1).max() <= 2.0 + 1e-5
    # uniform over the area: half the points within radius R/√2
    assert abs(np.mean(np.linalg.norm(r, axis=1) < 2.0 / np.sqrt(2)) - 0.5) < 0.03
    s = make(count=4000, emitter={"shape": "sphere", "center": list(c), "radius": 1.5, "surface": True})
    np.testing.assert_allclose(np.linalg.norm(s.position - c, axis=1), 1.5, rtol=1e-5)
    b = make(count=4000, emitter={"shape": "box", "center": list(c), "size": [2, 4, 6]})
    assert np.all(np.abs(b.position - c) <= np.array([1, 2, 3]) + 1e-6)
    p = make(count=10, emitter={"shape": "point", "center": list(c)})
    np.testing.assert_allclose(p.position, np.tile(c, (10, 1)))


def test_grid_emitter_rows_from_the_top():
    g = make(count=6, emitter={"shape": "grid", "cells": [3, 2], "size": [3, 2, 1], "normal": [0, 0, 1]})
    np.testing.assert_allclose(g.position[:, :2], [[-1, 0.5], [0, 0.5], [1, 0.5], [-1, -0.5], [0, -0.5], [1, -0.5]],
                               atol=1e-6)
    with pytest.raises(ValidationError, match="count"):
        ParticleSection(count=5, emitter={"shape": "grid", "cells": [3, 2]})


def test_plane_basis_is_right_handed():
    for n in ([0, 0, 1], [0, 1, 0], [1, 2, 3], [0, -1, 0]):
        a, b = plane_basis(n)
        nn = np.asarray(n, float) / np.linalg.norm(n)
        np.testing.assert_allclose(np.cross(a, b), nn, atol=1e-12)
    np.testing.assert_allclose(plane_basis([0, 0, 1])[0], [1, 0, 0])


def test_distributions():
    even = make(count=10, birth={"distribution": "even", "min": 0.0, "max": 5.0})
    np.testing.assert_allclose(even.birth, np.arange(10) * 0.5)
    uni = make(count=5000, lifetime=[1.0, 3.0])
    assert 1.0 <= uni.lifetime.min() and uni.lifetime.max() <= 3.0 and abs(uni.lifetime.mean() - 2.0) < 0.05
    nor = make(count=5000, lifetime={"distribution": "normal", "mean": 2.0, "std": 0.5, "min": 1.5})
    assert nor.lifetime.min() >= 1.5 and abs(np.median(nor.lifetime) - 2.0) < 0.05
    const = make(count=3, birth={"distribution": "constant", "value": 1.25})
    np.testing.assert_allclose(const.birth, 1.25)


def test_velocity_cone_spread():
    s = make(count=5000, velocity={"direction": [0, 0, 2], "speed": 3.0, "spread": 30})
    speed = np.linalg.norm(s.velocity, axis=1)
    np.testing.assert_allclose(speed, 3.0, rtol=1e-5)
    cos = s.velocity[:, 2] / speed
    assert cos.min() >= np.cos(np.radians(30)) - 1e-5 and cos.max() <= 1 + 1e-6
    radial = make(count=100, emitter={"shape": "sphere", "surface": True}, velocity={"radial": True, "speed": 1.0})
    np.testing.assert_allclose(radial.velocity, radial.position, atol=1e-5)


def test_alive_matches_birth_and_lifetime():
    s = make(count=10, birth={"distribution": "even", "min": 0.0, "max": 10.0}, lifetime=2.5)
    for t in (0.5, 3.2, 9.9, 12.0, 13.0):
        expected = (s.birth <= t) & (t < s.birth + 2.5)
        np.testing.assert_array_equal(s.alive(t), expected)
    looped = ParticleSystem.from_section(ParticleSection(count=10, birth={"distribution": "even", "min": 0.0,
                                                                          "max": 10.0}, lifetime=2.5, loop=True))
    assert looped.alive(50.0).all() and looped.alive(0.5).sum() == 1


def test_analytic_positions():
    s = make(count=3, velocity={"direction": [1, 0, 0], "speed": 2.0}, gravity=[0, -10, 0], birth=1.0)
    np.testing.assert_allclose(s.positions(2.0), [[2.0, -5.0, 0.0]] * 3, atol=1e-5)
    np.testing.assert_allclose(s.positions(0.0), 0.0, atol=1e-7)  # unborn: at the emitter


@pytest.mark.parametrize("kw, match", [
    ({"count": MAX_PARTICLES + 1}, "limit of 10,000,000"),
    ({"count": 0}, "greater than or equal to 1"),
    ({"birth": [2.0, 1.0]}, "max < min"),
    ({"lifetime": {"distribution": "poisson"}}, "distribution"),
    ({"lifetime": {"distribution": "normal", "mean": 1.0}}, "std"),
    ({"velocity": {"speed": "fast"}}, "velocity"),
    ({"color": []}, "color over life"),
    ({"size": [-1.0]}, "size over life"),
    ({"render": "mesh"}, "render"),
    ({"mode": "simulate", "wave": {}}, "wave"),
])
def test_bad_sections(kw, match):
    with pytest.raises(ValidationError, match=match):
        ParticleSection(**kw)


def test_direct_arrays_are_checked():
    with pytest.raises(ParameterError, match="lifetime"):
        ParticleSystem(position=np.zeros((2, 3)), velocity=np.zeros((2, 3)), birth=[0, 0], lifetime=[1, 0])
    with pytest.raises(ParameterError, match="rows"):
        ParticleSystem(position=np.zeros((2, 3)), velocity=np.zeros((3, 3)), birth=[0, 0], lifetime=[1, 1])

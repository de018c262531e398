"""Instanced drawing of objects that share a mesh and a material gives the same pixels as one draw each."""

import numpy as np
import pytest

from sintesis import transforms as T
from sintesis.geometry import make_primitive
from sintesis.render import Renderer, batching
from sintesis.render.batching import normal_matrices
from sintesis.scene import Camera, Light, Material, Node, Scene


def grid_scene(mirror_some=False):
    cube, ball = make_primitive("cube"), make_primitive("sphere", segments=12, rings=6)
    red = Material(shading="phong", color=(0.9, 0.2, 0.1), ks=(0.5, 0.5, 0.5))
    blue = Material(shading="gouraud", color=(0.1, 0.3, 0.9))
    flat = Material(color=(0.1, 0.8, 0.2))
    nodes = []
    for i in range(6):
        for j in range(6):
            mesh, mat = ((cube, red), (ball, blue), (cube, flat))[(i + j) % 3]
            m = T.translate([i * 1.3 - 3.2, j * 1.3 - 3.2, 0]) @ T.rotate(0.3 * i + 0.2 * j, [1, 1, 0]) @ T.scale(0.5)
            if mirror_some and i % 2:
                m = m @ T.scale([-1, 1, 1])
            nodes.append(Node(f"n{i}{j}", mesh, mat, m))
    return Scene(nodes=nodes, camera=Camera(eye=(2, 3, 12), fovy=45),
                 lights=[Light(type="point", position=(4, 5, 8))], background=(1, 1, 1))


@pytest.mark.parametrize("mirror_some", [False, True])
def test_instanced_equals_single_draws(monkeypatch, mirror_some):
    sc = grid_scene(mirror_some)
    with Renderer(96, 96) as r:
        instanced = r.render(sc)
        monkeypatch.setattr(batching, "MIN_INSTANCES", 10 ** 9)
        single = r.render(sc)
    assert np.abs(instanced.astype(int) - single.astype(int)).max() <= 1
    assert (instanced[..., :3] != 255).any(axis=-1).mean() > 0.1  # something was drawn


def test_vectorised_normal_matrices_equal_the_single_one():
    rng = np.random.default_rng(3)
    ms = np.stack([T.rotate(rng.uniform(-3, 3), rng.uniform(-1, 1, 3)) @ T.scale(rng.uniform(-2, 2, 3))
                   for _ in range(50)])
    np.testing.assert_allclose(normal_matrices(ms), np.stack([T.normal_matrix(m) for m in ms]), rtol=1e-5, atol=1e-6)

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
    flat = Material(color=(0.1, 0.8, 0.2), shading="unlit")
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


def render_counting(monkeypatch, sc, min_instances=None):
    """The image of ``sc`` from a fresh renderer, and how many instanced and single draws made it."""
    from sintesis.gl.resources import GpuMesh
    counts = {"instanced": 0, "single": 0}
    real_inst, real_single = GpuMesh.render_instanced, GpuMesh.render

    def inst(self, *a, **k):
        counts["instanced"] += 1
        return real_inst(self, *a, **k)

    def single(self, *a, **k):
        counts["single"] += 1
        return real_single(self, *a, **k)
    with monkeypatch.context() as m:
        m.setattr(GpuMesh, "render_instanced", inst)
        m.setattr(GpuMesh, "render", single)
        if min_instances is not None:
            m.setattr(batching, "MIN_INSTANCES", min_instances)
        with Renderer(96, 96) as r:  # a fresh renderer: no batching plan kept from another run
            return r.render(sc), counts


@pytest.mark.parametrize("mirror_some", [False, True])
def test_instanced_equals_single_draws(monkeypatch, mirror_some):
    sc = grid_scene(mirror_some)
    instanced, n_inst = render_counting(monkeypatch, sc)
    single, n_single = render_counting(monkeypatch, sc, min_instances=10 ** 9)
    assert n_inst["instanced"] >= 3 and n_single == {"instanced": 0, "single": 36}
    assert np.abs(instanced.astype(int) - single.astype(int)).max() <= 1
    assert (instanced[..., :3] != 255).any(axis=-1).mean() > 0.1  # something was drawn


def test_objects_differing_only_in_phong_terms_share_a_draw(monkeypatch):
    """Each cube its own colour, ks and shininess: one instanced draw, each instance with its material."""
    cube = make_primitive("cube")
    rng = np.random.default_rng(5)
    nodes = [Node(f"c{i}", cube, Material(shading=shading, color=tuple(rng.uniform(0.1, 1.0, 3)),
                                          ks=tuple(rng.uniform(0, 0.8, 3)), shininess=float(rng.uniform(5, 80))),
                  T.translate([i % 5 * 1.4 - 2.8, i // 5 * 1.4 - 2.8, 0]) @ T.rotate(0.4 * i, [1, 1, 0]) @ T.scale(0.5))
             for i in range(25) for shading in ["phong" if i % 2 else "gouraud"]]
    sc = Scene(nodes=nodes, camera=Camera(eye=(1, 2, 11), fovy=45), lights=[Light(type="point", position=(4, 5, 8))],
               background=(1, 1, 1))
    instanced, n_inst = render_counting(monkeypatch, sc)
    single, n_single = render_counting(monkeypatch, sc, min_instances=10 ** 9)
    assert n_inst == {"instanced": 2, "single": 0}  # one per shading
    assert n_single["single"] == 25
    assert np.abs(instanced.astype(int) - single.astype(int)).max() <= 1
    colours = {tuple(c) for c in instanced[..., :3].reshape(-1, 3)[::7]}
    assert len(colours) > 50  # 25 different materials, shaded


def test_vectorised_normal_matrices_equal_the_single_one():
    rng = np.random.default_rng(3)
    ms = np.stack([T.rotate(rng.uniform(-3, 3), rng.uniform(-1, 1, 3)) @ T.scale(rng.uniform(-2, 2, 3))
                   for _ in range(50)])
    np.testing.assert_allclose(normal_matrices(ms), np.stack([T.normal_matrix(m) for m in ms]), rtol=1e-5, atol=1e-6)

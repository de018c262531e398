"""Static scenes are flattened and batched once; every change to the scene graph is still seen.

The revision counter (sintesis.scene.revision) decides when Scene.collect and the
batching plan may reuse the last frame's work. Each test changes the scene one way
between two renders and checks the pixels against a renderer that never saw the
first version (a fresh Renderer and a fresh copy of the scene).
"""

import copy

import numpy as np
import pytest

from sintesis import transforms as T
from sintesis.geometry import make_primitive
from sintesis.render import Renderer
from sintesis.scene import Camera, Light, Material, Node, Scene
from sintesis.scene import revision

SIZE = (96, 72)


def cubes_scene(n=12):
    cube = make_primitive("cube")
    mat = Material(shading="phong", color=(0.8, 0.3, 0.2), ks=(0.4, 0.4, 0.4))
    nodes = [Node(f"c{i}", cube, mat, T.translate([(i % 4) * 1.5 - 2.25, (i // 4) * 1.5 - 1.5, 0]) @ T.scale(0.5))
             for i in range(n)]
    return Scene(nodes=nodes, camera=Camera(eye=(0, 0, 9), fovy=50), background=(1, 1, 1),
                 lights=[Light(type="point", position=(3, 4, 8))])


def fresh(scene):
    with Renderer(*SIZE) as r:
        return r.render(copy.deepcopy(scene))


def test_a_static_scene_is_collected_once():
    sc = cubes_scene()
    a, b = sc.collect(), sc.collect()
    assert a is not b and len(a) == 12
    assert all(x is y for x, y in zip(a, b))  # the same items, in a new list


def test_an_expression_is_evaluated_every_frame():
    sc = cubes_scene(2)
    sc.nodes[0].transform = [("translate", ["time", 0, 0])]
    x0 = sc.collect(time=0.0)[0].model[0, 3]
    x1 = sc.collect(time=1.5)[0].model[0, 3]
    assert (x0, x1) == (0.0, 1.5)


def test_an_expression_visibility_is_evaluated_every_frame():
    sc = cubes_scene(2)
    sc.nodes[1].visible = "time < 1"
    assert len(sc.collect(time=0.0)) == 2 and len(sc.collect(time=2.0)) == 1


CHANGES = {
    "assign a transform": lambda sc: setattr(sc.nodes[3], "transform", T.translate([0.5, 2.0, 1.0])),
    "assign a material field": lambda sc: setattr(sc.nodes[0].material, "kd", (0.1, 0.9, 0.1)),
    "give one node its own material": lambda sc: setattr(sc.nodes[5], "material",
                                                          Material(shading="phong", color=(0.1, 0.2, 0.9))),
    "append a node": lambda sc: sc.nodes.append(Node("extra", make_primitive("sphere"), Material(color=(0, 0, 0)),
                                                     T.translate([0, 0, 2]) @ T.scale(0.7))),
    "remove a node": lambda sc: sc.nodes.pop(2),
    "add a child": lambda sc: sc.nodes[4].children.append(Node("kid", make_primitive("cube"),
                                                               Material(color=(0, 0, 1)), T.translate([0, 1.2, 0]))),
    "hide a node": lambda sc: setattr(sc.nodes[7], "visible", False),
    "swap a mesh": lambda sc: setattr(sc.nodes[1], "mesh", make_primitive("sphere")),
    "make a material double-sided": lambda sc: sc.nodes[0].material.__setattr__("double_sided", True),
    "edit a material's features": lambda sc: sc.nodes[0].material.features.__setitem__("lattice", {"repeat": [2, 2], "size": [0.3, 0.3]}),
}


@pytest.mark.parametrize("change", sorted(CHANGES))
def test_a_change_between_frames_is_drawn(change):
    sc = cubes_scene()
    with Renderer(*SIZE) as r:
        before = r.render(sc)
        assert np.array_equal(r.render(sc), before)  # the reused plan draws the same frame
        CHANGES[change](sc)
        after = r.render(sc)
    expected = fresh(sc)
    assert np.array_equal(after, expected), change
    if change != "make a material double-sided":  # closed cubes look the same from outside
        assert not np.array_equal(after, before), f"{change}: nothing changed in the picture"


def test_the_plan_is_reused_while_nothing_changes():
    sc = cubes_scene()
    with Renderer(*SIZE) as r:
        r.render(sc)
        plans = r.batches.plans
        plan = next(iter(plans.values()))
        r.render(sc)
        assert next(iter(plans.values())) is plan
        rev = revision.current()
        sc.nodes[0].name = "renamed"
        assert revision.current() > rev
        r.render(sc)
        assert next(iter(plans.values())) is not plan


def test_tracked_containers_survive_reassignment():
    n = Node("a")
    n.children = [Node("b")]
    rev = revision.current()
    n.children.append(Node("c"))
    assert revision.current() > rev
    assert isinstance(n.children, revision.TrackedList) and isinstance(Material().features, revision.TrackedDict)


def test_read_without_copy_is_the_same_image():
    sc = cubes_scene()
    with Renderer(*SIZE) as r:
        img = r.render(sc)
        view = r.render(sc, copy=False)
        assert np.array_equal(view, img)
        assert view.base is not None and img.base is None  # a view of the readback buffer, and a fresh array
        assert np.array_equal(r.target.read_depth(copy=False), r.target.read_depth())


def test_multisampled_depth_reads_the_resolve():
    sc = cubes_scene()
    with Renderer(*SIZE) as plain, Renderer(*SIZE, samples=4) as msaa:
        plain.render(sc)
        msaa.render(sc)
        d0, d4 = plain.target.read_depth(), msaa.target.read_depth()
    covered = d0 < 1.0
    assert 0.02 < covered.mean() < 0.9
    inner = covered & np.roll(covered, 1, 0) & np.roll(covered, -1, 0) & np.roll(covered, 1, 1) & np.roll(covered, -1, 1)
    assert np.abs(d4[inner] - d0[inner]).max() < 1e-3  # away from edges the resolved depth is the surface's


def test_copies_and_pickles_carry_no_per_frame_cache():
    import pickle
    sc = cubes_scene()
    sc.collect()
    assert "_collect_cache" in sc.__dict__
    for other in (copy.deepcopy(sc), pickle.loads(pickle.dumps(sc))):
        assert "_collect_cache" not in other.__dict__ and isinstance(other.nodes, revision.TrackedList)
        assert len(other.collect()) == 12

"""The fast scene loader builds the scene the plain one built: the same node tree, matrices and materials.

The plain loader is the fast one with every shortcut put back the way it was
(``reference_loader``): a material made per object through ``Material(...)``
and ``dataclasses.replace``, ``Node(...)``, no material cache, each transform
a numpy product of ``op_matrix`` matrices. World matrices are also checked
against PyGLM, and the parsed document against the standard library's tomllib.
"""

from __future__ import annotations

import contextlib
import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest

from sintesis.errors import SintesisError

from sintesis.scene import loader, material as material_mod, node as node_mod, tomltext
from sintesis.scene.material import Material
from sintesis.scene.node import Node, op_matrix

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

SCENE = """
[camera]
eye = [6, 5, 9]

[[lights]]
type = "point"
position = [4, 6, 8]

[materials.m]
color = [0.8, 0.5, 0.3]
ks = [0.5, 0.5, 0.5]
shininess = 40

[materials.g]
base = "gold"
shininess = 60
alpha = 0.5

[params.turn]
value = 20

[[objects]]
name = "a"
mesh = "cube"
material = "m"
transform = [{ translate = [1.25, -2, 0.5] }, { rotate = [33.3, 0.2, 0.5, 0.8] }, { scale = 0.45 }]

[[objects]]
name = "b"
mesh = "cube"
material = "m"
transform = [{ translate = [1.25, -2, 0.5] }, { rotate = [33.3, 0.2, 0.5, 0.8] }, { scale = 0.45 }]

[[objects]]
name = "c"
mesh = "sphere"
material = "ruby"
shading = "gouraud"
transform = [{ rotate_x = 30 }, { rotate_y = -45.5 }, { rotate_z = 400 }, { scale = [1, -2, 0.5] }]

[[objects]]
name = "d"
mesh = { primitive = "sphere", segments = 10, rings = 5 }
material = { base = "jade", color = [0.1, 0.9, 0.3], ks = [0.2, 0.2, 0.2], shininess = 12 }
double_sided = true
wireframe = [0, 0, 1]
transform = [{ matrix = [1, 0, 0, 2,  0, 1, 0, 0,  0, 0, 1, -1,  0, 0, 0, 1] }, { rotate = [90, 0, 0, 1] }]

  [[objects.children]]
  name = "d1"
  mesh = "cube"
  material = "g"
  blend = "additive"
  transform = [{ translate = [0, 1.5, 0] }, { rotate = ["turn", 0, 1, 0] }]

    [[objects.children.children]]
    name = "d11"
    mesh = "cube"
    color = [0.2, 0.4, 0.6]
    alpha = 0.75
    transform = [{ scale = 0.5 }, { translate = [100.125, 0, -3] }]

[[objects]]
name = "e"
mesh = "cube"
color = [0.9, 0.1, 0.1]
vertex_colors = false
visible = true
transform = [{ translate = [-2, 0, 0] }]

[[objects]]
name = "f"
mesh = "cube"
material = { color = [0.3, 0.3, 0.9], shading = "flat" }
transform = [{ rotate = [10, 1, 0, 0] }, { rotate = [20, 0, 0, 3] }, { translate = [0, 0, 2] }]
"""


def _plain_ops_matrix(ops, env):
    m = np.eye(4, dtype=np.float64)
    for op, args in ops:
        m = m @ op_matrix(op, args, env)
    return m.astype(np.float32)


@contextlib.contextmanager
def reference_loader():
    """The loader as it was before its shortcuts: every material, node and matrix made the plain way."""
    mp = pytest.MonkeyPatch()
    try:
        mp.setattr(loader, "_material_key", lambda o: None)
        mp.setattr(Material, "_copy", lambda self: Material(**{f.name: getattr(self, f.name)
                                                               for f in dataclasses.fields(self)}))
        mp.setattr(Material, "with_", lambda self, **changes: dataclasses.replace(self, **changes))
        mp.setattr(Node, "_create", classmethod(lambda cls, **values: cls(**values)))
        mp.setattr(node_mod, "ops_matrix", _plain_ops_matrix)
        mp.setattr(material_mod, "_NAMED", {})
        mp.setattr(loader, "fill_static", lambda roots: 0)  # no batched matrices: each node's own product
        yield
    finally:
        mp.undo()


def build(text: str, path: Path):
    path.write_text(text, encoding="utf-8")
    return loader.load_scene(path)


def nodes_of(scene):
    return list(scene.walk())


def test_parsed_document_equals_tomllib():
    assert tomltext.loads(SCENE) == tomllib.loads(SCENE)


def test_fast_scene_equals_plain_scene(tmp_path):
    fast = build(SCENE, tmp_path / "s.toml")
    with reference_loader():
        plain = build(SCENE, tmp_path / "s.toml")
    a, b = nodes_of(fast), nodes_of(plain)
    assert [p for p, _ in a] == [p for p, _ in b] == ["a", "b", "c", "d", "d/d1", "d/d1/d11", "e", "f"]
    env = fast.env(0.0)
    for (path, x), (_, y) in zip(a, b):
        assert x.material == y.material, path
        assert type(x.material.features) is type(y.material.features)
        assert x.transform == y.transform and x.visible == y.visible and x.pickable == y.pickable
        np.testing.assert_array_equal(x.local_matrix(env), _plain_ops_matrix(y.transform, env), err_msg=path)
        assert (x.mesh is None) == (y.mesh is None)
        for k, v in x.mesh.attributes.items():
            np.testing.assert_array_equal(v, y.mesh.attributes[k])
    fi, pi = fast.collect(0.0), plain.collect(0.0)
    assert [i.name for i in fi] == [i.name for i in pi]
    for i, j in zip(fi, pi):
        np.testing.assert_allclose(i.model, j.model, rtol=1e-6, atol=1e-6)
        assert i.material == j.material and i.id == j.id


def _random_ops(rng):
    def num():
        k = rng.random()
        if k < 0.1:
            return int(rng.integers(-5, 6))
        if k < 0.12:
            return 0.0
        if k < 0.13:
            return float(rng.choice([1e38, -3e38, 1e20]))  # beyond float32 alone, or in a product
        return float(rng.uniform(-400, 400))
    ops = []
    for op in rng.choice(["translate", "scale", "rotate", "rotate_x", "rotate_y", "rotate_z"], int(rng.integers(1, 6))):
        r = rng.random()
        if op == "translate":
            args = [num() for _ in range(3)]
        elif op == "scale":
            args = num() if r < 0.5 else [num() for _ in range(3)]
        elif op == "rotate":
            args = [num()] + ([0.0, 0.0, 0.0] if r < 0.05 else [num() if r < 0.9 or k else 0.0 for k in range(3)])
        else:
            args = num() if r < 0.8 else [num()]
        ops.append((str(op), args))
    return ops


def test_batched_static_matrices_are_ops_matrix_bit_for_bit():
    from sintesis.scene.transform_batch import fill_static
    rng = np.random.default_rng(11)
    nodes = [Node._create(name=f"n{i}", transform=_random_ops(rng)) for i in range(4000)]
    parent = Node._create(name="p", children=nodes[3000:])  # children are filled too
    filled = fill_static(nodes[:3000] + [parent])
    failing = 0
    for n in nodes:
        try:
            ref = node_mod.ops_matrix(n.transform, {})
        except SintesisError:
            failing += 1
            assert n._static is None  # left to ops_matrix, whose error it gives
            with pytest.raises(SintesisError):
                n.local_matrix({})
            continue
        assert n._static is not None and n._static[0] is n.transform
        assert n._static[1].dtype == np.float32 and n._static[1].tobytes() == ref.tobytes()
    assert filled == len(nodes) - failing and 20 < failing < 400
    # expressions and matrix operations are not taken
    e = Node._create(name="e", transform=[("translate", ["time", 0.0, 0.0])])
    m = Node._create(name="m", transform=[("matrix", [float(i) for i in range(16)])])
    assert fill_static([e, m]) == 0 and e._static is None and m._static is None


def _glm_world(objs, parent, out, env):
    glm = pytest.importorskip("glm")
    for o in objs:
        m = glm.dmat4(parent)
        for op in o.get("transform", []):
            ((k, v),) = op.items()
            v = [env.get(x, x) if isinstance(x, str) else x for x in (v if isinstance(v, list) else [v])]
            if k == "translate":
                m = m * glm.translate(glm.dvec3(*v))
            elif k == "scale":
                m = m * glm.scale(glm.dvec3(*(v * 3 if len(v) == 1 else v)))
            elif k == "rotate":
                m = m * glm.rotate(np.radians(v[0]), glm.normalize(glm.dvec3(*v[1:])))
            elif k.startswith("rotate_"):
                axis = {"rotate_x": (1, 0, 0), "rotate_y": (0, 1, 0), "rotate_z": (0, 0, 1)}[k]
                m = m * glm.rotate(np.radians(v[0]), glm.dvec3(*axis))
            elif k == "matrix":
                m = m * glm.transpose(glm.dmat4(*v))  # the file gives rows; glm takes columns
        out.append((o["name"], np.array(m.to_list()).T))
        _glm_world(o.get("children", []), m, out, env)
    return out


def test_world_matrices_match_pyglm(tmp_path):
    glm = pytest.importorskip("glm")
    scene = build(SCENE, tmp_path / "s.toml")
    ref = _glm_world(tomllib.loads(SCENE)["objects"], glm.dmat4(1.0), [], {"turn": 20.0})
    items = scene.collect(0.0)
    assert [i.name.rsplit("/", 1)[-1] for i in items] == [n for n, _ in ref]
    for it, (name, m) in zip(items, ref):
        np.testing.assert_allclose(it.model, m, rtol=1e-6, atol=1e-5 * max(1.0, np.abs(m).max()), err_msg=name)


def test_objects_with_one_description_get_their_own_material(tmp_path):
    scene = build(SCENE, tmp_path / "s.toml")
    a, b = scene.find("a").material, scene.find("b").material
    assert a == b and a is not b and a.textures is not b.textures and a.features is not b.features
    items = scene.collect(0.0)
    a.color = (0.0, 1.0, 0.0)  # an edit of one object's material: the other keeps its own, the frame sees it
    assert b.color == (0.8, 0.5, 0.3)
    assert scene.collect(0.0) is not items and scene.find("a").material.color == (0.0, 1.0, 0.0)
    g1, g2 = Material.named("gold"), Material.named("oro")
    assert g1 == g2 and g1 is not g2
    g1.kd = (1.0, 0.0, 0.0)
    assert Material.named("gold").kd == (0.75, 0.61, 0.23)


def test_material_with_checks_like_replace():
    m = Material(shading="phong", color=(0.5, 0.5, 0.5))
    # as in a scene file's material table, a new colour sets kd and ka (0.2 · colour) too
    assert m.with_(color=(1, 0, 0)) == dataclasses.replace(m, color=(1, 0, 0), kd=(1, 0, 0), ka=(0.2, 0, 0))
    assert m.with_(shininess=20.0) == dataclasses.replace(m, shininess=20.0)
    with pytest.raises(SintesisError, match="unknown field 'colour'"):
        m.with_(colour=(1, 0, 0))
    with pytest.raises(Exception, match="colour of 3 numbers"):
        m.with_(ks=(1.0, float("nan"), 0.0))
    with pytest.raises(Exception, match="alpha"):
        m.with_(alpha=2.0)


def test_toml_error_is_one_line_with_file_and_place(tmp_path):
    from sintesis.errors import SceneError
    path = tmp_path / "bad.toml"
    path.write_text("a = 1\nb = [1, 2\nc = 3\n", encoding="utf-8")
    with pytest.raises(SceneError) as exc:
        loader.load_scene(path)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith(f"{path}: not valid TOML: ") and msg.endswith("(at line 3, column 1)")


def _objects_text(n: int, tail: str = "") -> str:
    head = '[render]\nsize = [32, 24]\n\n[materials.m]\ncolor = [0.8, 0.5, 0.3]\n'
    body = "".join(f'\n[[objects]]\nname = "o{i}"\nmesh = "cube"\ntransform = [{{ translate = [{i}, 0.5, -1] }}]\n'
                   f'  [[objects.children]]\n  name = "c{i}"\n' for i in range(n))
    return head + body + tail


def test_pieces_parse_to_the_same_document(monkeypatch):
    monkeypatch.setattr(tomltext, "CHUNK", 7)
    monkeypatch.setattr(tomltext, "CHUNK_BYTES", 100)
    text = _objects_text(50)
    assert tomltext._pieces(text) is not None  # read in pieces
    assert tomltext.loads(text) == tomllib.loads(text)
    assert list(tomltext.loads(text)) == list(tomllib.loads(text))
    # a table after the objects, or a multi-line string: the whole text at once, the same document
    for tail in ('\n[camera]\neye = [1, 2, 3]\n', '\n[[objects]]\nname = """x"""\n'):
        assert tomltext._pieces(_objects_text(50, tail)) is None
        assert tomltext.loads(_objects_text(50, tail)) == tomllib.loads(_objects_text(50, tail))
    # an error in a piece, or a table defined twice across pieces: the whole text's error and place
    bad = _objects_text(50).replace('name = "o40"', 'name = "o40', 1)
    with pytest.raises(tomltext.TOMLError) as err:
        tomltext.loads(bad)
    assert err.value.lineno == bad[:bad.index('name = "o40')].count("\n") + 1
    twice = _objects_text(50, '\n[render]\nsize = [1, 1]\n')
    with pytest.raises(tomltext.TOMLError):
        tomltext.loads(twice)


def _regex_scan(text):
    from sintesis.scene import nesting
    bare = nesting._STRINGS.sub(" ", text)
    steps = nesting._STEP[np.frombuffer(bare.encode("utf-8", "replace"), dtype=np.uint8)]
    level = np.cumsum(steps, dtype=np.int64)
    deepest = int((level - np.minimum(np.minimum.accumulate(level), 0)).max()) if steps.size else 0
    parts = max((m.group().count(".") + 1 for m in nesting._DOTTED.finditer(bare)), default=1)
    return deepest, parts


def test_nesting_scan_by_numpy_equals_the_regular_expression():
    from sintesis.scene import nesting
    rng = np.random.default_rng(4)
    tokens = ['\n# c"[', '\n  #{', '"', '[', ']', '{', '}', '\n', 'a', 'b.c', '.', ' ', '\t', 'x.y.z', '=', '1.5',
              'é', "'", '#', '\\', '\r']
    fast = 0
    for _ in range(4000):
        k = 14 if rng.random() < 0.7 else len(tokens)
        text = "".join(tokens[i] for i in rng.integers(0, k, int(rng.integers(0, 50))))
        fast += nesting._plain_strings(text) is not None
        assert nesting._scan(text) == _regex_scan(text), repr(text)
    assert fast > 1000
    text = _objects_text(30).replace('name = "o3"', 'name = "[[[{{"', 1) + "\n# a comment \"[[\n"
    assert nesting._plain_strings(text) is not None and nesting._scan(text) == _regex_scan(text) == (3, 1)

"""Property-based and mutation fuzzing of every file loader.

Each loader may only ever raise the project's own error type with a one-line
message. The normal suite runs a fixed-seed sample; ``make fuzz`` runs the
campaign (SINTESIS_FUZZ_EXAMPLES, default 10,000 per loader).
"""

from __future__ import annotations

import os
import random
import sys

import numpy as np
import pytest
from hypothesis import HealthCheck, given, seed, settings, strategies as st

from sintesis.errors import SintesisError

from ..conftest import EXAMPLES

CAMPAIGN = int(os.environ.get("SINTESIS_FUZZ_EXAMPLES", "10000"))
SAMPLE = 60
if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


def _settings(n):
    return settings(max_examples=n, deadline=None, database=None, derandomize=True,
                    suppress_health_check=list(HealthCheck))


def expect_own_error(fn, *args, **kw):
    """Call fn; any exception must be a SintesisError with a one-line message."""
    try:
        fn(*args, **kw)
    except SintesisError as exc:
        msg = str(exc)
        assert msg and "\n" not in msg, f"multi-line or empty message: {msg!r}"
    # Any other exception propagates and fails the test.


def mutate(data: bytes, rnd: random.Random, n: int | None = None) -> bytes:
    b = bytearray(data)
    for _ in range(n or rnd.randint(1, 8)):
        op = rnd.randrange(5)
        pos = rnd.randrange(len(b) + 1) if b else 0
        if op == 0 and b:
            b[min(pos, len(b) - 1)] = rnd.randrange(256)
        elif op == 1:
            b[pos:pos] = bytes(rnd.randrange(256) for _ in range(rnd.randint(1, 6)))
        elif op == 2 and b:
            del b[pos:pos + rnd.randint(1, 12)]
        elif op == 3 and b:  # duplicate a chunk (repeated keys, repeated faces)
            chunk = b[pos:pos + rnd.randint(1, 40)]
            b[pos:pos] = chunk
        else:  # splice in a token that tends to break parsers
            tok = rnd.choice([b"nan", b"inf", b"-1", b"1e308", b"[]", b"{}", b"\"\"", b"0", b"99999999",
                              b"[[objects]]\n", b"= ", b"\x00", b"../", b"\xff\xfe"])
            b[pos:pos] = tok
    return bytes(b)


SCENES = sorted((EXAMPLES / "scenes").glob("*.toml"))


# --- scene files -------------------------------------------------------------
def check_scene_mutations(tmp_path, count, rnd_seed):
    from sintesis.scene import load_scene
    rnd = random.Random(rnd_seed)
    sources = [(p, p.read_bytes()) for p in SCENES]
    for i in range(count):
        path, data = rnd.choice(sources)
        target = path.parent / f".fuzz-{os.getpid()}-{i}.toml"  # beside the originals: relative files resolve
        target.write_bytes(mutate(data, rnd))
        try:
            expect_own_error(load_scene, target)
        finally:
            target.unlink()


def test_scene_file_mutations_sample(tmp_path):
    check_scene_mutations(tmp_path, SAMPLE, 1)


@pytest.mark.slow
def test_fuzz_scene_file_mutations(tmp_path):
    check_scene_mutations(tmp_path, CAMPAIGN, 2)


values = st.recursive(
    st.none() | st.booleans() | st.integers(-10 ** 12, 10 ** 12) | st.floats(allow_nan=True) | st.text(max_size=12),
    lambda children: st.lists(children, max_size=5) | st.dictionaries(st.text(max_size=8), children, max_size=5),
    max_leaves=20)
KEYS = ["render", "camera", "objects", "lights", "params", "views", "materials", "menu", "base", "mesh",
        "transform", "children", "color", "material", "texture", "size", "eye", "fovy", "near", "far"]
documents = st.dictionaries(st.sampled_from(KEYS) | st.text(max_size=6), values, max_size=6)
objects = st.fixed_dictionaries({}, optional={
    "name": st.text(max_size=5), "mesh": st.sampled_from(["cube", "sphere", "teapot", "nope", "x.obj"]) | values,
    "color": values, "transform": st.lists(st.dictionaries(st.sampled_from(["translate", "rotate", "scale",
                                                                             "rotate_y", "matrix", "bogus"]),
                                                            values, max_size=2), max_size=4),
    "material": st.sampled_from(["gold", "ruby", "nope"]) | values, "children": values, "alpha": values})


def check_build(doc):
    from sintesis.scene import build_scene
    expect_own_error(build_scene, doc, EXAMPLES / "scenes" / "fuzz.toml")


@_settings(SAMPLE)
@given(documents)
def test_random_scene_documents_sample(doc):
    check_build(doc)


@_settings(SAMPLE)
@given(st.lists(objects, max_size=4))
def test_random_objects_sample(objs):
    check_build({"objects": objs})


@pytest.mark.slow
@_settings(CAMPAIGN)
@given(documents)
def test_fuzz_random_scene_documents(doc):
    check_build(doc)


@pytest.mark.slow
@_settings(CAMPAIGN)
@given(st.lists(objects, max_size=4))
def test_fuzz_random_objects(objs):
    check_build({"objects": objs})


# --- mesh files --------------------------------------------------------------
def check_obj_mutations(tmp_path, count, rnd_seed):
    from sintesis.geometry import load_mesh
    rnd = random.Random(rnd_seed)
    src = (EXAMPLES / "scenes" / "meshes" / "cube.obj").read_bytes()
    extra = b"v 1 2 3\nvn 0 0 1\nvt 0.5 0.5\nf 1/1/1 2/1/1 3/1/1\nf 1 2 99\no name\ng group\n"
    for i in range(count):
        p = tmp_path / f"m{i % 7}.obj"
        p.write_bytes(mutate(src + (extra if rnd.random() < 0.5 else b""), rnd))
        expect_own_error(load_mesh, p)


def test_obj_mutations_sample(tmp_path):
    check_obj_mutations(tmp_path, SAMPLE, 3)


@pytest.mark.slow
def test_fuzz_obj_mutations(tmp_path):
    check_obj_mutations(tmp_path, CAMPAIGN, 4)


def check_random_mesh_bytes(tmp_path_factory, ext, data):
    from sintesis.geometry import load_mesh
    p = tmp_path_factory.mktemp("mesh") / f"x{ext}"
    p.write_bytes(data)
    expect_own_error(load_mesh, p)


MESH_EXTS = st.sampled_from([".obj", ".stl", ".ply", ".off", ".glb"])


@_settings(SAMPLE)
@given(MESH_EXTS, st.binary(max_size=300))
def test_random_bytes_as_mesh_files_sample(tmp_path_factory, ext, data):
    check_random_mesh_bytes(tmp_path_factory, ext, data)


@pytest.mark.slow
@_settings(CAMPAIGN)
@given(MESH_EXTS, st.binary(max_size=300))
def test_fuzz_random_bytes_as_mesh_files(tmp_path_factory, ext, data):
    check_random_mesh_bytes(tmp_path_factory, ext, data)


# --- images ------------------------------------------------------------------
def _png_bytes():
    import io
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.arange(4 * 5 * 3, dtype=np.uint8).reshape(4, 5, 3)).save(buf, format="PNG")
    return buf.getvalue()


def check_image_mutations(tmp_path, count, rnd_seed):
    from sintesis.images import read_image
    rnd = random.Random(rnd_seed)
    sources = [(".png", _png_bytes()), (".jpg", (EXAMPLES / "scenes" / "cat.jpg").read_bytes()[:3000])]
    for i in range(count):
        ext, data = rnd.choice(sources)
        p = tmp_path / f"i{i % 5}{ext}"
        p.write_bytes(mutate(data, rnd))
        expect_own_error(read_image, p)
        raw = tmp_path / "r.rgb"
        raw.write_bytes(bytes(rnd.randrange(256) for _ in range(rnd.randint(0, 80))))
        expect_own_error(read_image, raw, width=rnd.randint(-2, 6), height=rnd.randint(-2, 6))


def test_image_mutations_sample(tmp_path):
    check_image_mutations(tmp_path, SAMPLE, 5)


@pytest.mark.slow
def test_fuzz_image_mutations(tmp_path):
    check_image_mutations(tmp_path, CAMPAIGN, 6)


# --- GLSL includes -----------------------------------------------------------
include_names = st.lists(st.sampled_from(list("abc./_-\\\"\n ") + ["..", "common/", "phong.glsl"]),
                         max_size=8).map("".join)


def check_glsl(tmp_path_factory, names, body):
    from sintesis.gl.shaders import preprocess
    d = tmp_path_factory.mktemp("glsl")
    p = d / "x.glsl"
    p.write_text("".join(f'#include "{n}"\n' for n in names) + body)
    expect_own_error(preprocess, p, search=[d])


@_settings(SAMPLE)
@given(st.lists(include_names, max_size=4), st.text(max_size=60))
def test_glsl_preprocessor_sample(tmp_path_factory, names, body):
    check_glsl(tmp_path_factory, names, body)


@pytest.mark.slow
@_settings(CAMPAIGN)
@given(st.lists(include_names, max_size=4), st.text(max_size=60))
def test_fuzz_glsl_preprocessor(tmp_path_factory, names, body):
    check_glsl(tmp_path_factory, names, body)


# --- convolution kernels from the command line ------------------------------
kernel_text = st.lists(st.sampled_from(list("0123456789.,;- eE+") + ["nan", "inf", "1e999", ",,", ";;"]),
                       max_size=40).map("".join)


def check_kernel(text):
    from sintesis.passes.image.convolution import as_kernel, parse_kernel
    try:
        k = parse_kernel(text)
    except SintesisError as exc:
        assert "\n" not in str(exc)
        return
    as_kernel(k)  # a parsed kernel is finite and 2-D, or as_kernel says why not (one line)


@_settings(SAMPLE)
@given(kernel_text)
def test_kernel_strings_sample(text):
    expect_own_error(check_kernel, text)


@pytest.mark.slow
@_settings(CAMPAIGN)
@given(kernel_text)
def test_fuzz_kernel_strings(text):
    expect_own_error(check_kernel, text)


# --- cube-map folders --------------------------------------------------------
def check_cubemap_folders(tmp_path, count, rnd_seed):
    import shutil
    from sintesis.textures import load_cubemap
    rnd = random.Random(rnd_seed)
    src = EXAMPLES / "scenes" / "cubemap"
    faces = sorted(src.iterdir())
    for i in range(count):
        d = tmp_path / f"cube{i % 4}"
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir()
        for f in faces:
            r = rnd.random()
            if r < 0.1:
                continue  # a missing face
            data = f.read_bytes()
            (d / f.name).write_bytes(mutate(data, rnd) if r < 0.3 else data)
            if rnd.random() < 0.05:  # a second candidate for the same face
                (d / (f.stem + ".jpg")).write_bytes(data)
        expect_own_error(load_cubemap, d)


def test_cubemap_folders_sample(tmp_path):
    check_cubemap_folders(tmp_path, 20, 7)


@pytest.mark.slow
def test_fuzz_cubemap_folders(tmp_path):
    check_cubemap_folders(tmp_path, CAMPAIGN, 8)

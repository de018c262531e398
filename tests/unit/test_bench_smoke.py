"""The benchmark suite: its shared scene data is right, and a quick run goes end to end.

The fast tests check what every contender is fed (``benchmarks/bench_render.py``
and ``benchmarks/peers/_common.py``) against independent references: PyGLM's
camera matrices, the scene file's own model matrices as sintesis's loader
computes them. The slow test runs ``benchmarks/run.py --quick`` and checks the
table, the pictures, and that sintesis and the raw-moderngl floor drew the same
pixels.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
BENCH = ROOT / "benchmarks"


@pytest.fixture(scope="module")
def bench():
    sys.path.insert(0, str(BENCH))
    sys.path.insert(0, str(BENCH / "peers"))
    try:
        import _common
        import bench_render
        yield bench_render, _common
    finally:
        sys.path.remove(str(BENCH))
        sys.path.remove(str(BENCH / "peers"))


@pytest.fixture(scope="module")
def data(bench, tmp_path_factory):
    return bench[0].prepare(tmp_path_factory.mktemp("bench-data"))


def test_camera_matrices_match_glm(bench):
    glm = pytest.importorskip("glm")
    _, common = bench
    eye, target, up = (0.0, 7.0, 19.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    ref_view = np.array(glm.lookAtRH(glm.vec3(*eye), glm.vec3(*target), glm.vec3(*up)).to_list()).T
    np.testing.assert_allclose(common.look_at(eye, target, up), ref_view, atol=1e-6)
    ref_proj = np.array(glm.perspectiveRH_NO(np.radians(45.0), 4 / 3, 0.1, 100.0).to_list()).T
    np.testing.assert_allclose(common.perspective(45.0, 4 / 3, 0.1, 100.0), ref_proj, rtol=1e-6, atol=1e-7)


def test_normal_matrices_are_inverse_transpose(bench):
    _, common = bench
    rng = np.random.default_rng(3)
    models = rng.normal(size=(5, 4, 4))
    models[:, 3] = (0.0, 0.0, 0.0, 1.0)  # affine, as model matrices are
    view = common.look_at((1.0, 2.0, 3.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    nm = common.normal_matrices(view, models)
    for m, n in zip(models, nm):
        mv = (view @ m)[:3, :3]
        np.testing.assert_allclose(n @ mv.T, np.eye(3), atol=1e-9)  # (MV)^-T · (MV)^T = I


def test_prepared_data_sizes(data):
    with np.load(data / "w1.npz") as z:
        assert z["indices"].size // 3 == 1_000_000  # W1: 10⁶ triangles
        assert z["positions"].shape == z["normals"].shape
        np.testing.assert_allclose(np.linalg.norm(z["normals"], axis=1), 1.0, atol=1e-5)
        assert z["indices"].max() < len(z["positions"])
    with np.load(data / "w2.npz") as z:
        assert z["models"].shape == (2000, 4, 4)
        assert z["cube_indices"].size == 36


def test_scene_file_draws_the_floors_matrices(data):
    """W2's TOML, read by sintesis's loader, gives the very model matrices the floor and the peers draw."""
    from sintesis.scene import load_scene
    scene = load_scene(data / "w2.toml")
    items = scene.collect()
    with np.load(data / "w2.npz") as z:
        models = z["models"]
    assert len(items) == len(models) == 2000
    got = np.stack([it.model for it in items])
    np.testing.assert_allclose(got, models, atol=2e-5)
    light = scene.lights[0]
    assert light.type == "point" and tuple(light.position) == (5.0, 12.0, 20.0)


@pytest.mark.slow
def test_quick_run_end_to_end(tmp_path):
    results, out = tmp_path / "RESULTS.md", tmp_path / "out"
    p = subprocess.run([sys.executable, str(BENCH / "run.py"), "--quick", "--only", "W1,W3,W4",
                        "--results", str(results), "--out", str(out)],
                       capture_output=True, text=True, timeout=900, cwd=str(ROOT))
    assert p.returncode == 0, p.stderr[-2000:]
    text = results.read_text()
    assert "GL:" in text and "cores usable" in text
    rows = [l for l in text.splitlines() if re.match(r"\| W[13] \|", l)]
    wanted = ["floor (minimal)", "sintesis (api)"]
    if importlib.util.find_spec("pyvista"):
        wanted.append("pyvista (actors)")
    if importlib.util.find_spec("pyrender"):
        wanted.append("pyrender")
    for wl in ("W1", "W3"):
        for who in wanted:
            hits = [r for r in rows if r.startswith(f"| {wl} |") and f"| {who} |" in r]
            assert hits, f"no {wl} row for {who}"
            assert all("failed" not in r for r in hits), hits
            fps = float(hits[0].split("|")[4])
            assert fps > 0
    assert re.search(r"\| W4 \| render one cube to PNG \(whole process\) \| sintesis render \| \d+\.\d+ \|", text)

    from PIL import Image

    def img(name):
        return np.asarray(Image.open(out / name).convert("RGB")).astype(np.int16)

    floor, ours = img("W1_msaa0_floor-minimal.png"), img("W1_msaa0_sintesis-api.png")
    assert floor.std() > 10, "the floor's sphere is missing"
    # sintesis's Phong and the floor's own one-light Phong: the same picture within rounding.
    assert np.abs(floor - ours).mean() < 0.5
    assert (np.abs(floor - ours).max(axis=2) > 2).mean() < 0.001
    bg = img("W3_msaa0_sintesis-api.png")
    np.testing.assert_array_equal(bg[0, 0], np.round(np.array([0.2, 0.2, 0.25]) * 255))
    assert (out / "W1_compare.png").is_file()
    cube = img("W4_cube_sintesis.png")
    assert cube.std() > 5, "sintesis render drew nothing"

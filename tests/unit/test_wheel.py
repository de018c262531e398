"""The distribution: ``python -m build`` makes an sdist and a wheel (built from the sdist) that install
in a fresh virtual environment and work there, away from the source tree (slow: ``make wheel-check``).

The wheel must carry the shaders, the teapot data and the example scenes, so
that ``sintesis render`` and ``sintesis gallery`` work from an installed package.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tarfile
import venv
import zipfile
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "sintesis"


def _run(cmd, cwd=None, timeout=900, env=None):
    res = subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True, timeout=timeout,
                         env=env)
    assert res.returncode == 0, f"{' '.join(map(str, cmd))} failed ({res.returncode}):\n{res.stdout[-3000:]}\n" \
                                f"{res.stderr[-3000:]}"
    return res


@pytest.fixture(scope="module")
def dist(tmp_path_factory):
    pytest.importorskip("build", reason="the 'build' package is in the docs extra (pip install -e '.[docs]')")
    out = tmp_path_factory.mktemp("dist")
    _run([sys.executable, "-m", "build", "-o", out, ROOT], cwd=ROOT)  # the sdist, then the wheel from it
    (wheel,) = out.glob("sintesis-*.whl")
    (sdist,) = out.glob("sintesis-*.tar.gz")
    return wheel, sdist


@pytest.fixture(scope="module")
def fresh_venv(tmp_path_factory, dist):
    """A new virtual environment with the wheel (and its dependencies, from the package index) installed."""
    where = tmp_path_factory.mktemp("venv")
    venv.create(where, with_pip=True)
    py = where / "bin" / "python"
    _run([py, "-m", "pip", "install", "-q", dist[0]])
    return py


def _version() -> str:
    import sintesis
    return sintesis.__version__


def test_wheel_carries_shaders_data_and_examples(dist):
    names = set(zipfile.ZipFile(dist[0]).namelist())
    shaders = {f"sintesis/{p.relative_to(SRC).as_posix()}" for p in SRC.glob("shaders/**/*.glsl")}
    assert shaders and shaders <= names, f"shaders missing from the wheel: {sorted(shaders - names)[:5]}"
    data = {f"sintesis/{p.relative_to(SRC).as_posix()}" for p in (SRC / "data").iterdir() if p.is_file()}
    assert data and data <= names
    assert {"sintesis/py.typed", "sintesis/__main__.py"} <= names  # typed (PEP 561), and python -m sintesis
    scenes = {f"sintesis/examples/scenes/{p.relative_to(ROOT / 'examples' / 'scenes').as_posix()}"
              for p in (ROOT / "examples" / "scenes").rglob("*") if p.is_file()}
    assert scenes <= names, f"example scenes missing: {sorted(scenes - names)[:5]}"
    notebooks = {f"sintesis/examples/notebooks/{p.name}" for p in (ROOT / "examples" / "notebooks").glob("*.ipynb")}
    assert notebooks and notebooks <= names, f"notebooks missing: {sorted(notebooks - names)[:5]}"  # sintesis examples
    assert not any(n.startswith(("tests/", "docs/", "examples/")) for n in names), "only the package is installed"
    assert f"sintesis-{_version()}.dist-info/METADATA" in names  # the version comes from sintesis.__version__


def test_sdist_has_what_the_wheel_is_built_from(dist):
    names = {n.split("/", 1)[1] for n in tarfile.open(dist[1]).getnames() if "/" in n}
    for needed in ("pyproject.toml", "setup.py", "README.md", "CHANGELOG.md", "src/sintesis/__init__.py",
                   "src/sintesis/shaders/common/phong.glsl", "src/sintesis/data/teapot.bpt",
                   "examples/scenes/crane.toml", "examples/scenes/meshes/cube.obj"):
        assert needed in names, f"{needed} is not in the sdist"


SMOKE = r"""
import sys, numpy as np, sintesis
from pathlib import Path
assert "site-packages" in sintesis.__file__, sintesis.__file__   # the installed copy, not the checkout
print(sintesis.__version__)
scene = sintesis.build_scene({
    "render": {"size": [32, 32], "background": [1, 1, 1]},
    "camera": {"projection": "ortho", "eye": [0, 0, 5], "left": -1, "right": 1, "bottom": -1, "top": 1},
    "objects": [{"mesh": "cube", "color": [1, 0, 0]}]})
img = sintesis.render_scene(scene)
assert img.shape == (32, 32, 4) and tuple(img[16, 16, :3]) == (255, 0, 0) and tuple(img[0, 0, :3]) == (255, 255, 255)
from sintesis.gallery import examples_dir
ex = examples_dir()
assert "site-packages" in str(ex) and (ex / "scenes" / "crane.toml").is_file(), ex
print(ex)
"""


def check_smoke(py: Path, work: Path) -> None:
    work.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    res = _run([py, "-c", SMOKE], cwd=work, env=env)
    version, examples = res.stdout.split()[:2]
    assert version == _version()
    bin_ = py.parent
    out = _run([bin_ / "sintesis", "--version"], cwd=work, env=env).stdout
    assert _version() in out
    _run([bin_ / "sintesis", "render", Path(examples) / "scenes" / "red_cube.toml", "-o", work / "cube.png"],
         cwd=work, env=env)
    from sintesis.images import read_image
    cube = read_image(work / "cube.png", channels=3)
    assert tuple(cube[cube.shape[0] // 2, cube.shape[1] // 2]) == (255, 0, 0)
    # The gallery from the installed package: entries that load the shipped example scenes.
    _run([bin_ / "sintesis", "gallery", "--only", "exercise-3.*", "-o", work / "gallery"], cwd=work, env=env)
    shots = sorted(p.name for p in (work / "gallery").glob("*.png"))
    assert shots == ["exercise-3.1.png", "exercise-3.2.png", "exercise-3.3.png", "exercise-3.4.png",
                     "exercise-3.5.png"], shots
    assert np.asarray(read_image(work / "gallery" / "exercise-3.5.png"))[..., :3].std() > 2, "a blank image"
    # A pip user's start: the examples copied out of the installed package, a copied scene rendered there.
    _run([bin_ / "sintesis", "examples", work / "mine"], cwd=work, env=env)
    assert (work / "mine" / "notebooks" / "01-transforms-and-camera.ipynb").is_file()
    _run([bin_ / "sintesis", "render", "crane.toml", "-o", work / "crane.png", "--size", "80x60"],
         cwd=work / "mine" / "scenes", env=env)
    assert np.asarray(read_image(work / "crane.png"))[..., :3].std() > 2, "a blank image"
    listed = _run([bin_ / "sintesis", "gallery", "--list"], cwd=work, env=env).stdout
    from sintesis.gallery import entries
    missing = [e.id for e in entries() if e.id not in listed]
    assert not missing, f"entries not found in the installed package: {missing}"


def test_wheel_installs_in_a_fresh_venv_and_renders(fresh_venv, tmp_path):
    check_smoke(fresh_venv, tmp_path / "wheel")


def test_sdist_installs_too(fresh_venv, dist, tmp_path):
    _run([fresh_venv, "-m", "pip", "install", "-q", "--force-reinstall", "--no-deps", dist[1]])
    check_smoke(fresh_venv, tmp_path / "sdist")

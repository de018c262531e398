"""The example notebooks (``examples/notebooks/*.ipynb``) run top to bottom headless, and show images inline.

Each notebook names the modules it needs in its metadata (``sintesis.requires``);
one whose modules do not exist yet is skipped with that reason. The cells'
own ``assert``s check the results against numpy.
"""

from __future__ import annotations

import base64
import importlib.util
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "examples" / "notebooks").glob("*.ipynb"))
# The lesson of each notebook, by its file name: all five must exist.
EXPECTED = ["01-transforms-and-camera", "02-lighting", "03-image-processing", "04-curves", "05-animation"]


def test_there_is_a_notebook_for_each_topic():
    assert [p.stem for p in NOTEBOOKS] == EXPECTED


def test_notebooks_are_committed_without_outputs():
    nbformat = pytest.importorskip("nbformat", reason="nbformat is in the docs extra (pip install -e '.[docs]')")
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        nbformat.validate(nb)
        dirty = [i for i, c in enumerate(nb.cells) if c.cell_type == "code" and (c.outputs or c.execution_count)]
        assert not dirty, f"{path.name}: cells {dirty} keep outputs (clear them before committing)"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_headless(path, tmp_path):
    nbformat = pytest.importorskip("nbformat", reason="nbformat is in the docs extra (pip install -e '.[docs]')")
    nbclient = pytest.importorskip("nbclient", reason="nbclient is in the docs extra (pip install -e '.[docs]')")
    pytest.importorskip("ipykernel", reason="ipykernel is in the docs extra (pip install -e '.[docs]')")
    nb = nbformat.read(path, as_version=4)
    for mod in nb.metadata.get("sintesis", {}).get("requires", []):
        if importlib.util.find_spec(mod) is None:
            pytest.skip(f"{path.name} needs {mod}, which does not exist yet")
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError, with the cell and the traceback, if a cell fails
    pngs = [o["data"]["image/png"] for c in nb.cells if c.cell_type == "code" for o in c.outputs
            if o.get("output_type") in ("execute_result", "display_data") and "image/png" in o.get("data", {})]
    assert pngs, f"{path.name} displayed no image inline"
    from PIL import Image
    import io
    for b64 in pngs:  # every image shown is a real picture, not a blank frame
        img = np.asarray(Image.open(io.BytesIO(base64.b64decode(b64))).convert("RGB"))
        assert img.size and img.std() > 2.0, f"{path.name}: a blank image was displayed"


# --------------------------------------------------------------------------- sintesis.notebook.show

def _decode(shown) -> np.ndarray:
    import io
    from PIL import Image
    return np.asarray(Image.open(io.BytesIO(shown._repr_png_())))


def test_show_displays_the_array_it_was_given():
    from sintesis.notebook import show
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (5, 7, 3), dtype=np.uint8)
    assert np.array_equal(_decode(show(img)), img)
    grey = rng.random((4, 6)).astype(np.float32)
    assert np.array_equal(_decode(show(grey)), np.round(grey * 255).astype(np.uint8))


def test_show_scale_is_a_nearest_neighbour_enlargement():
    from PIL import Image
    from sintesis.notebook import show
    img = np.arange(2 * 3 * 4, dtype=np.uint8).reshape(2, 3, 4) * 10
    ref = np.asarray(Image.fromarray(img).resize((12, 8), Image.NEAREST))
    assert np.array_equal(_decode(show(img, scale=4)), ref)


def test_show_lays_a_list_out_side_by_side():
    from sintesis.notebook import show
    a, b = np.zeros((8, 10, 3), np.uint8), np.full((8, 10, 3), 255, np.uint8)
    out = _decode(show([a, b]))
    assert out.shape[0] == 8 and out.shape[1] > 20
    assert (out[:, :10] == 0).all() and (out[:, -10:] == 255).all()


@pytest.mark.parametrize("call", [
    lambda show: show(np.zeros((4, 4, 5), np.uint8)),
    lambda show: show(np.zeros((4, 4), np.int64)),
    lambda show: show(np.zeros((4, 4, 3), np.uint8), scale=0),
    lambda show: show(np.zeros((4, 4, 3), np.uint8), labels=["a"]),
    lambda show: show([np.zeros((4, 4, 3), np.uint8)], labels=["a", "b"]),
    lambda show: show([]),
    lambda show: show("no/such/image.png"),
], ids=["channels", "dtype", "scale", "labels-without-list", "labels-count", "empty-list", "missing-file"])
def test_show_rejects_bad_input_with_an_image_error(call):
    from sintesis.errors import ImageError
    from sintesis.notebook import show
    with pytest.raises(ImageError):
        call(show)

"""Chapter 10: interaction — the picking pass and a selection as the viewer shows it."""

from __future__ import annotations

import numpy as np

from . import entry, scene_path
from .compose import tile


def id_colors(ids: np.ndarray) -> np.ndarray:
    """Object IDs → distinct colours for display (the raw encoding of small IDs is nearly black).

    Hues step by the golden angle so neighbouring IDs differ; 0 (background) is white.
    """
    ids = np.asarray(ids, dtype=np.uint32)
    h = (ids.astype(np.float64) * 0.618033988749895) % 1.0
    k = (np.stack([h + 0.0, h + 2 / 3, h + 1 / 3], -1) * 6.0) % 6.0
    rgb = 0.25 + 0.7 * np.clip(np.abs(k - 3.0) - 1.0, 0.0, 1.0)
    rgb[ids == 0] = 1.0
    return (rgb * 255 + 0.5).astype(np.uint8)


def _crane_viewer(size):
    from ..app.viewer import Viewer
    from ..scene import load_scene
    return Viewer(load_scene(scene_path("crane.toml")), *size, out=lambda s: None)


@entry("section-10.3-ids", "Picking: each object in its own flat colour in an offscreen buffer (Listings 10.2, 10.3)",
       spec=("C10.3",), chapter=10, source="Section 10.3")
def picking_ids() -> np.ndarray:
    from ..render import Renderer
    from ..render.picking import Picker
    from ..scene import load_scene
    scene = load_scene(scene_path("picking.toml"))
    with Renderer(124, 93) as r:
        image = r.render(scene)
        buf = Picker(r).id_buffer(scene)
    tri = np.where(buf.primitive >= 0, buf.primitive * 37 + buf.ids * 1000, 0)  # triangles, shuffled per object
    return tile([image, id_colors(buf.ids), id_colors(tri.astype(np.uint32))],
                ["scene", "object IDs", "triangle IDs"], cols=2)


@entry("section-10.3-selection", "The viewer after a click on the load: the object found by picking, highlighted",
       spec=("C10.1", "C10.3"), chapter=10, source="Section 10.3")
def selection() -> np.ndarray:
    from ..render import Renderer
    from ..render.picking import Picker
    w, h = 256, 192
    viewer = _crane_viewer((w, h))
    with Renderer(w, h) as r:
        viewer.attach_renderer(r)
        buf = Picker(r).id_buffer(viewer.scene, camera=viewer.camera)
        load = next(it.id for it in buf.items.values() if it.name.endswith("/load"))
        ys, xs = np.nonzero(buf.ids == load)
        viewer.dispatch_mouse("left", "down", int(xs.mean()), int(ys.mean()))
        viewer.dispatch_mouse("left", "up", int(xs.mean()), int(ys.mean()))
        viewer.render()
        image = r.target.read()
    return tile([image], [f"selected: {viewer.selection.name if viewer.selection else 'none'}"])

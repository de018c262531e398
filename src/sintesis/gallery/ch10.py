"""Chapter 10: interaction — the picking pass and a selection as the viewer shows it."""

from __future__ import annotations

import numpy as np

from . import entry, px, renderer, scaled_scene, scene_path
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
    from ..render.picking import Picker
    from ..scene import load_scene
    scene = load_scene(scene_path("picking.toml"))
    with renderer(124, 93) as r:
        image = r.render(scaled_scene(scene))
        buf = Picker(r).id_buffer(scene)
    tri = np.where(buf.primitive >= 0, buf.primitive * 37 + buf.ids * 1000, 0)  # triangles, shuffled per object
    return tile([image, id_colors(buf.ids), id_colors(tri.astype(np.uint32))],
                ["scene", "object IDs", "triangle IDs"], cols=2)


@entry("section-10.3-selection", "The viewer after a click on the load: the object found by picking, highlighted",
       spec=("C10.1", "C10.3"), chapter=10, source="Section 10.3")
def selection() -> np.ndarray:
    from ..render.picking import Picker
    w, h = 256, 192
    viewer = _crane_viewer((px(w), px(h)))
    with renderer(w, h) as r:
        viewer.attach_renderer(r)
        buf = Picker(r).id_buffer(viewer.scene, camera=viewer.camera)
        load = next(it.id for it in buf.items.values() if it.name.endswith("/load"))
        ys, xs = np.nonzero(buf.ids == load)
        viewer.dispatch_mouse("left", "down", int(xs.mean()), int(ys.mean()))
        viewer.dispatch_mouse("left", "up", int(xs.mean()), int(ys.mean()))
        viewer.render()
        image = r.target.read()
    return tile([image], [f"selected: {viewer.selection.name if viewer.selection else 'none'}"])


@entry("figure-10.1", "The viewer's pop-up menu (Listing 10.1 and the crane's entries), Parallel ▸ Top chosen, "
       "drawn headless", spec=("C10.2",), chapter=10, source="Figure 10.1, Listing 10.1")
def popup_menu() -> np.ndarray:
    from ..app.popup import draw_open_menu
    from . import quality
    w, h = 256, 192
    viewer = _crane_viewer((px(w), px(h)))
    with renderer(w, h) as r:
        viewer.attach_renderer(r)
        viewer.dispatch_mouse("right", "down", px(8), px(88))  # the right button opens the menu at the cursor
        viewer.render()
        # imgui's pop-up, drawn by the window's own code, the cursor resting on Parallel, then Top
        draw_open_menu(r, viewer, hover=("Parallel", "Top"), scale=quality().scale)
        image = r.target.read()
    return tile([image], ["right button ▸ Parallel ▸ Top"])

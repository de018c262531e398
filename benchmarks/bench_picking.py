"""Picking (section 10.3): the book's full ID pass against a one-pixel scissored pass, in one run.

Contenders, each run at least twice, best time kept, at 640×480 on the
crane (10 objects) and on a 64×64 grid of quads (4096 objects):

- full pass + read one pixel: Listing 10.3 as printed (clear, draw every
  object in its ID colour over the whole framebuffer, glReadPixels of one pixel);
- scissored pass: the same draws with a one-pixel scissor, so only that pixel
  is rasterised (what :meth:`Picker.pick` does);
- full pass + read everything: the whole ID, primitive and depth buffers
  (what rectangle selection or the gallery needs).

Run: ``.venv/bin/python benchmarks/bench_picking.py``.
"""

from __future__ import annotations


import numpy as np

from _timing import best_of  # benchmarks/ is on sys.path when a script here runs

SIZE = (640, 480)


def _grid_scene():
    from sintesis.geometry.primitives import make_primitive
    from sintesis.scene import Camera, Material, Node, Scene
    quad, n = make_primitive("quad"), 64
    nodes = []
    for r in range(n):
        for c in range(n):
            m = np.eye(4, dtype=np.float32)
            m[:3, :3] *= 0.45
            m[:3, 3] = (c + 0.5, r + 0.5, 0.0)
            nodes.append(Node(name=f"q{r}_{c}", mesh=quad, material=Material(shading="unlit"), transform=m))
    cam = Camera(projection="ortho", eye=(0, 0, 5), target=(0, 0, 0), left=0, right=n, bottom=0, top=n, near=1, far=10)
    return Scene(nodes=nodes, camera=cam)


def main() -> None:
    from sintesis.gallery import scene_path
    from sintesis.render import Renderer
    from sintesis.render.picking import Picker
    from sintesis.scene import load_scene
    scenes = {"crane (10 objects)": load_scene(scene_path("crane.toml")), "grid (4096 objects)": _grid_scene()}
    rows = []
    with Renderer(*SIZE) as r:
        p = Picker(r)
        x, y = SIZE[0] // 2, SIZE[1] // 2
        for label, scene in scenes.items():
            def full_one():
                p.draw(scene)
                return p.target.read_pixel(x, SIZE[1] - 1 - y)
            t_full = best_of(full_one)
            t_sc = best_of(lambda: p.pick(scene, x, y))
            t_all = best_of(lambda: p.id_buffer(scene))
            assert full_one()[0] == (p.pick(scene, x, y).id if p.pick(scene, x, y) else 0)
            rows += [(label, "full pass + 1 pixel (book)", t_full, t_full),
                     (label, "1-pixel scissor (Picker.pick)", t_sc, t_full),
                     (label, "full pass + whole readback", t_all, t_full)]
        renderer_name = r.ctx.info["GL_RENDERER"]
    print(f"picking at {SIZE[0]}x{SIZE[1]} on {renderer_name}")
    print(f"{'scene':<22}{'contender':<34}{'ms':>9}{'× book':>9}")
    for scene, name, t, ref in rows:
        print(f"{scene:<22}{name:<34}{t * 1000:9.2f}{t / ref:9.2f}")


if __name__ == "__main__":
    main()

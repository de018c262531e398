"""Write ``teapot_textured.obj`` with its ``.mtl`` and ``.png``: the Utah teapot, built by sintesis from its
32 Bézier patches, as a real OBJ file would store it.

Positions are shared between the patches that meet at a seam (one ``v`` line per point), while texture
coordinates and normals are their own lists (``vt``, ``vn``) and each face corner names its own triple
``v/vt/vn``: a reader that keeps one texture coordinate per position smears the texture along the seams.
The texture is a glaze pattern drawn here (blue and white tiles, a red band at the top of the image so
that its orientation shows). Run: ``python examples/scenes/meshes/make_textured_teapot.py``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def texture(size: int = 256) -> np.ndarray:
    y, x = np.mgrid[0:size, 0:size] / size  # row 0 = top of the image = t near 1
    tiles = ((np.floor(x * 16) + np.floor(y * 8)) % 2).astype(bool)
    img = np.where(tiles[..., None], [236, 240, 248], [40, 80, 170]).astype(np.float64)
    ring = np.abs(((x * 16) % 1) - 0.5) + np.abs(((y * 8) % 1) - 0.5) < 0.25  # a diamond in every tile
    img[ring & tiles] = [70, 120, 200]
    img[ring & ~tiles] = [250, 250, 255]
    img[y < 0.08] = [190, 40, 35]  # the top of the image: the red band
    return img.astype(np.uint8)


def main() -> None:
    from sintesis.geometry import make_primitive
    from sintesis.geometry.weld import weld
    from sintesis.images import write_image
    m = make_primitive("teapot")
    tris = m.triangles()
    pos, nor, uv = m.positions, m.attributes["normal"], m.attributes["texcoord"]
    shared, lowest = weld(pos, 5)  # one v line per point
    vt, vt_of = np.unique(np.round(uv, 5), axis=0, return_inverse=True)
    vn, vn_of = np.unique(np.round(nor, 4), axis=0, return_inverse=True)
    lines = ["# The Utah teapot (M. Newell, 1975) tessellated by sintesis from its Bézier patches.",
             "# Written by make_textured_teapot.py.", "mtllib teapot_textured.mtl", "o teapot"]
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in pos[lowest]]
    lines += [f"vt {s:.5f} {t:.5f}" for s, t in vt]
    lines += [f"vn {x:.4f} {y:.4f} {z:.4f}" for x, y, z in vn]
    lines.append("usemtl glaze")
    v1, t1, n1 = shared + 1, vt_of.reshape(-1) + 1, vn_of.reshape(-1) + 1
    for a, b, c in tris:
        lines.append("f " + " ".join(f"{v1[i]}/{t1[i]}/{n1[i]}" for i in (a, b, c)))
    (HERE / "teapot_textured.obj").write_text("\n".join(lines) + "\n")
    (HERE / "teapot_textured.mtl").write_text(
        "# The teapot's glaze: the texture modulates Kd; a white, fairly sharp highlight.\n"
        "newmtl glaze\nKa 0.25 0.25 0.25\nKd 1 1 1\nKs 0.6 0.6 0.6\nNs 80\nd 1\nmap_Kd teapot_textured.png\n")
    write_image(HERE / "teapot_textured.png", texture())


if __name__ == "__main__":
    main()

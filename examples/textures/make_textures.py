"""Regenerate the small example textures in this folder (all procedural, seeded, < 200 KB in total).

- ``checker.png``      64×64 checkerboard of 8×8 squares (Figure 6.2's repeat tests)
- ``checker.rgb``      the same at 32×32 as raw RGB bytes, Listing 6.1's format (load with width=height=32)
- ``cube/posx.png`` …  a labelled test cube map, 64 px faces (posx/negx/posy/negy/posz/negz)
- ``bumps_height.png`` 64×64 tileable fBm height field; ``bumps_normal.png`` its tangent-space normal map

Run: ``.venv/bin/python examples/textures/make_textures.py``.
"""

from __future__ import annotations

from pathlib import Path


from sintesis.images import write_image
from sintesis.textures import (checkerboard, labelled_cubemap, noise_texture2d, normal_map_from_height,
                               unfold_cubemap)

HERE = Path(__file__).resolve().parent
CUBE_NAMES = ("posx", "negx", "posy", "negy", "posz", "negz")


def main(folder: Path = HERE) -> list[Path]:
    folder = Path(folder)
    written = [write_image(folder / "checker.png", checkerboard(64, 8, colors=((235, 235, 225), (40, 60, 110)))),
               write_image(folder / "checker.rgb", checkerboard(32, 4, colors=((235, 235, 225), (40, 60, 110))))]
    cube = labelled_cubemap(64)
    for name, face in zip(CUBE_NAMES, cube.faces):
        written.append(write_image(folder / "cube" / f"{name}.png", face))
    written.append(write_image(folder / "cube_unfolded.png", unfold_cubemap(cube, background=32)))
    height = noise_texture2d(64, seed=7, scale=4, octaves=3)
    written.append(write_image(folder / "bumps_height.png", height))
    written.append(write_image(folder / "bumps_normal.png", normal_map_from_height(height, strength=6.0)))
    return written


if __name__ == "__main__":
    files = main()
    total = sum(p.stat().st_size for p in files)
    print(f"wrote {len(files)} files, {total / 1024:.1f} KB")

"""Chapter 8: advanced textures — cube maps and a skybox, lattices, solid textures, bump and displacement.

The cube map of ``examples/scenes/cubemap/`` (six 64-pixel faces) was made by
:func:`sky_cubemap`: ``write_cubemap(sky_cubemap(64), folder)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import entry, magnify, render, render_file, scene_path, scene_table
from .compose import tile

FACE_FILES = ("posx", "negx", "posy", "negy", "posz", "negz")  # GL order +X, −X, +Y, −Y, +Z, −Z
TOWER_COLOURS = ((0.85, 0.2, 0.15), (0.95, 0.8, 0.2), (0.2, 0.35, 0.85), (0.92, 0.92, 0.92), (0.6, 0.2, 0.7),
                 (0.15, 0.6, 0.6))


def sky(directions: np.ndarray) -> np.ndarray:
    """A procedural environment: a sky with a sun, a checkered ground, six coloured towers on the horizon."""
    d = directions / np.linalg.norm(directions, axis=-1, keepdims=True)
    y = d[..., 1]
    horizon, zenith = np.array([0.88, 0.91, 0.95]), np.array([0.22, 0.42, 0.85])
    out = horizon + (zenith - horizon) * np.sqrt(np.clip(y, 0, 1))[..., None]
    sun = np.array([0.5, 0.55, -0.67])
    sun /= np.linalg.norm(sun)
    glow = np.clip(d @ sun, 0, 1)[..., None]
    out = out + np.array([1.0, 0.85, 0.55]) * (3.0 * glow ** 300 + 0.25 * glow ** 8)
    t = -1.0 / np.minimum(y, -1e-3)                        # where the ray meets the ground y = −1
    check = (np.floor(d[..., 0] * t) + np.floor(d[..., 2] * t)) % 2
    ground = np.array([0.55, 0.42, 0.30]) + (np.array([0.30, 0.50, 0.28]) - np.array([0.55, 0.42, 0.30])) * check[..., None]
    haze = np.exp(-np.abs(y) * 6)[..., None]
    ground = ground * (1 - haze) + 0.8 * horizon * haze
    out = np.where((y < 0)[..., None], ground, out)
    azimuth = np.arctan2(d[..., 0], -d[..., 2])
    for k, c in enumerate(TOWER_COLOURS):
        a0 = -np.pi + (k + 0.5) * 2 * np.pi / len(TOWER_COLOURS)
        off = np.angle(np.exp(1j * (azimuth - a0)))
        tower = (np.abs(off) < 0.13) & (y > -0.02) & (y < 0.18 + 0.1 * (k % 2))
        out[tower] = c
    return np.clip(out, 0, 1)


def sky_cubemap(size: int = 64):
    """Six ``size``-pixel uint8 faces of :func:`sky`."""
    from ..images import to_uint8
    from ..textures import CubeMap, cubemap_from_function
    return CubeMap(to_uint8(cubemap_from_function(size, sky).faces), name="procedural sky")


def write_cubemap(cube, folder: Path) -> None:
    """The faces as posx.png … negz.png (what :func:`sintesis.textures.load_cubemap` reads)."""
    from ..images import write_image
    folder.mkdir(parents=True, exist_ok=True)
    for face, name in zip(cube.faces, FACE_FILES):
        write_image(folder / f"{name}.png", face)


@entry("figure-8.1", "A cube map unfolded, and a teapot reflecting it inside its skybox (figure 8.1)",
       spec=("C8.1",), chapter=8, source="Figure 8.1, Listings 8.1, 8.2")
def figure_8_1() -> np.ndarray:
    from ..textures import load_cubemap, unfold_cubemap
    cube = load_cubemap(scene_path("cubemap"))
    cross = magnify(unfold_cubemap(cube, background=255)[..., :3])             # 192 × 256 (the 64-px faces)
    scene = render_file("ch8_environment.toml", size=(192, 192))
    return tile([cross, scene], ["the six faces", "environment map + skybox"])


@entry("figure-8.2", "Lattices with discard (figure 8.2)", spec=("C8.2",), chapter=8,
       source="Figure 8.2, Listing 8.3")
def figure_8_2() -> np.ndarray:
    cases = [((16, 8), (0.25, 0.25)), ((8, 4), (0.1, 0.5)), ((24, 1), (0.3, 0.0))]
    imgs = [render_file("ch8_lattice.toml", sets=(f"objects.0.lattice.repeat=[{r[0]}, {r[1]}]",
                                                  f"objects.0.lattice.size=[{s[0]}, {s[1]}]")) for r, s in cases]
    return tile(imgs, [f"{r[0]}×{r[1]}, size {s[0]}, {s[1]}" for r, s in cases])


@entry("figure-8.3-8.4", "Solid textures from a 3D noise texture: wood and marble (figures 8.3, 8.4)",
       spec=("C8.3",), chapter=8, source="Figures 8.3, 8.4, Listing 8.4")
def figure_8_3_8_4() -> np.ndarray:
    wood = render_file("ch8_solid.toml")
    marble = render_file("ch8_solid.toml", sets=('objects.0.solid_texture.kind="marble"',
                                                 "objects.0.solid_texture.s1=0.35", "objects.0.solid_texture.s2=2.5"))
    noise = render_file("ch8_solid.toml", sets=('objects.0.solid_texture.kind="noise"',
                                                "objects.0.solid_texture.s1=2.0", "objects.0.solid_texture.s2=1.2"))
    return tile([wood, marble, noise], ["wood", "marble", "noise (S1 = 2)"])


@entry("figure-8.5-8.6", "Bump mapping by algorithm, by noise and by a normal map (figures 8.5, 8.6)",
       spec=("C8.4",), chapter=8, source="Figures 8.5, 8.6, section 8.4")
def figure_8_5_8_6() -> np.ndarray:
    plain = render_file("ch8_bump.toml", sets=("objects.0.bump.strength=0",))
    bumps = render_file("ch8_bump.toml")
    noise = render_file("ch8_bump.toml", sets=('objects.0.bump.kind="noise"', "objects.0.bump.strength=0.5",
                                               "objects.0.bump.repeat=[2, 1]"))
    normal_map = render_file("ch8_bump.toml", sets=('objects.0.bump.kind="normal_map"', "objects.0.bump.repeat=[3, 2]"))
    return tile([plain, bumps, noise, normal_map], ["no bump", "algorithm", "noise", "normal map"], cols=4)


@entry("figure-8.7", "Displacement mapping on a tessellated plane (figure 8.7)", spec=("C8.5",), chapter=8,
       source="Figure 8.7, section 8.5")
def figure_8_7() -> np.ndarray:
    flat = render_file("ch8_displacement.toml", sets=("objects.0.displacement.amount=0",))
    moved = render_file("ch8_displacement.toml")
    return tile([flat, moved], ["amount = 0", "amount = 0.45"])



# The book's shaders of this chapter (shaders/book/), drawn through the reader's-program path beside the
# built-in techniques. The vertex stages the book does not print light per vertex with Listing 5.1's
# phong, for one point light, so the built-in side is drawn with Gouraud shading and the same light.
LISTING_LIGHT = {"type": "point", "position": [2.5, 3.0, 4.0], "La": [0.35, 0.35, 0.35]}


def _with_program(table: dict, program: dict, features: tuple[str, ...]) -> dict:
    """The same scene with its first object drawn by ``program`` instead of the built-in ``features``."""
    import copy
    out = copy.deepcopy(table)
    out["programs"] = {"book": program}
    obj = out["objects"][0]
    for key in features:
        obj.pop(key, None)
    obj["program"] = "book"
    return out


def _render_table(table: dict, w: int = 112, h: int = 112) -> np.ndarray:
    from ..scene import build_scene
    return render(build_scene(table, scene_path("textures.toml")), w, h)


@entry("listing-8.3-program", "Listing 8.3 as a program file (book:listing-8.3) beside the built-in lattice",
       spec=("C13.5", "C8.2"), chapter=8, source="Listing 8.3")
def listing_8_3_program() -> np.ndarray:
    table = {"render": {"background": [1, 1, 1]},
             "camera": {"eye": [0.0, 0.9, 3.2], "target": [0, 0, 0], "fovy": 40.0},
             "lights": [LISTING_LIGHT],
             "objects": [{"mesh": {"primitive": "sphere", "segments": 64, "rings": 32},
                          "material": {"color": [0.95, 0.55, 0.15], "ks": [0.4, 0.4, 0.4], "shininess": 30.0,
                                       "shading": "gouraud"},
                          "double_sided": True, "lattice": {"repeat": [16, 8], "size": [0.25, 0.25]}}]}
    # nVeces and talla are the listing's own uniforms: the built-in lattice's repeat and size.
    book = _with_program(table, {"vertex": "book:listing-8.3", "fragment": "book:listing-8.3",
                                 "uniforms": {"nVeces": [16, 8], "talla": [0.25, 0.25]}}, ("lattice",))
    return tile([_render_table(book), _render_table(table)], ["book:listing-8.3", "built-in lattice"])


@entry("listing-8.1-program", "Listing 8.1 as a program file (book:listing-8.1) beside the built-in environment map",
       spec=("C13.5", "C8.1"), chapter=8, source="Listing 8.1")
def listing_8_1_program() -> np.ndarray:
    path = scene_path("ch8_environment.toml")
    table = scene_table(path.name)
    obj = table["objects"][0]
    obj["environment"] = {"map": "cubemap", "amount": 1.0}  # a perfect mirror, as the listing draws it
    # mapa, the listing's samplerCube, takes the same folder of six faces as the built-in.
    book = _with_program(table, {"vertex": "book:listing-8.1", "fragment": "book:listing-8.1",
                                 "uniforms": {"mapa": "cubemap"}}, ("environment",))
    from ..scene import build_scene
    images = [render(build_scene(t, path), 112, 112) for t in (book, table)]
    return tile(images, ["book:listing-8.1", "built-in environment"])


@entry("listing-8.4-program", "The 3D texture read of section 8.3 (Listing 8.4's volume) as a program file "
       "(book:listing-8.4) beside the built-in solid texture", spec=("C13.5", "C8.3"), chapter=8,
       source="Listing 8.4, section 8.3")
def listing_8_4_program() -> np.ndarray:
    from ..passes.solid_texture import NOISE_OCTAVES, NOISE_SCALE
    from ..scene import build_scene
    from ..textures import Texture3D, noise_texture3d
    path = scene_path("ch8_solid.toml")
    table = scene_table(path.name)
    s1, s2 = 2.0, 1.2
    obj = table["objects"][0]
    obj["material"]["shading"] = "gouraud"  # the listing lights per vertex (Listing 5.2)
    obj["solid_texture"] = {"kind": "noise", "s1": s1, "s2": s2, "colors": [[0, 0, 0], [1, 1, 1]]}
    # madera: the volume the built-in reads (64³, seed 0), given to the listing as a grey RGB Texture3D
    # (the listing multiplies the colour by the texel's three channels).
    noise = np.asarray(noise_texture3d(64, seed=0, scale=NOISE_SCALE, octaves=NOISE_OCTAVES, tileable=True))
    grey = noise.reshape(noise.shape[:3])
    volume = Texture3D(np.stack([grey, grey, grey], axis=-1))
    book = _with_program(table, {"vertex": "book:listing-8.4", "fragment": "book:listing-8.4",
                                 "uniforms": {"madera": volume, "S1": s1, "S2": s2}}, ("solid_texture",))
    images = [render(build_scene(t, path), 112, 112) for t in (book, table)]
    return tile(images, ["book:listing-8.4", "built-in solid texture"])

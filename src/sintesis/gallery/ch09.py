"""Chapter 9: image processing — effects, convolution, antialiasing, warps and morphs.

The photographs are scikit-image's sample images (astronaut, chelsea,
coffee), shipped with the library, cropped square and reduced with Pillow.
Drawn larger (:func:`sintesis.gallery.readable`), an effect that does not
depend on the pixel size (swirl, brightness, blend, flips, warps) runs on the
photograph resized to the larger size; the convolutions, whose kernels are
counted in pixels, and the antialiasing of figure 9.4 run at the small size and
their panels are magnified pixel by pixel, so they show what the filter did.
"""

from __future__ import annotations

import math

from functools import lru_cache

import numpy as np

from . import entry, magnify, px
from .compose import tile


@lru_cache(maxsize=None)
def photo(name: str, size: int = 108) -> np.ndarray:
    """One of the sample photographs in ``examples/images`` (scikit-image's, cropped), ``size`` px a side, RGB."""
    from PIL import Image
    from . import examples_dir
    from ..images import read_image
    img = read_image(examples_dir() / "images" / f"{name}.png", channels=3)
    return np.asarray(Image.fromarray(img).resize((size, size), Image.LANCZOS))


def _magnify(img: np.ndarray, k: int) -> np.ndarray:
    """Nearest-neighbour enlargement, so single pixels (stairs) stay visible."""
    return np.repeat(np.repeat(img, k, axis=0), k, axis=1)


@entry("figure-9.1", "Swirl (Figure 9.1)", spec=("C9.1",), chapter=9, source="Figure 9.1")
def figure_9_1() -> np.ndarray:
    from .. import imaging
    a = photo("astronaut", px(124))
    return tile([a, imaging.swirl(a, math.degrees(3.0), 0.5)], ["original", "swirl 3.0, r 0.5"])


@entry("figure-9.2", "Brightness, negative and greyscale (Figure 9.2, Listing 9.1)", spec=("C9.1",), chapter=9,
       source="Figure 9.2")
def figure_9_2() -> np.ndarray:
    from .. import imaging
    a = photo("chelsea", px(108))
    panels = [a, imaging.brightness(a, 1.6), imaging.negative(a), imaging.grayscale(a)]
    return tile(panels, ["(a) original", "(b) brightness 1.6", "(c) negative", "(d) greyscale"], cols=2)


@entry("figure-9.3", "Blend of two images, alpha 0.33 and 0.66 (Figure 9.3, Listing 9.2)", spec=("C9.1",), chapter=9,
       source="Figure 9.3")
def figure_9_3() -> np.ndarray:
    from .. import imaging
    # As the book: the original of Figure 9.2 mixed with the swirl of Figure 9.1.
    a = photo("chelsea", px(124))
    b = imaging.swirl(photo("astronaut", px(124)), math.degrees(3.0), 0.5)
    return tile([imaging.blend(a, b, 0.33), imaging.blend(a, b, 0.66)], ["(a) alpha = 0.33", "(b) alpha = 0.66"])


@entry("exercise-9.1", "Difference of two images (Exercise 9.1)", spec=("C9.1",), chapter=9, source="Exercise 9.1")
def exercise_9_1() -> np.ndarray:
    from .. import imaging
    a = photo("coffee", px(82))
    b = imaging.swirl(a, math.degrees(1.5), 0.45)
    return tile([a, b, imaging.brightness(imaging.difference(a, b), 2.0)], ["a", "b: swirled", "|a - b| x 2"])


@entry("table-9.1", "Convolution filters: blur, sharpen, edges (Table 9.1, Listing 9.3)", spec=("C9.2",), chapter=9,
       source="Table 9.1")
def table_9_1() -> np.ndarray:
    from .. import imaging
    a = photo("astronaut")
    # Edges of the greyscale image, brightened to be seen: one chain, one upload, one download.
    edges = imaging.chain(a, ["grayscale", ("convolve", "edges"), ("brightness", 3.0)])
    panels = [a, imaging.convolve(a, "blur"), imaging.convolve(a, "sharpen"), edges]
    return tile([magnify(p) for p in panels], ["original", "(a) blur", "(b) sharpen", "(c) edges x 3"], cols=2)


@entry("exercise-9.2", "Filters of any size: 7x7 box, 15x15 Gaussian (two passes), 3x5 motion (Exercise 9.2)",
       spec=("C9.2",), chapter=9, source="Exercise 9.2")
def exercise_9_2() -> np.ndarray:
    from .. import imaging
    a = photo("coffee")
    g = np.exp(-np.linspace(-2.5, 2.5, 15) ** 2)
    motion = np.zeros((3, 5))
    motion[1] = 1.0
    motion[0, 4] = motion[2, 0] = 0.5
    panels = [a, imaging.convolve(a, np.ones((7, 7)), normalize=True),
              imaging.convolve(a, np.outer(g, g), normalize=True, wrap="mirror"),
              imaging.convolve(a, motion, normalize=True)]
    return tile([magnify(p) for p in panels], ["original", "7x7 box", "15x15 Gaussian", "3x5 motion"], cols=2)


@entry("figure-9.4", "Aliased and multisampled lines, and FXAA (Figure 9.4, section 9.3)", spec=("C9.3",), chapter=9,
       source="Figure 9.4")
def figure_9_4() -> np.ndarray:
    from .. import imaging
    size = 54
    rng = np.random.default_rng(94)
    angles = np.linspace(0.15, 1.35, 5)
    segs = [(4, 50, 4 + 46 * np.cos(t), 50 - 46 * np.sin(t)) for t in angles]
    segs += [(6 + 8 * k + rng.uniform(0, 1), 6, 50, 10 + 8 * k) for k in range(3)]
    panels, labels = [], []
    aliased, _ = imaging.draw_lines(segs, (size, size), samples=0)
    for asked in (0, 4, 8):
        img, got = imaging.draw_lines(segs, (size, size), samples=asked)
        panels.append(img)
        labels.append("0 samples" if asked == 0 else f"{asked} asked: got {got}")
    panels.insert(1, imaging.fxaa(aliased))
    labels.insert(1, "0 + FXAA")
    return tile([_magnify(p[..., :3], px(2)) for p in panels], labels, cols=2)


@entry("exercise-9.4", "Flips and scaling that keeps the aspect ratio (Exercise 9.4, section 9.4)", spec=("C9.4",),
       chapter=9, source="Exercise 9.4")
def exercise_9_4() -> np.ndarray:
    from .. import imaging
    a = photo("chelsea", px(82))
    wide = np.ascontiguousarray(a[px(20):px(62)])  # 82 x 42: scaling keeps this aspect
    panels = [a, imaging.flip(a, "horizontal"), imaging.flip(a, "vertical")]
    half = imaging.scale(wide, 0.5)
    canvas = np.full_like(a, 255)
    canvas[:px(42), :] = wide
    canvas[px(50):px(50) + half.shape[0], :half.shape[1]] = half
    return tile(panels + [canvas], ["original", "horizontal", "vertical", "scale 0.5"], cols=2)


def _mesh_picture(offsets: np.ndarray, grid: tuple[int, int], size: int) -> np.ndarray:
    from .. import imaging
    from ..passes.image.geometric import grid_vertices
    v = grid_vertices(grid, (size, size)) + offsets
    segs = [(*v[r, c], *v[r, c + 1]) for r in range(v.shape[0]) for c in range(v.shape[1] - 1)]
    segs += [(*v[r, c], *v[r + 1, c]) for r in range(v.shape[0] - 1) for c in range(v.shape[1])]
    img, _ = imaging.draw_lines(segs, (size, size), samples=4, width=px(1.0), color=(0.1, 0.2, 0.6, 1.0))
    return img


@entry("figure-9.5", "Warping with a polygon mesh (Figure 9.5)", spec=("C9.4",), chapter=9, source="Figure 9.5")
def figure_9_5() -> np.ndarray:
    from .. import imaging
    from ..passes.image.geometric import ripple
    size, grid = px(82), (12, 12)
    a = photo("astronaut", size)
    d = ripple(grid, (size, size), amplitude=0.08, waves=1.5, phase=0.0)
    return tile([a, _mesh_picture(d, grid, size), imaging.warp(a, d, grid)],
                ["original", "mesh", "warped"])


@entry("section-9.4-morph", "Morphing two images: meshes moved by point pairs while colours cross-fade (section 9.4)",
       spec=("C9.4",), chapter=9, source="Section 9.4")
def morph_sheet() -> np.ndarray:
    from .. import imaging
    size = px(96)
    a, b = photo("astronaut", size), photo("chelsea", size)
    # The eyes and mouth of one face to those of the other, in pixels of the 96-px crops.
    pairs = np.array([[38, 21, 34, 38], [47, 21, 64, 36], [42, 29, 50, 66]], dtype=np.float64) * px(1)
    frames = list(imaging.morph_frames(a, b, 5, (12, 12), pairs=pairs))
    return tile(frames, [f"t = {k / 4:.2f}" for k in range(5)])


# --------------------------------------------------------------------------- the book's listings as shader files
# Listings 9.1–9.3 as printed (shaders/book/), run through `sintesis image shader` / imaging.shader,
# beside sintesis's own effect: the two give the same pixels (tests/gl/test_image_user_shader.py).

@entry("listing-9.1-program", "Listing 9.1 as a shader file (alfa = 1.6) beside the built-in brightness",
       spec=("C13.5", "C13.3", "C9.1"), chapter=9, source="Listing 9.1")
def listing_9_1_program() -> np.ndarray:
    from .. import imaging
    a = photo("chelsea", px(108))
    return tile([a, imaging.shader(a, "book:listing-9.1", alfa=1.6), imaging.brightness(a, 1.6)],
                ["original", "book:listing-9.1", "built-in brightness"])


@entry("listing-9.2-program", "Listing 9.2 as a shader file (alfa = 0.33) beside the built-in blend",
       spec=("C13.5", "C13.3", "C9.1"), chapter=9, source="Listing 9.2")
def listing_9_2_program() -> np.ndarray:
    from .. import imaging
    a = photo("chelsea", px(108))
    b = imaging.swirl(photo("astronaut", px(108)), math.degrees(3.0), 0.5)  # the two images of Figure 9.3
    return tile([imaging.shader(a, "book:listing-9.2", b, alfa=0.33), imaging.blend(a, b, 0.33)],
                ["book:listing-9.2", "built-in blend"])


@entry("listing-9.3-program", "Listing 9.3 as a shader file (Table 9.1's filters) beside the built-in convolution",
       spec=("C13.5", "C13.3", "C9.2"), chapter=9, source="Listing 9.3")
def listing_9_3_program() -> np.ndarray:
    from .. import imaging
    a = photo("astronaut")
    # Edges of the greyscale image, brightened to be seen, as in table-9.1: the shader is a chain step.
    mine = [imaging.shader(a, "book:listing-9.3", filtro="blur"),
            imaging.shader(a, "book:listing-9.3", filtro="sharpen"),
            imaging.chain(a, ["grayscale", "shader:book:listing-9.3:filtro=edges", ("brightness", 3.0)])]
    builtin = [imaging.convolve(a, "blur"), imaging.convolve(a, "sharpen"),
               imaging.chain(a, ["grayscale", ("convolve", "edges"), ("brightness", 3.0)])]
    panels = [magnify(p) for p in mine + builtin]  # the kernels are in pixels: shown at their own size, magnified
    return tile(panels, ["9.3 blur", "9.3 sharpen", "9.3 edges x 3", "built-in blur", "built-in sharpen",
                         "built-in edges x 3"], cols=3)

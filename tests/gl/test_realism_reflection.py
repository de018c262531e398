"""Planar reflections (section 7.2, eq 7.3, Listing 7.2): where the mirrored object appears, and only there."""

import numpy as np
import pytest
from scipy import ndimage
from skimage.draw import polygon as fill_polygon

from sintesis.render import Renderer
from sintesis.scene import build_scene
from sintesis.transforms import mirror

N = 64
RED, GREEN, WHITE = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([1.0, 1, 1])
MIRROR_SIZE = (0.35, 2.6)   # narrow in x: the reflection of the cube is wider than the mirror
CUBE = {"name": "cube", "mesh": "cube", "color": list(RED), "transform": [{"translate": [0, 0.45, 0]},
                                                                         {"rotate_y": 30}, {"scale": 0.5}]}


def scene(stencil=True, alpha=0.5):
    floor = {"name": "mirror", "mesh": {"primitive": "plane", "size": list(MIRROR_SIZE)}, "color": list(GREEN)}
    return build_scene({"render": {"background": list(WHITE)},
                        "camera": {"eye": [0.3, 1.4, 2.4], "target": [0, 0, 0], "fovy": 45},
                        "objects": [floor, CUBE], "mirrors": [{"object": "mirror", "alpha": alpha,
                                                               "stencil": stencil}]})


def project(frame, points):
    """Pixel (row, column) centres of world points, through the frame's matrices and the viewport."""
    p = np.c_[points, np.ones(len(points))] @ (frame.projection @ frame.view).T
    ndc = p[:, :3] / p[:, 3:]
    col = (ndc[:, 0] + 1) / 2 * N - 0.5
    row = N - (ndc[:, 1] + 1) / 2 * N - 0.5
    return row, col


def hull_mask(frame, points):
    from scipy.spatial import ConvexHull
    row, col = project(frame, points)
    h = ConvexHull(np.c_[row, col])
    mask = np.zeros((N, N), bool)
    rr, cc = fill_polygon(row[h.vertices] + 0.5, col[h.vertices] + 0.5, (N, N))  # pixel-centre convention
    mask[rr, cc] = True
    return mask


def render_with_frame(sc):
    with Renderer(N, N) as r:
        frame = r.frames(sc)[0]
        return r.render(sc)[..., :3].astype(float) / 255, frame


def cube_corners(model):
    c = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    return (np.c_[c, np.ones(8)] @ model.T)[:, :3]


@pytest.fixture(scope="module")
def masks():
    sc = scene()
    img, frame = render_with_frame(sc)
    cube = next(it for it in frame.items if it.name == "cube")
    corners = cube_corners(cube.model.astype(np.float64))
    M = mirror((0, 0, 0), (0, 1, 0)).astype(np.float64)
    mirrored = (np.c_[corners, np.ones(8)] @ M.T)[:, :3]
    sx, sz = MIRROR_SIZE
    quad = np.array([[-sx / 2, 0, -sz / 2], [sx / 2, 0, -sz / 2], [sx / 2, 0, sz / 2], [-sx / 2, 0, sz / 2]])
    return dict(img=img, frame=frame, real=hull_mask(frame, corners), reflected=hull_mask(frame, mirrored),
                mirror=hull_mask(frame, quad), mirrored_centre=project(frame, (M @ np.r_[0, 0.45, 0, 1])[None, :3]))


def close(img, colour, tol=2.5 / 255):
    return np.all(np.abs(img - colour) <= tol, axis=-1)


def test_the_mirror_matrix_reflects_the_cube_below_the_floor(masks):
    row, col = masks["mirrored_centre"]
    r, c = int(round(row[0])), int(round(col[0]))
    assert masks["mirror"][r, c] and not masks["real"][r, c]
    # the mirrored centre's pixel shows the cube through the half-transparent mirror: ½·green + ½·red
    assert close(masks["img"][r, c], 0.5 * GREEN + 0.5 * RED)


def test_the_reflection_shows_only_inside_the_mirror(masks):
    img = masks["img"]
    shrink = lambda m: ndimage.binary_erosion(m, iterations=1)
    grow = lambda m: ndimage.binary_dilation(m, iterations=1)
    inside = shrink(masks["reflected"]) & shrink(masks["mirror"]) & ~grow(masks["real"])
    outside = shrink(masks["reflected"]) & ~grow(masks["mirror"]) & ~grow(masks["real"])
    assert inside.sum() > 20 and outside.sum() > 20  # the reflection is wider than the mirror
    assert close(img[inside], 0.5 * GREEN + 0.5 * RED).all()
    assert close(img[outside], WHITE).all()          # the stencil really masks
    # The mirror where nothing is reflected: its colour over the background.
    bare = shrink(masks["mirror"]) & ~grow(masks["reflected"]) & ~grow(masks["real"])
    assert bare.sum() > 10 and close(img[bare], 0.5 * GREEN + 0.5 * WHITE).all()


def test_without_the_stencil_the_reflection_spills_outside_the_mirror(masks):
    img, _ = render_with_frame(scene(stencil=False))
    outside = ndimage.binary_erosion(masks["reflected"], iterations=1) & \
        ~ndimage.binary_dilation(masks["mirror"] | masks["real"], iterations=1)
    assert close(img[outside], RED).mean() > 0.9      # Figure 7.3, left


def test_the_real_cube_is_drawn_normally(masks):
    core = ndimage.binary_erosion(masks["real"], iterations=1)
    assert close(masks["img"][core], RED).all()


def test_a_perfect_mirror_shows_the_reflection_unchanged(masks):
    img, _ = render_with_frame(scene(alpha=0.0))
    inside = ndimage.binary_erosion(masks["reflected"] & masks["mirror"], iterations=1) & \
        ~ndimage.binary_dilation(masks["real"], iterations=1)
    assert close(img[inside], RED).all()


def test_every_technique_together_in_two_views_with_multisampling(tmp_path):
    """Mirror + skybox + shadow map + reflective, bumped, lattice and transparent objects, OIT, 2 views, MSAA."""
    from sintesis.gallery.ch08 import sky_cubemap, write_cubemap
    write_cubemap(sky_cubemap(16), tmp_path / "sky")
    cam = {"eye": [1.5, 1.5, 2.5], "target": [0, 0.3, 0]}
    raw = {"render": {"transparency": "weighted", "samples": 4},
           "views": [{"viewport": [0, 0, 0.5, 1], "camera": cam},
                     {"viewport": [0.5, 0, 0.5, 1], "camera": {**cam, "eye": [-2.0, 1.0, 2.0]}}],
           "lights": [{"type": "directional", "direction": [-0.3, -1, -0.4]}],
           "skybox": "sky", "mirrors": [{"object": "floor", "alpha": 0.3}], "shadows": {"method": "map", "size": 256},
           "objects": [{"name": "floor", "mesh": {"primitive": "plane", "size": 3}, "material": {"color": [0.7, 0.7, 0.7]}},
                       {"name": "chrome", "mesh": "sphere", "environment": True, "bump": {"kind": "bumps"},
                        "transform": [{"translate": [0, 0.6, 0]}, {"scale": 0.4}]},
                       {"name": "cage", "mesh": "cube", "lattice": {"repeat": [4, 4]}, "material": {"color": [1, 0.5, 0]},
                        "double_sided": True, "transform": [{"translate": [0.8, 0.4, 0]}, {"scale": 0.5}]},
                       {"name": "glass", "mesh": "cube", "alpha": 0.4, "material": {"color": [0.2, 0.4, 1]},
                        "transform": [{"translate": [-0.8, 0.4, 0.2]}, {"scale": 0.5}]}]}
    sc = build_scene(raw, tmp_path / "s.toml")
    with Renderer(64, 32, samples=4) as r:
        img = r.render(sc)
    left, right = img[:, :32, :3], img[:, 32:, :3]
    assert left.std() > 10 and right.std() > 10
    assert np.abs(left.astype(int) - right.astype(int)).mean() > 5   # two different views

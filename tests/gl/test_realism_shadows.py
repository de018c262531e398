"""Shadows (section 7.3): eq 7.4's projection at the pixel, polygon offset, stencil; a shadow map on a sphere."""

import numpy as np
import pytest
from scipy import ndimage
from skimage.draw import polygon as fill_polygon

from sintesis.render import Renderer
from sintesis.scene import build_scene

N = 64
LIGHT = [0.6, 3.0, 0.4]
FLOOR_GREY = 0.8


def planar_scene(**shadow):
    floor = {"name": "floor", "mesh": {"primitive": "plane", "size": 4}, "color": [FLOOR_GREY] * 3}
    box = {"name": "box", "mesh": "cube", "color": [0.1, 0.2, 0.9],
           "transform": [{"translate": [-0.1, 0.9, 0.1]}, {"rotate": [35, 0.3, 1, 0.2]}, {"scale": 0.6}]}
    return build_scene({"render": {"background": [1, 1, 1]},
                        "camera": {"eye": [1.8, 3.2, 3.4], "target": [0, 0, 0], "fovy": 42},
                        "lights": [{"type": "point", "position": LIGHT}],
                        "objects": [floor, box],
                        "shadows": {"method": "planar", "receiver": "floor", "alpha": 0.5, **shadow}})


def render(sc, n=N):
    with Renderer(n, n) as r:
        frame = r.frames(sc)[0]
        return r.render(sc)[..., :3].astype(float) / 255, frame


def to_pixels(frame, points):
    p = np.c_[points, np.ones(len(points))] @ (frame.projection @ frame.view).T
    ndc = p[:, :3] / p[:, 3:]
    return N - (ndc[:, 1] + 1) / 2 * N, (ndc[:, 0] + 1) / 2 * N  # (row, col) with pixel centres at +0.5


def triangles_mask(frame, tris):
    """Union of the pixels whose centres fall in the projected triangles (T, 3, 3)."""
    mask = np.zeros((N, N), bool)
    for t in tris:
        row, col = to_pixels(frame, t)
        rr, cc = fill_polygon(row - 0.5 + 1e-9, col - 0.5 + 1e-9, (N, N))
        mask[rr, cc] = True
    return mask


def eq_7_4(light, plane):
    """Eq 7.4 written out as the book prints it (L a point light, plane N·x + d = 0)."""
    L, n, d = np.asarray(light, float), np.asarray(plane[:3], float), float(plane[3])
    nl = n @ L
    m = np.zeros((4, 4))
    m[:3, :3] = (nl + d) * np.eye(3) - np.outer(L, n)
    m[:3, 3] = -L * d
    m[3, :3] = -n
    m[3, 3] = nl
    return m


@pytest.fixture(scope="module")
def expected():
    sc = planar_scene()
    img, frame = render(sc)
    box = next(it for it in frame.items if it.name == "box")
    mesh = box.mesh
    world = (np.c_[mesh.positions, np.ones(mesh.vertex_count)] @ box.model.astype(np.float64).T)
    S = eq_7_4(LIGHT, (0, 1, 0, 0))
    shadow = world @ S.T
    shadow = shadow[:, :3] / shadow[:, 3:]
    assert np.allclose(shadow[:, 1], 0, atol=1e-9)          # on the floor's plane
    tris = mesh.triangles()
    return dict(img=img, frame=frame, shadow=triangles_mask(frame, shadow[tris]),
                box=triangles_mask(frame, world[:, :3][tris]))


def shadow_pixels(img):
    return np.all(np.abs(img - 0.5 * FLOOR_GREY) <= 2 / 255, axis=-1)


def test_shadow_pixels_are_the_projection_of_eq_7_4(expected):
    img, shadow, box = expected["img"], expected["shadow"], expected["box"]
    seen = shadow & ~box                                       # where the box does not hide its own shadow
    assert seen.sum() > 150
    got = shadow_pixels(img) & ~ndimage.binary_dilation(box)
    want = seen & ~ndimage.binary_dilation(box)
    edge = ndimage.binary_dilation(want) & ~ndimage.binary_erosion(want)
    wrong = (got ^ want) & ~edge
    assert wrong.sum() == 0, f"{wrong.sum()} pixels off the projected silhouette by more than one pixel"
    # and nothing outside the projection is darkened
    assert shadow_pixels(img)[~ndimage.binary_dilation(shadow | box, iterations=1)].sum() == 0


def test_polygon_offset_removes_all_z_fighting(expected):
    interior = ndimage.binary_erosion(expected["shadow"] & ~expected["box"], iterations=1)
    with_offset, _ = render(planar_scene(polygon_offset=True))
    without, _ = render(planar_scene(polygon_offset=False))
    speckle_with = int((~shadow_pixels(with_offset) & interior).sum())
    speckle_without = int((~shadow_pixels(without) & interior).sum())
    assert speckle_with == 0
    assert speckle_without > 0  # the test sees stitching when there is some


def test_translucent_shadow_is_darkened_once_where_shadow_triangles_overlap(expected):
    # A closed box projects its front and back faces onto the same pixels: every shadow pixel is covered twice.
    interior = ndimage.binary_erosion(expected["shadow"] & ~expected["box"], iterations=1)
    once, _ = render(planar_scene(stencil=True))
    twice, _ = render(planar_scene(stencil=False))
    assert np.all(np.abs(once[interior] - 0.5 * FLOOR_GREY) <= 1.5 / 255)
    double = np.all(np.abs(twice - 0.25 * FLOOR_GREY) <= 2 / 255, axis=-1)
    assert double[interior].mean() > 0.9  # without the stencil, eq 7.1 twice: (1 − α)²


def test_the_stencil_keeps_shadows_on_the_receiver():
    small_floor = {"name": "floor", "mesh": {"primitive": "plane", "size": 1.0}, "color": [FLOOR_GREY] * 3}
    box = {"name": "box", "mesh": "cube", "color": [0.1, 0.2, 0.9],
           "transform": [{"translate": [0, 1.5, 0]}, {"scale": 0.8}]}
    raw = {"render": {"background": [1, 1, 1]}, "camera": {"eye": [0, 5, 0.01], "target": [0, 0, 0], "fovy": 50},
           "lights": [{"type": "point", "position": [2.0, 3.0, 0.0]}], "objects": [small_floor, box],
           "shadows": {"method": "planar", "receiver": "floor", "alpha": 0.5}}
    on, frame = render(build_scene(raw))
    off, _ = render(build_scene({**raw, "shadows": {**raw["shadows"], "stencil": False}}))
    floor = triangles_mask(frame, np.array([[[-0.5, 0, -0.5], [0.5, 0, -0.5], [0.5, 0, 0.5]],
                                            [[-0.5, 0, -0.5], [0.5, 0, 0.5], [-0.5, 0, 0.5]]]))
    box = np.abs(on - [0.1, 0.2, 0.9]).max(axis=-1) < 0.02
    beyond = ~ndimage.binary_dilation(floor | box, iterations=1)
    darkened = lambda img: img.max(axis=-1) < 0.9   # a shadow over the white background
    assert (darkened(off) & beyond).sum() > 20      # the projected box reaches beyond the small floor …
    assert (darkened(on) & beyond).sum() == 0       # … but with the stencil nothing falls off its edge


# --- shadow map on a curved receiver ---------------------------------------------------------------

SUN = np.array([-0.35, -1.0, -0.25])
BIG, SMALL = (np.array([0.0, -2.0, 0.0]), 2.0), (np.array([0.15, 0.7, 0.1]), 0.3)
KA, LA, LD = 0.2, 0.3, 0.8


def sphere_hit(o, d, centre, radius):
    """Nearest t ≥ 0 of rays o + t·d (…, 3) on a sphere, inf where they miss."""
    oc = o - centre
    b = np.einsum("...i,...i", oc, d)
    c = np.einsum("...i,...i", oc, oc) - radius ** 2
    a = np.einsum("...i,...i", d, d)
    disc = b * b - a * c
    sq = np.sqrt(np.maximum(disc, 0))
    t0, t1 = (-b - sq) / a, (-b + sq) / a
    t = np.where(t0 > 1e-6, t0, np.where(t1 > 1e-6, t1, np.inf))
    return np.where(disc >= 0, t, np.inf)


def map_scene(size=512, pcf=1):
    mat = {"color": [1, 1, 1], "ka": [KA] * 3, "kd": [1, 1, 1], "ks": [0, 0, 0]}
    return build_scene({"render": {"background": [0, 0, 0]},
                        "camera": {"eye": [0.6, 2.2, 2.6], "target": [0, 0.2, 0], "fovy": 45},
                        "lights": [{"type": "directional", "direction": SUN.tolist(), "La": [LA] * 3, "Ld": [LD] * 3}],
                        "objects": [{"name": "ground", "mesh": {"primitive": "sphere", "segments": 128, "rings": 64},
                                     "material": mat, "transform": [{"translate": BIG[0].tolist()}, {"scale": BIG[1]}]},
                                    {"name": "ball", "mesh": {"primitive": "sphere", "segments": 48, "rings": 24},
                                     "material": mat, "transform": [{"translate": SMALL[0].tolist()},
                                                                    {"scale": SMALL[1]}]}],
                        "shadows": {"method": "map", "size": size, "pcf": pcf}})


def test_shadow_map_on_a_sphere_matches_a_cpu_ray_test():
    img, frame = render(map_scene())
    # Camera rays through the pixel centres.
    inv = np.linalg.inv(frame.projection.astype(np.float64) @ frame.view.astype(np.float64))
    c = (np.arange(N) + 0.5) / N * 2 - 1
    x, y = np.meshgrid(c, -c)
    near = np.stack([x, y, -np.ones_like(x), np.ones_like(x)], -1) @ inv.T
    far = np.stack([x, y, np.ones_like(x), np.ones_like(x)], -1) @ inv.T
    o, e = near[..., :3] / near[..., 3:], far[..., :3] / far[..., 3:]
    d = e - o
    t_big, t_small = sphere_hit(o, d, *BIG), sphere_hit(o, d, *SMALL)
    on_ground = np.isfinite(t_big) & (t_big < t_small)
    X = o + np.where(on_ground, t_big, 0.0)[..., None] * d
    n = (X - BIG[0]) / BIG[1]
    L = -SUN / np.linalg.norm(SUN)
    ndotl = n @ L
    blocked = np.isfinite(sphere_hit(X + 1e-4 * n, np.broadcast_to(L, X.shape), *SMALL))
    lit_value = KA * LA + LD * np.maximum(ndotl, 0)
    dark_value = KA * LA
    # Compare where lit and shadowed differ clearly and away from the silhouettes.
    usable = on_ground & (ndotl > 0.25) & ~ndimage.binary_dilation(~on_ground, iterations=1)
    got_dark = np.abs(img[..., 0] - dark_value) < np.abs(img[..., 0] - lit_value)
    want_dark = blocked
    assert (want_dark & usable).sum() > 60, "the test scene must have a visible shadow"
    edge = ndimage.binary_dilation(want_dark, iterations=2) & ~ndimage.binary_erosion(want_dark, iterations=2)
    wrong = (got_dark ^ want_dark) & usable & ~edge
    assert wrong.sum() == 0, f"{wrong.sum()} receiver pixels disagree with the ray test"
    # lit pixels are the Phong value (no acne), shadowed ones the ambient term only
    lit = usable & ~want_dark & ~edge
    assert np.abs(img[..., 0][lit] - lit_value[lit]).max() < 4 / 255
    dark = usable & want_dark & ~edge
    assert np.abs(img[..., 0][dark] - dark_value).max() < 2 / 255


def test_planar_shadows_refuse_a_curved_receiver():
    from sintesis.errors import SceneError
    with pytest.raises(SceneError, match="not planar"):
        build_scene({"lights": [{"type": "point", "position": [0, 3, 0]}],
                     "objects": [{"name": "ground", "mesh": "sphere"}, {"name": "ball", "mesh": "cube"}],
                     "shadows": {"method": "planar", "receiver": "ground"}})

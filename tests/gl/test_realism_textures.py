"""Advanced textures (chapter 8) through the renderer: cube-map faces, lattice holes, solid textures,
bump and displacement mapping."""

import numpy as np
import pytest

from sintesis.images import to_uint8, write_image
from sintesis.render import Renderer
from sintesis.scene import build_scene
from sintesis.textures import noise_texture3d, wood
from sintesis.textures.cubemap import FACES

AXES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1), "-z": (0, 0, -1)}
FACE_COLOURS = np.array([[200, 30, 30], [30, 200, 200], [30, 200, 30], [200, 30, 200], [30, 30, 200],
                         [200, 200, 30]], np.uint8)


def ortho(eye, target=(0, 0, 0), up=(0, 1, 0), half=1.2):
    return {"projection": "ortho", "eye": list(eye), "target": list(target), "up": list(up), "left": -half,
            "right": half, "bottom": -half, "top": half, "near": 0.1, "far": 20}


def render(raw, n=32, path="<scene>", read_depth=False):
    sc = build_scene(raw, path) if path == "<scene>" else build_scene(raw, path, allow_outside=True)
    with Renderer(n, n) as r:
        img = r.render(sc)
        return (img, r.target.read_depth(), r.frames(sc)[0]) if read_depth else img


@pytest.fixture(scope="module")
def coded_cube(tmp_path_factory):
    """A folder of six faces, one flat colour each (posx.png … negz.png); returns the scene path beside them."""
    folder = tmp_path_factory.mktemp("cube")
    for colour, name in zip(FACE_COLOURS, ("posx", "negx", "posy", "negy", "posz", "negz")):
        write_image(folder / f"{name}.png", np.broadcast_to(colour, (8, 8, 3)).copy())
    return folder / "scene.toml"


@pytest.mark.parametrize("looking", list(AXES))
def test_reflection_at_the_centre_picks_the_face_of_the_reflected_vector(coded_cube, looking):
    """Looking along d at a sphere, the centre's normal is −d, so R = reflect(d, −d) = −d."""
    d = np.array(AXES[looking], float)
    up = (0, 0, -1) if looking in ("+y", "-y") else (0, 1, 0)
    raw = {"render": {"background": [0, 0, 0]}, "camera": ortho(-3 * d, up=up),
           "objects": [{"mesh": {"primitive": "sphere", "segments": 64, "rings": 32},
                        "environment": {"map": "."}}]}
    img = render(raw, 16, path=coded_cube)
    centre = img[7:9, 7:9, :3].reshape(-1, 3)
    want = FACE_COLOURS[FACES.index({"+": "-", "-": "+"}[looking[0]] + looking[1])]
    assert (centre == want).all(), f"looking along {looking}: got {centre[0]}, want face of {-d}"


def test_eye_space_reflection_turns_with_the_camera(coded_cube):
    """Listing 8.1 literally (space = "eye"): R at the centre is +Z in eye space whatever the view."""
    for looking, d in AXES.items():
        up = (0, 0, -1) if looking in ("+y", "-y") else (0, 1, 0)
        raw = {"render": {"background": [0, 0, 0]}, "camera": ortho(-3 * np.array(d, float), up=up),
               "objects": [{"mesh": {"primitive": "sphere", "segments": 64, "rings": 32},
                            "environment": {"map": ".", "space": "eye"}}]}
        assert (render(raw, 16, path=coded_cube)[7:9, 7:9, :3] == FACE_COLOURS[FACES.index("+z")]).all()


def test_the_skybox_shows_the_face_the_camera_looks_at(coded_cube):
    for looking, d in AXES.items():
        up = (0, 0, -1) if looking in ("+y", "-y") else (0, 1, 0)
        raw = {"camera": {"eye": [0, 0, 0], "target": list(d), "up": list(up), "fovy": 30},
               "skybox": {"map": "."}}
        img = render(raw, 16, path=coded_cube)
        assert (img[..., :3] == FACE_COLOURS[FACES.index(looking)]).all(), looking


def lattice_expected(n, repeat, size):
    c = (np.arange(n) + 0.5) / n
    s, t = np.meshgrid(c, 1 - c)  # row 0 is the top: t = 1
    fs, ft = np.modf(s * repeat[0])[0], np.modf(t * repeat[1])[0]
    hole = (fs > size[0]) & (ft > size[1])
    near_edge = (np.abs(fs - size[0]) < 0.03) | (np.abs(ft - size[1]) < 0.03) | (fs < 0.03) | (ft < 0.03) | \
        (fs > 0.97) | (ft > 0.97)
    return hole, near_edge


def test_lattice_discard_leaves_holes_where_listing_8_3_says():
    n, repeat, size = 48, (4, 3), (0.3, 0.4)
    raw = {"render": {"background": [1, 1, 1]}, "camera": ortho((0, 0, 5), half=1.0),
           "objects": [{"name": "behind", "mesh": "quad", "color": [0, 0, 1], "transform": [{"translate": [0, 0, -1]},
                                                                                            {"scale": 2}]},
                       {"mesh": "quad", "color": [1, 0.5, 0], "lattice": {"repeat": list(repeat), "size": list(size)}}]}
    img = render(raw, n)[..., :3]
    hole, near_edge = lattice_expected(n, repeat, size)
    ok = ~near_edge
    assert (img[hole & ok] == [0, 0, 255]).all()       # through a hole: what is behind
    assert (img[~hole & ok] == [255, 128, 0]).all()    # the bars


def test_lattice_works_with_phong_shading_too():
    raw = {"render": {"background": [1, 1, 1]}, "camera": ortho((0, 0, 5), half=1.0),
           "lights": [{"type": "directional", "direction": [0, 0, -1]}],
           "objects": [{"mesh": "quad", "material": {"color": [1, 0.5, 0]}, "lattice": {"repeat": [4, 4]}}]}
    img = render(raw, 32)[..., :3]
    hole, near_edge = lattice_expected(32, (4, 4), (0.3, 0.3))
    assert (img[hole & ~near_edge] == 255).all()
    assert (img[~hole & ~near_edge] != 255).any(axis=-1).all()


def solid_quad(kind="wood", seed=3, s1=1.0, s2=1.0, size=32):
    return {"render": {"background": [0, 0, 0]}, "camera": ortho((0, 0, 5), half=1.0),
            "objects": [{"mesh": "quad", "color": [1, 1, 1],
                         "solid_texture": {"kind": kind, "seed": seed, "s1": s1, "s2": s2, "size": size}}]}


def test_solid_texture_equals_the_numpy_wood_on_the_same_volume():
    n = 48
    img = render(solid_quad(s1=0.8, s2=1.5), n)[..., :3].astype(int)
    c = (np.arange(n) + 0.5) / n * 2 - 1
    x, y = np.meshgrid(c, -c)
    p = np.stack([x, y, np.zeros_like(x)], -1)     # object space of the quad: z = 0
    volume = noise_texture3d(32, seed=3, scale=4, octaves=4, tileable=True)
    want = to_uint8(wood(p, 0.8, 1.5, noise=volume)).astype(int)
    diff = np.abs(img - want)
    assert np.mean(diff > 2) < 0.005 and diff.max() <= 8
    assert img.std() > 10


def test_solid_texture_is_deterministic_by_seed():
    a, b = render(solid_quad(kind="marble", seed=5)), render(solid_quad(kind="marble", seed=5))
    assert np.array_equal(a, b)
    c = render(solid_quad(kind="marble", seed=6))
    assert np.abs(a.astype(int) - c.astype(int)).mean() > 3


def test_solid_noise_mixes_its_two_colours():
    raw = solid_quad(kind="noise", s1=1.0, s2=1.0)
    raw["objects"][0]["solid_texture"]["colors"] = [[1, 0, 0], [0, 0, 1]]
    img = render(raw, 32)[..., :3].astype(float) / 255
    assert np.all(img[..., 1] <= 1 / 255)                      # only red and blue
    assert np.allclose(img[..., 0] + img[..., 2], 1, atol=2 / 255)  # mix(c0, c1, v)
    assert img[..., 2].std() > 0.03


def test_bump_mapping_changes_the_shading_but_not_the_silhouette():
    base = {"render": {"background": [0, 0, 0]},
            "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fovy": 40},
            "lights": [{"type": "directional", "direction": [-0.4, -0.5, -1]}],
            "objects": [{"mesh": {"primitive": "sphere", "segments": 64, "rings": 32},
                         "material": {"color": [0.8, 0.8, 0.8], "ks": [0.4, 0.4, 0.4], "shininess": 30}}]}
    plain = render(base, 64)[..., :3].astype(int)
    for bump in ({"kind": "bumps", "repeat": [12, 6]}, {"kind": "noise", "strength": 0.6},
                 {"kind": "normal_map", "repeat": [2, 1]}):
        raw = {**base, "objects": [{**base["objects"][0], "bump": bump}]}
        bumped = render(raw, 64)[..., :3].astype(int)
        assert np.array_equal(plain.max(axis=-1) > 0, bumped.max(axis=-1) > 0), bump["kind"]
        inside = plain.max(axis=-1) > 0
        assert np.abs(plain - bumped)[inside].mean() > 4, bump["kind"]


def test_displacement_moves_the_plane_by_the_map_times_the_amount(tmp_path):
    n, amount = 48, 0.5
    h = lambda s, t: 0.5 + 0.4 * np.sin(2 * np.pi * s) * np.cos(np.pi * t)
    size = 128
    c = (np.arange(size) + 0.5) / size
    s, t = np.meshgrid(c, 1 - c)                    # the file's first row is t = 1
    write_image(tmp_path / "height.png", to_uint8(h(s, t)))
    raw = {"render": {"background": [0, 0, 0]}, "camera": ortho((0, 5, 0), up=(0, 0, -1), half=1.0),
           "lights": [{"type": "directional", "direction": [0, -1, 0]}],
           "objects": [{"mesh": {"primitive": "plane", "size": 2, "divisions": 96}, "material": {"color": [1, 1, 1]},
                        "displacement": {"map": "height.png", "amount": amount}}]}
    img, depth, frame = render(raw, n, path=tmp_path / "s.toml", read_depth=True)
    # Pixel centres → world (x, z) on the plane, and window depth → height y, by the frame's matrices.
    cc = (np.arange(n) + 0.5) / n * 2 - 1
    x_ndc, y_ndc = np.meshgrid(cc, -cc)
    z_ndc = depth * 2 - 1
    inv = np.linalg.inv(frame.projection.astype(np.float64) @ frame.view.astype(np.float64))
    w = np.stack([x_ndc, y_ndc, z_ndc, np.ones_like(z_ndc)], -1) @ inv.T
    world = w[..., :3] / w[..., 3:]
    u, v = world[..., 0] / 2 + 0.5, 0.5 - world[..., 2] / 2   # primitives.plane: x = (u − ½)·2, z = (½ − v)·2
    inside = (u > 0.02) & (u < 0.98) & (v > 0.02) & (v < 0.98)
    want = h(u, v) * amount
    err = np.abs(world[..., 1] - want)[inside]
    assert inside.sum() > 0.8 * n * n
    assert err.max() < 0.01, f"height off by up to {err.max():.4f}"
    assert world[..., 1][inside].std() > 0.05                # it really moved


def test_the_python_api_takes_plain_data_features():
    from sintesis.errors import ParameterError
    from sintesis.geometry import make_primitive
    from sintesis.scene import Camera, Light, Material, Node, Scene
    from sintesis.textures import CubeMap
    cube = CubeMap(np.broadcast_to(FACE_COLOURS[:, None, None, :], (6, 4, 4, 3)).copy(), filter="nearest")
    cam = Camera(projection="ortho", eye=(0, 0, 3), target=(0, 0, 0), left=-1.2, right=1.2, bottom=-1.2, top=1.2)
    ball = make_primitive("sphere", segments=64, rings=32)
    shiny = Material(shading="phong", features={"environment": cube})
    sc = Scene(nodes=[Node("ball", ball, shiny)], camera=cam, lights=[Light()], background=(0, 0, 0))
    with Renderer(16, 16) as r:
        assert (r.render(sc)[7:9, 7:9, :3] == FACE_COLOURS[FACES.index("+z")]).all()
    bumpy = Material(shading="phong", features={"bump": {"kind": "bumps"}})
    with Renderer(16, 16) as r:
        with pytest.raises(ParameterError, match="with_tangents"):
            r.render(Scene(nodes=[Node("ball", ball, bumpy)], camera=cam, lights=[Light()]))
        img = r.render(Scene(nodes=[Node("ball", ball.with_tangents(), bumpy)], camera=cam, lights=[Light()]))
        assert img[..., :3].std() > 5

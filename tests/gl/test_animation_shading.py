"""Shader animation (section 12.1) against numpy: Listing 12.1's displacement, fades, animated lights,
a moving 3D texture, texture wobble; and frames that depend on their time only."""

import math

import numpy as np

from sintesis.passes import animate as shading
from sintesis.images import write_image
from sintesis.render import Renderer
from sintesis.scene import build_scene
from sintesis.textures import Texture2D, sample_texture, sample_volume
from sintesis.textures.noise import noise_texture2d, noise_texture3d

ORTHO = {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -1, "right": 1,
         "bottom": -1, "top": 1, "near": 0.1, "far": 10}


def scene(objects, camera=ORTHO, background=(1, 1, 1), path="<scene>", **extra):
    return build_scene({"render": {"size": [64, 64], "background": list(background)}, "camera": camera,
                        "objects": objects, **extra}, path)


def draw(sc, t, size=(64, 64)):
    with Renderer(*size) as r:
        return r.render(sc, time=t).astype(np.float64)


def test_listing_12_1_noise_displacement_matches_numpy():
    # A 2×1 strip on XZ (normal +Y) seen obliquely by a parallel camera: the top of its image is the
    # back edge (v = 1, z = −½, y = −0.3), lifted by h = S2·noise(uv·S1 + velocity·t); on screen y = (y − z)/√2.
    s1, s2, vel = 2.0, 1.0, (0.3, 0.1)
    cam = {"projection": "ortho", "eye": [0, 5, 5], "target": [0, 0, 0], "left": -1, "right": 1, "bottom": -1,
           "top": 1, "near": 0.1, "far": 20}
    obj = {"mesh": {"primitive": "plane", "size": [2.0, 1.0], "divisions": [64, 1]}, "color": [0, 0, 0],
           "transform": [{"translate": [0, -0.3, 0]}],
           "double_sided": True, "animate": {"displace_noise": {"s1": s1, "s2": s2, "velocity": list(vel)}}}
    sc = scene([obj], camera=cam)
    noise = Texture2D(noise_texture2d(shading.NOISE2D_SIZE, seed=0, scale=4, octaves=3, tileable=True),
                      filter="linear")
    u_vert = np.linspace(0, 1, 65)
    cols = (np.arange(64) + 0.5) / 64
    for t in (0.0, 0.8):
        st = np.stack([u_vert * s1 + vel[0] * t, np.full_like(u_vert, s1) + vel[1] * t], axis=-1)
        h = s2 * sample_texture(noise, st)[..., 0]
        top = (np.interp(cols, u_vert, h) - 0.3 + 0.5) / math.sqrt(2)  # screen y of the top edge
        expected_rows = (1 - top) * 32                                 # its pixel row, from the top
        img = draw(sc, t)
        dark = img[..., 0] < 128
        first = np.argmax(dark, axis=0)
        # the first dark row is the first whose centre (row + ½) lies below the edge
        err = first + 0.5 - expected_rows
        assert np.all((err > -0.15) & (err < 1.15)), f"t={t}: {err.min():.2f} … {err.max():.2f}"
        assert np.ptp(first) >= 4  # the noise really shapes the edge


def test_fade_alpha_expression_blends_over_the_background():
    sc = scene([{"mesh": "quad", "color": [1, 0, 0], "alpha": "clamp(time / 2, 0, 1)"}])
    for t in (0.5, 1.5, 3.0):
        a = min(t / 2, 1.0)
        px = draw(sc, t)[32, 32, :3]
        np.testing.assert_allclose(px, [255, 255 * (1 - a), 255 * (1 - a)], atol=2)


def test_animated_directional_light():
    # N·L = cos(t) for the light travelling along −(sin t, 0, cos t) onto a quad facing +Z.
    sc = scene([{"mesh": "quad", "material": {"color": [1, 1, 1], "ka": [0, 0, 0], "ks": [0, 0, 0]}}],
               lights=[{"type": "directional", "direction": ["-sin(time)", 0.0, "-cos(time)"], "La": [0, 0, 0]}])
    for t in (0.0, 0.6, 1.2):
        np.testing.assert_allclose(draw(sc, t)[20:44, 20:44, :3], 255 * math.cos(t), atol=2)


def test_moving_3d_texture_matches_numpy_and_repeats_with_the_volume():
    s1, s2, vel = 0.7, 1.6, (0.5, 0.2, 0.1)
    ca, cb = (0.1, 0.2, 0.3), (0.9, 0.8, 0.2)
    sc = scene([{"mesh": "quad", "color": [1, 1, 1], "animate": {"noise3d": {
        "s1": s1, "s2": s2, "velocity": list(vel), "colors": [list(ca), list(cb)]}}}])
    vol = noise_texture3d(shading.NOISE3D_SIZE, seed=0, scale=4, octaves=3, tileable=True)
    c = (np.arange(64) + 0.5) / 32 - 1
    x, y = np.meshgrid(c, -c)                                   # row 0 at the top
    for t in (0.0, 0.3):
        p = np.stack([x, y, np.zeros_like(x)], -1) * s1 + np.asarray(vel) * t
        n = np.clip(np.reshape(sample_volume(vol, p), (64, 64)) * s2, 0, 1)[..., None]
        ref = 255 * (np.asarray(ca) * (1 - n) + np.asarray(cb) * n)
        got = draw(sc, t)[..., :3]
        assert np.abs(got - ref).max() <= 2.0
    # velocity·t = (1, 0.4, 0.2)·… : with velocity (1, 0, 0) one second moves exactly one volume
    sc1 = scene([{"mesh": "quad", "animate": {"noise3d": {"s1": s1, "velocity": [1.0, 0.0, 0.0]}}}])
    a, b, mid = draw(sc1, 0.0), draw(sc1, 1.0), draw(sc1, 0.5)
    assert np.abs(a - b).max() <= 1 and np.abs(a - mid).mean() > 2


def test_texture_wobble_moves_the_stripe_edge_by_sines(tmp_path):
    img = np.zeros((4, 64, 3), np.uint8)
    img[:, 32:] = 255
    write_image(tmp_path / "half.png", img)
    amp, freq, speed = 0.1, 1.0, 2.0
    sc = scene([{"mesh": "quad", "color": [1, 1, 1],
                 "texture": {"file": "half.png", "wrap": "clamp", "filter": "nearest"},
                 "animate": {"wobble": {"amplitude": amp, "frequency": freq, "speed": speed}}}],
               path=tmp_path / "scene.toml")
    u = (np.arange(64) + 0.5) / 64
    for t in (0.0, 0.7):
        got = draw(sc, t)[..., 0] > 127
        for row in range(0, 64, 7):
            v = 1 - (row + 0.5) / 64
            white = u + amp * np.sin(2 * np.pi * freq * v + speed * t) >= 0.5
            assert abs(int(np.argmax(got[row])) - int(np.argmax(white))) <= 1, (t, row)


def test_frame_depends_on_its_time_only_not_on_order_or_renderer():
    sc = build_scene({
        "render": {"size": [64, 48], "background": [0.1, 0.1, 0.1]},
        "camera": {"eye": [0, 2, 6], "target": [0, 0.5, 0]},
        "lights": [{"type": "point", "position": ["3 * cos(time)", 3, "3 * sin(time)"]}],
        "animation": {"tracks": [{"name": "spin", "keys": [[0, 0], [1, 90]], "interpolation": "smooth"}]},
        "objects": [{"mesh": "sphere", "material": "pearl", "transform": [{"rotate_y": "spin"}],
                     "animate": {"displace_noise": {"s2": 0.2}, "noise3d": {}}}],
        "particles": [{"count": 300, "birth": [0, 1], "lifetime": 1.0, "velocity": {"speed": 2, "spread": 40}},
                      {"count": 100, "mode": "simulate", "birth": [0, 0.5], "lifetime": 3, "gravity": [0, -9.8, 0],
                       "velocity": {"speed": 3, "spread": 30}, "simulate": {"ground": 0.0}}],
    })
    fps = 12
    with Renderer(64, 48) as r:
        seq = {k: r.render(sc, time=k / fps) for k in (3, 7, 3, 0, 7, 5)}
        again = r.render(sc, time=7 / fps)
    with Renderer(64, 48) as fresh:
        one = fresh.render(sc, time=7 / fps)
    np.testing.assert_array_equal(seq[7], again)
    np.testing.assert_array_equal(seq[7], one)
    assert not np.array_equal(seq[3], seq[7])


def test_many_copies_of_an_animated_object_keep_their_animation():
    # Three objects sharing mesh and material would be drawn instanced; animated ones must not lose their shader.
    quads = [{"mesh": "quad", "color": [1, 1, 1], "animate": {"noise3d": {"s1": 2.0, "s2": 1.5}},
              "transform": [{"translate": [x, 0, 0]}, {"scale": [0.3, 0.9, 1]}]} for x in (-0.66, 0.0, 0.66)]
    img = draw(scene(quads, background=(0, 0, 0)), 0.0)
    for cx in (11, 32, 53):
        patch = img[10:54, cx - 6:cx + 6, 0]
        assert patch.min() > 0 and patch.std() > 5  # the 3D texture, not a flat white quad

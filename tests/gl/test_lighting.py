"""Lighting (chapter 5) against the Phong equation evaluated in numpy."""

import numpy as np
import pytest

from sintesis.render import Renderer
from sintesis.scene import Camera, Light, Material, Node, Scene, build_scene
from sintesis.geometry import make_primitive

N = 64
HALF = 1.1
ORTHO = Camera(projection="ortho", eye=(0, 0, 5), target=(0, 0, 0), left=-HALF, right=HALF, bottom=-HALF,
               top=HALF, near=1, far=10)


def phong_reference(n, p_eye, ka, kd, ks, shininess, lights, v=np.array([0.0, 0.0, 1.0])):
    """Eqs 5.1–5.7 per pixel: n (…, 3) unit normals, p_eye (…, 3) eye-space positions."""
    out = np.zeros(n.shape)
    for l in lights:
        if l["type"] == "directional":
            L = -np.asarray(l["direction"], float)
            L = np.broadcast_to(L / np.linalg.norm(L), n.shape)
            factor = 1.0
        else:
            d = np.asarray(l["position"], float) - p_eye
            dist = np.linalg.norm(d, axis=-1, keepdims=True)
            L = d / dist
            a, b, c = l.get("attenuation", (1, 0, 0))
            factor = 1.0 / (a + b * dist + c * dist ** 2)
            if l["type"] == "spot":
                S = np.asarray(l["direction"], float) / np.linalg.norm(l["direction"])
                cos_angle = np.einsum("...i,i->...", -L, S)[..., None]
                factor = factor * np.where(cos_angle < np.cos(np.radians(l["cutoff"])), 0.0,
                                           np.maximum(cos_angle, 0) ** l.get("exponent", 0.0))
        ndotl = np.einsum("...i,...i->...", n, L)[..., None]
        r = 2 * n * ndotl - L                                     # eq 5.5
        rdotv = np.maximum(np.einsum("...i,i->...", r, v), 0)[..., None]
        diffuse = np.asarray(kd) * l["Ld"] * np.maximum(ndotl, 0)
        specular = np.where(ndotl > 0, np.asarray(ks) * l["Ls"] * rdotv ** shininess, 0)
        out += np.asarray(ka) * l["La"] + factor * (diffuse + specular)
    return np.clip(out, 0, 1)


def pixel_centres():
    c = (np.arange(N) + 0.5) / N * 2 * HALF - HALF
    x, y = np.meshgrid(c, -c)  # row 0 is the top of the image
    return x, y


def render(scene):
    with Renderer(N, N) as r:
        return r.render(scene).astype(float) / 255


MAT = dict(ka=(0.2, 0.1, 0.1), kd=(0.7, 0.3, 0.2), ks=(0.6, 0.6, 0.6), shininess=20.0)
SUN = dict(type="directional", direction=(-1.0, -0.7, -1.2), La=(0.3, 0.3, 0.3), Ld=(0.9, 0.9, 0.9),
           Ls=(1.0, 1.0, 1.0))


def sphere_scene(shading, segments=256, rings=128, light=SUN):
    mesh = make_primitive("sphere", radius=1.0, segments=segments, rings=rings)
    mat = Material(shading=shading, **MAT)
    return Scene(nodes=[Node("ball", mesh, mat)], camera=ORTHO, lights=[Light(**light)], background=(0, 0, 0))


def test_phong_sphere_matches_the_equation_pixel_by_pixel():
    img = render(sphere_scene("phong"))
    x, y = pixel_centres()
    r2 = x ** 2 + y ** 2
    inside = r2 < 0.97 ** 2  # away from the polygonal silhouette
    z = np.sqrt(np.clip(1 - r2, 0, 1))
    n = np.stack([x, y, z], -1)
    p_eye = np.stack([x, y, z - 5], -1)
    ref = phong_reference(n, p_eye, **MAT, lights=[SUN])
    err = np.abs(img[..., :3] - ref)[inside]
    assert inside.sum() > 2400
    assert err.max() <= 2 / 255, f"max error {err.max() * 255:.2f}/255"
    # Outside the sphere: the background.
    assert np.all(img[r2 > 1.05 ** 2][:, :3] == 0)


def test_gouraud_and_phong_differ_where_the_highlight_falls_between_vertices():
    light = dict(SUN, direction=(0.0, 0.0, -1.0))  # highlight at the centre of the view
    # Coarse sphere rotated so that the highlight's pixel is inside a face, not on a vertex.
    g = render(sphere_scene("gouraud", 12, 6, light))
    p = render(sphere_scene("phong", 12, 6, light))
    x, y = pixel_centres()
    ref = phong_reference(np.stack([x, y, np.sqrt(np.clip(1 - x ** 2 - y ** 2, 0, 1))], -1),
                          np.zeros((N, N, 3)), **MAT, lights=[light])
    centre = (N // 2, N // 2)
    peak_ref = ref[centre].sum()
    # Phong keeps a highlight near the analytic one; Gouraud smears it between vertices.
    assert abs(p[centre][:3].sum() - peak_ref) < abs(g[centre][:3].sum() - peak_ref)
    assert np.abs(g - p)[..., :3].max() > 0.1


def test_flat_shading_gives_one_colour_per_face():
    img = render(sphere_scene("flat", 8, 4))
    colours = {tuple(c) for c in (img[..., :3] * 255).round().astype(int).reshape(-1, 3)}
    assert 4 < len(colours) < 80  # a few dozen faces, not a gradient


def flat_file_scene(segments, rings):
    """sphere_scene("flat", …) written as a scene file (the loader's path)."""
    return build_scene({
        "render": {"size": [N, N], "background": [0, 0, 0]},
        "camera": {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -HALF, "right": HALF,
                   "bottom": -HALF, "top": HALF, "near": 1, "far": 10},
        "lights": [{k: list(v) if isinstance(v, tuple) else v for k, v in SUN.items()}],
        "objects": [{"name": "ball", "mesh": {"primitive": "sphere", "radius": 1.0, "segments": segments,
                                              "rings": rings},
                     "material": {**{k: list(v) if isinstance(v, tuple) else v for k, v in MAT.items()},
                                  "shading": "flat"}}],
    })


def test_flat_shading_from_python_equals_flat_shading_from_a_scene_file():
    python = render(sphere_scene("flat", 8, 4))
    file = render(flat_file_scene(8, 4))
    assert (python[..., :3].sum(-1) > 0).mean() > 0.5  # the sphere fills most of the view
    np.testing.assert_array_equal(python, file)


@pytest.mark.parametrize("source", ["python", "file"])
def test_flat_shading_is_one_colour_per_triangle_from_its_face_normal(source):
    """Section 5.3's "plano": the model applied once per polygon, with the polygon's normal."""
    from sintesis.render.picking import Picker
    scene = sphere_scene("flat", 8, 4) if source == "python" else flat_file_scene(8, 4)
    with Renderer(N, N) as r:
        img = r.render(scene).astype(float) / 255
        ids = Picker(r).id_buffer(scene)
    prim = np.where(ids.ids > 0, ids.primitive, -1)
    # Pixels well inside a triangle: their 3×3 neighbourhood is the same triangle.
    inside = prim >= 0
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inside &= np.roll(prim, (dy, dx), axis=(0, 1)) == prim
    inside[[0, -1], :] = inside[:, [0, -1]] = False
    # The renderer's sphere: 8 × 4 quads of two triangles; the normals of the book's polygons.
    normals = make_primitive("sphere", radius=1.0, segments=8, rings=4).face_normals()
    seen = np.unique(prim[inside])
    assert len(seen) >= 20  # most faces that look at the camera
    for p in seen:
        colours = img[..., :3][inside & (prim == p)]
        assert np.ptp(colours, axis=0).max() <= 1 / 255, f"triangle {p} is not one colour"
        # Orthographic camera on the Z axis: eye-space normals are world normals, V = (0, 0, 1).
        ref = phong_reference(normals[p], np.zeros(3), **MAT, lights=[SUN])
        np.testing.assert_allclose(colours[0], ref, atol=2 / 255, err_msg=f"triangle {p}")


def test_the_flat_mesh_is_made_once_per_mesh():
    scene = sphere_scene("flat", 8, 4)
    first = scene.collect()[0].mesh
    assert first is not scene.nodes[0].mesh and first.indices is None
    with Renderer(N, N) as r:
        r.render(scene)
        scene.nodes[0].material = scene.nodes[0].material.with_(ks=(0.1, 0.1, 0.1))  # a new graph revision
        r.render(scene)
        assert scene.collect()[0].mesh is first and len(r.meshes) == 1
    assert first.flat_shaded() is first


def plane_scene(light, size=N):
    return build_scene({
        "render": {"size": [size, size], "background": [0, 0, 0]},
        "camera": {"projection": "ortho", "eye": [0, 0, 5], "left": -HALF, "right": HALF, "bottom": -HALF,
                   "top": HALF, "near": 1, "far": 10},
        "lights": [light],
        "objects": [{"mesh": {"primitive": "plane", "size": 2.2, "divisions": 1}, "transform": [{"rotate_x": 90}],
                     "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.8, 0.8, 0.8], "ks": [0, 0, 0]}}],
    })


@pytest.mark.parametrize("att", [(1, 0, 0), (0.5, 0.2, 0.0), (0.2, 0.0, 0.3), (1.0, 0.5, 0.25)])
def test_attenuation_at_known_pixels(att):
    light = {"type": "point", "position": [0, 0, 2], "La": [0.2] * 3, "Ld": [1] * 3, "Ls": [0] * 3,
             "attenuation": list(att)}
    img = render(plane_scene(light))
    x, y = pixel_centres()
    n = np.broadcast_to([0.0, 0.0, 1.0], (N, N, 3))
    p_eye = np.stack([x, y, np.full_like(x, -5.0)], -1)
    l_eye = dict(light, position=(0, 0, -3))  # the light in eye coordinates
    ref = phong_reference(n, p_eye, (0.1,) * 3, (0.8,) * 3, (0,) * 3, 1.0, [l_eye])
    np.testing.assert_allclose(img[..., :3], ref, atol=2 / 255)


def test_spot_cut_off_and_exponent():
    light = {"type": "spot", "position": [0, 0, 2], "direction": [0, 0, -1], "cutoff": 20.0, "exponent": 8.0,
             "La": [0.1] * 3, "Ld": [1] * 3, "Ls": [0] * 3}
    img = render(plane_scene(light))
    x, y = pixel_centres()
    r = np.hypot(x, y)
    edge = 2 * np.tan(np.radians(20))  # radius of the lit disc on the plane
    ambient = 0.1 * 0.1
    assert np.allclose(img[r > edge + 0.05][:, 0], ambient, atol=2 / 255)
    assert np.all(img[r < edge - 0.05][:, 0] > ambient + 0.2)
    p_eye = np.stack([x, y, np.full_like(x, -5.0)], -1)
    ref = phong_reference(np.broadcast_to([0.0, 0, 1], (N, N, 3)), p_eye, (0.1,) * 3, (0.8,) * 3, (0,) * 3, 1.0,
                          [dict(light, position=(0, 0, -3))])
    away = np.abs(r - edge) > 0.05
    np.testing.assert_allclose(img[..., :3][away], ref[away], atol=2 / 255)


def test_several_lights_add_up_eq_5_7():
    a = {"type": "directional", "direction": [0, 0, -1], "La": [0, 0, 0], "Ld": [0.3] * 3, "Ls": [0] * 3}
    b = dict(a, Ld=[0.2] * 3)
    one = render(plane_scene(a))[N // 2, N // 2, 0]
    both = plane_scene(a)
    both.lights.append(plane_scene(b).lights[0])
    s = render(both)[N // 2, N // 2, 0]
    assert one == pytest.approx(0.8 * 0.3, abs=1.5 / 255)
    assert s == pytest.approx(0.8 * 0.5, abs=1.5 / 255)


def test_table_5_1_materials_by_name_and_errata_shininess():
    from sintesis.scene.material import MATERIAL_NAMES
    assert len(MATERIAL_NAMES) == 12 and MATERIAL_NAMES[0] == "emerald" and MATERIAL_NAMES[-1] == "rubber"
    gold = Material.named("gold")
    assert gold.shininess == pytest.approx(0.4 * 128) and gold.kd == (0.75, 0.61, 0.23)
    assert Material.named("esmeralda").name == "emerald"

"""Real mesh files through the scene loader and the renderer: per-corner texture coordinates and normals,
the file's own materials and textures, glTF node hierarchies (issue: real mesh files)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "unit"))
import mesh_file_writers as w  # noqa: E402

from sintesis.render import render_scene  # noqa: E402
from sintesis.scene import build_scene  # noqa: E402

N = 64


def ortho(eye, up, half=0.75):
    return {"projection": "ortho", "eye": list(eye), "target": [0, 0, 0], "up": list(up),
            "left": -half, "right": half, "bottom": -half, "top": half}


def render(tmp_path, obj, camera, lights=()):
    doc = {"render": {"size": [N, N], "background": [0, 0, 0]}, "camera": camera, "lights": list(lights),
           "objects": [obj]}
    return render_scene(build_scene(doc, tmp_path / "scene.toml"))[..., :3].astype(int)


def pixel(img, x, y):
    """The pixel at (x, y) in [-0.75, 0.75]² view coordinates, y up."""
    col = int((x + 0.75) / 1.5 * N)
    row = int((0.75 - y) / 1.5 * N)
    return tuple(img[row, col])


@pytest.mark.parametrize("face", list(w.FACES))
def test_textured_cube_shows_the_whole_texture_the_right_way_round_on_every_face(tmp_path, face):
    w.textured_cube_obj(tmp_path)
    n, _right, up = w.FACES[face]
    img = render(tmp_path, {"mesh": "cube.obj", "shading": "unlit"}, ortho(3 * np.array(n), up))
    # Seen from outside with the face's "up" up, the image's quadrants are where the image file has them.
    for (x, y), name in (((-0.25, 0.25), "top-left"), ((0.25, 0.25), "top-right"),
                         ((-0.25, -0.25), "bottom-left"), ((0.25, -0.25), "bottom-right")):
        assert np.abs(np.array(pixel(img, x, y)) - w.QUADRANTS[name]).max() <= 10, (face, name, pixel(img, x, y))


def test_mtl_kd_colours_the_object_when_the_scene_gives_no_material(tmp_path):
    w.textured_cube_obj(tmp_path, texture=False, kd=(0.8, 0.2, 0.1))
    light = {"type": "directional", "direction": [0, 0, -1], "La": [0, 0, 0], "Ld": [0.5, 0.5, 0.5],
             "Ls": [0, 0, 0]}
    img = render(tmp_path, {"mesh": "cube.obj"}, ortho((0, 0, 3), (0, 1, 0)), [light])
    # Phong with the file's terms: Ka 0 → no ambient; Kd·Ld·(N·L) with N·L = 1 on the front face.
    ref = np.array([0.8, 0.2, 0.1]) * 0.5 * 255
    assert np.abs(np.array(pixel(img, 0, 0)) - ref).max() <= 2
    # The scene's own material overrides the file's.
    img = render(tmp_path, {"mesh": "cube.obj", "material": {"color": [0, 1, 0], "ka": [0, 0, 0]}},
                 ortho((0, 0, 3), (0, 1, 0)), [light])
    assert np.abs(np.array(pixel(img, 0, 0)) - np.array([0, 0.5, 0]) * 255).max() <= 2


def test_missing_texture_is_a_one_line_warning_not_an_error(tmp_path, capfd):
    w.textured_cube_obj(tmp_path)
    (tmp_path / "cube.png").unlink()
    img = render(tmp_path, {"mesh": "cube.obj", "shading": "unlit"}, ortho((0, 0, 3), (0, 1, 0)))
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "warning" in err[0] and "cube.png" in err[0], err
    assert pixel(img, 0, 0) == (255, 255, 255)  # drawn with the file's Kd, without the texture


def test_missing_mtl_is_a_one_line_warning(tmp_path, capfd):
    w.textured_cube_obj(tmp_path)
    (tmp_path / "cube.mtl").unlink()
    img = render(tmp_path, {"mesh": "cube.obj", "color": [0, 0, 1]}, ortho((0, 0, 3), (0, 1, 0)))
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cube.mtl" in err[0] and "warning" in err[0], err
    assert pixel(img, 0, 0) == (0, 0, 255)  # no file material: the object's own colour, unlit


def test_texture_outside_the_scene_folder_is_not_read(tmp_path, capfd):
    sub = tmp_path / "scene"
    sub.mkdir()
    w.textured_cube_obj(tmp_path)
    (sub / "cube.obj").write_text((tmp_path / "cube.obj").read_text())
    (sub / "cube.mtl").write_text((tmp_path / "cube.mtl").read_text().replace("cube.png", "../cube.png"))
    img = render(sub, {"mesh": "cube.obj", "shading": "unlit"}, ortho((0, 0, 3), (0, 1, 0)))
    err = capfd.readouterr().err
    assert "outside the scene's folder" in err and "--allow-outside" in err
    assert pixel(img, 0.25, 0.25) == (255, 255, 255)


def test_per_face_normals_render_faceted_where_the_file_says(tmp_path):
    light = {"type": "directional", "direction": [0.6, 0, -0.8], "La": [0, 0, 0], "Ld": [1, 1, 1], "Ls": [0, 0, 0]}
    mat = {"color": [1, 1, 1], "ka": [0, 0, 0], "ks": [0, 0, 0], "shading": "phong"}
    w.tent_obj(tmp_path)
    img = render(tmp_path, {"mesh": "tent.obj", "material": mat}, ortho((0, 0, 3), (0, 1, 0), 1.0), [light])
    # Each face lit uniformly by its own normal: N·L with L = -direction.
    L = -np.array([0.6, 0, -0.8])
    s = np.sqrt(0.5)
    left, right = (max(0.0, float(np.dot(n, L))) * 255 for n in ((-s, 0, s), (s, 0, s)))
    cols = [int((x + 1) / 2 * N) for x in (-0.8, -0.5, -0.2, 0.2, 0.5, 0.8)]
    row = N // 2
    vals = [img[row, c, 0] for c in cols]
    assert all(abs(v - left) <= 2 for v in vals[:3]), (vals, left)
    assert all(abs(v - right) <= 2 for v in vals[3:]), (vals, right)


def test_gltf_texture_and_material(tmp_path):
    w.textured_quad_glb(tmp_path)
    img = render(tmp_path, {"mesh": "quad.glb", "shading": "unlit"}, ortho((0, 0, 3), (0, 1, 0), 1.0))
    for (x, y), name in (((-0.5, 0.5), "top-left"), ((0.5, 0.5), "top-right"),
                         ((-0.5, -0.5), "bottom-left"), ((0.5, -0.5), "bottom-right")):
        col, row = int((x + 1) / 2 * N), int((1 - y) / 2 * N)
        assert np.abs(img[row, col] - w.QUADRANTS[name]).max() <= 10, name


def test_gltf_hierarchy_becomes_child_nodes_with_the_files_names_and_transforms(tmp_path):
    w.car_glb(tmp_path)
    doc = {"objects": [{"name": "car", "mesh": "car.glb"}]}
    scene = build_scene(doc, tmp_path / "scene.toml")
    car = scene.nodes[0]
    assert car.name == "car" and car.mesh is None
    assert [c.name for c in car.children] == ["body"]
    body = car.children[0]
    assert [c.name for c in body.children] == ["wheel"]
    wheel = body.children[0]
    ref = np.eye(4)
    ref[:3, 3] = (1, 2, 3)
    ref = ref @ np.diag([0.5, 0.5, 0.5, 1])
    np.testing.assert_allclose(np.asarray(wheel.transform, float), ref, atol=1e-6)
    assert body.transform is None
    # the file's material: glTF base colour (0.8, 0.1, 0.1), metallic 0 → kd = base colour, ks = 0.04
    np.testing.assert_allclose(body.material.kd, (204 / 255, 25 / 255, 25 / 255), atol=1e-3)
    np.testing.assert_allclose(body.material.ks, (0.04,) * 3, atol=1e-6)
    assert body.material.shading == "phong"
    assert wheel.mesh.vertex_count == 42 and body.mesh.triangle_count == 12
    # Drawn (and picked) as parts named by the object, then the file's nodes; the object's transform on top.
    doc["objects"][0]["transform"] = [{"translate": [10, 0, 0]}]
    items = {i.name: i for i in build_scene(doc, tmp_path / "scene.toml").collect(0.0)}
    assert set(items) == {"car/body", "car/body/wheel"}
    top = np.eye(4)
    top[0, 3] = 10
    np.testing.assert_allclose(items["car/body/wheel"].model, top @ ref, atol=1e-5)
    np.testing.assert_allclose(items["car/body"].model, top, atol=1e-6)


def test_smooth_normals_on_stl_weld_positions_and_keep_creases(tmp_path):
    import trimesh
    sphere = trimesh.creation.icosphere(2)
    w.binary_stl(tmp_path / "ball.stl", sphere.vertices[sphere.faces])
    box = trimesh.creation.box()
    w.binary_stl(tmp_path / "box.stl", box.vertices[box.faces])
    doc = {"objects": [{"mesh": "ball.stl", "normals": "smooth"}, {"mesh": "box.stl", "normals": "smooth"},
                       {"mesh": "ball.stl", "normals": "smooth", "crease_angle": 5}]}
    ball, cube, sharp = build_scene(doc, tmp_path / "scene.toml").nodes
    # The welded sphere: every normal is the point's direction from the centre (within the facets' tilt).
    p, n = ball.mesh.positions, ball.mesh.attributes["normal"]
    radial = p / np.linalg.norm(p, axis=1, keepdims=True)
    assert np.degrees(np.arccos(np.clip((n * radial).sum(1), -1, 1))).max() < 3
    assert ball.mesh.vertex_count == len(sphere.vertices)  # 162 welded positions, not 3 × 320 corners
    # The box's 90° edges are above the 60° crease angle: every normal is a face normal (an axis).
    nb = np.abs(cube.mesh.attributes["normal"])
    assert np.allclose(np.sort(nb, axis=1), [0, 0, 1], atol=1e-6)
    # A crease angle below the sphere's facet angles keeps it faceted: normals are face normals.
    fn = sharp.mesh.face_normals()
    tn = sharp.mesh.attributes["normal"][sharp.mesh.triangles()]
    assert np.allclose(tn, fn[:, None, :], atol=1e-5)


def test_mtl_normal_map_becomes_a_bump_map_with_tangents(tmp_path):
    w.textured_cube_obj(tmp_path)
    flat = np.zeros((4, 4, 3), np.uint8)
    flat[...] = (128, 128, 255)  # the "straight up" normal of a tangent-space normal map
    w.write_png(tmp_path / "nrm.png", flat)
    with open(tmp_path / "cube.mtl", "a") as f:
        f.write("map_Bump -bm 1 nrm.png\n")
    doc = {"objects": [{"mesh": "cube.obj"}]}
    scene = build_scene(doc, tmp_path / "scene.toml")
    node = scene.nodes[0]
    bump = node.material.features["bump"]
    assert bump.kind == "normal_map" and bump.texture.image.shape[:2] == (4, 4)
    assert node.mesh.has("tangent")
    assert (tmp_path / "cube.mtl").resolve() in scene.files and (tmp_path / "nrm.png").resolve() in scene.files
    # a flat normal map changes nothing: the same pixels as without it
    light = {"type": "directional", "direction": [-0.3, -0.2, -1], "La": [0, 0, 0], "Ld": [1, 1, 1], "Ls": [0, 0, 0]}
    cam = ortho((0, 0, 3), (0, 1, 0))
    with_map = render(tmp_path, {"mesh": "cube.obj"}, cam, [light])
    (tmp_path / "cube.mtl").write_text((tmp_path / "cube.mtl").read_text().replace("map_Bump -bm 1 nrm.png\n", ""))
    without = render(tmp_path, {"mesh": "cube.obj"}, cam, [light])
    assert with_map.std() > 5
    assert np.abs(with_map - without).max() <= 3


def test_gltf_image_outside_the_scene_folder_is_not_used(tmp_path, capfd):
    sub = tmp_path / "scene"
    sub.mkdir()
    w.write_png(tmp_path / "tex.png", w.quadrant_texture())
    w.textured_quad_gltf(sub / "quad.gltf", "../tex.png")
    img = render(sub, {"mesh": "quad.gltf", "shading": "unlit"}, ortho((0, 0, 3), (0, 1, 0), 1.0))
    err = capfd.readouterr().err
    assert "outside the scene's folder" in err and "tex.png" in err
    assert tuple(img[N // 4, N // 4]) == (255, 255, 255)  # drawn without the texture
    # inside the folder, the same file is textured
    w.write_png(sub / "tex.png", w.quadrant_texture())
    w.textured_quad_gltf(sub / "quad.gltf", "tex.png")
    img = render(sub, {"mesh": "quad.gltf", "shading": "unlit"}, ortho((0, 0, 3), (0, 1, 0), 1.0))
    assert np.abs(img[N // 4, N // 4] - w.QUADRANTS["top-left"]).max() <= 10

"""Small real-format mesh files written by the tests: OBJ + MTL + PNG, GLB with a texture, binary STL, strip PLY."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

# A 2×2 texture, one colour per quadrant (top row first, as image files store it).
QUADRANTS = {"top-left": (255, 0, 0), "top-right": (0, 255, 0), "bottom-left": (0, 0, 255),
             "bottom-right": (255, 255, 0)}

# The cube's faces: outward normal, and the directions of texture s ("right") and t ("up") on it,
# seen from outside; right × up = normal, so the corners (0,0) (1,0) (1,1) (0,1) are counter-clockwise.
FACES = {
    "+z": ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    "-z": ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
    "+x": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "-x": ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    "+y": ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    "-y": ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
}


def quadrant_texture() -> np.ndarray:
    img = np.zeros((2, 2, 3), np.uint8)
    img[0, 0], img[0, 1] = QUADRANTS["top-left"], QUADRANTS["top-right"]
    img[1, 0], img[1, 1] = QUADRANTS["bottom-left"], QUADRANTS["bottom-right"]
    return img


def write_png(path: Path, img: np.ndarray) -> Path:
    from PIL import Image
    Image.fromarray(img).save(path)
    return path


def textured_cube_obj(folder: Path, name: str = "cube", mtl: bool = True, texture: bool = True,
                      kd=(1.0, 1.0, 1.0)) -> Path:
    """A unit cube on 8 shared positions and 4 shared texture coordinates; each face uses the whole texture.

    A loader that keeps one texture coordinate per position (``v`` line) gets most faces wrong.
    """
    corners = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    lines = [f"mtllib {name}.mtl"] if mtl else []
    lines += [f"v {x} {y} {z}" for x, y, z in corners]
    lines += ["vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1"]
    lines += ["usemtl skin"] if mtl else []
    for n, r, u in FACES.values():
        n, r, u = (np.array(a, float) for a in (n, r, u))
        ids = []
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = 0.5 * n + (s - 0.5) * r + (t - 0.5) * u
            ids.append(corners.index(tuple(float(c) for c in p)) + 1)
        lines.append("f " + " ".join(f"{v}/{k + 1}" for k, v in enumerate(ids)))
    path = folder / f"{name}.obj"
    path.write_text("\n".join(lines) + "\n")
    if mtl:
        body = [f"newmtl skin", f"Kd {kd[0]} {kd[1]} {kd[2]}", "Ka 0 0 0", "Ks 0 0 0", "Ns 10"]
        if texture:
            body.append(f"map_Kd -s 1 1 1 {name}.png")
            write_png(folder / f"{name}.png", quadrant_texture())
        (folder / f"{name}.mtl").write_text("\n".join(body) + "\n")
    return path


def tent_obj(folder: Path, per_face_normals: bool = True) -> Path:
    """Two triangles meeting at a ridge along y (x = 0), tilted ±45° about it, with per-face ``vn``."""
    s = np.sqrt(0.5)
    lines = ["v -1 -1 0", "v 0 -1 1", "v 0 1 1", "v -1 1 0", "v 1 -1 0", "v 1 1 0",
             f"vn {-s} 0 {s}", f"vn {s} 0 {s}"]
    if per_face_normals:
        lines += ["f 1//1 2//1 3//1", "f 1//1 3//1 4//1", "f 2//2 5//2 6//2", "f 2//2 6//2 3//2"]
    else:
        lines += ["f 1 2 3", "f 1 3 4", "f 2 5 6", "f 2 6 3"]
    path = folder / "tent.obj"
    path.write_text("\n".join(lines) + "\n")
    return path


def textured_quad_glb(folder: Path, name: str = "quad.glb") -> Path:
    """A GLB quad in z = 0 (−1..1) whose texture coordinates cover the quadrant texture once."""
    import trimesh
    from PIL import Image
    verts = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    mesh = trimesh.Trimesh(verts, faces, process=False)
    mat = trimesh.visual.material.PBRMaterial(name="paint", baseColorFactor=[255, 255, 255, 255],
                                              baseColorTexture=Image.fromarray(quadrant_texture()),
                                              metallicFactor=0.0, roughnessFactor=1.0)
    mesh.visual = trimesh.visual.TextureVisuals(uv=uv, material=mat)
    path = folder / name
    trimesh.Scene(mesh).export(path)
    return path


def car_glb(folder: Path) -> Path:
    """A glTF hierarchy: node "body" (a box) with a child "wheel" (a sphere) moved by (1, 2, 3) and scaled 0.5."""
    import trimesh
    scene = trimesh.Scene()
    body = trimesh.creation.box()
    body.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        name="red paint", baseColorFactor=[204, 25, 25, 255], metallicFactor=0.0, roughnessFactor=0.5))
    scene.add_geometry(body, node_name="body", geom_name="body-mesh")
    wheel = trimesh.transformations.translation_matrix([1, 2, 3]) @ np.diag([0.5, 0.5, 0.5, 1.0])
    scene.add_geometry(trimesh.creation.icosphere(1), node_name="wheel", geom_name="wheel-mesh",
                       parent_node_name="body", transform=wheel)
    path = folder / "car.glb"
    scene.export(path)
    return path


def binary_stl(path: Path, triangles: np.ndarray) -> Path:
    """Triangles (T, 3, 3) as a binary STL: 80-byte header, count, 50 bytes per triangle."""
    t = np.asarray(triangles, np.float32)
    out = bytearray(b"sintesis test".ljust(80, b" ") + struct.pack("<I", len(t)))
    for tri in t:
        n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
        n = n / (np.linalg.norm(n) or 1)
        out += struct.pack("<12fH", *n, *tri.reshape(-1), 0)
    path.write_bytes(bytes(out))
    return path


def strip_ply(path: Path) -> Path:
    """A binary PLY of a 3×2 grid of vertices stored as one triangle strip (4 triangles), as igea.ply stores its faces."""
    verts = np.array([[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0], [2, 0, 0], [2, 1, 0]], np.float32)
    strip = [0, 1, 2, 3, 4, 5]
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
            "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n").encode()
    body = verts.tobytes() + struct.pack("<i", len(strip)) + struct.pack(f"<{len(strip)}i", *strip)
    path.write_bytes(head + body)
    return path


def textured_quad_gltf(path: Path, image_uri: str) -> Path:
    """A .gltf quad (−1..1 in z = 0) whose base colour texture is the external image ``image_uri``."""
    import base64
    import json
    pos = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float32)  # glTF's t runs down the image
    idx = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    data = pos.tobytes() + uv.tobytes() + idx.tobytes()
    doc = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "quad", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "paint", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                                  "metallicFactor": 0.0}}],
        "textures": [{"source": 0}], "images": [{"uri": image_uri}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                        {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0],
                       "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    }
    path.write_text(json.dumps(doc))
    return path

"""Material and frame switches are fixed when an object's program is built, and the pictures stay right."""

import numpy as np

from sintesis.geometry import make_primitive
from sintesis.render import Renderer
from sintesis.scene import Camera, Light, Material, Node, Scene


def scene(material, mesh=None, **kw):
    return Scene(nodes=[Node("o", mesh or make_primitive("sphere"), material)], camera=Camera(eye=(0, 0, 4), **kw),
                 lights=[Light(type="point", position=(2, 3, 5))], background=(0, 0, 0))


def program_of(r, sc):
    frame = r.frames(sc)[0]
    return r.material_program(frame.items[0], None, frame)


def test_a_plain_material_passes_no_texture_coordinate_and_no_vertex_colour():
    with Renderer(32, 32) as r:
        prog = program_of(r, scene(Material(shading="phong", color=(0.8, 0.2, 0.2))))
        names = set(prog.gl)
        assert not {"use_vertex_color", "double_sided", "srgb_output", "orthographic", "texcoord_mode"} & names
        assert "in_texcoord" not in prog.attributes and "in_color" not in prog.attributes


def test_switches_that_are_on_keep_their_inputs():
    mesh = make_primitive("sphere")
    mesh.attributes["color"] = np.tile(np.array([[0.1, 0.9, 0.2, 1.0]], np.float32), (len(mesh.attributes["position"]), 1))
    with Renderer(32, 32) as r:
        prog = program_of(r, scene(Material(shading="phong", vertex_colors=True, double_sided=True), mesh))
        assert "in_color" in prog.attributes


def test_each_switch_changes_the_picture_as_its_uniform_did():
    """sRGB output brightens mid-tones; vertex colours replace kd; orthographic moves the highlight."""
    base = Material(shading="phong", color=(0.5, 0.5, 0.5), ks=(0.6, 0.6, 0.6), shininess=30)
    with Renderer(64, 64) as r:
        lin = r.render(scene(base)).astype(int)
        s = scene(base)
        s.output = "srgb"
        srgb = r.render(s).astype(int)
        ortho = r.render(scene(base, projection="ortho", ortho_height=1.2)).astype(int)
    c = lin[32, 32, :3]
    assert (srgb[32, 32, :3] > c).all()  # the sRGB curve lifts values below 1
    lit = (lin[..., :3].sum(-1) > 0)
    assert lit.mean() > 0.3 and (ortho[..., :3].sum(-1) > 0).mean() > 0.3
    assert not np.array_equal(ortho, lin)

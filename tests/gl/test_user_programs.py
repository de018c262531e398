"""The reader's own programs in scene files and Python: built-in names, uniforms, errors, techniques."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sintesis import Program
from sintesis.errors import SceneError, ShaderError, SintesisError
from sintesis.geometry import make_primitive
from sintesis.render import Renderer
from sintesis.scene import Light, Material, Node, Scene, build_scene, load_scene

FLAT_VERT = """
in vec3 posicion;
uniform mat4 projection, camera, transf;   // Listing 5.2's names
void main() { gl_Position = projection * camera * transf * vec4(posicion, 1.0); }
"""
VALUE_FRAG = """
uniform float value;
uniform vec3 tint;
out vec4 colorFragmento;
void main() { colorFragmento = vec4(tint * value, 1.0); }
"""


def write(folder: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(textwrap.dedent(text))
    return folder


SCENE = """
[params]
k = 0.25
[render]
size = [32, 32]
background = [0, 0, 0]
[camera]
projection = "ortho"
eye = [0, 0, 3]
height = 1.0
[programs.value]
vertex = "shaders/flat.vert"
fragment = "shaders/value.frag"
[programs.value.uniforms]
value = "k * time"
tint = [1.0, 0.5, 0.25]
[[objects]]
name = "quad"
mesh = { primitive = "plane", size = 4 }
transform = [ { rotate_x = 90 } ]
program = "value"
"""


@pytest.fixture
def folder(tmp_path):
    return write(tmp_path, {"shaders/flat.vert": FLAT_VERT, "shaders/value.frag": VALUE_FRAG, "scene.toml": SCENE})


def test_a_uniform_expression_over_params_and_time_changes_pixels_as_computed(folder):
    scene = load_scene(folder / "scene.toml")
    with Renderer(32, 32) as r:
        for t in (0.0, 1.0, 2.5, 3.7):
            px = r.render(scene, time=t)[16, 16, :3].astype(float)
            v = min(1.0, 0.25 * t)
            np.testing.assert_allclose(px, np.round(255 * np.array([1.0, 0.5, 0.25]) * v), atol=1)
        over = r.render(scene, time=2.0, overrides={"k": 0.1})[16, 16, 0]
        assert abs(int(over) - round(255 * 0.2)) <= 1


def test_the_scene_lists_the_programs_files_for_a_watcher(folder):
    scene = load_scene(folder / "scene.toml")
    assert {folder / "shaders/flat.vert", folder / "shaders/value.frag"} <= {Path(f) for f in scene.files}


def test_the_book_matrices_and_material_names_are_filled(folder):
    # Listing 3.1's M and N, Listing 5.2's transf/camera/normal, the material's Kd as vec4 and the light's Lp.
    vert = """
    in vec3 posicion; in vec3 vNormal;
    uniform mat4 M, camera, projection; uniform mat3 N, normal;
    out vec3 world_n; out vec3 eye_n;
    void main() { world_n = N * vNormal; eye_n = normal * vNormal;
                  gl_Position = projection * camera * M * vec4(posicion, 1.0); }
    """
    frag = """
    in vec3 world_n; in vec3 eye_n; uniform vec4 Kd; uniform vec4 Lp; uniform float alfa;
    out vec4 c;
    void main() { c = vec4(normalize(world_n) * 0.5 + 0.5, 1.0) * Kd.a + 0.0 * (Lp + alfa); }
    """
    p = Program(vertex=vert, fragment=frag)
    node = Node("quad", make_primitive("plane", size=4), Material(shading="phong", kd=(1, 1, 1)), program=p,
                transform=[("rotate_x", 90.0)])  # the plane's +Y normal turned to +Z (towards the camera)
    scene = Scene(nodes=[node], lights=[Light(type="point", position=(0, 0, 5))], background=(0, 0, 0))
    scene.camera.eye, scene.camera.target = (0, 0, 3), (0, 0, 0)
    with Renderer(16, 16) as r:
        px = r.render(scene)[8, 8, :3].astype(int)
    np.testing.assert_allclose(px, [128, 128, 255], atol=1)  # world normal (0, 0, 1)


def test_an_unknown_uniform_a_wrong_type_and_a_missing_attribute_are_one_line_each(folder):
    bad = (folder / "scene.toml").read_text()
    cases = {
        "tint = [1.0, 0.5, 0.25]": ("tnt = 1.0", "declares no uniform 'tnt'"),
        "value = \"k * time\"": ("value = [1, 2]", "takes a number"),
    }
    for old, (new, expected) in cases.items():
        (folder / "bad.toml").write_text(bad.replace(old, new))
        with pytest.raises(SceneError, match=expected) as err:
            load_scene(folder / "bad.toml")
        assert "\n" not in str(err.value) and "bad.toml" in str(err.value)
    write(folder, {"shaders/uv.vert": "in vec3 in_position; in vec2 coordTextura; out vec2 uv;\n"
                                      "void main() { uv = coordTextura; gl_Position = vec4(in_position, 1.0); }\n"})
    raw = {"programs": {"uv": {"vertex": "shaders/uv.vert", "fragment": "shaders/value.frag"}},
           "objects": [{"mesh": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}, "program": "uv"}]}
    with pytest.raises(SceneError, match="coordTextura.*texcoord"):
        build_scene(raw, folder / "inline.toml")
    raw["programs"]["uv"]["vertex"] = "shaders/flat.vert"
    (folder / "shaders/bogus.vert").write_text("in vec3 posicion; in vec3 velocidad;\nvoid main() {}\n")
    raw["programs"]["uv"]["vertex"] = "shaders/bogus.vert"
    with pytest.raises(SceneError, match="'velocidad' is not one sintesis feeds"):
        build_scene(raw, folder / "inline.toml")


def test_a_builtin_name_is_not_a_users_uniform(folder):
    raw = {"programs": {"p": {"vertex": "shaders/flat.vert", "fragment": "shaders/value.frag",
                              "uniforms": {"camera": 1.0}}}}
    with pytest.raises(SceneError, match="no uniform 'camera'|filled by sintesis"):
        build_scene(raw, folder / "x.toml")


def run_cli(*args, cwd):
    env = {**os.environ, "SINTESIS_MAX_GLSL_BYTES": "4096"}
    return subprocess.run([sys.executable, "-m", "sintesis.cli", *args], cwd=cwd, capture_output=True, text=True,
                          env=env, timeout=120)


def test_compile_errors_are_one_line_each_at_the_readers_file_and_line(folder):
    write(folder, {"shaders/value.frag": """\
        uniform float value;
        uniform vec3 tint;
        out vec4 colorFragmento;
        void main() {
            float x = not_declared;
            colorFragmento = vec4(tint * value, 1.0) + also_missing;
        }
        """})
    got = run_cli("render", "scene.toml", "-o", "out.png", cwd=folder)
    assert got.returncode == 2 and "Traceback" not in got.stderr
    lines = [l for l in got.stderr.splitlines() if l.strip()]
    assert any("value.frag:5:" in l and "not_declared" in l for l in lines)
    assert any("value.frag:6:" in l and "also_missing" in l for l in lines)
    assert all(l.startswith("sintesis render: error: ") for l in lines)
    assert not (folder / "out.png").exists()


@pytest.mark.parametrize("case", ["outside", "cycle", "large", "missing"])
def test_bad_program_files_are_refused_with_one_line(folder, tmp_path_factory, case):
    scene = (folder / "scene.toml").read_text()
    if case == "outside":
        other = tmp_path_factory.mktemp("elsewhere")
        (other / "v.frag").write_text(VALUE_FRAG)
        scene = scene.replace('"shaders/value.frag"', f'"{other / "v.frag"}"')
        expected = "outside the scene's folder"
    elif case == "cycle":
        write(folder, {"shaders/a.glsl": '#include "b.glsl"\n', "shaders/b.glsl": '#include "a.glsl"\n'})
        (folder / "shaders/value.frag").write_text('#include "a.glsl"\n' + VALUE_FRAG)
        expected = "#include cycle"
    elif case == "large":
        (folder / "shaders/value.frag").write_text(VALUE_FRAG + "// padding\n" * 1000)
        expected = "larger than 4096 bytes"
    else:
        scene = scene.replace('"shaders/value.frag"', '"shaders/nothere.frag"')
        expected = "no such GLSL file"
    (folder / "scene.toml").write_text(scene)
    got = run_cli("render", "scene.toml", "-o", "out.png", cwd=folder)
    assert got.returncode == 2 and "Traceback" not in got.stderr, got.stderr
    assert len(got.stderr.strip().splitlines()) == 1 and expected in got.stderr, got.stderr
    if case == "outside":
        ok = run_cli("render", "scene.toml", "-o", "out.png", "--allow-outside", cwd=folder)
        assert ok.returncode == 0, ok.stderr


RISE_VERT = """
in vec3 in_position;
uniform mat4 projection, view, model;
uniform float lift;
void main() { gl_Position = projection * view * model * vec4(in_position + vec3(0.0, lift, 0.0), 1.0); }
"""
WHITE_FRAG = "out vec4 c;\nvoid main() { c = vec4(1.0); }\n"


def shadow_scene(caster: dict) -> dict:
    return {"render": {"size": [64, 64], "background": [0, 0, 0]},
            "camera": {"eye": [0, 6, 0.01], "target": [0, 0, 0], "fovy": 50},
            "lights": [{"type": "directional", "direction": [-1.0, -1.0, 0.0], "La": [0.2, 0.2, 0.2]}],
            "objects": [{"name": "floor", "mesh": {"primitive": "plane", "size": 6}, "material": {"color": [1, 1, 1]}},
                        caster],
            "shadows": {"method": "map", "size": 512}}


def test_a_readers_vertex_shader_decides_where_its_shadow_falls(tmp_path):
    write(tmp_path, {"rise.vert": RISE_VERT, "white.frag": WHITE_FRAG})
    raised = {"name": "box", "mesh": "cube", "program": "rise", "transform": [{"translate": [0, 0.5, 0]}]}
    placed = {"name": "box", "mesh": "cube", "material": {"color": [1, 1, 1]},
              "transform": [{"translate": [0, 1.5, 0]}]}
    user = shadow_scene(raised)
    user["programs"] = {"rise": {"vertex": "rise.vert", "fragment": "white.frag", "uniforms": {"lift": 1.0}}}
    with Renderer(64, 64) as r:
        a = r.render(build_scene(user, tmp_path / "a.toml"))[..., 0].astype(int)
        b = r.render(build_scene(shadow_scene(placed), tmp_path / "b.toml"))[..., 0].astype(int)
    # The floor's shadowed pixels (ambient only, far darker than the lit floor and the white box) agree:
    # the depth pass drew the box where the reader's vertex shader put it, one unit up.
    shadow_a, shadow_b = a < 60, b < 60
    assert shadow_b.sum() > 100
    assert (shadow_a != shadow_b).sum() <= 0.02 * shadow_b.sum()


def test_a_program_object_from_strings_and_files_in_python(tmp_path):
    write(tmp_path, {"v.vert": FLAT_VERT})
    p = Program(vertex=tmp_path / "v.vert", fragment=VALUE_FRAG, uniforms={"value": 0.5, "tint": (1, 1, 1)})
    node = Node("q", make_primitive("plane", size=4), program=p, transform=[("rotate_x", 90.0)])
    scene = Scene(nodes=[node], background=(0, 0, 0))
    scene.camera.eye = (0, 0, 3)
    with Renderer(8, 8) as r:
        assert abs(int(r.render(scene)[4, 4, 0]) - 128) <= 1
    with pytest.raises(SintesisError, match="declares no uniform 'vlaue'"):
        Program(vertex=FLAT_VERT, fragment=VALUE_FRAG, uniforms={"vlaue": 1.0})
    with pytest.raises(SintesisError, match="needs a fragment shader"):
        Program(vertex=FLAT_VERT)


def test_a_sampler_uniform_takes_an_image_file(tmp_path):
    from sintesis.images import write_image
    img = np.zeros((4, 4, 4), np.uint8)
    img[..., 1] = 200
    img[..., 3] = 255
    write_image(tmp_path / "green.png", img)
    frag = "uniform sampler2D pattern; out vec4 c;\nvoid main() { c = texture(pattern, vec2(0.5)); }\n"
    write(tmp_path, {"v.vert": FLAT_VERT, "tex.frag": frag})
    raw = {"render": {"size": [8, 8]}, "camera": {"eye": [0, 0, 3]},
           "programs": {"t": {"vertex": "v.vert", "fragment": "tex.frag", "uniforms": {"pattern": "green.png"}}},
           "objects": [{"mesh": {"primitive": "plane", "size": 4}, "transform": [{"rotate_x": 90}], "program": "t"}]}
    with Renderer(8, 8) as r:
        px = r.render(build_scene(raw, tmp_path / "s.toml"))[4, 4]
    assert tuple(px[:3]) == (0, 200, 0)
    raw["programs"]["t"]["uniforms"]["pattern"] = "nothere.png"
    with pytest.raises(SceneError, match="no such image file 'nothere.png'"):
        build_scene(raw, tmp_path / "s.toml")


@pytest.mark.parametrize("listing, shading", [("book:listing-5.2", "gouraud"), ("book:listing-5.3", "phong")])
def test_the_books_lighting_listings_match_the_builtin_programs(listing, shading):
    """Listing 5.2 (Gouraud, with 5.1's phong) and 5.3 (Phong) as printed, with the book's names, against
    sintesis's own programs on a finely tessellated sphere (5.3 does not renormalise the interpolated
    vectors; at 160×80 quads that costs less than the 3 levels allowed)."""
    from sintesis.gallery.ch05 import listing_sphere
    with Renderer(160, 160) as r:
        book = r.render(listing_sphere(program=listing, segments=160, rings=80)).astype(int)
        builtin = r.render(listing_sphere(shading, segments=160, rings=80)).astype(int)
    lit = builtin[..., 0] < 250  # the sphere, not the white background
    assert lit.sum() > 10_000
    assert np.abs(book - builtin)[..., :3].max() <= 3


def _teapot_pixels(image):
    return image[..., :3].astype(int)


def test_a_sampler_cube_takes_a_folder_of_faces_listing_8_1():
    """Listing 8.1 reads ``mapa``, a samplerCube given the same six-face folder as the built-in
    environment map. The listing reflects per vertex (as printed), the built-in per fragment: the
    two agree except where the interpolated vector crosses an edge of the sky's pattern."""
    from sintesis.gallery import scene_path, scene_table
    from sintesis.gallery.ch08 import _with_program
    path = scene_path("ch8_environment.toml")
    table = scene_table(path.name)
    table.pop("skybox")
    table["objects"][0]["environment"] = {"map": "cubemap", "amount": 1.0}
    book = _with_program(table, {"vertex": "book:listing-8.1", "fragment": "book:listing-8.1",
                                 "uniforms": {"mapa": "cubemap"}}, ("environment",))
    with Renderer(96, 96) as r:
        a = _teapot_pixels(r.render(build_scene(book, path)))
        b = _teapot_pixels(r.render(build_scene(table, path)))
    teapot = b.sum(-1) > 0
    assert teapot.sum() > 800 and (a.sum(-1) > 0).sum() == pytest.approx(teapot.sum(), abs=20)
    d = np.abs(a - b).max(-1)[teapot]
    assert np.median(d) <= 1 and np.percentile(d, 90) <= 6, (np.median(d), np.percentile(d, 90))
    # The wrong folder is one line naming the key.
    book["programs"]["book"]["uniforms"]["mapa"] = "textures.toml"
    with pytest.raises(SceneError, match=r"uniforms\.mapa: a samplerCube takes a folder of six face images"):
        build_scene(book, path)


def test_a_sampler_3d_takes_a_volume_listing_8_4(tmp_path):
    """Section 8.3's read of the 3D texture (book:listing-8.4) from a .npy volume: a volume of one
    grey value v gives the Gouraud-lit colour times v·S2, as computed."""
    np.save(tmp_path / "madera.npy", np.full((4, 4, 4, 3), 0.5, np.float32))
    np.save(tmp_path / "flat.npy", np.zeros((4, 4), np.float32))
    obj = {"mesh": {"primitive": "sphere", "segments": 48, "rings": 24}, "material": {"color": [0.7, 0.7, 0.7],
           "ks": [0, 0, 0], "shading": "gouraud"}}  # no highlight: the lit colour stays below 1
    base = {"render": {"background": [0, 0, 0]}, "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
            "lights": [{"type": "point", "position": [2, 2, 3]}]}
    book = {**base, "programs": {"p": {"vertex": "book:listing-8.4", "fragment": "book:listing-8.4",
                                       "uniforms": {"madera": "madera.npy", "S1": 1.0, "S2": 1.5}}},
            "objects": [{**obj, "program": "p"}]}
    with Renderer(48, 48) as r:
        a = _teapot_pixels(r.render(build_scene(book, tmp_path / "s.toml")))
        book["programs"]["p"]["uniforms"]["S2"] = 2.0  # v·S2 = 1: the lit colour itself
        lit = _teapot_pixels(r.render(build_scene(book, tmp_path / "s.toml")))
    assert (tmp_path / "madera.npy").resolve() in build_scene(book, tmp_path / "s.toml").files  # watched
    sphere = lit.sum(-1) > 30
    assert sphere.sum() > 500
    np.testing.assert_allclose(a[sphere], lit[sphere] * 0.75, atol=1.5)
    book["programs"]["p"]["uniforms"]["madera"] = "flat.npy"
    with pytest.raises(SceneError, match=r"uniforms\.madera: .*\(4, 4\)"):
        build_scene(book, tmp_path / "s.toml")


RECEIVE_VERT = """
in vec3 in_position;
uniform mat4 projection, view, model;
out vec3 eye_position;
void main() { vec4 p = view * model * vec4(in_position, 1.0); eye_position = p.xyz; gl_Position = projection * p; }
"""
RECEIVE_FRAG = """
#include "common/phong.glsl"
#include "passes/shadow_sampling.glsl"
in vec3 eye_position;
out vec4 c;
void main() {
#ifdef SHADOW_MAP
    c = vec4(vec3(shadow_visibility(eye_position)), 1.0);
#else
    c = vec4(1.0, 0.0, 0.0, 1.0);
#endif
}
"""


def test_a_readers_program_can_receive_the_shadow_map_itself(tmp_path):
    """The frame's SHADOW_MAP define and shadow uniforms reach a reader's program: with
    passes/shadow_sampling.glsl it finds the same shadowed pixels as the built-in floor."""
    write(tmp_path, {"receive.vert": RECEIVE_VERT, "receive.frag": RECEIVE_FRAG})
    box = {"name": "box", "mesh": "cube", "material": {"color": [1, 1, 1]}, "transform": [{"translate": [0, 1.5, 0]}]}
    builtin = shadow_scene(box)
    user = shadow_scene(box)
    user["programs"] = {"receive": {"vertex": "receive.vert", "fragment": "receive.frag"}}
    user["objects"][0]["program"] = "receive"
    with Renderer(64, 64) as r:
        a = r.render(build_scene(user, tmp_path / "a.toml"))[..., :3].astype(int)
        b = r.render(build_scene(builtin, tmp_path / "b.toml"))[..., 0].astype(int)
    floor_shadow = a[..., 0] < 128  # visibility below one half (red would mean no SHADOW_MAP define)
    assert (a[..., 0] > 200).sum() > 1000 and not ((a[..., 0] > 200) & (a[..., 1] < 50)).any()
    builtin_shadow = b < (60 + 191) / 2  # between the ambient-only and the lit floor
    assert builtin_shadow.sum() > 30
    assert (floor_shadow != builtin_shadow).sum() <= 0.1 * builtin_shadow.sum() + 4


CLIPPED_VERT = """
#include "passes/clip_plane.glsl"
in vec3 in_position;
uniform mat4 projection, view, model;
void main() {
    vec4 world = model * vec4(in_position, 1.0);
    apply_clip_plane(world);  // writes gl_ClipDistance[0] inside a mirror (CLIP_PLANE defined)
    gl_Position = projection * view * world;
}
"""


def mirror_scene(box: dict) -> dict:
    return {"render": {"size": [64, 64], "background": [0, 0, 0]},
            "camera": {"eye": [0.0, 1.2, 3.5], "target": [0, 0, 0], "fovy": 50},
            "objects": [{"name": "mirror", "mesh": {"primitive": "plane", "size": 4},
                         "material": {"color": [0, 0, 0]}}, box],
            "mirrors": [{"object": "mirror", "alpha": 0.0}]}


@pytest.mark.parametrize("vertex", ["rise.vert", "clipped.vert"])
def test_a_readers_program_is_reflected_in_a_mirror_like_the_builtin(tmp_path, vertex):
    """A white box drawn by a reader's program shows in a floor mirror where the same box with
    sintesis's unlit white material does: drawn with the mirrored model matrix (with or without
    clipping at the mirror's plane, which a box above the floor does not cross)."""
    write(tmp_path, {"rise.vert": RISE_VERT, "clipped.vert": CLIPPED_VERT, "white.frag": WHITE_FRAG})
    where = [{"translate": [0, 0.6, 0]}, {"scale": 0.5}]
    user = mirror_scene({"name": "box", "mesh": "cube", "program": "p", "transform": where})
    user["programs"] = {"p": {"vertex": vertex, "fragment": "white.frag"}}
    if vertex == "rise.vert":
        user["programs"]["p"]["uniforms"] = {"lift": 0.0}
    builtin = mirror_scene({"name": "box", "mesh": "cube", "material": {"color": [1, 1, 1], "shading": "unlit"},
                            "transform": where})
    with Renderer(64, 64) as r:
        a = r.render(build_scene(user, tmp_path / "a.toml"))[..., 0].astype(int)
        b = r.render(build_scene(builtin, tmp_path / "b.toml"))[..., 0].astype(int)
        builtin["mirrors"] = []
        no_mirror = r.render(build_scene(builtin, tmp_path / "c.toml"))[..., 0].astype(int)
    reflection = (b > 128) & (no_mirror < 128)
    assert reflection.sum() > 50  # the mirror shows the box below the floor line
    assert ((a > 128) != (b > 128)).sum() <= 4


def test_a_sampler_takes_a_texture_table_with_wrap_and_filter(tmp_path):
    """``{ file, wrap, filter }``: reading at s = 1.25 gives texel column 1 with repeat and the last
    column with clamp (nearest filtering, so exact texel values)."""
    from sintesis.images import write_image
    img = np.zeros((1, 4, 4), np.uint8)
    img[0, :, 0] = [10, 60, 110, 160]  # red grows along s
    img[..., 3] = 255
    write_image(tmp_path / "ramp.png", img)
    frag = "uniform sampler2D pattern; out vec4 c;\nvoid main() { c = texture(pattern, vec2(1.25 + 0.125, 0.5)); }\n"
    write(tmp_path, {"v.vert": FLAT_VERT, "tex.frag": frag})
    raw = {"render": {"size": [8, 8]}, "camera": {"eye": [0, 0, 3]},
           "programs": {"t": {"vertex": "v.vert", "fragment": "tex.frag"}},
           "objects": [{"mesh": {"primitive": "plane", "size": 4}, "transform": [{"rotate_x": 90}], "program": "t"}]}
    got = {}
    with Renderer(8, 8) as r:
        for wrap in ("repeat", "clamp"):
            raw["programs"]["t"]["uniforms"] = {"pattern": {"file": "ramp.png", "wrap": wrap, "filter": "nearest"}}
            got[wrap] = int(r.render(build_scene(raw, tmp_path / "s.toml"))[4, 4, 0])
    assert got == {"repeat": 60, "clamp": 160}
    raw["programs"]["t"]["uniforms"] = {"pattern": {"file": "ramp.png", "mode": "decal"}}
    with pytest.raises(SceneError, match="texture table takes file, wrap, filter.*unknown key 'mode'"):
        build_scene(raw, tmp_path / "s.toml")


def test_an_array_sized_by_a_const_int_takes_its_values(tmp_path):
    """``const int N = 3; uniform float w[N];`` (the way Listing 9.3 sizes its arrays): three values are
    checked against N and reach the shader; four are one line naming the length."""
    frag = ("const int N = 3;\nuniform float w[N];\nout vec4 c;\n"
            "void main() { c = vec4(w[0] + w[1] + w[2], w[1], 0.0, 1.0); }\n")
    write(tmp_path, {"v.vert": FLAT_VERT, "w.frag": frag})
    raw = {"render": {"size": [8, 8]}, "camera": {"eye": [0, 0, 3]},
           "programs": {"t": {"vertex": "v.vert", "fragment": "w.frag", "uniforms": {"w": [0.2, 0.4, 0.2]}}},
           "objects": [{"mesh": {"primitive": "plane", "size": 4}, "transform": [{"rotate_x": 90}], "program": "t"}]}
    with Renderer(8, 8) as r:
        px = r.render(build_scene(raw, tmp_path / "s.toml"))[4, 4, :2].astype(int)
    np.testing.assert_allclose(px, [round(0.8 * 255), round(0.4 * 255)], atol=1)
    raw["programs"]["t"]["uniforms"]["w"] = [0.1, 0.2, 0.3, 0.4]
    with pytest.raises(SceneError, match=r"float\[3\].*got 4 values"):
        build_scene(raw, tmp_path / "s.toml")


def test_the_books_light_position_is_mirrored_inside_a_mirror():
    """Inside a mirror the reader's ``Lp`` is the mirrored light's, like the built-in lights block: the
    reflection of a Listing 5.3 sphere is lit as the built-in Phong sphere's reflection is."""
    from sintesis.gallery.ch05 import LISTING_LIGHT, LISTING_MATERIAL
    def scene(program):
        ball = {"name": "ball", "mesh": {"primitive": "sphere", "segments": 96, "rings": 48},
                "material": dict(LISTING_MATERIAL, shading="phong"), "transform": [{"translate": [0, 1.2, 0]}]}
        if program:
            ball["program"] = program
        return build_scene({"render": {"background": [0, 0, 0]},
                            "camera": {"eye": [0.0, 2.0, 5.0], "target": [0.0, 0.3, 0.0], "fovy": 50.0},
                            "lights": [dict(LISTING_LIGHT, position=[2.0, 3.0, 1.0])],
                            "objects": [{"name": "floor", "mesh": {"primitive": "plane", "size": 6},
                                         "material": {"color": [0, 0, 0], "shading": "unlit"}}, ball],
                            "mirrors": [{"object": "floor", "alpha": 0.0}]})
    with Renderer(96, 96) as r:
        book = r.render(scene("book:listing-5.3"))[..., :3].astype(int)
        builtin = r.render(scene(None))[..., :3].astype(int)
    lit = builtin.max(-1) > 20
    assert lit[60:].sum() > 200  # the reflection, below the floor's horizon
    assert np.abs(book - builtin).max() <= 3

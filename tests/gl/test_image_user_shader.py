"""The reader's own image shaders (chapter 9): ``sintesis image shader``, ``shader:`` chain steps, ``post``.

Listings 9.1–9.3 as printed (``book:listing-9.N``) and shaders written here run over small crops of
scikit-image's photographs (an odd width, so row-alignment mistakes show) and are checked against
numpy and scipy equations and against the built-in effects. Bad input: exit status 2, one stderr
line per problem, no traceback, no output file.
"""

from __future__ import annotations

import copy
import os
import textwrap
from pathlib import Path

import numpy as np
import pytest
import scipy.ndimage as ndi
import skimage.data

from sintesis import imaging
from sintesis.errors import ParameterError, SceneError, ShaderError
from sintesis.images import read_image, write_image
from sintesis.passes.post import POST_PROCESSING
from sintesis.render import Renderer
from sintesis.scene import build_scene, load_scene

NEGATIVE = """
// Section 9.1.2 with textures: no #version, the book's names
uniform sampler2D imagen;
in vec2 coordenadaTextura;
out vec4 colorFragmento;
void main()
{
    vec4 c = texture(imagen, coordenadaTextura);
    colorFragmento = vec4(1.0 - c.rgb, c.a);
}
"""
SCALED = """
uniform sampler2D imagen;
uniform float alfa;
in vec2 coordenadaTextura;
out vec4 colorFragmento;
void main() { colorFragmento = texture(imagen, coordenadaTextura) * alfa; }
"""
BROKEN = """
uniform sampler2D imagen;
in vec2 coordenadaTextura;
out vec4 colorFragmento;
void main()
{
    colorFragmento = ganancia;
}
"""


def levels(a, b) -> int:
    return int(np.abs(np.asarray(a, np.int32) - np.asarray(b, np.int32)).max())


def write(folder: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (folder / name).write_text(textwrap.dedent(text).lstrip())
    return folder


@pytest.fixture(scope="module")
def photos():
    """Two real photographs, 61×64 (an odd width): astronaut and chelsea."""
    a = np.ascontiguousarray(skimage.data.astronaut()[::8, ::8][:, :61])
    b = np.ascontiguousarray(skimage.data.chelsea()[::4, ::4][10:74, 30:91])
    assert a.shape == b.shape == (64, 61, 3)
    return a, b


@pytest.fixture
def files(tmp_path, photos):
    a, b = photos
    write_image(tmp_path / "a.png", a)
    write_image(tmp_path / "b.png", b)
    write_image(tmp_path / "small.png", a[:20, :30])
    write(tmp_path, {"negative.frag": NEGATIVE, "scaled.frag": SCALED, "broken.frag": BROKEN,
                     "cycle.frag": '#include "one.glsl"\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n',
                     "one.glsl": '#include "two.glsl"\n', "two.glsl": '#include "one.glsl"\n'})
    return tmp_path, a, b


# --------------------------------------------------------------------------- the book's listings


def test_listing_9_1_multiplies_every_channel_alpha_included(photos):
    a, _ = photos
    rgba = np.dstack([a, np.full(a.shape[:2], 120, np.uint8)])
    out = imaging.shader(rgba, "book:listing-9.1", alfa=1.6)
    assert out.shape == rgba.shape and out.dtype == np.uint8
    assert levels(out, np.clip(rgba * 1.6, 0, 255)) <= 1  # as printed: color * alfa, opacity too
    assert (out[..., 3] == 192).all()
    assert levels(out[..., :3], imaging.brightness(rgba, 1.6)[..., :3]) <= 1  # the built-in keeps the opacity
    assert levels(imaging.shader(a, "book:listing-9.1", alfa=0.5), a * 0.5) <= 1  # < 1 darkens
    assert levels(imaging.shader(a, "book:listing-9.1", alfa=1.6), imaging.brightness(a, 1.6)) <= 1


def test_section_9_1_2_negative_in_listing_9_1(photos):
    a, _ = photos
    book = (Path(imaging.__file__).parent / "shaders" / "book" / "listing-9.1.frag.glsl").read_text()
    negative = book.replace("colorFragmento = color * alfa;", "colorFragmento = 1.0 - color;")
    negative = negative.replace("uniform float alfa;", "")
    assert negative != book
    out = imaging.shader(a, negative)  # GLSL text works as well as a file
    assert levels(out, 255 - a.astype(int)) <= 1
    assert levels(out, imaging.negative(a)) <= 1


def test_listing_9_2_is_numpys_mix_of_two_images(photos):
    a, b = photos
    for alfa in (0.33, 0.66):
        out = imaging.shader(a, "book:listing-9.2", b, alfa=alfa)
        assert levels(out, a * (1 - alfa) + b * alfa) <= 1
        assert levels(out, imaging.blend(a, b, alfa)) <= 1
    assert levels(imaging.shader(a, "book:listing-9.2", b, alfa=0.0), a) == 0
    assert levels(imaging.shader(a, "book:listing-9.2", b, alfa=1.0), b) == 0


@pytest.mark.parametrize("filtro, kernel", [
    ("blur", np.full((3, 3), 1 / 9)),
    ("sharpen", np.array([[0, -1, 0], [-1, 5, -1], [0, -1, 0]])),
    ("edges", np.array([[0, 1, 0], [1, -4, 1], [0, 1, 0]])),
    ("1,2,1,2,4,2,1,2,1", np.array([[1, 2, 1], [2, 4, 2], [1, 2, 1]])),  # not normalised: brighter
    ("0,0,0,0,0,1,0,0,0", np.array([[0, 0, 0], [0, 0, 1], [0, 0, 0]])),  # shifts the image: order of the taps
])
def test_listing_9_3_equals_the_builtin_convolution_and_scipy(photos, filtro, kernel):
    a, _ = photos
    out = imaging.shader(a, "book:listing-9.3", filtro=filtro)
    ref = np.stack([ndi.correlate(a[..., c].astype(float), kernel, mode="nearest") for c in range(3)], -1)
    assert levels(out, np.clip(np.round(ref), 0, 255)) <= 1
    assert levels(out, imaging.convolve(a, kernel)) <= 1


def test_listing_9_3_with_fractions_and_other_wrap_modes(photos):
    a, _ = photos
    out = imaging.shader(a, "book:listing-9.3", filtro=",".join(["1/9"] * 9))
    assert levels(out, imaging.convolve(a, "blur")) <= 1
    for wrap in ("mirror", "repeat"):
        out = imaging.shader(a, "book:listing-9.3", filtro="sharpen", wrap=wrap)
        assert levels(out, imaging.convolve(a, "sharpen", wrap=wrap)) <= 1
    out = imaging.shader(a, "book:listing-9.3", filtro=np.ones(9) / 9)  # numbers from Python
    assert levels(out, imaging.convolve(a, "blur")) <= 1


# --------------------------------------------------------------------------- what the shader is given


def test_coordinates_texel_and_image_size(photos):
    a, _ = photos
    h, w = a.shape[:2]
    out = imaging.shader(a, """
        uniform sampler2D imagen;
        uniform vec2 texel_size, image_size;
        in vec2 coordenadaTextura;
        out vec4 o;
        void main() { o = vec4(coordenadaTextura, 0.25 * texel_size.x * image_size.x, 1.0); }
    """)
    y, x = np.mgrid[0:h, 0:w]
    assert levels(out[..., 0], (x + 0.5) / w * 255) <= 1
    assert levels(out[..., 1], (y + 0.5) / h * 255) <= 1  # t = 0 is the first row: the top
    assert (np.abs(out[..., 2].astype(int) - 64) <= 1).all()
    ident = imaging.shader(a, """
        uniform sampler2D imagen;
        uniform vec2 image_size;
        in vec2 coordenadaTextura;
        out vec4 o;
        void main() { o = texelFetch(imagen, ivec2(coordenadaTextura * image_size), 0); }
    """)
    np.testing.assert_array_equal(ident, a)
    rgba = np.dstack([a, np.full(a.shape[:2], 255, np.uint8)])
    sizes = imaging.shader(rgba, """
        uniform sampler2D imagen;
        uniform float anchoImagen, altoImagen;
        out vec4 o;
        void main() { o = vec4(anchoImagen, altoImagen, 0.0, 255.0) / 255.0; }
    """)
    assert (sizes[..., 0] == w).all() and (sizes[..., 1] == h).all()


def test_linear_filter_reads_between_texel_centres(photos):
    a, _ = photos
    half = """
        uniform sampler2D imagen;
        uniform vec2 texel_size;
        in vec2 coordenadaTextura;
        out vec4 o;
        void main() { o = texture(imagen, coordenadaTextura + vec2(0.5 * texel_size.x, 0.0)); }
    """
    right = np.concatenate([a[:, 1:], a[:, -1:]], axis=1).astype(float)  # clamp at the border
    assert levels(imaging.shader(a, half, filter="linear"), (a + right) / 2) <= 1
    near = imaging.shader(a, half, filter="nearest").astype(float)
    # On the edge between two texels, nearest gives one of them (which one is the driver's), never a mean.
    assert (np.minimum(np.abs(near - a).max(-1), np.abs(near - right).max(-1)) == 0).all()


def test_uniform_types_from_text_and_from_python(tmp_path):
    write(tmp_path, {"types.frag": """
        uniform int n;
        uniform bool flag;
        uniform ivec2 iv;
        uniform mat3 m;
        uniform float w[4];
        uniform vec3 cols[2];
        uniform uint u;
        uniform float k = 0.5;
        out vec4 o;
        void main()
        {
            if (gl_FragCoord.y < 1.0) o = vec4(m[0][0], m[1][0], m[2][0], 1.0);  // the first row as given
            else if (gl_FragCoord.y < 2.0) o = vec4(float(n), flag ? 10.0 : 0.0, float(iv.x + iv.y), float(u)) / 10.0;
            else if (gl_FragCoord.y < 3.0) o = vec4(w[0], w[1], w[2], w[3]);
            else o = vec4(cols[1], k);
        }
    """})
    img = np.zeros((4, 3, 4), np.uint8)
    out = imaging.shader(img, tmp_path / "types.frag", n=3, flag=True, iv="1,2",
                         m="0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9",
                         w=[0.1, 0.2, 0.3, 0.4], cols="0,0,0,1,0.5,0.25", u=7)
    expected = np.array([[0.1, 0.2, 0.3, 1.0], [0.3, 1.0, 0.3, 0.7], [0.1, 0.2, 0.3, 0.4], [1.0, 0.5, 0.25, 0.5]])
    assert levels(out, np.broadcast_to(expected[:, None] * 255, out.shape)) <= 1


def test_includes_beside_the_file_and_from_sintesis(tmp_path, photos):
    a, _ = photos
    write(tmp_path, {"helpers.glsl": "vec4 read(sampler2D s, vec2 t) { return texture(s, t); }\n",
                     "fx.frag": """
        #version 330 core
        #include "helpers.glsl"
        #include "image/point.glsl"
        uniform sampler2D imagen;
        in vec2 coordenadaTextura;
        out vec4 colorFragmento;
        void main() { colorFragmento = negative(read(imagen, coordenadaTextura), vec4(0.0)); }
    """})
    out = imaging.shader(a, str(tmp_path / "fx.frag"))
    np.testing.assert_array_equal(out, imaging.negative(a))
    assert imaging.UserShader(tmp_path / "fx.frag").files[:2] == [tmp_path / "fx.frag", tmp_path / "helpers.glsl"]


# --------------------------------------------------------------------------- the command line


def test_cli_image_shader_writes_what_the_api_computes(files, run_cli):
    tmp, a, b = files
    runs = [
        (["book:listing-9.1", tmp / "a.png", "--set", "alfa=1.6"], imaging.shader(a, "book:listing-9.1", alfa=1.6),
         imaging.brightness(a, 1.6)),
        (["book:listing-9.2", tmp / "a.png", tmp / "b.png", "--set", "alfa=0.33"],
         imaging.shader(a, "book:listing-9.2", b, alfa=0.33), a * 0.67 + b * 0.33),
        (["book:listing-9.3", tmp / "a.png", "--set", "filtro=edges"],
         imaging.shader(a, "book:listing-9.3", filtro="edges"), imaging.convolve(a, "edges")),
        (["book:listing-9.3", tmp / "a.png", "--set", "filtro=0,-1,0,-1,5,-1,0,-1,0", "--wrap", "mirror"],
         imaging.shader(a, "book:listing-9.3", filtro="sharpen", wrap="mirror"),
         imaging.convolve(a, "sharpen", wrap="mirror")),
        ([tmp / "negative.frag", tmp / "a.png"], imaging.shader(a, tmp / "negative.frag"), imaging.negative(a)),
    ]
    for k, (args, api, builtin) in enumerate(runs):
        out = tmp / f"out{k}.png"
        code, _, err = run_cli("image", "shader", *args, "-o", out)
        assert code == 0 and err == "", err
        got = read_image(out)
        np.testing.assert_array_equal(got, api)
        assert levels(got, builtin) <= 1


def test_chain_step_equals_the_single_call(files, run_cli):
    tmp, a, _ = files
    code, _, err = run_cli("image", "chain", tmp / "a.png", "-o", tmp / "c.png",
                           f"shader:{tmp / 'scaled.frag'}:alfa=1.6")
    assert code == 0, err
    single = imaging.shader(a, tmp / "scaled.frag", alfa=1.6)
    np.testing.assert_array_equal(read_image(tmp / "c.png"), single)
    assert levels(single, np.clip(a * 1.6, 0, 255)) <= 1
    code, _, err = run_cli("image", "chain", tmp / "a.png", "-o", tmp / "d.png", "grayscale",
                           "shader:book:listing-9.3:filtro=edges", "brightness:3")
    assert code == 0, err
    np.testing.assert_array_equal(read_image(tmp / "d.png"),
                                  imaging.chain(a, ["grayscale", ("convolve", "edges"), ("brightness", 3.0)]))
    both = imaging.chain(a, [("shader", "book:listing-9.1", {"alfa": 1.6}), "negative"])
    np.testing.assert_array_equal(both, imaging.negative(imaging.shader(a, "book:listing-9.1", alfa=1.6)))
    np.testing.assert_array_equal(imaging.chain(a, [{"shader": str(tmp / "scaled.frag"), "uniforms": {"alfa": 1.6}}]),
                                  single)


# --------------------------------------------------------------------------- scene files

SCENE = """
[render]
background = [0.9, 0.9, 1.0]
post = [{ shader = "fx.frag", uniforms = { tint = [1.0, 0.5, 0.25] } }]

[camera]
eye = [1.5, 1.2, 2.5]
target = [0, 0, 0]
fovy = 45

[[lights]]
type = "directional"
direction = [-1, -1, -1]

[[objects]]
mesh = "torus"
material = "gold"
"""
FX = """
uniform sampler2D imagen;
uniform vec2 texel_size;
uniform vec3 tint;
in vec2 coordenadaTextura;
out vec4 colorFragmento;
void main()
{
    vec4 c = texture(imagen, coordenadaTextura + vec2(texel_size.x, 0.0));  // a neighbour: read as a texture
    colorFragmento = vec4((1.0 - c.rgb) * tint, c.a);
}
"""


def test_scene_post_shader_equals_rendering_then_imaging_shader(tmp_path):
    write(tmp_path, {"scene.toml": SCENE, "fx.frag": FX})
    scene = load_scene(tmp_path / "scene.toml")
    assert scene.post == [{"shader": str(tmp_path / "fx.frag"), "uniforms": {"tint": [1.0, 0.5, 0.25]}}]
    assert tmp_path / "fx.frag" in scene.files  # what a file watcher watches
    with Renderer(80, 64) as r:
        got = r.render(scene)
        plain_scene = load_scene(tmp_path / "scene.toml")
        plain_scene.post = []
        plain = r.render(plain_scene)
        book = copy.deepcopy(plain_scene)
        book.post = ["shader:book:listing-9.1:alfa=1.6"]
        brightened = r.render(book)
    expected = imaging.shader(plain, tmp_path / "fx.frag", tint=(1.0, 0.5, 0.25))
    assert got.shape == expected.shape == (64, 80, 4)
    assert levels(got, expected) <= 1
    assert np.abs(got.astype(int) - plain).mean() > 20  # the shader did something
    assert levels(brightened, imaging.shader(plain, "book:listing-9.1", alfa=1.6)) <= 1


def test_scene_post_shader_stays_in_the_scene_folder(tmp_path):
    (tmp_path / "sub").mkdir()
    write(tmp_path, {"fx.frag": FX, "sub/scene.toml": SCENE.replace('"fx.frag"', '"../fx.frag"')})
    with pytest.raises(SceneError, match="outside the scene's folder"):
        load_scene(tmp_path / "sub" / "scene.toml")
    outside = load_scene(tmp_path / "sub" / "scene.toml", allow_outside=True)
    assert outside.post[0]["shader"] == str(tmp_path / "fx.frag")


# --------------------------------------------------------------------------- errors

BAD = [
    (["{tmp}/broken.frag", "{tmp}/a.png"], "{tmp}/broken.frag:6: error: `ganancia' undeclared"),
    (["{tmp}/scaled.frag", "{tmp}/a.png", "--set", "alfa=1", "--set", "beta=2"], "declares no uniform 'beta'"),
    (["{tmp}/scaled.frag", "{tmp}/a.png", "--set", "alfa=1,0.5"], "uniform alfa (float): expected 1 number, got 2"),
    (["{tmp}/scaled.frag", "{tmp}/a.png", "--set", "alfa=bright"], "uniform alfa (float): 'bright' is not a number"),
    (["{tmp}/scaled.frag", "{tmp}/a.png"], "uniform alfa (float) has no value"),
    (["{tmp}/scaled.frag", "{tmp}/a.png", "--set", "alfa"], "expected NAME=VALUE"),
    (["book:listing-9.3", "{tmp}/a.png", "--set", "filtro=1,2,3"], "uniform filtro (float[9]): expected 9 numbers"),
    (["book:listing-9.2", "{tmp}/a.png", "--set", "alfa=0.3"], "reads two images (imagenA, imagenB): give INPUT2"),
    (["book:listing-9.1", "{tmp}/a.png", "{tmp}/b.png", "--set", "alfa=2"], "reads one image"),
    (["book:listing-9.2", "{tmp}/a.png", "{tmp}/small.png", "--set", "alfa=0.3"], "61x64 and 30x20"),
    (["{tmp}/cycle.frag", "{tmp}/a.png"], "#include cycle"),
    (["{tmp}/missing.frag", "{tmp}/a.png"], "no such fragment shader file"),
    (["book:listing-9.9", "{tmp}/a.png"], "no such book shader"),
    (["{tmp}/negative.frag", "{tmp}/missing.png"], "no such image file"),
    (["{tmp}/negative.frag", "{tmp}/a.png", "--tile", "16"], "cannot be processed in tiles"),
]


@pytest.mark.parametrize("args, message", BAD, ids=[m.format(tmp="")[:28] for _, m in BAD])
def test_bad_input_exits_2_with_one_line_and_no_file(files, run_cli, args, message):
    tmp = files[0]
    before = set(tmp.iterdir())
    out = tmp / "out.png"
    code, _, err = run_cli("image", "shader", *[str(x).format(tmp=tmp) for x in args], "-o", out)
    assert code == 2, err
    assert err.count("\n") == 1 and message.format(tmp=tmp) in err, err
    assert "Traceback" not in err
    assert not out.exists()
    assert set(tmp.iterdir()) == before  # no temporary left behind either


def test_shader_file_over_the_limit_is_one_line(files, run_cli, monkeypatch):
    tmp = files[0]
    monkeypatch.setenv("SINTESIS_MAX_GLSL_BYTES", "64")
    assert (tmp / "negative.frag").stat().st_size > 64
    for args in ([tmp / "negative.frag", tmp / "a.png"], ["book:listing-9.1", tmp / "a.png", "--set", "alfa=2"],
                 ["chain", tmp / "a.png", f"shader:{tmp / 'negative.frag'}"]):
        cmd = ["image", "chain", *args[1:]] if args[0] == "chain" else ["image", "shader", *args]
        code, _, err = run_cli(*cmd, "-o", tmp / "out.png")
        assert code == 2 and err.count("\n") == 1 and "larger than 64 bytes (SINTESIS_MAX_GLSL_BYTES)" in err, err
        assert not (tmp / "out.png").exists()


def test_every_compile_error_is_a_line_naming_the_readers_file(files, run_cli):
    tmp = files[0]
    write(tmp, {"two.frag": """
        uniform sampler2D imagen;
        in vec2 coordenadaTextura;
        out vec4 colorFragmento;
        void main()
        {
            vec4 c = texture(imagen, coordenadaTextura) * ganancia;
            colorFragmento = c + desvio;
        }
    """})
    code, _, err = run_cli("image", "shader", tmp / "two.frag", tmp / "a.png", "-o", tmp / "out.png")
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) >= 2 and "Traceback" not in err
    assert all(f"{tmp / 'two.frag'}:" in line for line in lines), err
    assert any(":6: error" in line and "ganancia" in line for line in lines), err
    assert any(":7: error" in line and "desvio" in line for line in lines), err
    assert not (tmp / "out.png").exists()


def test_chain_and_python_errors(files, run_cli, photos):
    tmp, a, b = files
    code, _, err = run_cli("image", "chain", tmp / "a.png", "-o", tmp / "c.png", "negative",
                           f"shader:{tmp / 'scaled.frag'}:alfa=1,2")
    assert code == 2 and err.count("\n") == 1 and "uniform alfa (float): expected 1 number, got 2" in err, err
    assert not (tmp / "c.png").exists()
    with pytest.raises(ShaderError, match="declares no uniform 'beta'"):
        imaging.shader(a, tmp / "scaled.frag", alfa=1.0, beta=2.0)
    with pytest.raises(ShaderError, match=r"uniform alfa \(float\): expected 1 number, got 3"):
        imaging.shader(a, tmp / "scaled.frag", alfa=(1.0, 2.0, 3.0))
    with pytest.raises(ParameterError, match="reads two images"):
        imaging.shader(a, "book:listing-9.2", alfa=0.5)
    with pytest.raises(ShaderError, match=r"broken\.frag:6: error"):
        imaging.shader(a, tmp / "broken.frag")
    with pytest.raises(ParameterError, match="needs two images; chains take one"):
        imaging.chain(a, ["negative", ("shader", "book:listing-9.2", {"alfa": 0.5})])
    scene = build_scene({"render": {"post": [{"shader": "book:listing-9.1", "colour": 1}]},
                         "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [{"mesh": "cube"}]})
    with Renderer(16, 16) as r, pytest.raises(ParameterError, match="unknown key 'colour'"):
        r.render(scene)


def test_a_post_shader_gets_the_frames_time(tmp_path):
    """``time`` in a post shader is the frame's: at t the output is t/4 grey (0 would be black)."""
    write(tmp_path, {"scene.toml": SCENE.replace('"fx.frag"', '"clock.frag"'),
                     "clock.frag": "uniform sampler2D imagen;\nuniform vec3 tint;\nuniform float time;\n"
                                   "in vec2 coordenadaTextura;\nout vec4 c;\n"
                                   "void main() { c = vec4(vec3(time / 4.0) + 0.0 * tint, 1.0)"
                                   " + 0.0 * texture(imagen, coordenadaTextura); }\n"})
    scene = load_scene(tmp_path / "scene.toml")
    with Renderer(16, 16) as r:
        for t in (0.0, 1.0, 2.0):
            px = r.render(scene, time=t)[8, 8, :3].astype(int)
            np.testing.assert_allclose(px, [round(255 * t / 4)] * 3, atol=1)


def test_a_post_shader_is_made_once_and_again_when_its_file_changes(tmp_path):
    """The renderer keeps the post steps it made (the shader is not read every frame) and makes them
    again when the shader's file changes: an edit shows in the next frame of the same renderer."""
    write(tmp_path, {"scene.toml": SCENE.replace('"fx.frag"', '"grey.frag"'),
                     "grey.frag": "uniform sampler2D imagen;\nuniform vec3 tint;\nin vec2 coordenadaTextura;\n"
                                  "out vec4 c;\nvoid main() { c = vec4(vec3(0.25) + 0.0 * tint, 1.0)"
                                  " + 0.0 * texture(imagen, coordenadaTextura); }\n"})
    scene = load_scene(tmp_path / "scene.toml")
    with Renderer(16, 16) as r:
        first = r.render(scene)[8, 8, :3].astype(int)
        steps = r.technique_state(POST_PROCESSING)
        made = steps.passes
        r.render(scene)
        assert steps.passes is made  # the same steps: nothing read again
        frag = tmp_path / "grey.frag"
        frag.write_text(frag.read_text().replace("vec3(0.25)", "vec3(0.75)"))
        os.utime(frag, ns=(frag.stat().st_mtime_ns + 10**9,) * 2)  # a later time, whatever the clock's grain
        second = r.render(scene)[8, 8, :3].astype(int)
    np.testing.assert_allclose(first, [64] * 3, atol=1)
    np.testing.assert_allclose(second, [191] * 3, atol=1)

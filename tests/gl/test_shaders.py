"""Shader programs from .glsl files (Listing 1.3): includes, defines, errors with file:line, strict names."""

import numpy as np
import pytest

from sintesis.errors import ShaderError
from sintesis.gl.shaders import SHADER_DIR, ShaderLibrary, preprocess


@pytest.fixture
def lib(ctx, tmp_path):
    return ShaderLibrary(ctx, [tmp_path])


def write(d, name, text):
    p = d / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return p


FRAG = "out vec4 frag_color;\nvoid main() { frag_color = vec4(1.0); }\n"


def test_compile_error_names_the_file_and_line(lib, tmp_path):
    write(tmp_path, "helpers.glsl", "float twice(float x) {\n    return 2.0 * x;\n}\n")
    write(tmp_path, "bad.vert.glsl", "in vec3 in_position;\n#include \"helpers.glsl\"\nvoid main() {\n"
                                     "    gl_Position = vec4(in_position * twice(1.0), 1.0);\n    oops;\n}\n")
    write(tmp_path, "bad.frag.glsl", FRAG)
    with pytest.raises(ShaderError) as info:
        lib.get("bad")
    msg = str(info.value)
    assert "bad.vert.glsl:5" in msg and "oops" in msg and "\n" not in msg


def test_error_inside_an_included_file_names_that_file(lib, tmp_path):
    write(tmp_path, "broken.glsl", "float f() {\n  return 1.0\n}\n")  # missing ;
    write(tmp_path, "inc.vert.glsl", "#include \"broken.glsl\"\nvoid main() { gl_Position = vec4(f()); }\n")
    write(tmp_path, "inc.frag.glsl", FRAG)
    with pytest.raises(ShaderError, match=r"broken\.glsl:3"):
        lib.get("inc")


def test_link_error_is_reported(lib, tmp_path):
    write(tmp_path, "link.vert.glsl", "out vec3 v;\nvoid main() { v = vec3(1); gl_Position = vec4(0); }\n")
    write(tmp_path, "link.frag.glsl", "in vec4 v;\nout vec4 c;\nvoid main() { c = v; }\n")
    with pytest.raises(ShaderError, match="link error"):
        lib.get("link")


def test_missing_include_and_cycle(lib, tmp_path):
    write(tmp_path, "m.vert.glsl", "#include \"nowhere.glsl\"\nvoid main() {}\n")
    write(tmp_path, "m.frag.glsl", FRAG)
    with pytest.raises(ShaderError, match="nowhere.glsl"):
        lib.get("m")
    write(tmp_path, "a.glsl", "#include \"b.glsl\"\n")
    write(tmp_path, "b.glsl", "#include \"a.glsl\"\n")
    with pytest.raises(ShaderError, match="cycle"):
        preprocess(tmp_path / "a.glsl", search=[tmp_path])


def test_include_cannot_leave_the_search_folders(lib, tmp_path):
    inner = tmp_path / "inner"
    write(inner, "x.vert.glsl", "#include \"../../etc/passwd\"\nvoid main() {}\n")
    write(inner, "x.frag.glsl", FRAG)
    strict = ShaderLibrary(lib.ctx, [inner])
    with pytest.raises(ShaderError):
        strict.get("x")


def test_defines_are_injected_after_version():
    src = preprocess(SHADER_DIR / "materials" / "phong.frag.glsl", {"MAX_LIGHTS": 4, "TEXTURE_COUNT": 2})
    lines = src.text.splitlines()
    assert lines[0].startswith("#version 330")
    assert "#define MAX_LIGHTS 4" in lines[1:3] and "#define TEXTURE_COUNT 2" in lines[1:3]
    assert src.text.count("struct Light {") == 1  # the include guard / once-per-file include works


def test_phong_function_is_written_once():
    hits = [p for p in SHADER_DIR.rglob("*.glsl") if "vec3 phong(" in p.read_text()]
    assert [p.name for p in hits] == ["phong.glsl"]


def test_strict_uniform_names(ctx):
    lib = ShaderLibrary(ctx)
    prog = lib.get("materials/unlit")
    prog["color"] = (1.0, 0.0, 0.0, 1.0)
    m = np.arange(16, dtype=np.float32).reshape(4, 4)
    prog["model"] = m
    # Written transposed (column-major for GL): reading back gives the book's matrix.
    back = np.frombuffer(prog.gl["model"].read(), dtype=np.float32).reshape(4, 4).T
    np.testing.assert_array_equal(back, m)
    with pytest.raises(ShaderError, match="no active uniform 'colour'"):
        prog["colour"] = (1.0, 0.0, 0.0, 1.0)
    with pytest.raises(ShaderError, match="no active attribute"):
        prog.attribute("in_tangent")
    assert prog.set_if_present("not_there", 1.0) is False


def test_programs_are_cached(ctx):
    lib = ShaderLibrary(ctx)
    assert lib.get("materials/unlit") is lib.get("materials/unlit")
    assert lib.get("materials/phong", {"MAX_LIGHTS": 2}) is not lib.get("materials/phong", {"MAX_LIGHTS": 3})


def test_every_shipped_program_compiles(ctx):
    lib = ShaderLibrary(ctx)
    names = sorted({str(p.relative_to(SHADER_DIR)).rsplit(".", 2)[0] for p in SHADER_DIR.rglob("*.vert.glsl")})
    assert "materials/phong" in names
    for n in names:
        if (SHADER_DIR / f"{n}.frag.glsl").is_file():
            lib.get(n)


def test_scene_png_formatter_shows_the_rendered_scene():
    import io

    import pytest
    from PIL import Image

    from sintesis.notebook import register, scene_png
    from sintesis.render import render_scene
    from sintesis.scene import load_scene
    from ..conftest import EXAMPLES
    scene = load_scene(EXAMPLES / "scenes" / "red_cube.toml")
    png = scene_png(scene)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    shown = np.asarray(Image.open(io.BytesIO(png)))
    w, h = scene.size
    k = min(1.0, 640 / max(w, h))
    assert np.array_equal(shown, render_scene(scene, int(w * k), int(h * k)))
    formatters = pytest.importorskip("IPython.core.formatters")

    class Shell:  # what register() needs of an IPython shell
        display_formatter = formatters.DisplayFormatter()

    assert register(Shell())
    data, _ = Shell.display_formatter.format(scene)
    assert data["image/png"] == png

"""A ``[[particles]]`` system drawn with the reader's own vertex and fragment shader (section 12.3).

The scene is the one of ``test_particles.py``: an 8×8 grid of particles, one
per 8×8-pixel cell of a 64×64 orthographic image, particle i born at 0.1·i and
living 1 s, each drawn as a 4×4-pixel square. A reader's shader that decides
unborn / alive / dead from the time must light 16 pixels per living particle;
one that colours by an attribute must give, cell by cell, the colour computed
here from the particles' data; a uniform expression must change pixels as
computed. Bad input is one line naming the scene file and the key.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sintesis.animation.particles import ParticleSystem
from sintesis.errors import SceneError
from sintesis.render import Renderer
from sintesis.scene import build_scene, load_scene

N, L = 64, 1.0
TIMES = [0.05, 0.35, 2.05, 5.55, 7.45]
EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenes"

# Alive from the time, placed at its birth position (or the simulated one), a 4-pixel point.
ALIVE_VERT = """
in vec3 in_start;
in float in_birth;
in float in_life;
#ifdef SIMULATED
in vec3 in_sim_position;
#endif
#ifndef POINTS
in vec2 in_corner;   // only squares have corners: left out for render = "point"
#endif
uniform mat4 projection, view;
uniform float tiempo;
out vec4 v_color;    // what sintesis's own fragment stage reads for points
void main() {
    float age = tiempo - in_birth;
    if (age < 0.0 || age >= in_life) {
        v_color = vec4(0.0);
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
        return;
    }
#ifdef SIMULATED
    vec3 p = in_sim_position;
#else
    vec3 p = in_start;
#endif
    v_color = vec4(1.0);
    gl_Position = projection * view * vec4(p, 1.0);
    gl_PointSize = 4.0;
}
"""
WHITE_FRAG = "out vec4 c;\nvoid main() { c = vec4(1.0); }\n"

# Every particle drawn (no life test), coloured by three expressions of its attributes.
COLOUR_VERT = """
in vec3 in_start;
in vec3 in_velocity;
in float in_birth;
in float in_life;
in vec4 in_tint;
in vec4 in_random;
uniform mat4 projection, view;
uniform int which;
out vec3 colour;
void main() {
    colour = which == 0 ? vec3(in_random.x, in_birth / 6.4, (in_start.x + 4.0) / 8.0)
                        : vec3(in_life / 2.0, in_velocity.y / 2.0, in_tint.g);
    gl_Position = projection * view * vec4(in_start, 1.0);
    gl_PointSize = 4.0;
}
"""
COLOUR_FRAG = "in vec3 colour;\nout vec4 c;\nvoid main() { c = vec4(colour, 1.0); }\n"

# A uniform of the reader's, given in the scene as an expression over a parameter and the time.
VALUE_VERT = """
in vec3 in_start;
uniform mat4 projection, view;
uniform float level;
uniform vec3 tint;
out vec3 colour;
void main() {
    colour = tint * level;
    gl_Position = projection * view * vec4(in_start, 1.0);
    gl_PointSize = 4.0;
}
"""


def particles(**changes):
    p = {"count": N, "emitter": {"shape": "grid", "cells": [8, 8], "size": [8, 8, 0], "normal": [0, 0, 1]},
         "birth": {"distribution": "even", "min": 0.0, "max": 6.4}, "lifetime": L, "velocity": {"speed": 0.0},
         "color": [[1, 1, 1, 1]], "size": [0.5], "sprite": "square", "blend": "additive", "render": "point"}
    p.update(changes)
    return p


def scene_table(*systems, **top):
    return {"render": {"size": [64, 64], "background": [0, 0, 0]},
            "camera": {"projection": "ortho", "eye": [0, 0, 5], "target": [0, 0, 0], "left": -4, "right": 4,
                       "bottom": -4, "top": 4, "near": 0.1, "far": 10},
            "particles": list(systems), **top}


def write(folder: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(textwrap.dedent(text))
    return folder


def lit(img):
    return img[..., :3].max(axis=2) > 127


def cells(img):
    """RGB at the centre pixel of particle i's square (column 8c + 4, row 8r + 4; row 0 at the top)."""
    return np.array([img[8 * (i // 8) + 4, 8 * (i % 8) + 4, :3] for i in range(N)], dtype=float)


def alive(t, loop=False):
    age = t - np.arange(N) * 0.1
    if loop:
        age = np.where(age >= 0, np.mod(age, L), age)
    return (age >= 0) & (age < L)


@pytest.fixture
def folder(tmp_path):
    return write(tmp_path, {"shaders/alive.vert": ALIVE_VERT, "shaders/white.frag": WHITE_FRAG,
                            "shaders/colour.vert": COLOUR_VERT, "shaders/colour.frag": COLOUR_FRAG,
                            "shaders/value.vert": VALUE_VERT})


# --- pixels --------------------------------------------------------------------------------

@pytest.mark.parametrize("stages", [{"vertex": "shaders/alive.vert"},
                                    {"vertex": "shaders/alive.vert", "fragment": "shaders/white.frag"},
                                    {"fragment": "shaders/white.frag"}],
                         ids=["own-vertex", "own-both", "own-fragment"])
def test_a_readers_shader_lights_the_analytic_count_of_living_particles(folder, stages):
    scene = build_scene(scene_table(particles(**stages)), folder / "scene.toml")
    with Renderer(64, 64) as r:
        for t in TIMES:
            img = r.render(scene, time=t)
            assert lit(img).sum() == 16 * alive(t).sum(), f"t={t}"
            np.testing.assert_array_equal(cells(img).max(axis=1) > 127, alive(t))


def test_the_readers_point_shader_gives_the_builtin_pixels_simulated_too(folder):
    with Renderer(64, 64) as r:
        for mode in ("analytic", "simulate"):
            extra = {"mode": mode, "gravity": [0, -1, 0]} if mode == "simulate" else {}
            own = build_scene(scene_table(particles(vertex="shaders/alive.vert", **extra)), folder / "s.toml")
            builtin = build_scene(scene_table(particles(**extra)), folder / "s.toml")
            for t in (0.35, 2.05, 5.55):
                a, b = r.render(own, time=t), r.render(builtin, time=t)
                assert lit(b).sum() > 0
                np.testing.assert_array_equal(a[..., :3], b[..., :3], err_msg=f"{mode}, t={t}")


def test_the_attributes_are_fed_under_their_documented_names(folder):
    palette = [[0.2, 0.4, 0.6, 1.0], [0.8, 0.6, 0.4, 1.0]]
    changes = dict(vertex="shaders/colour.vert", fragment="shaders/colour.frag", lifetime=[1.0, 2.0],
                   velocity={"direction": [0, 1, 0], "speed": [0.0, 2.0]}, palette=palette, seed=7)
    for which in (0, 1):
        raw = scene_table(particles(**changes, uniforms={"which": which}))
        scene = build_scene(raw, folder / "scene.toml")
        system = ParticleSystem.from_section(scene.extras["particles"][0], folder)
        i = np.arange(N)
        if which == 0:  # in_random.x, in_birth / 6.4 (birth 0.1·i), in_start.x (column c at x = c − 3.5)
            want = np.stack([system.random[:, 0], 0.1 * i / 6.4, ((i % 8) - 3.5 + 4) / 8], axis=1)
        else:  # in_life / 2, in_velocity.y / 2, in_tint.g (one of the palette's greens)
            want = np.stack([system.lifetime / 2, system.velocity[:, 1] / 2, system.tint[:, 1]], axis=1)
            greens = system.tint[:, 1]
            assert np.all(np.isclose(greens, 0.4) | np.isclose(greens, 0.6)) and np.ptp(greens) > 0.1
            assert np.ptp(system.lifetime) > 0.5 and np.ptp(system.velocity[:, 1]) > 1.0
        with Renderer(64, 64) as r:
            got = cells(r.render(scene, time=3.0))
        np.testing.assert_allclose(got, np.round(255 * np.clip(want, 0, 1)), atol=1, err_msg=f"which={which}")


def test_a_uniform_expression_over_a_parameter_and_the_time_changes_pixels_as_computed(folder):
    raw = scene_table(particles(vertex="shaders/value.vert", fragment="shaders/colour.frag",
                                uniforms={"level": "k * time", "tint": [1.0, 0.5, 0.25]}),
                      params={"k": 0.25})
    scene = build_scene(raw, folder / "scene.toml")
    with Renderer(64, 64) as r:
        for t in (0.0, 1.0, 2.5, 3.7, 5.0):
            got = cells(r.render(scene, time=t))
            want = np.round(255 * np.clip(np.array([1.0, 0.5, 0.25]) * 0.25 * t, 0, 1))  # 8-bit output clamps
            np.testing.assert_allclose(got, np.tile(want, (N, 1)), atol=1, err_msg=f"t={t}")
        over = cells(r.render(scene, time=2.0, overrides={"k": 0.1}))
        assert np.all(np.abs(over[:, 0] - round(255 * 0.2)) <= 1)


@pytest.mark.parametrize("render", ["point", "billboard", "quad"])
def test_the_book_program_matches_the_builtin_one(render):
    """book:particles (section 12.3, not printed in the book) against sintesis's program, same section."""
    p = {"count": 400, "seed": 3, "emitter": {"shape": "disc", "radius": 0.5, "normal": [0, 1, 0]},
         "birth": [0.0, 2.0], "lifetime": [1.0, 2.0], "loop": True,
         "velocity": {"direction": [0, 1, 0], "speed": [0.5, 1.5], "spread": 25}, "gravity": [0, -0.3, 0],
         "color": [[1, 0.8, 0.2, 1], [1, 0.2, 0, 0.5]], "size": [0.3, 0.1], "sprite": "soft",
         "noise": {"strength": 0.3}, "render": render, "facing": [0.3, 0.2, 1.0]}
    base = {"render": {"size": [96, 96], "background": [0, 0, 0]}, "camera": {"eye": [0, 1, 4], "target": [0, 1, 0]}}
    book = build_scene({**base, "particles": [{**p, "vertex": "book:particles", "fragment": "book:particles"}]})
    builtin = build_scene({**base, "particles": [p]})
    with Renderer(96, 96) as r:
        for t in (1.0, 2.5, 4.2):
            a = r.render(book, time=t)[..., :3].astype(int)
            b = r.render(builtin, time=t)[..., :3].astype(int)
            assert (b.max(axis=2) > 20).sum() > 300, "the built-in draws particles"
            assert np.abs(a - b).max() <= 1, f"{render}, t={t}"


def test_the_scene_lists_the_shader_files_and_their_includes(folder):
    write(folder, {"shaders/lib/life.glsl": "float alive_at(float t, float b, float l) "
                                            "{ return float(t >= b && t < b + l); }\n",
                   "shaders/inc.vert": '#include "lib/life.glsl"  // beside the file\n' + ALIVE_VERT,
                   "scene.toml": "[[particles]]\nvertex = \"shaders/inc.vert\"\nfragment = \"shaders/white.frag\"\n"
                                 "render = \"point\"\n"})
    scene = load_scene(folder / "scene.toml")
    files = {p.relative_to(folder).as_posix() for p in scene.files}
    assert {"scene.toml", "shaders/inc.vert", "shaders/lib/life.glsl", "shaders/white.frag"} <= files


def test_the_example_scene_renders_its_own_shaders():
    scene = load_scene(EXAMPLES / "particles_custom.toml")
    names = {p.name for p in scene.files}
    assert {"swirl.vert.glsl", "swirl.frag.glsl"} <= names
    with Renderer(128, 128) as r:
        a = r.render(scene, time=1.0)
        b = r.render(scene, time=1.0, overrides={"spin": 0.0})
    assert (a[..., :3].max(axis=2) > 40).sum() > 500
    assert np.abs(a.astype(int) - b.astype(int)).max() > 100  # the uniform giro = "spin" turns them


# --- errors at load: one line naming the scene file and the key -----------------------------

@pytest.mark.parametrize("changes, expected", [
    ({"vertex": "shaders/alive.vert", "render": "billboard"},
     r"particles\[0\]: the fragment shader \(sintesis's own fragment shader\) reads `in vec2 v_uv`"),
    ({"vertex": "shaders/colour.vert"}, r"reads `in vec4 v_color`, which the vertex shader"),
    ({"vertex": "shaders/alive.vert", "fragment": "shaders/colour.frag"}, r"reads `in vec3 colour`"),
    ({"vertex": "shaders/corner.vert"}, r"particles\[0\]\.vertex: .* `in vec2 in_corner`, which only billboards"),
    ({"vertex": "shaders/alive.vert", "uniforms": {"tiempo": 1.0}}, r"uniforms\.tiempo: tiempo is set by sintesis"),
    ({"vertex": "shaders/twotimes.vert"}, r"`uniform vec2 tiempo`; sintesis sets it as `uniform float tiempo`"),
    ({"vertex": "shaders/value.vert", "fragment": "shaders/colour.frag", "uniforms": {"level": True}},
     r"uniforms\.level: `uniform float level` needs numbers, got true"),
    ({"vertex": "book:nothere", "fragment": "book:nothere"},
     r"particles\[0\]\.vertex: no book particle program 'book:nothere' \(book particle programs: book:particles\)"),
    ({"uniforms": {"x": 1.0}}, r"uniforms are for a program of your own"),
])
def test_program_mistakes_are_one_line_naming_the_file_and_key(folder, changes, expected):
    write(folder, {"shaders/corner.vert": ALIVE_VERT.replace("#ifndef POINTS", "#if 1"),
                   "shaders/twotimes.vert": ALIVE_VERT.replace("uniform float tiempo;", "uniform vec2 tiempo;")
                                                      .replace("tiempo - in_birth", "tiempo.x - in_birth")})
    with pytest.raises(SceneError, match=expected) as err:
        build_scene(scene_table(particles(**changes)), folder / "bad.toml")
    assert "\n" not in str(err.value) and str(err.value).startswith(str(folder / "bad.toml") + ": particles[0]")


def run_cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "sintesis.cli", *args], cwd=cwd, capture_output=True, text=True,
                          env=dict(os.environ), timeout=120)


SCENE = """
[render]
size = [64, 64]
background = [0, 0, 0]
[camera]
projection = "ortho"
eye = [0, 0, 5]
left = -4
right = 4
bottom = -4
top = 4
[params]
k = 0.5
[[particles]]
count = 64
emitter = { shape = "grid", cells = [8, 8], size = [8, 8, 0], normal = [0, 0, 1] }
birth = 0.0
lifetime = 10.0
render = "point"
vertex = "shaders/value.vert"
fragment = "shaders/colour.frag"
uniforms = { level = "k * time", tint = [1.0, 0.5, 0.25] }
"""


@pytest.mark.parametrize("case", ["unknown-uniform", "wrong-type", "not-fed", "compile", "outside", "missing"])
def test_bad_input_through_the_cli_is_one_line_exit_2_and_no_image(folder, tmp_path_factory, case):
    scene = SCENE
    if case == "unknown-uniform":
        scene = scene.replace("tint = [1.0, 0.5, 0.25]", "tnt = [1.0, 0.5, 0.25]")
        expected = "scene.toml: particles[0].uniforms.tnt: the program declares no uniform 'tnt' (its own uniforms: "
    elif case == "wrong-type":
        scene = scene.replace("tint = [1.0, 0.5, 0.25]", "tint = [1.0, 0.5]")
        expected = "scene.toml: particles[0].uniforms.tint: `uniform vec3 tint` needs 3 numbers, got 2 numbers"
    elif case == "not-fed":
        write(folder, {"shaders/value.vert": "in vec3 velocidad;\n" + VALUE_VERT})
        expected = "scene.toml: particles[0].vertex: 'shaders/value.vert' reads `in vec3 velocidad`, which sintesis " \
                   "does not feed"
    elif case == "compile":
        write(folder, {"shaders/colour.frag": "in vec3 colour;\nout vec4 c;\nvoid main() {\n"
                                              "    c = vec4(colour, 1.0) * brillo;\n}\n"})
        expected = f"{(folder / 'shaders' / 'colour.frag').resolve()}:4: "
    elif case == "outside":
        other = tmp_path_factory.mktemp("elsewhere")
        (other / "value.vert").write_text(VALUE_VERT)
        scene = scene.replace('"shaders/value.vert"', f'"{other / "value.vert"}"')
        expected = f"scene.toml: particles[0].vertex: '{other / 'value.vert'}' is outside the scene's folder " \
                   "(use --allow-outside to permit it)"
    else:
        scene = scene.replace('"shaders/colour.frag"', '"shaders/nothere.frag"')
        expected = "scene.toml: particles[0].fragment: no such GLSL file 'shaders/nothere.frag'"
    (folder / "scene.toml").write_text(scene)
    got = run_cli("render", "scene.toml", "-o", "out.png", cwd=folder)
    assert got.returncode == 2 and "Traceback" not in got.stderr, got.stderr
    lines = got.stderr.strip().splitlines()
    assert all(l.startswith("sintesis render: error: ") and expected in l for l in lines), got.stderr
    if case == "compile":  # one line per driver message, each at the reader's file and line
        assert any("brillo" in l for l in lines), got.stderr
    else:
        assert len(lines) == 1, got.stderr
    assert not (folder / "out.png").exists()
    if case == "outside":
        ok = run_cli("render", "scene.toml", "-o", "out.png", "--time", "1", "--allow-outside", cwd=folder)
        assert ok.returncode == 0 and (folder / "out.png").is_file(), ok.stderr

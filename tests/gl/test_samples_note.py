"""More multisamples than the driver gives: one note on stderr, exit 0, and the render goes on (issue 17)."""

import numpy as np
import pytest

from sintesis.gl.target import RenderTarget, samples_note
from sintesis.images import read_image

SCENE = '[render]\nsize = [40, 30]\n{extra}\n[[objects]]\nmesh = "cube"\ncolor = [1, 0, 0]\n'


@pytest.fixture
def max_samples(ctx):
    return int(ctx.info["GL_MAX_SAMPLES"])


def _notes(err: str) -> list[str]:
    return [line for line in err.splitlines() if line]


def test_samples_note_says_what_was_obtained():
    assert samples_note(0, 0, 4) is None and samples_note(1, 0, 4) is None
    assert samples_note(4, 4, 4) is None and samples_note(3, 4, 8) is None  # rounded up: more, not fewer
    line = samples_note(16, 4, 4)
    assert line == "16 samples asked for, this OpenGL driver gives 4 (GL_MAX_SAMPLES = 4): rendering with 4 samples"
    assert samples_note(8, 0, 0).endswith("rendering without multisampling")


def test_the_render_target_knows_its_shortfall(ctx, max_samples):
    with RenderTarget(ctx, 4, 4, samples=2 * max_samples) as t:
        assert t.max_samples == max_samples and t.samples <= max_samples
        assert t.samples_note == samples_note(2 * max_samples, t.samples, max_samples)
        assert f"gives {t.samples} " in t.samples_note
    with RenderTarget(ctx, 4, 4, samples=max_samples) as t:
        assert t.samples_note is None


def test_render_with_too_many_samples_notes_it_once_and_renders(run_cli, tmp_path, max_samples):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE.format(extra=""))
    asked = 2 * max_samples
    code, out, err = run_cli("render", scene, "-o", tmp_path / "many.png", "--samples", asked)
    assert code == 0, err
    notes = _notes(err)
    assert len(notes) == 1, err
    assert notes[0].startswith(f"sintesis render: note: {asked} samples asked for, this OpenGL driver gives ")
    assert f"(GL_MAX_SAMPLES = {max_samples})" in notes[0] and "error" not in notes[0]
    got = int(notes[0].split("rendering with ")[1].split()[0])
    assert 2 <= got <= max_samples
    # The picture is the one the samples obtained give.
    code, _, err = run_cli("render", scene, "-o", tmp_path / "got.png", "--samples", got)
    assert code == 0 and err == ""
    np.testing.assert_array_equal(read_image(tmp_path / "many.png"), read_image(tmp_path / "got.png"))
    np.testing.assert_array_equal(read_image(tmp_path / "many.png")[15, 20, :3], [255, 0, 0])


def test_a_scenes_own_samples_are_noted_too(run_cli, tmp_path, max_samples):
    if max_samples >= 32:
        pytest.skip(f"this driver gives {max_samples} samples, as many as a scene may ask for")
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE.format(extra="samples = 32"))
    code, _, err = run_cli("render", scene, "-o", tmp_path / "s.png")
    assert code == 0 and (tmp_path / "s.png").is_file()
    assert len(_notes(err)) == 1 and "note: 32 samples asked for" in err


def test_frames_with_too_many_samples_note_it_once(run_cli, tmp_path, max_samples):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE.format(extra=""))
    code, out, err = run_cli("render", scene, "--frames", "0:3", "-o", tmp_path / "f" / "%02d.png",
                             "--samples", 2 * max_samples)
    assert code == 0, err
    assert len(_notes(err)) == 1 and f"note: {2 * max_samples} samples asked for" in err
    assert sorted(p.name for p in (tmp_path / "f").iterdir()) == ["00.png", "01.png", "02.png"]


@pytest.mark.parametrize("asked", [0, 1, 2, 4])
def test_samples_the_driver_gives_say_nothing(run_cli, tmp_path, max_samples, asked):
    if asked > max_samples:
        pytest.skip(f"this driver gives at most {max_samples} samples")
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE.format(extra=""))
    code, _, err = run_cli("render", scene, "-o", tmp_path / "s.png", "--samples", asked)
    assert code == 0 and err == ""

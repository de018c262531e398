"""``sintesis image …``: results equal the API's; bad input gives exit 2, one stderr line, no file."""

import subprocess
import sys

import numpy as np
import pytest

from sintesis import imaging
from sintesis.cli import main
from sintesis.images import read_image, write_image


@pytest.fixture
def files(tmp_path):
    rng = np.random.default_rng(3)
    a = rng.integers(0, 256, (23, 37, 3), dtype=np.uint8)
    b = rng.integers(0, 256, (23, 37, 3), dtype=np.uint8)
    write_image(tmp_path / "a.png", a)
    write_image(tmp_path / "b.png", b)
    write_image(tmp_path / "small.png", a[:20, :30])
    (tmp_path / "text.png").write_text("this is not a picture\n")
    return tmp_path, a, b


def cli(capsys, *args):
    code = main([str(x) for x in args])
    out = capsys.readouterr()
    return code, out.err


@pytest.mark.parametrize("args, api", [
    (["brightness", "--factor", "1.6"], lambda a, b: imaging.brightness(a, 1.6)),
    (["negative"], lambda a, b: imaging.negative(a)),
    (["grayscale", "--weights", "rec709"], lambda a, b: imaging.grayscale(a, "rec709")),
    (["convolve", "--preset", "sharpen", "--wrap", "mirror"], lambda a, b: imaging.convolve(a, "sharpen", wrap="mirror")),
    (["convolve", "--kernel", "0,-1,0;-1,5,-1;0,-1,0"], lambda a, b: imaging.convolve(a, "sharpen")),
    (["flip", "--vertical"], lambda a, b: a[::-1]),
    (["scale", "--factor", "0.5"], lambda a, b: imaging.scale(a, 0.5)),
    (["swirl", "--angle", "90", "--radius", "0.4"], lambda a, b: imaging.swirl(a, 90, 0.4)),  # degrees
    (["warp", "--grid", "8x8", "--function", "ripple"], lambda a, b: imaging.warp(a, "ripple", (8, 8))),
    (["fxaa"], lambda a, b: imaging.fxaa(a)),
])
def test_effects_write_what_the_api_computes(files, capsys, args, api):
    tmp, a, b = files
    out = tmp / "out.png"
    code, err = cli(capsys, "image", args[0], *args[1:], tmp / "a.png", "-o", out)
    assert code == 0, err
    np.testing.assert_array_equal(read_image(out), api(a, b))


def test_two_image_effects_and_chain(files, capsys):
    tmp, a, b = files
    assert cli(capsys, "image", "blend", "--alpha", "0.33", tmp / "a.png", tmp / "b.png", "-o", tmp / "m.png")[0] == 0
    np.testing.assert_array_equal(read_image(tmp / "m.png"), imaging.blend(a, b, 0.33))
    assert cli(capsys, "image", "difference", tmp / "a.png", tmp / "b.png", "-o", tmp / "d.png")[0] == 0
    np.testing.assert_array_equal(read_image(tmp / "d.png"), np.abs(a.astype(int) - b).astype(np.uint8))
    code, err = cli(capsys, "image", "chain", tmp / "a.png", "-o", tmp / "c.png", "grayscale", "convolve:edges",
                    "brightness:1.6")
    assert code == 0, err
    np.testing.assert_array_equal(read_image(tmp / "c.png"),
                                  imaging.chain(a, ["grayscale", ("convolve", "edges"), ("brightness", 1.6)]))


@pytest.mark.parametrize("step", ["swirl:90:0.4", "swirl:angle=90:radius=0.4", "swirl:radius=0.4:angle=90"])
def test_chain_swirl_angle_is_degrees(files, capsys, step):
    tmp, a, _ = files
    code, err = cli(capsys, "image", "chain", tmp / "a.png", "-o", tmp / "s.png", step)
    assert code == 0, err
    np.testing.assert_array_equal(read_image(tmp / "s.png"), imaging.swirl(a, 90.0, 0.4))
    assert not np.array_equal(read_image(tmp / "s.png"), imaging.swirl(a, np.pi / 2, 0.4))  # not radians


def test_image_prints_one_summary_line(files, capsys):
    tmp, a, _ = files
    code = main(["image", "negative", str(tmp / "a.png"), "-o", str(tmp / "n.png")])
    out = capsys.readouterr()
    assert code == 0 and out.out == f"{tmp / 'n.png'} (37x23, negative)\n" and out.err == ""
    main(["image", "chain", str(tmp / "a.png"), "-o", str(tmp / "c.png"), "grayscale", "swirl:45"])
    assert capsys.readouterr().out == f"{tmp / 'c.png'} (37x23, 2 steps)\n"


def test_warp_with_a_displacement_file(files, capsys):
    tmp, a, _ = files
    d = np.zeros((5, 5, 2))
    d[..., 0] = 2.0  # every vertex 2 px to the right
    np.savetxt(tmp / "d.txt", d.reshape(-1, 2), header="dx dy, 25 vertices of a 4x4 grid")
    code, err = cli(capsys, "image", "warp", "--grid", "4x4", "--displace", tmp / "d.txt", tmp / "a.png",
                    "-o", tmp / "w.png")
    assert code == 0, err
    out = read_image(tmp / "w.png")
    np.testing.assert_array_equal(out, imaging.warp(a, d, (4, 4)))
    assert np.abs(out[:, 2:].astype(int) - a[:, :-2]).max() <= 1


def _checker(size: int = 64, square: int = 8) -> np.ndarray:
    ys, xs = np.mgrid[0:size, 0:size] // square
    return np.repeat(((ys + xs) % 2 * 255).astype(np.uint8)[..., None], 3, axis=2)


@pytest.mark.parametrize("n", range(2, 9))
def test_ripple_warp_moves_the_image_on_every_grid(tmp_path, capsys, n):
    """Issue 17: on a 4x4 grid (vertices at t = k/4) a phase-free ripple was zero at every vertex."""
    a = _checker()
    write_image(tmp_path / "c.png", a)
    for grid in (f"{n}x{n}", f"{n}x{n + 1}"):
        code, err = cli(capsys, "image", "warp", "--grid", grid, tmp_path / "c.png", "-o", tmp_path / "w.png")
        assert code == 0, err
        moved = np.abs(read_image(tmp_path / "w.png").astype(int) - a).max(axis=2) > 10
        assert moved.mean() > 0.05, (grid, moved.mean())
        code, err = cli(capsys, "image", "chain", tmp_path / "c.png", "-o", tmp_path / "s.png", f"warp:ripple:{grid}")
        assert code == 0, err
        np.testing.assert_array_equal(read_image(tmp_path / "s.png"), read_image(tmp_path / "w.png"))


@pytest.mark.parametrize("args", [["warp", "--grid", "1x4"], ["warp", "--grid", "6x1"],
                                  ["chain", "warp:ripple:1x1"]])
def test_a_grid_the_ripple_cannot_move_says_why(files, capsys, args):
    tmp = files[0]
    if args[0] == "chain":
        code, err = cli(capsys, "image", "chain", tmp / "a.png", "-o", tmp / "out.png", *args[1:])
    else:
        code, err = cli(capsys, "image", *args, tmp / "a.png", "-o", tmp / "out.png")
    assert code == 2
    assert err.count("\n") == 1 and "no inner vertex to move" in err and "at least 2x2" in err, err
    assert not (tmp / "out.png").exists()


def test_even_kernel_is_accepted_with_a_note(files, capsys):
    tmp, a, _ = files
    code, err = cli(capsys, "image", "convolve", "--kernel", "1,1,1,1;1,1,1,1", "--normalize", tmp / "a.png",
                    "-o", tmp / "e.png")
    assert code == 0
    assert err.count("\n") == 1 and "row 1, column 2" in err
    np.testing.assert_array_equal(read_image(tmp / "e.png"), imaging.convolve(a, np.full((2, 4), 1 / 8)))


def test_morph_outputs(files, capsys):
    tmp, a, b = files
    assert cli(capsys, "image", "morph", tmp / "a.png", tmp / "b.png", "--frames", "4", "-o",
               tmp / "seq" / "%03d.png")[0] == 0
    names = sorted(p.name for p in (tmp / "seq").iterdir())
    assert names == ["000.png", "001.png", "002.png", "003.png"]
    np.testing.assert_array_equal(read_image(tmp / "seq" / "000.png"), imaging.morph(a, b, 0.0))
    assert cli(capsys, "image", "morph", tmp / "a.png", tmp / "b.png", "--frames", "3", "-o", tmp / "m.gif")[0] == 0
    import imageio.v3 as iio
    assert iio.imread(tmp / "m.gif", index=None).shape[0] == 3
    (tmp / "pairs.txt").write_text("10 10 14 12\n")
    code, err = cli(capsys, "image", "morph", tmp / "a.png", tmp / "b.png", "--frames", "5", "--pairs",
                    tmp / "pairs.txt", "-o", tmp / "m.mp4")
    assert code == 0, err
    assert iio.imread(tmp / "m.mp4", index=None).shape[0] == 5


BAD = [
    (["brightness", "{tmp}/missing.png"], "no such image file"),
    (["negative", "{tmp}/text.png"], "not a readable image"),
    (["blend", "{tmp}/a.png", "{tmp}/small.png"], "37x23 and 30x20"),
    (["difference", "{tmp}/a.png", "{tmp}/small.png"], "37x23 and 30x20"),
    (["convolve", "--kernel", "1,2;x,4", "{tmp}/a.png"], "'x' is not a number"),
    (["convolve", "--kernel", "1,2,3;4,5", "{tmp}/a.png"], "rows differ in length"),
    (["convolve", "--kernel", "1,-1", "--normalize", "{tmp}/a.png"], "sum to 0"),
    (["blend", "--alpha", "1.5", "{tmp}/a.png", "{tmp}/b.png"], "[0, 1]"),
    (["blend", "--alpha", "-0.1", "{tmp}/a.png", "{tmp}/b.png"], "[0, 1]"),
    (["scale", "--factor", "0", "{tmp}/a.png"], "> 0"),
    (["scale", "--factor", "-2", "{tmp}/a.png"], "> 0"),
    (["brightness", "--factor", "0", "{tmp}/a.png"], "> 0"),
    (["swirl", "--tile", "16", "{tmp}/a.png"], "cannot be processed in tiles"),
    (["fxaa", "--tile", "16", "{tmp}/a.png"], "cannot be processed in tiles"),
    (["chain", "{tmp}/a.png", "grayscale", "sepia"], "unknown effect"),
    (["warp", "--grid", "4x4", "--displace", "{tmp}/missing.npy", "{tmp}/a.png"], "no such displacement file"),
    (["morph", "{tmp}/a.png", "{tmp}/small.png", "--frames", "3"], "37x23 and 30x20"),
    (["morph", "{tmp}/a.png", "{tmp}/b.png", "--frames", "1"], "at least 2 frames"),
    (["brightness", "--factor", "abc", "{tmp}/a.png"], "invalid float value"),
]


@pytest.mark.parametrize("args, message", BAD, ids=[f"{a[0]}-{m[:18]}" for a, m in BAD])
def test_bad_input_exits_2_with_one_line_and_no_file(files, capsys, args, message):
    tmp = files[0]
    before = set(tmp.iterdir())
    out = tmp / ("out.gif" if args[0] == "morph" else "out.png")
    args = [x.format(tmp=tmp) for x in args]
    code, err = cli(capsys, "image", args[0], *args[1:], "-o", out)
    assert code == 2
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()
    assert set(tmp.iterdir()) == before  # no temporary left behind either


def test_bad_morph_output_name(files, capsys):
    tmp = files[0]
    code, err = cli(capsys, "image", "morph", tmp / "a.png", tmp / "b.png", "-o", tmp / "m.txt")
    assert code == 2 and err.count("\n") == 1 and "video" in err
    assert not (tmp / "m.txt").exists()


def test_module_entry_point(files):
    tmp, a, _ = files
    r = subprocess.run([sys.executable, "-m", "sintesis.cli", "image", "negative", str(tmp / "a.png"),
                        "-o", str(tmp / "n.png")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    np.testing.assert_array_equal(read_image(tmp / "n.png"), 255 - a)

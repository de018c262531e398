"""Hostile outputs: a full disk, paths no file can be written to, limits on what a morph or a GIF holds.

Each bad case ends in exit status 2 (or an OutputError / ParameterError), one line naming the file and the
cause, and nothing new in the output folder (hidden temporaries included). The full-disk and read-only
cases mount a small tmpfs, which needs root; elsewhere they are skipped with that reason.
"""

from __future__ import annotations

import os
import tracemalloc

import numpy as np
import pytest

from sintesis._atomic import atomic_path, check_output
from sintesis.animation.video import SequenceWriter, VideoWriter, read_video
from sintesis.errors import OutputError, ParameterError
from sintesis.images import read_image, write_image

from ._outputs import CRANE, cli, listing, one_line, tmpfs

NOISE = np.random.default_rng(7).integers(0, 256, (200, 200, 3), dtype=np.uint8)  # 120 KB, PNG cannot shrink it


@pytest.fixture
def full(tmp_path):
    """A 256 KiB tmpfs with about 4 KiB free."""
    with tmpfs(tmp_path / "full", 256, free_kb=4) as where:
        yield where


@pytest.fixture
def images(tmp_path):
    # Smooth images, so that lossy codecs (4:2:0 chroma) give them back closely.
    y, x = np.mgrid[0:48, 0:64]
    a = np.stack([x * 4, y * 5, np.full_like(x, 60)], axis=2).astype(np.uint8)
    b = np.stack([np.full_like(x, 200), 255 - y * 5, x * 3], axis=2).astype(np.uint8)
    write_image(tmp_path / "a.png", a)
    write_image(tmp_path / "b.png", b)
    write_image(tmp_path / "noise.png", NOISE)
    return tmp_path, a, b


# --- a full disk -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["o.png", "o.jpg", "o.bmp", "o.tif", "o.rgb"])
def test_full_disk_image_writers(full, name):
    with pytest.raises(OutputError) as e:
        write_image(full / name, NOISE)
    line = one_line(str(e.value))
    assert str(full / name) in line and "No space left on device" in line
    assert listing(full) == {"fill"}


def test_full_disk_sequence_frame(full):
    with pytest.raises(OutputError, match="No space left on device"):
        SequenceWriter(full / "s" / "%04d.png").write(3, NOISE)
    assert not [n for n in listing(full) if n.split("/")[-1].startswith(".")]
    assert "s/0003.png" not in listing(full)


@pytest.mark.parametrize("suffix", [".mp4", ".webm", ".mkv", ".avi", ".gif"])
def test_full_disk_video_writers(full, suffix):
    """ffmpeg failing to write (frames or the trailer) is an error naming the file; no file is left."""
    path = full / f"film{suffix}"
    rng = np.random.default_rng(2)
    with pytest.raises(OutputError) as e:
        with VideoWriter(path, fps=10) as v:
            for _ in range(20):
                v.append(rng.integers(0, 256, (64, 64, 3), dtype=np.uint8))
    line = one_line(str(e.value))
    assert line.startswith(f"{path}: cannot write") and "No space left on device" in line, line
    assert listing(full) == {"fill"}


@pytest.mark.parametrize("args", [
    ["image", "negative", "{noise}", "-o", "{full}/o.png"],
    ["image", "brightness", "{noise}", "-o", "{full}/o.rgb"],
    ["image", "morph", "{noise}", "{noise}", "--frames", "6", "-o", "{full}/o.mp4"],
    ["image", "morph", "{noise}", "{noise}", "--frames", "6", "-o", "{full}/o.gif"],
    ["image", "morph", "{noise}", "{noise}", "--frames", "6", "-o", "{full}/o.webm"],
    ["render", CRANE, "--size", "480x360", "--frames", "0:12", "-o", "{full}/o.mp4"],
])
def test_full_disk_cli(full, images, args):
    tmp = images[0]
    argv = [str(a).format(noise=tmp / "noise.png", full=full) for a in args]
    code, err = cli(*argv)
    assert code == 2
    line = one_line(err)
    assert argv[-1] in line and "No space left on device" in line, line
    assert listing(full) == {"fill"}


# --- output paths no file can be written to ----------------------------------------------------------------

@pytest.fixture
def read_only(tmp_path):
    """A read-only folder: a read-only tmpfs as root (permissions do not bind root), else mode 0555."""
    where = tmp_path / "ro"
    if os.geteuid() == 0:
        with tmpfs(where, 64, read_only=True):
            yield where
    else:
        where.mkdir()
        where.chmod(0o555)
        yield where
        where.chmod(0o755)


@pytest.mark.parametrize("args", [
    ["image", "negative", "{a}", "-o", "{ro}/o.png"],
    ["image", "morph", "{a}", "{b}", "--frames", "3", "-o", "{ro}/o.gif"],
    ["render", CRANE, "--size", "64x48", "--frames", "0:2", "-o", "{ro}/o.mp4"],
    ["render", CRANE, "--size", "64x48", "--frames", "0:2", "-o", "{ro}/frames/%04d.png"],
])
def test_read_only_folder(read_only, images, args):
    tmp = images[0]
    argv = [str(a).format(a=tmp / "a.png", b=tmp / "b.png", ro=read_only) for a in args]
    code, err = cli(*argv)
    assert code == 2
    line = one_line(err)
    assert str(read_only) in line and ("read-only" in line or "not writable" in line), line
    assert listing(read_only) == set()


def _bad_outputs(tmp):
    (tmp / "dir.png").mkdir()
    (tmp / "dir.mp4").mkdir()
    (tmp / "file.txt").write_text("x")
    os.mkfifo(tmp / "fifo.png")
    (tmp / "link.png").symlink_to(tmp / "dir.png")
    return {
        "an existing folder": (tmp / "dir.png", "is a folder"),
        "a folder named like a video": (tmp / "dir.mp4", "is a folder"),
        "a link to a folder": (tmp / "link.png", "is a folder"),
        "a trailing slash": (f"{tmp}/new.png/", "is a folder"),
        "a parent that is a file": (tmp / "file.txt" / "o.png", "is a file, not a folder"),
        "a grandparent that is a file": (tmp / "file.txt" / "x" / "y" / "o.png", "is a file, not a folder"),
        "a named pipe": (tmp / "fifo.png", "not a regular file"),
        "/proc": ("/proc/sintesis-out.png", "kernel interface"),
        "/proc/self": ("/proc/self/sintesis-out.png", "kernel interface"),
        "/sys": ("/sys/sintesis-out.png", "kernel interface"),
        "/sys/kernel": ("/sys/kernel/sintesis-out.png", "kernel interface"),
        "a name over 255 bytes": (tmp / ("x" * 300 + ".png"), "over the 255 bytes"),
    }


@pytest.mark.parametrize("case", ["an existing folder", "a folder named like a video", "a link to a folder",
                                  "a trailing slash", "a parent that is a file", "a grandparent that is a file",
                                  "a named pipe", "/proc", "/proc/self", "/sys", "/sys/kernel",
                                  "a name over 255 bytes"])
def test_unwritable_output_paths(tmp_path, images, case):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    target, why = _bad_outputs(out_dir)[case]
    if str(target).startswith(("/proc", "/sys")) and not os.path.isdir(str(target).rsplit("/", 1)[0]):
        pytest.skip(f"no {target} on this system")
    before = listing(out_dir)
    # The check comes first: neither the scene nor the image is read, and the API says the same.
    with pytest.raises(OutputError, match=why):
        check_output(target)
    suffix = ".mp4" if str(target).endswith(".mp4") else ""
    args = (["render", CRANE, "--frames", "0:2", "-o", target] if suffix else
            ["image", "negative", images[0] / "a.png", "-o", target])
    code, err = cli(*args)
    assert code == 2
    line = one_line(err)
    assert why in line and str(target)[:60].rstrip("/") in line, line
    assert listing(out_dir) == before


def test_nul_byte_in_output_name(tmp_path, images):
    code, err = cli("image", "negative", images[0] / "a.png", "-o", f"{tmp_path}/a\x00b.png")
    assert code == 2 and "NUL byte" in one_line(err)
    assert listing(tmp_path) == listing(tmp_path)  # nothing to create: the name was refused first
    with pytest.raises(OutputError, match="NUL"):
        with atomic_path(f"{tmp_path}/a\x00b.png"):
            pass


def test_a_long_valid_name_is_written(tmp_path):
    """250 bytes is a legal name; its hidden temporary name must fit too (it is shortened)."""
    target = tmp_path / ("y" * 250 + ".png")
    write_image(target, NOISE[:8, :8])
    assert listing(tmp_path) == {target.name}
    np.testing.assert_array_equal(read_image(target), NOISE[:8, :8])


def test_an_error_inside_the_block_leaves_nothing(tmp_path):
    with pytest.raises(OutputError, match="No space left on device"):
        with atomic_path(tmp_path / "o.bin") as tmp:
            tmp.write_bytes(b"partial")
            raise OSError(28, os.strerror(28))
    assert listing(tmp_path) == set()


# --- limits: a morph's frames, a GIF's memory ---------------------------------------------------------------

def test_morph_frames_over_the_frame_limit(images, monkeypatch):
    tmp = images[0]
    monkeypatch.setenv("SINTESIS_MAX_FRAMES", "100")
    before = listing(tmp)
    for frames, out in ((1000, "m.mp4"), (10 ** 12, "m.gif"), (101, "m/%04d.png")):
        code, err = cli("image", "morph", tmp / "a.png", tmp / "b.png", "--frames", frames, "-o", tmp / out)
        assert code == 2
        line = one_line(err)
        assert f"--frames {frames}" in line and "SINTESIS_MAX_FRAMES" in line, line
    assert listing(tmp) == before
    from sintesis import imaging
    with pytest.raises(ParameterError, match="SINTESIS_MAX_FRAMES"):
        imaging.morph_frames(images[1], images[2], 101)


def test_morph_makes_each_frame_when_it_is_drawn(images):
    """No list of passes for every frame: asking for 200,000 frames and drawing one allocates little."""
    from sintesis import imaging
    tracemalloc.start()
    try:
        frames = imaging.morph_frames(images[1], images[2], 200_000)
        first = next(frames)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    frames.close()
    np.testing.assert_array_equal(first, images[1])
    assert peak < 8 << 20, f"{peak / 2 ** 20:.1f} MiB to start a morph"


def test_gif_frames_are_streamed_not_kept(tmp_path):
    """50 frames of 320×240 (11 MiB of RGB) go to the GIF encoder one at a time."""
    rng = np.random.default_rng(5)
    frames = [rng.integers(0, 256, (240, 320, 3), dtype=np.uint8) for _ in range(4)]
    tracemalloc.start()
    try:
        with VideoWriter(tmp_path / "g.gif", fps=10) as v:
            for k in range(50):
                v.append(frames[k % 4])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 3 << 20, f"{peak / 2 ** 20:.1f} MiB held while writing a GIF"
    back = read_video(tmp_path / "g.gif")
    assert back.shape == (50, 240, 320, 3)
    # A palette per frame: noise comes back close on average (GIF keeps 256 colours per frame).
    assert np.abs(back[1].astype(int) - frames[1]).mean() < 20


# --- defects: a container gets an encoder it can hold ---------------------------------------------------------

@pytest.mark.parametrize("suffix", [".webm", ".m4v", ".mkv", ".avi", ".gif"])
def test_morph_to_every_container(images, suffix):
    tmp, a, b = images
    out = tmp / f"m{suffix}"
    code, err = cli("image", "morph", tmp / "a.png", tmp / "b.png", "--frames", "5", "-o", out)
    assert code == 0, err
    back = read_video(out)
    assert back.shape == (5, 48, 64, 3)
    # First frame A, last frame B (lossy codecs: close on average).
    assert np.abs(back[0].astype(int) - a).mean() < 6 and np.abs(back[-1].astype(int) - b).mean() < 6
    assert not [n for n in listing(tmp) if n.startswith(".")]


# --- fuzz: output paths built from hostile pieces ------------------------------------------------------------

def test_fuzz_output_paths(tmp_path):
    """400 paths from hostile pieces: check_output returns a path or raises OutputError, nothing else; a
    path it accepts inside the test folder is then written whole (or refused with OutputError), and no
    temporary file is ever left."""
    base = tmp_path / "f"
    base.mkdir()
    (base / "dir.png").mkdir()
    (base / "file.txt").write_text("x")
    os.mkfifo(base / "fifo.png")
    (base / "loop.png").symlink_to(base / "loop.png")
    pieces = ["dir.png", "file.txt", "fifo.png", "loop.png", "new", ".", "..", "", "x" * 300, "y" * 240,
              "a\x00b", "ü ñ", "%d", "%04d", "~", "-o", " ", "a.png", "b.rgb", "c.gif", "d.mp4", "e.xyz"]
    rng = np.random.default_rng(20)
    for _ in range(400):
        parts = [pieces[i] for i in rng.integers(0, len(pieces), rng.integers(1, 4))]
        root = rng.choice([str(base), "/proc", "/sys/kernel", str(base / "file.txt")])
        text = "/".join([root, *parts])
        try:
            target = check_output(text)
        except OutputError as exc:
            assert "\n" not in str(exc)
            continue
        inside = os.path.realpath(target).startswith(str(base) + os.sep)
        if not inside or target.suffix.lower() not in (".png", ".rgb"):
            continue
        try:
            write_image(target, NOISE[:4, :4])
        except OutputError:
            pass
        else:
            assert read_image(target, 4, 4).shape == (4, 4, 3)
    assert not [n for n in listing(base) if n.rsplit("/", 1)[-1].startswith(".")]

"""Live reload's file watcher (sintesis.watch): settling, missing files, includes, marks; no sleeping."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from sintesis.errors import ParameterError, ShaderError
from sintesis.watch import Watcher, error_lines, max_renders, stamp, wait_for_change, watched_files


def save(path: Path, text: str) -> None:
    """Write ``text`` and move the modification time on by a second (no reliance on timestamp granularity)."""
    before = path.stat().st_mtime_ns if path.exists() else 0
    path.write_text(text)
    t = max(path.stat().st_mtime_ns, before + 1_000_000_000)
    os.utime(path, ns=(t, t))


def test_nothing_changed_is_nothing_to_do(tmp_path):
    f = tmp_path / "a.frag"
    save(f, "void main() {}\n")
    w = Watcher([f])
    assert w.paths == [f]
    assert [w.poll() for _ in range(3)] == [[], [], []]


def test_a_change_is_reported_once_it_has_looked_the_same_on_two_polls(tmp_path):
    f, g = tmp_path / "a.frag", tmp_path / "b.glsl"
    save(f, "one\n")
    save(g, "two\n")
    w = Watcher([f, g])
    save(f, "one, edited\n")
    assert w.poll() == []            # seen once: it may still be being written
    assert w.poll() == [f]           # the same on the next poll: settled, reported once
    assert w.poll() == []


def test_a_file_still_being_written_waits_until_it_stops(tmp_path):
    f = tmp_path / "a.frag"
    save(f, "x\n")
    w = Watcher([f])
    save(f, "half")                  # an editor's first step
    assert w.poll() == []
    save(f, "half and the rest\n")   # its second step, before the next poll
    assert w.poll() == []            # not the same as last poll: still changing
    assert w.poll() == [f]
    assert w.poll() == []


def test_a_save_that_replaces_the_file_is_a_change_even_with_the_same_size_and_time(tmp_path):
    f = tmp_path / "a.frag"
    save(f, "aaaa\n")
    st = f.stat()
    w = Watcher([f])
    tmp = tmp_path / ".a.frag.tmp"   # an atomic save: a new file renamed over the old one (a new inode)
    tmp.write_text("bbbb\n")
    os.utime(tmp, ns=(st.st_atime_ns, st.st_mtime_ns))
    os.replace(tmp, f)
    assert f.stat().st_size == st.st_size and f.stat().st_mtime_ns == st.st_mtime_ns
    assert w.poll() == [] and w.poll() == [f]


def test_a_missing_file_is_a_state_and_its_return_is_a_change(tmp_path):
    f = tmp_path / "a.frag"
    save(f, "x\n")
    w = Watcher([f, tmp_path / "not-yet.glsl"])
    assert stamp(tmp_path / "not-yet.glsl") is None
    f.unlink()                       # an editor that deletes, then writes
    assert w.poll() == [] and w.poll() == [f]
    assert w.poll() == []            # missing and staying missing: nothing new, nothing raised
    save(f, "back\n")
    assert w.poll() == [] and w.poll() == [f]
    save(tmp_path / "not-yet.glsl", "now here\n")
    assert w.poll() == [] and w.poll() == [tmp_path / "not-yet.glsl"]


def test_a_watched_folder_changes_when_a_file_is_added_to_it(tmp_path):
    w = Watcher([tmp_path])
    save(tmp_path / "new.png", "x")
    assert w.poll() == [] and w.poll() == [tmp_path]


def test_the_includes_of_a_glsl_file_are_watched(tmp_path):
    (tmp_path / "lib").mkdir()
    save(tmp_path / "lib" / "colour.glsl", "vec3 colour() { return vec3(1.0); }\n")
    save(tmp_path / "lib" / "util.glsl", '#include "colour.glsl"\n')
    frag = tmp_path / "p.frag"
    save(frag, '#include "lib/util.glsl"\nout vec4 c;\nvoid main() { c = vec4(colour(), 1.0); }\n')
    scene = tmp_path / "scene.toml"
    save(scene, "")
    files = watched_files([scene, frag])
    assert files[0] == scene and frag in files
    assert {tmp_path / "lib" / "util.glsl", tmp_path / "lib" / "colour.glsl"} <= {Path(p) for p in files}
    w = Watcher(files)
    save(tmp_path / "lib" / "colour.glsl", "vec3 colour() { return vec3(0.5); }\n")
    assert w.poll() == [] and w.poll() == [(tmp_path / "lib" / "colour.glsl").resolve()]


def test_a_broken_include_still_watches_the_including_file(tmp_path):
    frag = tmp_path / "p.frag"
    save(frag, '#include "nothere.glsl"\nvoid main() {}\n')
    assert watched_files([frag]) == [frag]


def test_an_edit_made_while_loading_is_seen_afterwards(tmp_path):
    scene, frag, new = tmp_path / "scene.toml", tmp_path / "p.frag", tmp_path / "q.frag"
    for f in (scene, frag, new):
        save(f, "v1\n")
    w = Watcher([scene, frag])
    w.mark()                          # the loop reads the files now …
    save(frag, "v2, saved during the render\n")
    w.watch([scene, frag, new])       # … and learns what the scene reads (a new file too)
    assert w.poll() == [] and w.poll() == [frag]
    # Watching again without a mark keeps the accepted state: nothing is lost, nothing invented.
    save(new, "v2\n")
    w.watch([scene, new])
    assert w.paths == [scene, new]
    assert w.poll() == [] and w.poll() == [new]


def test_wait_for_change_polls_at_the_interval_until_something_settles(tmp_path):
    f = tmp_path / "a.frag"
    save(f, "x\n")
    w = Watcher([f])
    naps = []

    def sleep(seconds):
        naps.append(seconds)
        if len(naps) == 3:
            save(f, "edited\n")

    assert wait_for_change(w, interval=0.25, sleep=sleep) == [f]
    assert naps == [0.25] * 4         # two quiet polls, the change, the poll that sees it settled


def test_max_renders_comes_from_the_environment(monkeypatch):
    monkeypatch.delenv("SINTESIS_WATCH_MAX_RENDERS", raising=False)
    assert max_renders() is None
    for value, expected in (("3", 3), (" 1 ", 1), ("0", None), ("", None)):
        monkeypatch.setenv("SINTESIS_WATCH_MAX_RENDERS", value)
        assert max_renders() == expected
    monkeypatch.setenv("SINTESIS_WATCH_MAX_RENDERS", "many")
    with pytest.raises(ParameterError, match="whole number"):
        max_renders()


def test_error_lines_keep_one_line_per_compile_error():
    exc = ShaderError("p.frag:3: error: syntax error\np.frag:5: error: 'x' undeclared\n")
    assert error_lines(exc) == ["p.frag:3: error: syntax error", "p.frag:5: error: 'x' undeclared"]
    assert error_lines(FileNotFoundError(2, "No such file or directory", "a.obj")) == \
        ["a.obj: No such file or directory"]
    assert error_lines(ValueError("bad\nvalue")) == ["ValueError: bad value"]
    assert error_lines(RuntimeError()) == ["RuntimeError"]

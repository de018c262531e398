"""Deep nesting is refused from a scan of the text, before a TOML parser recurses into it (issue 20)."""

from __future__ import annotations

import pytest

from sintesis.errors import SceneError
from sintesis.limits import limit
from sintesis.scene.nesting import check_nesting, document_depth, nesting_depth

from ._inputs import SCENE, refused, scene

N = 50_000
CASES = {
    "arrays": f"transform = [{{ translate = {'[' * N}{']' * N} }}]\n",
    "inline tables": "color = " + "{a = " * N + "1" + "}" * N + "\n",
    "params": "[params]\nx = " + "{ v = " * N + "1" + "}" * N + "\n",
    "dotted keys": "[params]\n" + ".".join(["k"] * N) + " = 1\n",
    "table header": "[" + ".".join(["t"] * N) + "]\n",
}


@pytest.fixture
def out(tmp_path):
    (tmp_path / "out").mkdir()
    return tmp_path / "out"


@pytest.mark.parametrize("case", CASES)
def test_deep_scene_file_is_refused_before_parsing(case, tmp_path, out, run_cli, monkeypatch):
    import tomllib

    def never(*a, **k):  # the parser must not even be called
        raise AssertionError("the TOML parser was reached")
    monkeypatch.setattr(tomllib, "loads", never)
    path = scene(tmp_path, CASES[case])
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "SINTESIS_MAX_NESTING"))
    assert f"nested more than {limit('NESTING')} levels deep" in line, line


@pytest.mark.parametrize("value", ["[" * 3000 + "]" * 3000, "{a=" * 3000 + "1" + "}" * 3000])
def test_deep_set_value_is_refused(value, tmp_path, out, run_cli):
    path = scene(tmp_path)
    line = refused(run_cli, out, path, "--set", f"camera.eye={value}", "-o", out / "x.png",
                   names=("--set", "SINTESIS_MAX_NESTING"))
    assert f"--set value {value[:20]!r}…: nested more than {limit('NESTING')} levels deep" in line, line


def test_depth_scan_matches_the_parsed_depth():
    """The scan agrees with the depth of what the parser builds, on ordinary and tricky texts."""
    import tomllib
    texts = [SCENE, 'a = [1, [2, [3]]]', 'a = { b = { c = [1] } }', 's = "[[[[ not nesting ]]]]"',
             "s = '''{{{{\n]]]]'''", 'x = 1.5 # [[[[ a comment', '[[objects]]\nmesh = "cube"\n',
             'a.b.c = 1', 'e = "\\"[[["']
    for text in texts:
        assert nesting_depth(text) >= document_depth(tomllib.loads(text)), text
        assert nesting_depth(text) <= document_depth(tomllib.loads(text)) + 1, text


def test_nesting_at_the_limit_still_loads(tmp_path):
    """A value nested exactly to the limit is read; one more level is refused."""
    from sintesis.scene import load_scene
    n = limit("NESTING") - 2  # [params] and x are two levels
    ok = scene(tmp_path, "[params]\nx = " + "{ v = " * n + "1" + "}" * n + "\n")
    load_scene(ok)
    with pytest.raises(SceneError, match="SINTESIS_MAX_NESTING"):
        check_nesting("x = " + "[" * (limit("NESTING") + 1) + "]" * (limit("NESTING") + 1), "t")


def test_dotted_keys_inside_inline_tables_are_measured_after_parsing(tmp_path, out, run_cli):
    """150 inline tables, each opened by a 40-part dotted key: 6,000 levels that no bracket shows.
    The scan sees long dotted keys and the parsed document's depth is measured (without recursion)."""
    key = ".".join(["a"] * 40)
    path = scene(tmp_path, "[params]\nx = " + ("{ " + key + " = ") * 150 + "1" + "}" * 150 + "\n")
    line = refused(run_cli, out, path, "-o", out / "x.png", names=("scene.toml", "SINTESIS_MAX_NESTING"))
    assert f"nested more than {limit('NESTING')} levels deep" in line, line


def test_scan_edge_cases():
    """A long ordinary scene, brackets in strings and comments, stray closers."""
    text = SCENE + '[[objects]]\nmesh = "cube"\ncolor = [0.5, 0.5, 0.5]\n' * 20_000
    assert nesting_depth(text) == 2
    assert nesting_depth('x = "' + "[" * 10_000 + '"') == 0  # brackets in strings do not count
    assert nesting_depth("# " + "{" * 10_000) == 0  # nor in comments
    assert nesting_depth("x = [" + "]" * 500 + "[" * 300) == 300  # stray closers clamp at zero

"""Warp and morph meshes, displacement files and chain steps of chapter 9, without GL."""

import numpy as np
import pytest

from sintesis.errors import ParameterError
from sintesis.imaging import make_pass, parse_step
from sintesis.passes.image.color import Brightness, Grayscale
from sintesis.passes.image.convolution import Convolution
from sintesis.passes.image.geometric import (Flip, Morph, Scale, Swirl, check_displacement, displacement_from_pairs,
                                             grid_indices, grid_vertices, load_displacement, load_pairs, parse_grid,
                                             ripple, scaled_size)


def test_grid_covers_the_image_with_consistent_triangles():
    v = grid_vertices((4, 3), (40, 30))
    assert v.shape == (4, 5, 2)
    np.testing.assert_array_equal(v[0, 0], [0, 0])
    np.testing.assert_array_equal(v[-1, -1], [40, 30])
    idx = grid_indices((4, 3)).reshape(-1, 3)
    assert len(idx) == 2 * 4 * 3
    p = v.reshape(-1, 2)[idx]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    cross = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    assert np.all(cross > 0)  # same winding everywhere
    np.testing.assert_allclose(0.5 * cross.sum(), 40 * 30)  # the triangles tile the frame


def test_ripple_keeps_the_border():
    d = ripple((8, 8), (64, 48))
    assert d.shape == (9, 9, 2)
    np.testing.assert_allclose(d[0], 0, atol=1e-9)
    np.testing.assert_allclose(d[:, 0], 0, atol=1e-9)
    assert np.abs(d).max() > 0.5


def test_ripple_moves_an_inner_vertex_of_every_grid():
    """Issue 17: without a phase the two waves are zero at every vertex of a 4x4 (or 2x2, 1xN) grid."""
    for cols in range(2, 33):
        for rows in (2, 3, 4, cols):
            d = ripple((cols, rows), (64, 64))
            assert np.abs(d).max() > 0.5 * 0.03 * 64, (cols, rows)  # half the amplitude or more somewhere
    for grid in ((1, 4), (6, 1), (1, 1)):
        with pytest.raises(ParameterError, match="no inner vertex to move"):
            ripple(grid, (64, 64))
        with pytest.raises(ParameterError, match="at least 2x2"):
            make_pass(("warp", "ripple", f"{grid[0]}x{grid[1]}"))


def test_parse_grid_and_scaled_size():
    assert parse_grid("16x8") == (16, 8)
    assert parse_grid((3, 4)) == (3, 4)
    for bad in ("16", "0x4", "axb", "5000x2"):
        with pytest.raises(ParameterError):
            parse_grid(bad)
    assert scaled_size((37, 23), 0.5) == (19, 12)  # halves round up
    assert scaled_size((3, 3), 0.01) == (1, 1)


def test_displacement_files(tmp_path):
    d = np.random.default_rng(0).normal(size=(4, 6, 2))
    np.save(tmp_path / "d.npy", d)
    got, grid = load_displacement(tmp_path / "d.npy")
    assert grid == (5, 3)
    np.testing.assert_allclose(got, d)
    np.savetxt(tmp_path / "d.txt", d.reshape(-1, 2), header="dx dy")
    got, grid = load_displacement(tmp_path / "d.txt", (5, 3))
    np.testing.assert_allclose(got, d)
    with pytest.raises(ParameterError, match="need the grid size"):
        load_displacement(tmp_path / "d.txt")
    with pytest.raises(ParameterError, match="24 offsets, but a 2x2 grid has 9"):
        load_displacement(tmp_path / "d.txt", (2, 2))
    (tmp_path / "bad.txt").write_text("1 2\nthree 4\n")
    with pytest.raises(ParameterError, match="bad.txt"):
        load_displacement(tmp_path / "bad.txt", (1, 1))
    with pytest.raises(ParameterError, match="no such"):
        load_displacement(tmp_path / "none.npy")
    with pytest.raises(ParameterError, match="for a 5x3 grid"):
        check_displacement(d, (4, 4))


def test_pairs_move_the_mesh_towards_b(tmp_path):
    (tmp_path / "p.txt").write_text("# xa ya xb yb\n32 32 40 28\n")
    pairs = load_pairs(tmp_path / "p.txt")
    assert pairs.shape == (1, 4)
    d = displacement_from_pairs(pairs, (8, 8), (64, 64))
    np.testing.assert_allclose(d[4, 4], [8, -4], atol=0.5)  # the vertex on the pair moves with it
    np.testing.assert_array_equal(d[:, 0, 0], 0)            # the border stays on the frame
    np.testing.assert_array_equal(d[0, :, 1], 0)


def test_chain_steps_from_text_and_tuples():
    p = parse_step("brightness:1.6")
    assert isinstance(p, Brightness) and p.factor == 1.6
    p = parse_step("convolve:edges:mirror")
    assert isinstance(p, Convolution) and p.wrap == "mirror" and p.kernel.shape == (3, 3)
    p = parse_step("convolve:0,-1,0;-1,5,-1;0,-1,0:wrap=repeat")
    assert p.wrap == "repeat" and p.kernel[1, 1] == 5
    p = parse_step("swirl:2:radius=0.3")
    assert isinstance(p, Swirl) and (p.angle, p.radius) == (2.0, 0.3)
    assert isinstance(parse_step("greyscale:rec709"), Grayscale)
    f = parse_step("flip:vertical")
    assert isinstance(f, Flip) and f.vertical and not f.horizontal
    assert isinstance(make_pass(("scale", 0.5)), Scale)
    c = make_pass(("convolve", np.ones((2, 2)), {"normalize": True}))
    np.testing.assert_allclose(c.kernel, 0.25)
    d = make_pass({"effect": "convolve", "kernel": "edges", "wrap": "mirror"})
    assert isinstance(d, Convolution) and d.wrap == "mirror"
    with pytest.raises(ParameterError, match="needs effect"):
        make_pass({"kernel": "edges"})
    with pytest.raises(ParameterError):
        make_pass({"effect": "brightness", "strength": 2})
    for bad in ("bogus", "brightness:x", "brightness:1:2", "negative:1", "swirl:radius=1:2", "convolve:1,2;3"):
        with pytest.raises(ParameterError):
            parse_step(bad)
    with pytest.raises(ParameterError):
        make_pass(42)


def test_effect_parameters_are_checked():
    for bad in (lambda: Brightness(0), lambda: Brightness("x"), lambda: Scale(-1), lambda: Scale(0),
                lambda: Swirl(radius=0), lambda: Morph(t=1.5), lambda: Flip(), lambda: Grayscale("sepia"),
                lambda: Convolution("sharpen", separable=True), lambda: Convolution("blur", wrap="border")):
        with pytest.raises(ParameterError):
            bad()

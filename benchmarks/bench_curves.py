"""Curves and surfaces (chapter 11): sintesis against scipy and geomdl on the same machine, in one run.

Contenders, each run at least twice, best time kept:

- 10⁶ points of a cubic Bézier curve, of a degree-7 Bézier curve and of a
  uniform cubic B-spline (20 control points, 17 segments): sintesis (the
  book's U·M·G, vectorised; de Casteljau for degree 7),
  scipy.interpolate.BSpline (compiled de Boor), geomdl (pure Python).
- The Utah teapot at 64×64 quads per patch (32 patches, 65×65 samples each):
  the raw patch evaluation (points and both partial derivatives) against
  geomdl's Bézier-as-B-spline surfaces (points only), and sintesis's whole
  ``teapot(64)`` (points, normals, welding, texture coordinates, mesh).

geomdl is pure Python and about four orders of magnitude slower, so it
evaluates fewer points (10⁴ curve points, 17×17 samples per patch) and its
time is scaled per point to the full count; the table says so. Run:
``.venv/bin/python benchmarks/bench_curves.py``.
"""

from __future__ import annotations


import numpy as np

from _timing import best_of  # benchmarks/ is on sys.path when a script here runs

N_CURVE = 1_000_000
N_GEOMDL = 10_000
TEAPOT_DIV = 64
GEOMDL_SURF_SAMPLES = 17


def _geomdl_curve(points, knots, degree=3):
    from geomdl import BSpline
    c = BSpline.Curve()
    c.degree = degree
    c.ctrlpts = points.tolist()
    c.knotvector = list(knots)
    return c


def bench_bezier() -> list[tuple[str, str, float, str]]:
    from scipy.interpolate import BSpline as SciBSpline
    from sintesis.curves import bezier
    p = np.random.default_rng(0).normal(size=(4, 3))
    u = np.linspace(0.0, 1.0, N_CURVE)
    knots = np.array([0.0] * 4 + [1.0] * 4)
    sci = SciBSpline(knots, p, 3)
    g = _geomdl_curve(p, knots)
    ug = np.linspace(0.0, 1.0, N_GEOMDL).tolist()
    # The three agree (same curve) before they are timed.
    assert np.allclose(bezier(p, u[:1000]), sci(u[:1000]), atol=1e-12)
    assert np.allclose(np.array(g.evaluate_list(ug[:50])), bezier(p, ug[:50]), atol=1e-12)
    rows = [
        ("cubic Bézier, 10⁶ points", "sintesis", best_of(lambda: bezier(p, u)), "measured"),
        ("cubic Bézier, 10⁶ points", "scipy BSpline", best_of(lambda: sci(u)), "measured"),
        ("cubic Bézier, 10⁶ points", "geomdl", best_of(lambda: g.evaluate_list(ug), 2) * N_CURVE / N_GEOMDL,
         f"{N_GEOMDL} points, ×{N_CURVE // N_GEOMDL}"),
    ]
    p7 = np.random.default_rng(2).normal(size=(8, 3))
    g7 = _geomdl_curve(p7, [0.0] * 8 + [1.0] * 8, degree=7)
    sci7 = SciBSpline(np.array([0.0] * 8 + [1.0] * 8), p7, 7)
    assert np.allclose(bezier(p7, u[:1000]), sci7(u[:1000]), atol=1e-10)
    rows += [
        ("Bézier degree 7 (de Casteljau), 10⁶ points", "sintesis", best_of(lambda: bezier(p7, u)), "measured"),
        ("Bézier degree 7 (de Casteljau), 10⁶ points", "scipy BSpline", best_of(lambda: sci7(u)), "measured"),
        ("Bézier degree 7 (de Casteljau), 10⁶ points", "geomdl",
         best_of(lambda: g7.evaluate_list(ug), 2) * N_CURVE / N_GEOMDL, f"{N_GEOMDL} points, ×{N_CURVE // N_GEOMDL}"),
    ]
    return rows


def bench_bspline() -> list[tuple[str, str, float, str]]:
    from scipy.interpolate import BSpline as SciBSpline
    from sintesis.curves import bspline
    m = 19
    p = np.random.default_rng(1).normal(size=(m + 1, 3))
    segs = m - 2
    u = np.linspace(0.0, segs, N_CURVE)
    knots = np.arange(m + 5, dtype=np.float64) - 3.0  # uniform: [t3, t(m+1)] = [0, m − 2]
    sci = SciBSpline(knots, p, 3)
    g = _geomdl_curve(p, knots)  # geomdl rescales the knots to [0, 1]: u ↦ (u + 3)/(m + 4)
    ug = ((np.linspace(0.0, segs, N_GEOMDL) + 3.0) / (m + 4)).tolist()
    assert np.allclose(bspline(p, u[:1000]), sci(u[:1000]), atol=1e-12)
    assert np.allclose(np.array(g.evaluate_list(ug[:50])), bspline(p, np.linspace(0, segs, N_GEOMDL)[:50]),
                       atol=1e-12)
    return [
        ("cubic B-spline (17 segments), 10⁶ points", "sintesis", best_of(lambda: bspline(p, u)), "measured"),
        ("cubic B-spline (17 segments), 10⁶ points", "scipy BSpline", best_of(lambda: sci(u)), "measured"),
        ("cubic B-spline (17 segments), 10⁶ points", "geomdl",
         best_of(lambda: g.evaluate_list(ug), 2) * N_CURVE / N_GEOMDL, f"{N_GEOMDL} points, ×{N_CURVE // N_GEOMDL}"),
    ]


def bench_teapot() -> list[tuple[str, str, float, str]]:
    from geomdl import BSpline
    from sintesis.curves.surfaces import BezierPatch
    from sintesis.curves.teapot import teapot, teapot_patches
    patches = teapot_patches()
    n = TEAPOT_DIV + 1
    uu = np.linspace(0.0, 1.0, n)

    def raw():
        for g in patches:
            bp = BezierPatch(g)
            bp.point(uu, uu)
            bp.derivative(uu, uu, 1, 0)
            bp.derivative(uu, uu, 0, 1)

    surfs = []
    for g in patches:
        s = BSpline.Surface()
        s.degree_u = s.degree_v = 3
        s.ctrlpts2d = g.tolist()
        s.knotvector_u = s.knotvector_v = [0.0] * 4 + [1.0] * 4
        s.sample_size = GEOMDL_SURF_SAMPLES
        surfs.append(s)
    ref = np.array(surfs[5].evalpts).reshape(GEOMDL_SURF_SAMPLES, GEOMDL_SURF_SAMPLES, 3)
    ug = np.linspace(0, 1, GEOMDL_SURF_SAMPLES)
    assert np.allclose(ref, BezierPatch(patches[5]).point(ug, ug), atol=1e-12)

    def geomdl_all():
        for s in surfs:
            s.evaluate()

    scale = n * n / GEOMDL_SURF_SAMPLES ** 2
    task = "teapot patches, 32 × 65² samples"
    return [
        (task, "sintesis Q, ∂Q/∂u, ∂Q/∂v", best_of(raw), "measured"),
        (task, "geomdl Q only", best_of(geomdl_all, 2) * scale, f"{GEOMDL_SURF_SAMPLES}² samples/patch, ×{scale:.1f}"),
        ("teapot mesh, teapot(64)", "sintesis", best_of(lambda: teapot(TEAPOT_DIV)),
         "points, normals, weld, texcoords, Mesh"),
    ]


def main() -> None:
    rows = bench_bezier() + bench_bspline() + bench_teapot()
    print(f"{'task':58s} {'contender':28s} {'time':>10s} {'× sintesis':>11s}  note")
    base = {}
    for task, who, t, note in rows:
        base.setdefault(task, t)  # the first contender of each task is sintesis
        print(f"{task:58s} {who:28s} {t * 1e3:8.1f}ms {t / base[task]:10.1f}×  {note}")


if __name__ == "__main__":
    main()

"""3D noise textures (section 8.3, Listing 8.4): how close a 256³ volume gets to the cost floors.

Contenders, each run at least twice, best time kept, all producing 256³ float32:

- floor 1: numpy just drawing 256³ uniform random numbers (``Generator.random``);
- floor 2: a trilinear interpolation of a 9³ lattice up to 256³, what any lattice noise
  must at least do once per octave: ``scipy.ndimage.zoom`` (order 1), and the same
  as three dense matrix products in numpy (the separable form used here);
- ``noise_texture3d`` (separable grid evaluation: three matrix products per octave)
  for 1 octave and for 4 octaves of fBm and of turbulence;
- the same noise evaluated point by point (``perlin`` on 256³ arbitrary points,
  eight gathers per point), measured on 64³ points and scaled to 256³;
- a cache hit: the volume read back from ``$SINTESIS_CACHE``.

Ratios are against the two floors. The ``noise`` package (C, Perlin's classic
noise, not a project dependency) is timed as a peer only when installed.
Run: ``.venv/bin/python benchmarks/bench_noise.py``.
"""

from __future__ import annotations

import os
import tempfile

import numpy as np

from _timing import best_of as _best_of  # benchmarks/ is on sys.path when a script here runs

SIZE = 256
POINTWISE = 64


def best_of(fn, repeat: int = 3) -> float:
    return _best_of(fn, repeat)  # three runs: a 256³ volume takes a while


def contenders() -> list[tuple[str, float, str]]:
    from scipy import ndimage
    from sintesis.textures import noise_texture3d, perlin
    from sintesis.textures.noise import texel_centres

    rows = []
    rng = np.random.default_rng(0)
    rows.append(("floor: numpy random 256³", best_of(lambda: rng.random((SIZE,) * 3, dtype=np.float32)), ""))
    lattice = rng.random((9, 9, 9)).astype(np.float32)
    zoom = SIZE / 9
    assert ndimage.zoom(lattice, zoom, order=1).shape == (SIZE,) * 3
    rows.append(("floor: trilinear 9³ → 256³ (scipy zoom)", best_of(lambda: ndimage.zoom(lattice, zoom, order=1)), ""))
    # The same interpolation as three dense matrix products (the separable form noise_texture3d uses).
    x = np.linspace(0, 8, SIZE)
    w = np.maximum(0.0, 1.0 - np.abs(x[:, None] - np.arange(9)[None, :])).astype(np.float32)   # (256, 9) hat weights

    def separable():
        t = np.tensordot(w, lattice, axes=(1, 0))              # (256, 9, 9)
        t = np.matmul(w, t)                                    # (256, 256, 9)
        return (t.reshape(-1, 9) @ w.T).reshape(SIZE, SIZE, SIZE)
    assert np.allclose(separable(), ndimage.zoom(lattice, zoom, order=1, grid_mode=False), atol=1e-4)
    rows.append(("floor: trilinear 9³ → 256³ (numpy, 3 matrix products)", best_of(separable), ""))

    # The grid evaluation equals the pointwise noise before anything is timed.
    small = noise_texture3d(32, seed=0, scale=8, octaves=1, cache=False)
    ref = 0.5 + 0.5 * perlin(texel_centres(32, 8, 3), seed=0, period=8)
    assert np.allclose(small, np.clip(ref, 0, 1), atol=1e-5)

    for label, kw in (("1 octave, scale 8", dict(scale=8, octaves=1)),
                      ("fBm 4 octaves, scale 4", dict(scale=4, octaves=4)),
                      ("turbulence 4 octaves, scale 4", dict(scale=4, octaves=4, kind="turbulence")),
                      ("fBm 6 octaves, scale 4", dict(scale=4, octaves=6))):
        rows.append((f"sintesis noise_texture3d 256³ {label}",
                     best_of(lambda kw=kw: noise_texture3d(SIZE, seed=0, cache=False, **kw)), ""))

    pts = texel_centres(POINTWISE, 8, 3)
    t = best_of(lambda: perlin(pts, seed=0, period=8), repeat=2) * (SIZE / POINTWISE) ** 3
    rows.append(("sintesis perlin() point by point, 1 octave", t, f"measured on {POINTWISE}³, ×{(SIZE // POINTWISE) ** 3}"))

    with tempfile.TemporaryDirectory() as tmp:
        old = os.environ.get("SINTESIS_CACHE")
        os.environ["SINTESIS_CACHE"] = tmp
        try:
            noise_texture3d(SIZE, seed=0, scale=4, octaves=4)
            rows.append(("sintesis noise_texture3d 256³ fBm 4, cache hit",
                         best_of(lambda: noise_texture3d(SIZE, seed=0, scale=4, octaves=4)), "read from disk"))
        finally:
            if old is None:
                os.environ.pop("SINTESIS_CACHE", None)
            else:
                os.environ["SINTESIS_CACHE"] = old

    try:
        import noise as peer  # optional peer: Perlin's classic noise in C, one call per point
    except ImportError:
        rows.append(("peer: 'noise' package (pnoise3)", float("nan"), "not installed"))
    else:
        n = 32
        c = (np.arange(n) + 0.5) / n * 8
        def run_peer():
            for z in c:
                for y in c:
                    for x in c:
                        peer.pnoise3(float(x), float(y), float(z), repeatx=8, repeaty=8, repeatz=8)
        rows.append(("peer: 'noise' package (pnoise3), 1 octave", best_of(run_peer, 2) * (SIZE / n) ** 3,
                     f"measured on {n}³, ×{(SIZE // n) ** 3}"))
    return rows


def main() -> None:
    rows = contenders()
    floor1, floor2 = rows[0][1], rows[2][1]
    print(f"{'contender':58s} {'time':>10s} {'÷ random':>9s} {'÷ trilinear':>12s}  note")
    print(f"{'':58s} {'':>10s} {'':>9s} {'(numpy)':>12s}")
    for name, t, note in rows:
        if np.isnan(t):
            print(f"{name:58s} {'—':>10s} {'':>9s} {'':>12s}  {note}")
            continue
        print(f"{name:58s} {t * 1000:8.1f} ms {t / floor1:9.2f} {t / floor2:12.2f}  {note}")


if __name__ == "__main__":
    main()

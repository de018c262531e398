"""What the chapter 7–8 techniques cost per frame, against the same scene without them.

Each contender renders an example scene (``examples/scenes/ch7_*.toml``,
``ch8_*.toml``) at 256 × 256 through one warm renderer: the technique on, and
the same scene with it off (mirror removed, shadows removed, sorted instead of
weighted transparency, …). Every contender runs at least twice; the best of
the runs is kept. Prints milliseconds per frame and the ratio to the scene
without the technique.

Run: ``.venv/bin/python benchmarks/bench_realism.py [--frames N]``.
"""

from __future__ import annotations

import argparse
import time

CASES = [
    # (label, scene, overrides with the technique on, for the baseline; "-key" drops a top-level section)
    ("mirror (stencil, eq 7.3)", "ch7_mirror.toml", (), ("-mirrors",)),
    ("planar shadows (eq 7.4)", "ch7_shadows.toml", (), ("-shadows",)),
    ("shadow map 1024², PCF 3×3", "ch7_shadow_map.toml", (), ("-shadows",)),
    ("shadow map 1024², no PCF", "ch7_shadow_map.toml", ("shadows.pcf=0",), ("-shadows",)),
    ("weighted OIT (vs sorted)", "ch7_oit.toml", (), ("render.transparency=\"sorted\"",)),
    ("skybox", "ch8_environment.toml", ("objects.0.environment=false",), ("-skybox", "objects.0.environment=false")),
    ("environment map on the teapot", "ch8_environment.toml", (), ("objects.0.environment=false",)),
    ("solid texture (wood)", "ch8_solid.toml", (), ("objects.0.solid_texture=false",)),
    ("bump (noise)", "ch8_bump.toml", ("objects.0.bump.kind=\"noise\"",), ("objects.0.bump=false",)),
    ("displacement 128² cells", "ch8_displacement.toml", (), ("objects.0.displacement=false",)),
]


def _time(scene, renderer, frames: int) -> float:
    renderer.render(scene)  # compile, upload
    best = float("inf")
    for _ in range(2):
        t = time.perf_counter()
        for _ in range(frames):
            renderer.draw(scene)
        renderer.ctx.finish()
        best = min(best, (time.perf_counter() - t) / frames)
    return best * 1000


def _scene(name: str, sets: tuple[str, ...]):
    from sintesis.gallery import scene_path
    from sintesis.scene import load_scene
    from sintesis.scene.loader import apply_overrides, build_scene, read_with_base
    path = scene_path(name)
    raw = apply_overrides(read_with_base(path), [s for s in sets if not s.startswith("-")], path)
    for s in sets:
        if s.startswith("-"):
            raw.pop(s[1:], None)
    for obj in raw.get("objects", []):  # "feature=false" drops an object feature
        for k in [k for k, v in obj.items() if v is False and k in ("solid_texture", "bump", "displacement")]:
            del obj[k]
    return build_scene(raw, path) if sets else load_scene(path)


def main(frames: int = 20) -> list[tuple[str, float, float]]:
    from sintesis.render import Renderer
    rows = []
    with Renderer(256, 256) as r:
        for label, name, on, off in CASES:
            t_on = _time(_scene(name, on), r, frames)
            t_off = _time(_scene(name, off), r, frames)
            rows.append((label, t_on, t_off))
    print(f"{'technique':32s} {'on ms':>8s} {'off ms':>8s} {'ratio':>6s}")
    for label, t_on, t_off in rows:
        print(f"{label:32s} {t_on:8.2f} {t_off:8.2f} {t_on / t_off:6.2f}")
    return rows


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=20)
    main(ap.parse_args().frames)

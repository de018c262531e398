"""Big meshes: ``sintesis mesh info`` and the first render of the Stanford bunny against trimesh loading it alone.

Every contender is a whole process (interpreter start, imports, reading the file), run in turn, best of
``--reps``: the peer is ``python -c "import trimesh; trimesh.load(FILE)"`` (trimesh's defaults), the floor
of what a user of trimesh waits for before seeing anything. sintesis runs ``sintesis mesh info FILE``
(counts, the edge and winding report, bounds) and ``sintesis render`` of a one-object scene of the file
(load, first frame, PNG written). trimesh runs with its defaults and with ``process=False`` (no vertex
merging); ratios are against the faster of the two; the goal is at most 1.5. Wall times are
noisy when other work shares the cores, so the CPU time (user + system) of each process is given too.

In-process rows split the load: sintesis's OBJ reader (``load_mesh``) against ``trimesh.load`` with the
same options as before (``process=False, maintain_order=True``), and the edge report and the named
topology report (``Mesh.edge_report``, ``topology.describe``).

Run: ``python benchmarks/bench_mesh.py [--file PATH] [--reps N]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
DEFAULT = ROOT.parent / "shared" / "data" / "bunny.obj"


def run(cmd: list[str], env: dict) -> tuple[float, float]:
    """(wall seconds, CPU seconds) of one process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {p.stderr.strip()[-400:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def best(cmd: list[str], env: dict, reps: int) -> tuple[float, float]:
    runs = [run(cmd, env) for _ in range(reps)]
    return min(r[0] for r in runs), min(r[1] for r in runs)


def scene_for(mesh: Path, folder: Path) -> Path:
    target = folder / mesh.name
    if not target.exists():
        shutil.copyfile(mesh, target)  # a copy: the scene's files stay inside its folder
    scene = folder / "mesh.toml"
    scene.write_text(f"""[render]
size = [400, 300]
[camera]
eye = [0.0, 0.1, 0.35]
target = [0.0, 0.1, 0.0]
fit = true
[[lights]]
type = "directional"
direction = [-0.4, -0.8, -0.5]
[[objects]]
mesh = "{mesh.name}"
material = "jade"
""")
    return scene


def in_process(path: Path, reps: int) -> list[tuple[str, float]]:
    import trimesh
    from sintesis.geometry.io import load_mesh
    from sintesis.geometry.topology import describe

    def t(f):
        out = []
        for _ in range(reps):
            t0 = time.process_time()
            f()
            out.append(time.process_time() - t0)
        return min(out)
    mesh = load_mesh(path)
    return [("trimesh.load(process=False, maintain_order=True)",
             t(lambda: trimesh.load(path, process=False, maintain_order=True))),
            ("sintesis load_mesh (OBJ reader)", t(lambda: load_mesh(path))),
            ("Mesh.edge_report", t(lambda: mesh.__class__(mesh.attributes, mesh.indices).edge_report())),
            ("topology.describe", t(lambda: describe(mesh)))]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--file", type=Path, default=DEFAULT, help="mesh file (default: the shared Stanford bunny)")
    ap.add_argument("--reps", type=int, default=5, help="runs of each process; the best is kept")
    args = ap.parse_args(argv)
    path = args.file.resolve()
    if not path.is_file():
        print(f"no mesh file {path}: nothing measured")
        return 0
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    py = sys.executable
    with tempfile.TemporaryDirectory() as tmp:
        scene = scene_for(path, Path(tmp))
        out = Path(tmp) / "first.png"
        peers = [("trimesh.load alone (defaults)", best([py, "-c", f"import trimesh; trimesh.load({str(path)!r})"],
                                                        env, args.reps)),
                 ("trimesh.load alone (process=False)",
                  best([py, "-c", f"import trimesh; trimesh.load({str(path)!r}, process=False, maintain_order=True)"],
                       env, args.reps))]
        peer = min((p for _, p in peers), key=lambda p: p[0])  # the faster peer is the reference
        rows = [("sintesis mesh info", best([py, "-m", "sintesis.cli", "mesh", "info", str(path)], env, args.reps)),
                ("sintesis render (first frame)", best([py, "-m", "sintesis.cli", "render", str(scene), "-o", str(out)],
                                                       env, args.reps))]
        floor = best([py, "-c", "pass"], env, args.reps)
    print(f"{path.name}: {path.stat().st_size / 1e6:.1f} MB; whole processes, best of {args.reps} "
          f"(python start-up alone {floor[0]:.2f} s wall)")
    print(f"{'contender':34} {'wall s':>8} {'cpu s':>8} {'wall ratio':>11} {'cpu ratio':>10}  goal")
    for name, (wall, cpu) in peers:
        print(f"{name:34} {wall:8.2f} {cpu:8.2f} {wall / peer[0]:11.2f} {cpu / peer[1]:10.2f}  (peer)")
    for name, (wall, cpu) in rows:
        ok = "met" if wall / peer[0] <= 1.5 else "NOT met"
        print(f"{name:34} {wall:8.2f} {cpu:8.2f} {wall / peer[0]:11.2f} {cpu / peer[1]:10.2f}  ≤ 1.5: {ok}")
    print()
    print(f"in one process (CPU time, best of {args.reps}):")
    sys.path.insert(0, str(ROOT / "src"))
    for name, secs in in_process(path, args.reps):
        print(f"  {name:50} {secs * 1000:8.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())

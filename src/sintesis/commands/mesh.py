"""``sintesis mesh info FILE``: counts, winding consistency, closedness, bounds."""

from __future__ import annotations

from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser("mesh", help="inspect mesh files")
    msub = p.add_subparsers(dest="mesh_command", metavar="ACTION", required=True)
    info = msub.add_parser("info", help="vertex/triangle counts, winding consistency, closed or not")
    info.add_argument("file", type=Path, help="mesh file (OBJ, STL, PLY, OFF, glTF, …) or a primitive name")
    info.add_argument("--strips", action="store_true", help="also stripify and report the number of strips")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..geometry import load_mesh, make_primitive, stripify
    from ..geometry.primitives import PRIMITIVES
    mesh = make_primitive(str(args.file)) if str(args.file) in PRIMITIVES else load_mesh(args.file)
    rep = mesh.edge_report()
    lo, hi = mesh.bounds()
    print(f"file            {args.file}")
    print(f"vertices        {mesh.vertex_count}")
    print(f"triangles       {mesh.triangle_count}")
    print(f"attributes      {', '.join(mesh.attributes)}")
    print(f"winding         {'consistent' if rep['consistent'] else 'INCONSISTENT'}"
          f" ({rep['inconsistent_edges']} edges traversed twice the same way)")
    print(f"closed          {'yes' if rep['closed'] else 'no'} ({rep['boundary_edges']} boundary edges, "
          f"{rep['nonmanifold_edges']} non-manifold)")
    print(f"bounds          [{lo[0]:.4g}, {lo[1]:.4g}, {lo[2]:.4g}] – [{hi[0]:.4g}, {hi[1]:.4g}, {hi[2]:.4g}]")
    if args.strips:
        _, count = stripify(mesh)
        print(f"strips          {count} (for {mesh.triangle_count} triangles)")
    return 0

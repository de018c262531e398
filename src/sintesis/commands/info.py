"""``sintesis info``: what GL this machine gives."""

from __future__ import annotations


def add_parser(sub) -> None:
    from ._args import examples
    p = sub.add_parser("info", help="print GL vendor, renderer, versions, backend and limits",
                       **examples("sintesis info", "sintesis info --samples 16   # how many MSAA samples this driver gives"))
    p.add_argument("--samples", type=int, default=4, help="multisample count to request as a probe (default 4)")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..gl.context import get_context, info
    from ..gl.target import RenderTarget
    ctx = get_context()
    facts = info(ctx)
    with RenderTarget(ctx, 4, 4, samples=args.samples) as t:
        facts["samples_obtained"] = f"{t.samples} (requested {args.samples})"
    width = max(len(k) for k in facts)
    for k, v in facts.items():
        print(f"{k:<{width}}  {v}")
    return 0

"""`rayscope bench`: every method's speed against the float64 reference, a table and a chart (core/lab);
`--scale`: read, build, kernel, whole render and memory at 1,000 to 100,000 spheres (core/lab/bench_scale.py)."""


def add_parser(sub):
    b = sub.add_parser("bench", help="time every method against the float64 reference; table and chart")
    b.add_argument("--out", default="bench-out", help="output folder (default bench-out)")
    b.add_argument("--quick", action="store_true", help="small images, one run each: checks the bench runs")
    b.add_argument("--scale", action="store_true",
                   help="instead: read, BVH build, kernel, whole render and peak memory at 1,000, 10,000 and "
                        "100,000 spheres, with POV-Ray's where it is installed (a few minutes; scale.md, scale.png)")
    b.set_defaults(run=run)
    return b


def run(args):
    if args.scale:
        from rayscope.core.lab.bench_scale import main as scale
        scale(args.out)
        return
    from rayscope.core.lab.bench import run as bench
    bench(args.out, quick=args.quick)

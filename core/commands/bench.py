"""`rayscope bench`: every method's speed against the float64 reference, a table and a chart (core/lab)."""


def add_parser(sub):
    b = sub.add_parser("bench", help="time every method against the float64 reference; table and chart")
    b.add_argument("--out", default="bench-out", help="output folder (default bench-out)")
    b.add_argument("--quick", action="store_true", help="small images, one run each: checks the bench runs")
    b.set_defaults(run=run)
    return b


def run(args):
    from rayscope.core.lab.bench import run as bench
    bench(args.out, quick=args.quick)

"""`rayscope accuracy OUTDIR`: the accuracy charts, where the textbook formulas fail (core/lab)."""


def add_parser(sub):
    a = sub.add_parser("accuracy", help="draw the accuracy charts (PNG) into OUTDIR")
    a.add_argument("outdir", metavar="OUTDIR", help="the folder the charts are written into (made where absent)")
    a.add_argument("--quick", action="store_true", help="coarse sweeps (seconds, not a minute)")
    a.set_defaults(run=run)
    return a


def run(args):
    from rayscope.core.lab.accuracy_charts import run as charts
    charts(args.outdir, quick=args.quick)

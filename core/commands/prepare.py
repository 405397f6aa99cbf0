"""`rayscope prepare`: compile every kernel now, with a progress line (once, before a class)."""


def add_parser(sub):
    c = sub.add_parser("prepare", help="compile every kernel now, with a progress line (once, before a class)")
    c.set_defaults(run=run)
    return c


def run(args):
    from rayscope.core.render import prepare
    prepare.run()

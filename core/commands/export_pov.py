"""`rayscope export-pov SCENE OUT.pov`: the same scene in POV-Ray's own language."""
from rayscope.core.commands.common import load


def add_parser(sub):
    e = sub.add_parser("export-pov", help="write the scene in POV-Ray's own language")
    e.add_argument("scene", nargs="?", metavar="SCENE", help="a scene file, or an example's name")
    e.add_argument("--default", action="store_true", help="use the built-in lecture scene")
    e.add_argument("output", metavar="OUT.pov", help="the POV-Ray file to write (whole or not at all)")
    e.set_defaults(run=run)
    return e


def run(args):
    from rayscope.core.commands.common import check_writable
    from rayscope.core.scene.povray import export
    check_writable(args.output, "the POV-Ray scene")
    export(load(args), args.output)

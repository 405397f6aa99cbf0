"""`rayscope export-pov SCENE OUT.pov`: the same scene in POV-Ray's own language."""
from rayscope.core.commands.common import load


def add_parser(sub):
    e = sub.add_parser("export-pov", help="write the scene in POV-Ray's own language")
    e.add_argument("scene", nargs="?")
    e.add_argument("--default", action="store_true", help="use the built-in lecture scene")
    e.add_argument("output")
    e.set_defaults(run=run)
    return e


def run(args):
    from rayscope.core.scene.povray import export
    export(load(args), args.output)

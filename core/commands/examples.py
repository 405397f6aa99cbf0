"""`rayscope examples`: the bundled scenes, what each teaches, and their folder."""


def add_parser(sub):
    x = sub.add_parser("examples", help="list the bundled scenes: name, installed path, what it teaches")
    x.set_defaults(run=run)
    return x


def run(args):
    """Name and what it teaches on one line, wrapped to the terminal; the paths below each group:
    they are long, and all in one folder."""
    import shutil
    import textwrap
    from rayscope.core.scene.examples import SCENES, examples
    width = max(60, min(120, shutil.get_terminal_size((100, 24)).columns))
    print("The bundled scenes: `rayscope NAME` opens one, `rayscope render NAME -o OUT.png` renders it.\n"
          f"Each is the file NAME.pov in\n  {SCENES}")
    group = None
    for g, name, path, what in examples():
        if g != group:
            print(f"\n{g}:")
            group = g
        lines = textwrap.wrap(what, width - 30) or [""]
        print(f"  {name:26s}  {lines[0]}")
        for more in lines[1:]:
            print(f"  {'':26s}  {more}")

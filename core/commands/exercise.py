"""`rayscope exercise list | start NAME [FILE] | check FILE`: students write the lecture's formulas
as Python functions, and the check says which pixel a formula gets wrong (docs/exercises.md).

    rayscope exercise list               the exercises, one a line: name and what it asks
    rayscope exercise start NAME [FILE]  a file with NAME's signature, docstring and a NotImplementedError
                                         body (NAME 'all': every exercise); FILE defaults to NAME.py
                                         (exercises.py for all)
    rayscope exercise check FILE         every exercise function in FILE against the lecture's

check exits 0 only if every pixel of every function found agrees; 1 if one disagrees, raises,
returns a wrong kind of value or runs out of time; 2 if the file cannot be checked at all (no
such file, a syntax error, an exception as it loads, no exercise function in it).
"""
import sys


def add_parser(sub):
    x = sub.add_parser("exercise", prog="rayscope exercise",
                       help="exercises: write the lecture's formulas, checked pixel by pixel",
                       description="Students write the lecture's formulas as Python functions; "
                                   "`check` compares them with Rayscope's own, pixel by pixel.")
    cmds = x.add_subparsers(dest="exercise_command", title="exercise commands", parser_class=type(x),
                            prog="rayscope exercise")
    ls = cmds.add_parser("list", help="the exercises, one a line: name and what it asks",
                         description="The exercises in the lecture's order: name, signature and what it asks.")
    ls.set_defaults(run=run_list)
    st = cmds.add_parser("start", help="write a file to fill in: signatures, docstrings, NotImplementedError bodies",
                         description="Write FILE (default NAME.py) with the exercise's signature, its docstring "
                                     "and a body that raises NotImplementedError. NAME 'all' writes every exercise. "
                                     "An existing file is never overwritten.")
    st.add_argument("name", metavar="NAME", help="an exercise (`rayscope exercise list`), or 'all'")
    st.add_argument("file", metavar="FILE", nargs="?", help="the file to write (default NAME.py; exercises.py for all)")
    st.set_defaults(run=run_start)
    ck = cmds.add_parser("check", help="check FILE's functions against the lecture's, pixel by pixel",
                         description="Render the exercise scenes with FILE's functions in place of the lecture's "
                                     "and say, per function, how many pixels agree and, for the first that does "
                                     "not, its inputs, your value and the lecture's. Exit 0 if all agree, 1 if "
                                     "not, 2 if the file cannot be checked.")
    ck.add_argument("file", metavar="FILE", help="the student's Python file")
    ck.add_argument("--time-limit", type=float, default=None, metavar="S",
                    help="seconds each function may take over all its pixels (default 10)")
    ck.set_defaults(run=run_check)
    x.set_defaults(run=run_none)
    return x


def run_none(args):
    from rayscope.core.errors import RayscopeError
    raise RayscopeError("name an exercise command: list, start NAME [FILE], check FILE")


def run_list(args):
    from rayscope.core.teaching.exercises.catalogue import EXERCISES
    width = max(len(e.signature) for e in EXERCISES)
    for e in EXERCISES:
        print(f"{e.signature:{width}s}  {e.asks} ({e.slide})")


def run_start(args):
    from rayscope.core.teaching.exercises.template import start
    path = args.file or ("exercises.py" if args.name == "all" else f"{args.name}.py")
    names = start(args.name, path)
    print(f"wrote {path}: {', '.join(names)}; fill in the bodies, then `rayscope exercise check {path}`")


def run_check(args):
    from rayscope.core.errors import RayscopeError
    from rayscope.core.teaching.exercises.results import TIME_LIMIT
    from rayscope.core.teaching.exercises.report import report_lines
    from rayscope.core.teaching.exercises.runner import check_file
    seconds = TIME_LIMIT if args.time_limit is None else args.time_limit
    if not 0 < seconds <= 600:
        raise RayscopeError(f"--time-limit must be a number of seconds above 0 and at most 600, found {seconds:g}")
    result = check_file(args.file, args.file, seconds)
    if result.error is not None:
        print(result.error, file=sys.stderr)
        return 2
    for line in report_lines(result):
        print(line)
    return 0 if result.ok else 1

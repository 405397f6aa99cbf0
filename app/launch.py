"""The `rayscope` command: the window, or one of core's commands (which need no Qt).

    rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--show VIEW] [--presentation]   the window
    rayscope render|inspect|accuracy|bench|export-pov|examples ...             core/cli.py
"""
import sys

from rayscope.core.cli import COMMANDS
from rayscope.core.cli import main as core_main


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and (argv[0] in COMMANDS or argv[0] in ("-h", "--help", "--version")):
        return core_main(argv)
    from rayscope.app.main import run_app
    return run_app(argv)


if __name__ == "__main__":
    sys.exit(main())

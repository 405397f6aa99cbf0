"""The `rayscope` command: the window, or one of core's commands (which need no Qt).

    rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--presentation]   the window
    rayscope render|inspect|accuracy|bench|export-pov ...                      core/cli.py
"""
import sys

from core.cli import COMMANDS
from core.cli import main as core_main


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and (argv[0] in COMMANDS or argv[0] in ("-h", "--help")):
        return core_main(argv)
    from .main import run_app
    return run_app(argv)


if __name__ == "__main__":
    sys.exit(main())

"""The `rayscope` command: the window, or one of core's commands (which need no Qt).

    rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--show VIEW] [--presentation]   the window
    rayscope render|inspect|accuracy|bench|export-pov|examples|prepare ...      core/cli.py

Before the window starts: a screenshot that could not be written is refused (before any
rendering), and Qt's messages that say nothing to a user are kept off the terminal.
"""
import sys

from rayscope.core.commands import COMMANDS
from rayscope.core.commands import main as core_main
from rayscope.core.errors import RayscopeError

# Qt's warnings that are no fault of the user's and that nothing can be done about: the offscreen
# platform's ("This plugin does not support propagateSizeHints()", every --screenshot) and the
# font database's on a machine with few fonts
QT_NOISE = ("This plugin does not support", "Populating font family aliases")


def screenshot_target(argv, option="--screenshot"):
    """The file `option` (--screenshot, or its --labels) names in argv, or None."""
    for k, word in enumerate(argv):
        if word == option and k + 1 < len(argv):
            return argv[k + 1]
        if word.startswith(option + "="):
            return word.split("=", 1)[1]
    return None


def check_screenshot(argv):
    """The one line for a screenshot that cannot be written, or None."""
    from rayscope.core.commands.common import check_writable
    target = screenshot_target(argv)
    if target is None:
        return None
    try:
        check_writable(target, "the screenshot")
        labels = screenshot_target(argv, "--labels")
        if labels is not None:
            check_writable(labels, "the labels")
    except RayscopeError as e:
        return f"rayscope: {e}"
    return None


def quiet_qt():
    """Install a Qt message handler (before the application exists, so from its first message)
    that drops QT_NOISE and writes every other message to stderr as Qt would."""
    from PySide6.QtCore import QtMsgType, qInstallMessageHandler

    def handler(kind, context, message):
        if any(noise in message for noise in QT_NOISE) and kind != QtMsgType.QtFatalMsg:
            return
        print(message, file=sys.stderr, flush=True)

    global _handler
    _handler = handler                    # kept alive as long as Qt may call it
    qInstallMessageHandler(handler)
    return handler


_handler = None


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and (argv[0] in COMMANDS or argv[0] in ("-h", "--help", "--version")):
        return core_main(argv)
    problem = check_screenshot(argv)
    if problem:
        print(problem, file=sys.stderr)
        return 2
    quiet_qt()
    from rayscope.app.main import run_app
    return run_app(argv)


if __name__ == "__main__":
    sys.exit(main())

"""Run by tests/test_presentation.py in a process of its own, on an offscreen screen of the size
given: every step of a lesson in presentation mode, reached as PageDown reaches it; prints, per
step, whether the notes and the pixel board show their whole text, the image's side and what
the toolbar hides in its overflow, as JSON."""
import json
import sys
import tempfile

from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication, QToolButton

from rayscope.app.document import Document
from rayscope.app.main import make_app
from rayscope.app.window import MainWindow
from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
from rayscope.core.teaching.lesson import LECTURE_LESSON


def settle(app, window, ms=300):
    """The step's passes shown (or 20 s), then `ms` more of the event loop: what a class sees."""
    from PySide6.QtCore import QElapsedTimer
    timer = QElapsedTimer()
    timer.start()
    while not window.render.done and timer.elapsed() < 20000:
        app.processEvents()
    timer.start()
    while timer.elapsed() < ms:
        app.processEvents()


def whole(panel):
    """The panel's text fits its label: the label's height for its width is within its height."""
    label = panel.label
    return label.isVisible() and label.heightForWidth(label.width()) <= label.height() + 1


def main(lesson):
    app = make_app()
    settings = QSettings(tempfile.mktemp(suffix=".ini"), QSettings.IniFormat)
    window = MainWindow(Document(LECTURE_TEXT, LECTURE_NAME, ""), settings)
    window.files.ask = window.lesson.ask = lambda *a: 0
    window.show()
    window.lesson.start(lesson)
    window.presentation.setChecked(True)
    out = []
    while True:
        settle(app, window)
        step = window.lesson.step
        board = window.panels["board"]
        extension = window.tools.findChild(QToolButton, "qt_toolbar_ext_button")
        out.append({"step": step.number, "notes": whole(window.panels["notes"]),
                    "board": whole(board) if step.pixel is not None else None,
                    "image": window.view.image_rect().width(),
                    "overflow": bool(extension and extension.isVisible()),
                    "points": window.panels["notes"].font().pointSizeF(),
                    "view": [window.view.width(), window.view.height()], "message": window.messages.text,
                    "fit": [(p.label.width(), p.label.heightForWidth(p.label.width()), p.label.height())
                            for p in (window.panels["notes"], board)]})
        if step.number == len(window.lesson.lesson.steps):
            break
        window.lesson.next()
    print(json.dumps(out))
    window.document.undo_stack.setClean()
    window.lesson.edits = {}
    window.close()


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else LECTURE_LESSON)

"""The Exercise menu: open a student's file (checked again at each save, in the Exercise window,
app/widgets/exercise_view.py), or start one to fill in (core's `rayscope exercise start`)."""
from PySide6.QtCore import QObject
from PySide6.QtWidgets import QFileDialog, QMenu, QMessageBox

from rayscope.app.exercise_check import ExerciseCheck
from rayscope.app.widgets.exercise_view import ExerciseView
from rayscope.core.errors import RayscopeError
from rayscope.core.teaching.exercises.template import start

PYTHON_FILES = "Python files (*.py)"


class ExerciseMenu(QObject):
    def __init__(self, parent):
        super().__init__(parent)
        self.owner = parent
        self.check = ExerciseCheck(self)
        self.view = None                    # the Exercise window, made when first needed
        self.menu = QMenu("E&xercise", parent)
        self.menu.addAction("&Open a student's file…").triggered.connect(lambda: self.ask_open())
        self.menu.addAction("&Start a file to fill in…").triggered.connect(lambda: self.ask_start())
        self.menu.addAction("Show the Exercise &window").triggered.connect(lambda: self.show())
        # replaceable, so that tests never block on a dialog
        self.open_name = lambda: QFileDialog.getOpenFileName(parent, "Open a student's file", "", PYTHON_FILES)[0]
        self.save_name = lambda: QFileDialog.getSaveFileName(parent, "Start a file to fill in", "exercises.py",
                                                             PYTHON_FILES)[0]

    def show(self):
        if self.view is None:
            self.view = ExerciseView(self.check, self.owner)
        self.view.show()
        self.view.raise_()
        return self.view

    def open(self, path):
        self.show()
        self.check.open(path)

    def ask_open(self):
        path = self.open_name()
        if path:
            self.open(path)

    def ask_start(self):
        path = self.save_name()
        if not path:
            return
        try:
            start("all", path)
        except RayscopeError as e:
            QMessageBox.warning(self.owner, "Start a file to fill in", str(e))
            return
        self.open(path)


def exercise_menu(bar, parent):
    """Add the Exercise menu to the QMenuBar `bar`; `parent` owns it and its window."""
    menu = ExerciseMenu(parent)
    bar.addMenu(menu.menu)
    return menu

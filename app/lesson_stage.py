"""A lesson step's state set on the window's parts, its scene already open (lesson_runner.py opens
it): the view, the method, the antialiasing, the drawings, the clicked pixel and Pin Q, the
panels in front. Presentation mode is entered where the step asks, never left."""
from PySide6.QtWidgets import QFileDialog

from rayscope.app.files import documents_folder
from rayscope.core.explain.term_views import FULL


class LessonStage:
    def __init__(self, runner, display, methods, aa, marks, pixel, pin, presentation, algorithm, raise_panel):
        self.runner = runner
        self.display, self.methods, self.aa, self.marks = display, methods, aa, marks
        self.pixel, self.pin, self.presentation = pixel, pin, presentation
        self.algorithm = algorithm                 # the stepper panel (a step may open at its step k)
        self.raise_panel = raise_panel             # name -> the panel brought forward
        runner.stepShown.connect(self.show)

    def show(self, step):
        self.display.show(step.show or FULL)
        self.methods.set(step.method, step.precision)
        self.aa.combo.setCurrentText("auto" if step.aa == 1 else f"{min(step.aa, 4)}×{min(step.aa, 4)}")
        self.marks.whole.setChecked(step.whole_tree)
        if step.pixel is not None:
            self.pixel.inspect(*step.pixel)
            self.pin.setChecked(step.pin)
        else:
            self.pixel.clear()
        if step.presentation:
            self.presentation.setChecked(True)
        self.raise_panels()
        if step.algorithm_step:
            self.algorithm.go(step.algorithm_step - 1)

    def raise_panels(self):
        """The step's text in front, then the step's view (behind it in presentation's column);
        nothing while no lesson runs."""
        step = self.runner.step
        if step is None:
            return False
        self.raise_panel("lesson")
        if step.view or step.pixel is not None:
            self.raise_panel(step.view or "inspector")
        return True

    def open_file(self, parent):
        path, _ = QFileDialog.getOpenFileName(parent, "Open a lesson", documents_folder(),
                                              "Lessons (*.lesson);;All files (*)")
        if path:
            self.runner.start(path)

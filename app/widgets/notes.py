"""A lesson step as presentation mode shows it, whole: its number and title, what to do, what to
point out, and the next step's title, with ◀ and ▶. The type is the largest that lets the whole
text fit the room the layout gives it (layouts.py asks height_for and sets set_points)."""
import html

from PySide6.QtWidgets import QHBoxLayout, QLabel, QToolButton, QVBoxLayout, QWidget

from rayscope.app.widgets.fit_text import Measure, wrapped_label
from rayscope.app.widgets.lesson_panel import markdown_html

MARGIN = 6


class Notes(QWidget):
    def __init__(self, runner, parent=None):
        super().__init__(parent)
        self.runner = runner
        self.setObjectName("notes")
        self.label = wrapped_label()
        self.measure = Measure()
        self.previous, self.next = QToolButton(), QToolButton()
        self.previous.setText("◀")
        self.next.setText("▶")
        self.previous.setToolTip("The previous step (PageUp)")
        self.next.setToolTip("The next step (PageDown)")
        self.previous.clicked.connect(runner.previous)
        self.next.clicked.connect(runner.next)
        self.where = QLabel()
        buttons = QHBoxLayout()
        buttons.setContentsMargins(0, 0, 0, 0)
        buttons.addWidget(self.previous)
        buttons.addWidget(self.next)
        buttons.addWidget(self.where, 1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(MARGIN, MARGIN, MARGIN, MARGIN)
        layout.addWidget(self.label, 1)
        layout.addLayout(buttons)
        runner.stepShown.connect(self.show_step)
        self.step = None

    def html(self):
        step = self.step
        if step is None:
            return ""
        lesson = self.runner.lesson
        slides = f" <span style='color:#666'>(slide{'s' if '-' in step.slides or ' ' in step.slides else ''} " \
                 f"{html.escape(step.slides)})</span>" if step.slides else ""
        parts = [f"<p style='font-size:large'><b>{step.number}. {html.escape(step.title)}</b>{slides}</p>"]
        if step.do:
            parts.append(markdown_html(step.do, "<b>Do:</b> "))
        if step.point:
            parts.append(markdown_html(step.point, "<b>Point out:</b> "))
        if step.number < len(lesson.steps):
            parts.append(f"<p style='color:#555'>Next: {html.escape(lesson.steps[step.number].title)}</p>")
        return "".join(parts)

    def show_step(self, step):
        self.step = step
        self.label.setText(self.html())
        total = len(self.runner.lesson.steps)
        self.where.setText(f"step {step.number} of {total}")
        self.previous.setEnabled(step.number > 1)
        self.next.setEnabled(step.number < total)

    def height_for(self, width, points):
        """The height that shows the whole step at `points` in a column `width` px wide."""
        buttons = self.previous.sizeHint().height() * points / max(1, self.font().pointSizeF())
        return self.measure.height(self.html(), self.font(), points, width - 2 * MARGIN) + buttons + 3 * MARGIN

    def set_points(self, points):
        font = self.font()
        font.setPointSizeF(points)
        self.setFont(font)

"""The Lesson panel: the step's number and slides, its title, what to do and what to point out,
with Previous, Next and Back to this step (also PageUp and PageDown, the keys a presenter's
remote sends, and Left and Right while the panel has the focus). Before a lesson: start the
lecture's, or open a lesson file."""
import html
import re

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QComboBox, QGridLayout, QLabel, QPushButton, QTextBrowser, QVBoxLayout, QWidget


def markdown_html(text, lead=""):
    """The lesson's little Markdown (**bold**, *italic*, `code`, paragraphs) as HTML; `lead` (HTML)
    opens the first paragraph."""
    out = []
    for k, paragraph in enumerate(text.split("\n\n")):
        s = html.escape(" ".join(paragraph.split()))
        s = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", s)
        s = re.sub(r"\*(.+?)\*", r"<i>\1</i>", s)
        s = re.sub(r"`(.+?)`", r"<code>\1</code>", s)
        out.append(f"<p>{lead if k == 0 else ''}{s}</p>")
    return "".join(out)


class LessonPanel(QWidget):
    openRequested = Signal()          # "Open a lesson file…" (the window asks for the file)

    def __init__(self, runner, parent=None):
        super().__init__(parent)
        self.runner = runner
        self.setFocusPolicy(Qt.StrongFocus)
        self.heading = QLabel()
        self.heading.setWordWrap(True)
        self.steps = QComboBox()
        self.steps.setSizeAdjustPolicy(QComboBox.AdjustToMinimumContentsLengthWithIcon)
        self.steps.setMinimumContentsLength(10)
        self.steps.activated.connect(lambda k: runner.go(k))
        self.text = QTextBrowser()
        self.text.setOpenLinks(False)
        self.previous, self.next = QPushButton("◀ Previous"), QPushButton("Next ▶")
        self.back = QPushButton("Back to this step")
        self.back.setToolTip("The step's scene and state again, after dragging, clicking or editing")
        self.leave = QPushButton("Leave")
        self.start = QPushButton("Start the lecture")
        self.start.setToolTip("The lecture's lesson, from its first step")
        self.open = QPushButton("Open a lesson…")
        self.open.setToolTip("A lesson file of your own (docs/lesson-format.md)")
        self.previous.clicked.connect(runner.previous)
        self.next.clicked.connect(runner.next)
        self.back.clicked.connect(runner.again)
        self.leave.clicked.connect(runner.leave)
        self.start.clicked.connect(lambda: runner.start())
        self.open.clicked.connect(self.openRequested.emit)
        buttons = QGridLayout()             # two a row: the panel stays as narrow as its column
        for k, b in enumerate((self.previous, self.next, self.back, self.leave, self.start, self.open)):
            buttons.addWidget(b, k // 2, k % 2)
        self.text.setMinimumWidth(120)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.heading)
        layout.addWidget(self.steps)
        layout.addWidget(self.text, 1)
        layout.addLayout(buttons)
        runner.lessonChanged.connect(self.show_lesson)
        runner.stepShown.connect(self.show_step)
        self.show_lesson(None)

    def show_lesson(self, lesson):
        running = lesson is not None
        for b in (self.previous, self.next, self.back, self.leave, self.steps):
            b.setVisible(running)
        self.start.setVisible(not running)
        self.open.setVisible(not running)
        self.steps.clear()
        if running:
            self.steps.addItems([f"{s.number}. {s.heading}" for s in lesson.steps])
        else:
            self.heading.setText("<b>Lesson</b>: the lecture as steps, each opening its scene in the "
                                 "state to show (docs/lesson-format.md: write your own).")
            self.text.setHtml(markdown_html(
                "Next and Previous, or PageDown and PageUp (a presenter's remote), go from step to "
                "step; *Back to this step* undoes a departure. A step's scene opens as an untitled "
                "copy: nothing of the lesson is written into your files."))

    def show_step(self, step):
        lesson = self.runner.lesson
        slides = f" · slides {step.slides}" if step.slides else ""
        self.heading.setText(f"<b>Step {step.number} of {len(lesson.steps)}</b>{slides}")   # its title: the list
        self.steps.setCurrentIndex(step.number - 1)
        body = ""
        if step.do:
            body += "<h4>Do</h4>" + markdown_html(step.do)
        if step.point:
            body += "<h4>Point out</h4>" + markdown_html(step.point)
        self.text.setHtml(body)
        self.previous.setEnabled(step.number > 1)
        self.next.setEnabled(step.number < len(lesson.steps))

    def keyPressEvent(self, event):
        if self.runner.lesson is not None and event.key() in (Qt.Key_Right, Qt.Key_Left):
            (self.runner.next if event.key() == Qt.Key_Right else self.runner.previous)()
            return
        super().keyPressEvent(event)

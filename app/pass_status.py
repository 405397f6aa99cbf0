"""The status bar's right end: while the kernels compile, how many are ready; the pass on screen
(its name, the method, its time, Mrays/s); for a long render only, a progress bar with the time
left and a Cancel that stops it where it is."""
import time

from PySide6.QtCore import QObject
from PySide6.QtWidgets import QLabel, QProgressBar, QToolButton

from rayscope.app.widgets.fixed_label import FixedLabel
from rayscope.app.widgets.methods import REFERENCE, label

LONG_RENDER_SECONDS = 0.5


class PassStatus(QObject):
    def __init__(self, status_bar, render, parent=None):
        super().__init__(parent)
        self.render = render
        self.label = FixedLabel("pass 6/6: antialiasing 16×16 · textbook float32 · 12345.6 ms · 123.4 Mrays/s")
        self.progress = QProgressBar()
        self.progress.setMaximumWidth(260)
        self.progress.setRange(0, 0)          # busy until the renderer is ready
        self.compiling = QLabel()             # "compiling: k of 7 kernels ready": no message erases it
        self.compiling.hide()
        self.cancel = QToolButton()
        self.cancel.setText("Cancel")
        self.cancel.setToolTip("Stop this render where it is (the next edit renders again)")
        self.cancel.clicked.connect(render.cancel)
        self.cancel.clicked.connect(lambda: (self.progress.hide(), self.cancel.hide()))
        self.cancel.hide()
        status_bar.addPermanentWidget(self.compiling)
        status_bar.addPermanentWidget(self.label)
        status_bar.addPermanentWidget(self.progress)
        status_bar.addPermanentWidget(self.cancel)
        render.imageReady.connect(self.shown)
        render.compileProgress.connect(self.compile_progress)
        render.readyChanged.connect(lambda ready: self.progress.hide())

    def compile_progress(self, text):
        self.compiling.setText(text)
        self.compiling.setVisible(bool(text))

    def shown(self, image, info):
        # (no rate for a pass traced only where spheres moved: its few rays say nothing of the speed)
        rate = f" · {info.rays / info.seconds / 1e6:.1f} Mrays/s" \
            if info.seconds > 0 and info.rays and not info.preview and info.relight != "retraced" else ""
        method = "" if self.render.method == REFERENCE else f" · {label(*self.render.method)}"
        self.label.setText(f"{info.label}{method} · {info.seconds * 1000:.1f} ms{rate}")
        # a progress bar only for a long render: updating it costs more than a fast pass
        elapsed = time.perf_counter() - self.render.requested_at
        if info.final or elapsed <= LONG_RENDER_SECONDS:
            self.progress.hide()
            self.cancel.hide()
        else:
            done = ((info.index - 1) + info.fraction) / info.count
            self.progress.setRange(0, 100)
            self.progress.setValue(int(100 * done))
            left = elapsed * (1 - done) / done if done > 0 else None
            self.progress.setFormat("%p%" if left is None else f"%p% · about {left:.0f} s left")
            self.progress.show()
            self.cancel.show()

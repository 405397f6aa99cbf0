"""Presentation mode (F11): full screen, large type, and the room to the image. The editor, the
object list, the speed chart and the status bar go; the properties and, once a pixel is clicked,
the inspector share one narrow column beside the image, which keeps its full height. Off again
restores the layout as it was (saveState)."""
from PySide6.QtCore import QObject, Qt, QTimer
from PySide6.QtGui import QAction, QFont, QKeySequence

POINTS = 18


class Presentation(QObject):
    def __init__(self, window, teaching):
        super().__init__(window)
        self.w, self.t = window, teaching
        self.action = QAction("Presentation mode", window)
        self.action.setCheckable(True)
        self.action.setShortcut(QKeySequence("F11"))
        self.action.toggled.connect(self.set)
        self.normal_font = None           # the window's font before, while presentation mode is on

    def on(self):
        return self.action.isChecked()

    def set(self, on):
        w, t = self.w, self.t
        if on:
            self.state = w.saveState()
            self.normal_font = QFont(w.font())
            big = QFont(w.font())
            big.setPointSize(max(POINTS, big.pointSize()))
            w.setFont(big)
            self.text_points = t.inspector.text.font().pointSize()
            self._board_points(POINTS - 2)
            # one column beside the image: the sliders above, the ray tree (or side view) below
            w.splitDockWidget(w.properties_dock, t.dock, Qt.Vertical)
            w.tabifyDockWidget(t.dock, t.side_dock)
            t.dock.raise_()
            hide = [w.editor_dock, w.objects_dock, t.tradeoff_dock, t.profile_dock, t.lobe_dock, t.derivation_dock,
                    t.algorithm_dock] + \
                ([t.dock, t.side_dock] if t.tree is None else [])
            for d in hide:                        # isHidden, not isVisible: also before the first show
                d.hide()
            w.statusBar().hide()
            w.showFullScreen()
            QTimer.singleShot(0, self.fit_column)        # once the large type is laid out
            QTimer.singleShot(0, t.draw_plots)
        elif self.normal_font is not None:
            w.setFont(self.normal_font)
            self._board_points(self.text_points)
            self.normal_font = None
            w.statusBar().show()
            w.showNormal()
            w.restoreState(self.state)
            QTimer.singleShot(0, t.draw_plots)

    def fit_column(self):
        """The column as narrow as the sliders allow; its height shared with the ray tree."""
        w = self.w
        panel = w.properties
        width = panel.widget().sizeHint().width() + panel.verticalScrollBar().sizeHint().width() + 2 * panel.frameWidth()
        w.resizeDocks([w.properties_dock], [width], Qt.Horizontal)
        if not self.t.dock.isHidden():
            half = w.height() // 2
            w.resizeDocks([w.properties_dock, self.t.dock], [half, half], Qt.Vertical)

    def _board_points(self, points):
        self.t.inspector.set_points(points)

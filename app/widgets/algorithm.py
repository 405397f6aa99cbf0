"""The lecture's algorithm (slides 5, 21, 26, 27) stepped through for the clicked pixel: the
pseudo-code, and Next / Previous (buttons, or Right / Left while the panel has the focus) walking
the pixel's own computation. Each step highlights its line, writes its numbers (from the ray tree)
and draws only its vector or ray over the image."""
from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QFont, QKeySequence, QPen, QShortcut
from PySide6.QtWidgets import QHBoxLayout, QLabel, QListWidget, QPushButton, QVBoxLayout, QWidget

from rayscope.app.widgets.overlay import COLORS, arrows
from rayscope.core.explain.constructions import CODE, steps
from rayscope.core.explain.pixel_tree import RayKind
from rayscope.core.explain.projection import to_pixel

class StepOverlay:
    """Over the image: only what the current step names (the pixel box always)."""

    def __init__(self, scene, tree, names):
        self.scene, self.tree, self.names = scene, tree, names

    def paint(self, p, view):
        i, j = self.tree.pixel
        p.setPen(QPen(QColor(255, 255, 255), 2))
        p.drawRect(QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1)))
        font = QFont(p.font())
        font.setPointSize(max(12, view.window().font().pointSize()))
        font.setBold(True)
        p.setFont(font)
        cam, ray = self.scene.camera, self.tree.ray
        hit = ray.hit
        if hit is not None and ({"Q", "children"} & self.names or any(n.startswith("shadow") for n in self.names)):
            Q = to_pixel(cam, hit.Q)
            if Q is not None:
                p.setBrush(QColor(255, 255, 255))
                p.drawEllipse(view.to_widget(*Q), 5, 5)
                p.setBrush(Qt.NoBrush)
                p.drawText(view.to_widget(*Q) + QPointF(8, -8), "Q")
        for name, a, b in arrows(self.scene, self.tree):
            if name in self.names:
                color = COLORS[name[0]]
                p.setPen(QPen(color, 3))
                p.drawLine(view.to_widget(*a), view.to_widget(*b))
                p.drawText(view.to_widget(*b) + QPointF(4, -4), name)
        for light in (ray.lights if hit else []):
            if f"shadow{light.light}" in self.names:
                end = light.blocked_at if light.blocked_at is not None else light.P
                a, b = to_pixel(cam, hit.Q), to_pixel(cam, end)
                if a is not None and b is not None:
                    p.setPen(QPen(COLORS["blocked" if not light.reaches else "shadow"], 2.5, Qt.DashLine))
                    p.drawLine(view.to_widget(*a), view.to_widget(*b))
        if "children" in self.names:
            for child in ray.children:
                end = child.hit.Q if child.hit else [child.origin[k] + cam.screen_size * child.direction[k]
                                                     for k in range(3)]
                a, b = to_pixel(cam, child.origin), to_pixel(cam, end)
                if a is not None and b is not None:
                    p.setPen(QPen(COLORS["mirror" if child.kind is RayKind.MIRROR else "refracted"], 2.5))
                    p.drawLine(view.to_widget(*a), view.to_widget(*b))


class Algorithm(QWidget):
    stepChanged = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self.code = QListWidget()
        self.code.addItems(CODE)
        mono = QFont("monospace")
        mono.setStyleHint(QFont.TypeWriter)
        self.code.setFont(mono)
        self.code.setSelectionMode(QListWidget.NoSelection)
        self.code.setWordWrap(True)                     # the lines wrap at the panel's width
        self.code.setResizeMode(QListWidget.Adjust)
        self.code.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.says = QLabel("Click a pixel, then Next: the algorithm, step by step, for that pixel")
        self.says.setWordWrap(True)
        self.previous, self.next = QPushButton("◀ Previous"), QPushButton("Next ▶")
        self.previous.clicked.connect(lambda: self.go(self.step - 1))
        self.next.clicked.connect(lambda: self.go(self.step + 1))
        for key, delta in ((QKeySequence(Qt.Key_Right), 1), (QKeySequence(Qt.Key_Left), -1)):
            shortcut = QShortcut(key, self)
            shortcut.setContext(Qt.WidgetWithChildrenShortcut)
            shortcut.activated.connect(lambda d=delta: self.go(self.step + d))
        buttons = QHBoxLayout()
        buttons.addWidget(self.previous)
        buttons.addWidget(self.next)
        layout = QVBoxLayout(self)
        layout.addWidget(self.code, 1)
        layout.addWidget(self.says)
        layout.addLayout(buttons)
        self.steps, self.step = [], 0
        self.scene = self.tree = None

    def show_tree(self, scene, tree):
        """A new pixel starts again at step 0; the same pixel after an edit keeps its step."""
        same = self.tree is not None and self.tree.pixel == tree.pixel
        self.scene, self.tree, self.steps = scene, tree, steps(scene, tree)
        self.go(min(self.step, len(self.steps) - 1) if same else 0)

    def go(self, step):
        if not self.steps:
            return
        self.step = max(0, min(len(self.steps) - 1, step))
        line, text, _ = self.steps[self.step]
        for k in range(self.code.count()):
            item = self.code.item(k)
            item.setBackground(QColor(255, 230, 120) if k == line else QColor(0, 0, 0, 0))
        self.says.setText(f"step {self.step + 1} of {len(self.steps)}: {text}")
        self.previous.setEnabled(self.step > 0)
        self.next.setEnabled(self.step < len(self.steps) - 1)
        self.stepChanged.emit()

    def overlay(self):
        return StepOverlay(self.scene, self.tree, self.steps[self.step][2]) if self.steps else None

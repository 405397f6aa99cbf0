"""The lecture's algorithm (slides 5, 21, 26, 27) stepped through for the clicked pixel: the
pseudo-code, and Next / Previous (buttons, or Right / Left while the panel has the focus) walking
the pixel's own computation. Each step highlights its line, writes its numbers (from the ray tree)
and draws only its vector or ray over the image."""
from PySide6.QtCore import QRectF, Qt, Signal
from PySide6.QtGui import QColor, QFont, QKeySequence, QPen, QShortcut
from PySide6.QtWidgets import QHBoxLayout, QLabel, QListWidget, QPushButton, QVBoxLayout, QWidget

from rayscope.app.widgets.overlay import (COLORS, MIN_SHOWN, arrows, draw_point, draw_shadow, draw_vector, label_font, legend,
                                          ray_key, scale)
from rayscope.core.explain.constructions import CODE, steps
from rayscope.core.explain.projection import to_pixel


class StepOverlay:
    """Over the image: only what the current step names (the pixel box always): Q, its vectors,
    each light's shadow ray (reaching or blocked), the secondary rays; labels placed by the view's
    LabelLayer, with a legend of what is drawn."""

    def __init__(self, scene, tree, names):
        self.scene, self.tree, self.names = scene, tree, names

    def paint(self, p, view):
        layer = view.labels
        i, j = self.tree.pixel
        box = QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1))
        p.setPen(QPen(QColor(255, 255, 255), 2))
        p.drawRect(box)
        layer.avoid(box.adjusted(-3, -3, 3, 3))
        font, k = label_font(p, view), scale(view)
        cam, ray = self.scene.camera, self.tree.ray
        hit = ray.hit
        keys = set()
        for light in (ray.lights if hit else []):
            if f"shadow{light.light}" in self.names:
                keys.add(draw_shadow(p, layer, view, self.scene, hit.Q, light, font, k))
        for name, a, b in arrows(self.scene, self.tree):
            if name in self.names and draw_vector(p, layer, view, view.to_widget(*a), view.to_widget(*b),
                                                 COLORS[name[0]], name, font, 3 * k) == "drawn":
                keys.add(name[0])
        if "children" in self.names:
            for child in ray.children:
                end = child.hit.Q if child.hit else [child.origin[c] + cam.screen_size * child.direction[c]
                                                     for c in range(3)]
                a, b = to_pixel(cam, child.origin), to_pixel(cam, end)
                if a is not None and b is not None:
                    key = ray_key(child.kind)
                    a, b = view.to_widget(*a), view.to_widget(*b)
                    p.setPen(QPen(COLORS[key], 2.5 * k))
                    p.drawLine(a, b)
                    layer.line(a, b)
                    if abs(b.x() - a.x()) + abs(b.y() - a.y()) >= MIN_SHOWN:    # not seen end-on
                        keys.add(key)
        if hit is not None and "Q" in self.names:
            Q = to_pixel(cam, hit.Q)
            if Q is not None:
                draw_point(p, layer, view, view.to_widget(*Q), "Q", font)
        keys.discard(None)
        legend(layer, keys, label_font(p, view, -1))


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

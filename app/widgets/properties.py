"""The selected object's parameters: a slider and a number field per value, a color button per color.

Thin: it reads the document's scene to show values and writes edits through the document.
One slider drag is one undo step (the drag's merge key).
"""
import itertools
import math

from PySide6.QtCore import QEvent, Qt, Signal
from PySide6.QtGui import QColor, QKeySequence, QValidator
from PySide6.QtWidgets import (QApplication, QColorDialog, QDoubleSpinBox, QFormLayout, QHBoxLayout, QLabel, QMenu,
                               QMessageBox, QPushButton, QScrollArea, QSlider, QVBoxLayout, QWidget)

from rayscope.app.widgets.params import TABLE, kind_of, scene_size, title, value_at
from rayscope.core.render.limits import WINDOW_BYTES_PER_PIXEL
from rayscope.core.scene import paths

SLIDER_STEPS = 1000
LARGE_DENSITY = 3000         # a typed density above this is asked for first (9 million pixels a pass)
_drags = itertools.count(1)


class NumberField(QDoubleSpinBox):
    """A number field that keeps every digit typed: it shows `decimals` places (35.00) unless the
    value needs more (0.001, 1e-05), and never rounds a value to one the reader rejects (a
    radius of 0.001 shown and written as 0)."""
    DIGITS = 12

    def __init__(self, decimals, parent=None):
        super().__init__(parent)
        self.shown_decimals = decimals
        self.setDecimals(self.DIGITS)           # what the field holds; textFromValue is what it shows

    def textFromValue(self, value):
        plain = f"{value:.{self.shown_decimals}f}"
        if abs(float(plain) - value) <= 1e-12 * max(1.0, abs(value)):
            return plain
        return f"{value:.6g}"

    def valueFromText(self, text):
        try:
            return float(text.replace(",", "."))
        except ValueError:
            return self.value()

    def validate(self, text, pos):
        stripped = text.strip()
        if stripped in ("", "-", "+", ".", "-.", "e") or stripped.lower().endswith(("e", "e-", "e+")):
            return QValidator.Intermediate, text, pos
        try:
            value = float(stripped.replace(",", "."))
        except ValueError:
            return QValidator.Invalid, text, pos
        return (QValidator.Acceptable if math.isfinite(value) else QValidator.Invalid), text, pos


class FineSlider(QSlider):
    """A slider that moves a tenth as fast while Shift is held (fine positions, a narrow highlight)."""
    FINE = 10

    def __init__(self, parent=None):
        super().__init__(Qt.Horizontal, parent)
        self.anchor = None               # (mouse x, slider value) where Shift took over

    def mouseMoveEvent(self, event):
        if not (event.modifiers() & Qt.ShiftModifier) or not self.isSliderDown():
            self.anchor = None
            return super().mouseMoveEvent(event)
        x = event.position().x()
        if self.anchor is None:
            self.anchor = (x, self.value())
        x0, v0 = self.anchor
        per_pixel = (self.maximum() - self.minimum()) / max(1, self.width())
        self.setSliderPosition(int(round(v0 + (x - x0) * per_pixel / self.FINE)))

    def mouseReleaseEvent(self, event):
        self.anchor = None
        super().mouseReleaseEvent(event)


class NumberRow(QWidget):
    """A slider and a number field for one value; emits edited(value, merge_key), and pressed(value)
    when the slider is pressed, with the value one step from where it stands (the drag's first move
    could be that)."""
    edited = Signal(float, object)
    pressed = Signal(float)
    historyRequested = Signal(bool)      # Ctrl+Z (True) or its redo in the field: the document's
    sweepRequested = Signal()            # the slider's context menu: "Sweep this parameter..."

    def __init__(self, param, path="", span=None, parent=None):
        super().__init__(parent)
        self.param = param
        self.span = span                           # a position slider's end-to-end move, or None
        # the slider's ends now: a position's are centred on its value as it is first shown
        self.lo, self.hi = (param.lo, param.hi) if span is None else (-span / 2, span / 2)
        self.slider = FineSlider()
        self.slider.setRange(0, SLIDER_STEPS)
        if param.mark is not None:                 # a tick at the marked value (eta = 1)
            self.slider.setTickPosition(QSlider.TicksBelow)
            self.slider.setTickInterval(SLIDER_STEPS // 2)
        self.spin = NumberField(param.decimals)
        self.spin.setRange(param.spin_lo, param.spin_hi)
        self.spin.setKeyboardTracking(False)
        self._fit_spin()
        self.spin.setSingleStep(1 if param.integer else 0.01 if param.log
                                else (span or (param.hi - param.lo)) / 100)
        for w in (self.slider, self.spin):         # the wheel scrolls the panel, not the values,
            w.setFocusPolicy(Qt.StrongFocus)       # unless the control was clicked first
            w.installEventFilter(self)
            w.setAccessibleName(path)              # the parameter's path: for screen readers and tests
        self.spin.lineEdit().installEventFilter(self)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.slider, 1)
        layout.addWidget(self.spin)
        self._drag = None
        self.slider.sliderPressed.connect(self._pressed)
        self.slider.sliderReleased.connect(self._released)
        self.slider.valueChanged.connect(self._slid)
        self.spin.valueChanged.connect(self._spun)
        self.slider.setContextMenuPolicy(Qt.CustomContextMenu)
        self.slider.customContextMenuRequested.connect(self._menu)
        self.setToolTip(param.tip)

    def _menu(self, at):
        menu = QMenu(self)
        menu.addAction("Sweep this parameter…", self.sweepRequested.emit)
        menu.exec(self.slider.mapToGlobal(at))

    def _fit_spin(self):
        """Every number field the same width (so every slider the same length), fitting -999.999."""
        self.spin.setFixedWidth(self.spin.fontMetrics().horizontalAdvance("-999.999") + 34)

    def eventFilter(self, obj, event):
        history = event.type() in (QEvent.ShortcutOverride, QEvent.KeyPress) and \
            (event.matches(QKeySequence.Undo) or event.matches(QKeySequence.Redo))
        if history and event.type() == QEvent.ShortcutOverride:
            event.ignore()                         # the window's Undo may take it: the document's
            return True
        if history:                                # no shortcut took it: the document's all the same
            self.historyRequested.emit(event.matches(QKeySequence.Undo))
            return True
        if event.type() == QEvent.Wheel and not obj.hasFocus():
            area = self.parentWidget()
            while area is not None and not isinstance(area, QScrollArea):
                area = area.parentWidget()
            if area is not None:                   # scroll the panel instead
                QApplication.sendEvent(area.verticalScrollBar(), event)
            return True
        return super().eventFilter(obj, event)

    def changeEvent(self, event):
        super().changeEvent(event)
        if event.type() == QEvent.FontChange:      # presentation mode: larger fields
            self._fit_spin()

    # slider position <-> value
    def to_value(self, position):
        p, t, lo, hi = self.param, position / SLIDER_STEPS, self.lo, self.hi
        v = math.exp(math.log(lo) + t * (math.log(hi) - math.log(lo))) if p.log else lo + t * (hi - lo)
        if p.integer:
            return float(round(v))
        if p.log:
            return float(f"{v:.4g}")
        return round(v, max(2, p.decimals))

    def to_position(self, value):
        lo, hi = self.lo, self.hi
        if self.param.log:
            t = (math.log(max(value, 1e-300)) - math.log(lo)) / (math.log(hi) - math.log(lo))
        else:
            t = (value - lo) / (hi - lo)
        return int(round(min(1.0, max(0.0, t)) * SLIDER_STEPS))

    def fit_range(self, value):
        """Ends that hold `value`: a position slider centred on it (when it is near an end), any
        other widened to it (a scene's eta of 0.67 or n of 20000 is on its slider)."""
        p = self.param
        if self.span is not None:
            if not self.lo + 0.1 * self.span <= value <= self.hi - 0.1 * self.span:
                self.lo, self.hi = value - self.span / 2, value + self.span / 2
        elif p.log:
            self.lo, self.hi = min(p.lo, value / 2) if value > 0 else p.lo, max(p.hi, value * 2)
        else:
            self.lo, self.hi = min(p.lo, value), max(p.hi, value)

    def show_value(self, value):
        # untouched when it already shows the value: a refresh after every slider event would
        # otherwise repaint every row of the panel (3 widgets each) at 60 frames a second
        if self.slider.isSliderDown() or (self.spin.value() == value and self.slider.value() == self.to_position(value)):
            return
        self.fit_range(value)
        for w in (self.slider, self.spin):
            w.blockSignals(True)
        self.spin.setValue(value)
        self.slider.setValue(self.to_position(value))
        for w in (self.slider, self.spin):
            w.blockSignals(False)

    def _pressed(self):
        self._drag = ("drag", next(_drags))
        position, now = self.slider.value(), self.spin.value()
        step = 1 if position < SLIDER_STEPS else -1
        ahead = next((v for k in range(1, 20) if (v := self.to_value(position + k * step)) != now), now)
        self.pressed.emit(ahead)

    def _released(self):
        self._drag = None
        self.fit_range(self.spin.value())              # the next drag starts with room both ways
        self.slider.blockSignals(True)
        self.slider.setValue(self.to_position(self.spin.value()))
        self.slider.blockSignals(False)

    def _slid(self, position):
        value = self.to_value(position)
        self.spin.blockSignals(True)
        self.spin.setValue(value)
        self.spin.blockSignals(False)
        self.edited.emit(value, self._drag)

    def _spun(self, value):
        self.fit_range(value)
        self.slider.blockSignals(True)
        self.slider.setValue(self.to_position(value))
        self.slider.blockSignals(False)
        self.edited.emit(value, ("typed", next(_drags)))      # each typed value is an undo step of its own


class ColorButton(QPushButton):
    """A swatch of the color; a click opens the color chooser. Emits picked((r, g, b))."""
    picked = Signal(object)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.rgb = (1.0, 1.0, 1.0)
        self._shown = None                 # (rgb, font points) of the style sheet set last
        self.setObjectName("swatch")
        self.setMinimumHeight(28)
        self.clicked.connect(self._choose)

    def show_value(self, rgb):
        points = self.window().font().pointSize()     # a style sheet stops the font's propagation
        if (tuple(rgb), points) == self._shown:       # a new style sheet restyles and repaints
            return
        self._shown = (tuple(rgb), points)
        self.rgb = tuple(rgb)
        c = QColor.fromRgbF(*(min(1.0, max(0.0, x)) for x in rgb))
        text = "#000" if c.lightnessF() > 0.5 else "#fff"
        self.setText(" ".join(f"{x:g}" for x in rgb))
        # scoped to the button: a bare style sheet would also paint the color dialog, its child
        self.setStyleSheet(f"QPushButton#swatch {{ background: {c.name()}; color: {text}; font-size: {points}pt; "
                           f"border: 1px solid #888; border-radius: 4px; }}")

    def _choose(self):
        c = QColor.fromRgbF(*(min(1.0, max(0.0, x)) for x in self.rgb))
        chosen = QColorDialog.getColor(c, self, "Choose a color")
        if chosen.isValid():
            self.picked.emit(tuple(round(x, 3) for x in (chosen.redF(), chosen.greenF(), chosen.blueF())))


class Properties(QScrollArea):
    sliderPressed = Signal(str, float)   # path, the value one step away (NumberRow.pressed)
    sweepRequested = Signal(str, float, float, bool, bool)   # path, the slider's ends, log, integer

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self.ask = QMessageBox.question      # replaceable, so tests never block on a dialog
        self.setWidgetResizable(True)
        self.key = None
        self.rows = {}            # full path -> NumberRow or ColorButton
        document.sceneChanged.connect(self.refresh)
        # back to a text that reads (an undo after an invalid edit): the scene may equal the last
        # good one, so no sceneChanged; the fields may still show the invalid value
        document.errorChanged.connect(lambda error: error is None and self.refresh(document.scene))
        self.select(None)

    def select(self, key):
        """Build the controls for object `key` ('sphere[0]', 'camera', ...), or none."""
        self.key, self.rows = key, {}
        body = QWidget()
        outer = QVBoxLayout(body)
        self.heading = QLabel(title(key) if key else "Select an object in the list or click the image")
        self.heading.setWordWrap(True)
        bold = self.heading.font()
        bold.setBold(True)
        self.heading.setFont(bold)
        outer.addWidget(self.heading)
        form = QFormLayout()
        form.setFieldGrowthPolicy(QFormLayout.AllNonFixedFieldsGrow)
        outer.addLayout(form)
        outer.addStretch(1)
        scene = self.document.scene
        if key and scene is not None:
            for param in TABLE[kind_of(key)]:
                path = f"{key}.{param.field}"
                span = scene_size(scene) if param.position else None
                widget = ColorButton() if param.kind == "color" else NumberRow(param, path, span)
                widget.setAccessibleName(path)
                if param.kind == "color":
                    widget.picked.connect(lambda rgb, path=path: self.document.set_value(path, rgb))
                else:
                    widget.edited.connect(lambda v, drag, path=path: self._edit(path, v, drag))
                    widget.pressed.connect(lambda v, path=path: self.sliderPressed.emit(path, v))
                    widget.sweepRequested.connect(lambda path=path, row=widget: self.sweepRequested.emit(
                        path, row.lo, row.hi, row.param.log, row.param.integer))
                    widget.historyRequested.connect(lambda undo: self.document.undo_stack.undo() if undo
                                                    else self.document.undo_stack.redo())
                label = QLabel(param.label)
                label.setToolTip(param.tip)
                form.addRow(label, widget)
                self.rows[path] = widget
        self.setWidget(body)
        self.refresh(scene)

    def changeEvent(self, event):
        super().changeEvent(event)
        if event.type() == QEvent.FontChange and self.document.scene is not None:
            self.refresh(self.document.scene)        # the swatches take the new size too

    def dragging(self):
        """True while one of the sliders is held down."""
        return any(isinstance(w, NumberRow) and w.slider.isSliderDown() for w in self.rows.values())

    def _edit(self, path, value, drag):
        if path == "camera.density" and value > LARGE_DENSITY and not self._large_density_ok(int(value)):
            self.refresh(self.document.scene)            # the field shows the density still in the text
            return
        key = ("control", path) + (drag or ())
        self.document.set_value(path, value, key)

    def _large_density_ok(self, density):
        """A density this large is asked for first: what it will cost, before it starts."""
        pixels = density * density
        text = (f"A density of {density} is {pixels / 1e6:.0f} million pixels per pass: about "
                f"{pixels * WINDOW_BYTES_PER_PIXEL / 2**30:.1f} GiB of memory, and each pass does "
                f"{pixels // (300 * 300)} times the work of the lecture's 300 x 300. Render it?")
        return self.ask(self, "A very large image", text, QMessageBox.Yes | QMessageBox.No,
                        QMessageBox.No) == QMessageBox.Yes

    def refresh(self, scene):
        if scene is None:
            return
        if self.key and not paths.exists(scene, self.key):
            self.select(None)
            return
        for path, widget in self.rows.items():
            widget.show_value(value_at(scene, path))


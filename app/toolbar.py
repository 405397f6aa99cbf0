"""The toolbar: what the image shows (Show, Normalize, antialiasing), what is drawn over it (Pin Q,
Whole tree, Vectors, Pixel grid), the method, presentation mode, and a held look A to compare.
Built once; its controls belong to the objects they steer."""
from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import QComboBox, QLabel, QSizePolicy, QToolBar, QToolButton

AA_CHOICES = ["auto", "off", "2×2", "3×3", "4×4"]


class Antialiasing(QObject):
    """The antialiasing choice: None as the time budget allows, 1 off, n an n x n pass."""
    changed = Signal(object)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.combo = QComboBox()
        self.combo.addItems(AA_CHOICES)
        self.combo.setToolTip("Antialiasing: auto adds 2×2 and 3×3 passes while each takes under 2 s")
        self.combo.currentTextChanged.connect(lambda text: self.changed.emit(self.level()))

    def level(self):
        text = self.combo.currentText()
        return None if text == AA_CHOICES[0] else 1 if text == "off" else int(text[0])


def toolbar(display, aa, pin, marks, methods, presentation, menus, hold=None):
    """One toolbar row, and the action of its Menu button (`menus`, for while the menu bar is hidden);
    `hold` (app/hold.py) adds Hold A, how A and B are shown, and Release A."""
    bar = QToolBar("Tools")
    bar.setObjectName("tools")
    bar.setMovable(False)
    menu_button = QToolButton()
    menu_button.setText("☰")
    menu_button.setToolTip("The menus (the menu bar is hidden in presentation mode)")
    menu_button.setPopupMode(QToolButton.InstantPopup)
    for menu in menus:
        menu_button.addAction(menu.menuAction())
    menu_action = bar.addWidget(menu_button)
    menu_action.setVisible(False)
    bar.addWidget(QLabel(" Show "))
    bar.addWidget(display.views)
    bar.addAction(display.normalize)
    bar.addWidget(QLabel("  AA "))
    bar.addWidget(aa.combo)
    bar.addSeparator()
    for action in (pin, marks.whole, marks.vectors, marks.grid):
        bar.addAction(action)
    bar.addSeparator()
    bar.addWidget(methods.combo())
    bar.addSeparator()
    bar.addAction(presentation)
    if hold is not None:                  # Hold A on and off, and how A and B are shown while held: last,
        bar.addSeparator()                # so a narrow screen's overflow takes them (the ☰ menu has them)
        bar.addAction(hold.toggle)
        modes = bar.addWidget(hold.modes)
        modes.setVisible(False)
        hold.changed.connect(modes.setVisible)
    for combo in bar.findChildren(QComboBox):     # never squeezed to a cut text: a full bar overflows instead
        combo.setSizePolicy(QSizePolicy.Fixed, combo.sizePolicy().verticalPolicy())
    return bar, menu_action

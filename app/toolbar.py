"""The toolbar: what the image shows (Show, Normalize, antialiasing), what is drawn over it (Pin Q,
Whole tree, Vectors, Pixel grid), the method, presentation mode, and a held look A to compare.
Built once; its controls belong to the objects they steer."""
from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import QComboBox, QLabel, QMenu, QSizePolicy, QToolBar, QToolButton

# the antialiasing levels and their names: None as the time budget allows, 1 off, n an n x n pass
AA_CHOICES = ((None, "auto"), (1, "off"), (2, "2×2"), (3, "3×3"), (4, "4×4"))


class Antialiasing(QObject):
    """The antialiasing choice, held here; the combo box shows it and sets it."""
    changed = Signal(object)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.value = None
        self.combo = QComboBox()
        for level, name in AA_CHOICES:
            self.combo.addItem(name, level)
        self.combo.setToolTip("Antialiasing: auto adds 2×2 and 3×3 passes while each takes under 2 s")
        self.combo.currentIndexChanged.connect(lambda k: self.set(AA_CHOICES[k][0]))

    def level(self):
        return self.value

    def set(self, level):
        """Choose `level` (None, 1 to 4; larger ones as 4 x 4, the window's largest)."""
        level = None if level is None else max(1, min(int(level), AA_CHOICES[-1][0]))
        self.combo.setCurrentIndex([lv for lv, _ in AA_CHOICES].index(level))
        if level != self.value:
            self.value = level
            self.changed.emit(level)


def toolbar(display, aa, pin, marks, methods, presentation, menus, hold=None):
    """One toolbar row, the action of its Menu button (`menus`, for while the menu bar is hidden),
    and the toolbar's actions that only the normal layout shows (presentation mode's row keeps
    what a lesson uses: Show, AA, Pin Q, Vectors, Legend; the rest is in the Menu button's menus);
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
    full = []                             # the normal layout's only
    for action in (pin, marks.whole, marks.vectors, marks.legend, marks.grid):
        bar.addAction(action)
    full += [marks.whole, marks.grid, bar.addSeparator()]
    full.append(bar.addWidget(methods.combo()))
    bar.addSeparator()
    bar.addAction(presentation)
    if hold is not None:                  # Hold A on and off, and how A and B are shown while held: last,
        full.append(bar.addSeparator())   # so a narrow screen's overflow takes them (the ☰ menu has them)
        bar.addAction(hold.toggle)
        full.append(hold.toggle)
        modes = bar.addWidget(hold.modes)
        modes.setVisible(False)
        hold.changed.connect(modes.setVisible)
    for combo in bar.findChildren(QComboBox):     # never squeezed to a cut text: a full bar overflows instead
        combo.setSizePolicy(QSizePolicy.Fixed, combo.sizePolicy().verticalPolicy())
    return bar, menu_action, Brief(bar, full)


class Brief:
    """Presentation mode's toolbar: the normal layout's only actions taken off the bar (those in a
    menu too are taken off, not hidden, so the Menu button's menus keep them) and put back."""

    def __init__(self, bar, actions):
        self.bar, self.actions = bar, actions
        self.in_menus = {a for a in actions if any(isinstance(o, QMenu) for o in a.associatedObjects())}
        self.after = {a: bar.actions()[bar.actions().index(a) + 1] for a in self.in_menus}
        self.on = False

    def set(self, on):
        if on == self.on:
            return
        self.on = on
        for action in self.actions:
            if action not in self.in_menus:
                action.setVisible(not on)
            elif on:
                self.bar.removeAction(action)
            else:
                self.bar.insertAction(self.after[action], action)

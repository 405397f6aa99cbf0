"""The window's two layouts as data, each built whole from the table of panels (panels.py).

A layout is columns of stacks beside the image: a stack is the panels whose row names it, tabbed
in the table's order. Presentation mode is a layout of its own, not changes made to the normal one
and undone later: switching builds the other layout from the table, with its own type size, and
the normal layout the user arranged (docks moved, resized, closed) comes back as it was. What is
saved at quit is always the normal layout, so no start inherits presentation mode.

The functions below work on a QMainWindow through Qt's own API only; Layouts is the part of the
main window that switches between them.
"""
from dataclasses import dataclass

from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QApplication, QMenu, QTabBar, QToolBar, QWidget

STATE_VERSION = 3          # saveState's version: a state saved by an older window is not restored
FIT_MS = 3000              # how long after a switch of layout, or the first show, its shares fit the window


@dataclass(frozen=True)
class Column:
    area: Qt.DockWidgetArea
    stacks: tuple              # ((stack name, share of the column's height), ...), top to bottom
    width: float = 0.0         # share of the window's width; 0: what the image's square leaves


@dataclass(frozen=True)
class Layout:
    name: str                  # the panels' field that names their stack ("normal", "presentation")
    columns: tuple
    points: int = 0            # the window's type size; 0: the application's
    toolbar_points: int = 0    # the toolbar's and the tab bars', where it differs (one row must fit)
    full_screen: bool = False
    bars: bool = True          # the menu bar, the status bar and the docks' title bars


NORMAL = Layout("normal", (
    Column(Qt.LeftDockWidgetArea, (("objects", 0.26), ("properties", 0.74)), width=0.22),
    Column(Qt.RightDockWidgetArea, (("text", 0.60), ("pixel", 0.40)), width=0.25)))
# The image as tall as the screen allows and square; one column beside it, the sliders and the
# inspected pixel's board and side view as its tabs (in 18-point type a 1280 x 800 screen has no
# room for ka to kr above 12 lines of the board). The menus are in the toolbar's Menu button.
PRESENTATION = Layout("presentation", (Column(Qt.RightDockWidgetArea, (("column", 1.0),)),),
                      points=18, toolbar_points=14, full_screen=True, bars=False)


def font(layout):
    f = QFont(QApplication.font())
    if layout.points:
        f.setPointSize(layout.points)
    return f


def arrange(main, layout, docks, stacks):
    """Place every dock as `layout` says; stacks: panel name -> its stack in this layout (None: hidden)."""
    for dock in docks.values():
        main.removeDockWidget(dock)
    groups = []
    for column in layout.columns:         # each stack's first dock placed, before any is tabbed:
        above = None                      # Qt adds a dock split off a tabbed one as a tab instead
        for stack, _share in column.stacks:
            group = [docks[name] for name, s in stacks.items() if s == stack]
            if not group:
                continue
            if above is None:
                main.addDockWidget(column.area, group[0])
            else:
                main.splitDockWidget(above, group[0], Qt.Vertical)
            group[0].show()
            groups.append(group)
            above = group[0]
    for group in groups:
        for dock in group[1:]:
            main.tabifyDockWidget(group[0], dock)
            dock.show()
        group[0].raise_()
    for dock in docks.values():
        dock.setTitleBarWidget(None if layout.bars else QWidget())     # an empty widget: no title bar
    set_font(main, font(layout))
    for bar in main.findChildren(QToolBar):
        bar.setFont(bar_font(layout))
    main.menuBar().setVisible(layout.bars)
    main.statusBar().setVisible(layout.bars)


def bar_font(layout):
    """The type of the toolbar and the docks' tab bars: one row of each fits the screen."""
    f = font(layout)
    if layout.toolbar_points:
        f.setPointSize(layout.toolbar_points)
    return f


def whole_tab_titles(main, layout):
    """Tabbed docks show their whole titles, with scroll buttons when they do not all fit (Qt's
    default cuts every title to a few letters); the tab bars are made anew by each arrangement."""
    for bar in main.findChildren(QTabBar):
        bar.setElideMode(Qt.ElideNone)
        bar.setUsesScrollButtons(True)
        bar.setFont(bar_font(layout))


def set_font(main, f):
    """The type size of the whole window: its widgets, and its menus, which are windows of their own
    and do not take their parent's font."""
    main.setFont(f)
    for menu in main.findChildren(QMenu):
        menu.setFont(f)


def fit(main, layout, docks, stacks, shares=None, widths=True):
    """The columns' widths and their stacks' heights as the layout shares them out (`shares`: a
    stack's share of its column's height where the window gives it another one)."""
    shares = shares or {}
    width, height = main.width(), main.height()
    bars = sum(w.height() for w in (main.menuBar(), main.statusBar()) if w.isVisible())
    bars += sum(bar.height() for bar in main.findChildren(QToolBar) if bar.isVisible()
                and main.toolBarArea(bar) in (Qt.TopToolBarArea, Qt.BottomToolBarArea))
    image_side = height - bars
    firsts, column_widths = [], []
    for column in layout.columns:
        groups = [[docks[n] for n, s in stacks.items() if s == stack] for stack, _ in column.stacks]
        heads = [(g[0], shares.get(stack, share)) for g, (stack, share) in zip(groups, column.stacks) if g]
        if not heads:
            continue
        firsts.append(heads[0][0])
        column_widths.append(int(column.width * width) if column.width else max(320, width - image_side - 8))
        main.resizeDocks([d for d, _ in heads], [int(share * image_side) for _, share in heads], Qt.Vertical)
    if widths:
        main.resizeDocks(firsts, column_widths, Qt.Horizontal)


class Layouts:
    """What the main window (a QMainWindow) does with its layouts: build one, fit its shares to the
    window's size for a moment after a switch or the first show (full screen and the window
    manager resize later), and keep the normal one for the next start."""

    def keep_layouts(self, docks, panels, menu_button):
        self.layout_docks, self.layout_panels, self.menu_button = docks, panels, menu_button
        self.layout_now, self.normal_saved = NORMAL, None
        self.fitting = None                   # (layout, stacks) whose shares the next resizes fit
        self.stack_shares = {}                # stack -> its share, where the window gives it another
        self.fit_time = QTimer(self)
        self.fit_time.setSingleShot(True)

    def set_layout(self, layout):
        """Build `layout` from the table of panels; leaving the normal one keeps how it was arranged."""
        if self.layout_now is NORMAL and layout is not NORMAL:
            self.normal_saved = (self.saveGeometry(), self.saveState(STATE_VERSION), self.windowState())
        stacks = {name: getattr(p, layout.name) for name, p in self.layout_panels.items()}
        arrange(self, layout, self.layout_docks, stacks)
        self.menu_button.setVisible(not layout.bars)
        self.layout_now, self.fitting = layout, (layout, stacks)
        self.fit_time.start(FIT_MS)
        if layout.full_screen:
            self.showFullScreen()
        elif self.normal_saved is not None:            # back to the normal layout as it was arranged
            _geometry, state, window_state = self.normal_saved
            self.normal_saved, self.fitting = None, None
            self.setWindowState(window_state)          # Qt gives back the geometry it had before
            self.restoreState(state, STATE_VERSION)
        QTimer.singleShot(0, self.fit_layout)
        QTimer.singleShot(0, lambda: whole_tab_titles(self, layout))

    def fit_layout(self):
        if self.fitting is not None:
            layout, stacks = self.fitting
            fit(self, layout, self.layout_docks, stacks, self.stack_shares)

    def share_stack(self, stack, share):
        """Give a stack of the normal layout another share of its column (None: the layout's own)."""
        if share is None:
            self.stack_shares.pop(stack, None)
        else:
            self.stack_shares[stack] = share
        if self.layout_now is NORMAL:
            stacks = {name: p.normal for name, p in self.layout_panels.items()}
            fit(self, NORMAL, self.layout_docks, stacks, self.stack_shares, widths=False)   # the user's widths kept

    def resizeEvent(self, event):
        super().resizeEvent(event)
        if self.fit_time.isActive():
            QTimer.singleShot(0, self.fit_layout)

    def shown_first(self):
        whole_tab_titles(self, self.layout_now)
        if self.fitting is not None:
            self.fit_time.start(FIT_MS)        # the window manager may size it once it is mapped

    def restore_layout(self, settings):
        geometry, state = settings.value("geometry"), settings.value("state")
        if geometry is not None:
            self.restoreGeometry(geometry)
        if state is not None and self.restoreState(state, STATE_VERSION):
            self.fitting = None                # the user's own arrangement

    def save_layout(self, settings):
        geometry, state, _ = self.normal_saved or (self.saveGeometry(), self.saveState(STATE_VERSION), None)
        settings.setValue("geometry", geometry)
        settings.setValue("state", state)

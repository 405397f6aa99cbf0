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
from PySide6.QtGui import QFont, QFontMetrics
from PySide6.QtWidgets import QApplication, QMenu, QTabBar, QToolBar, QWidget

STATE_VERSION = 4          # saveState's version: a state saved by an older window is not restored
FIT_MS = 3000              # how long after a switch of layout, or the first show, its shares fit the window
REFIT_MS = 40              # a fitted column is fitted this long after its text or its panels change


@dataclass(frozen=True)
class Column:
    area: Qt.DockWidgetArea
    stacks: tuple              # ((stack name, share of the column's height), ...), top to bottom
    width: float = 0.0         # share of the window's width; 0: what the image's square leaves
    image: float = 0.0         # with width 0: the image's side at most this share of the window's width
    fitted: tuple = ()         # stacks as tall as their whole text (their widgets' height_for and
                               # set_points), in the layout's type or smaller; the last stack has the rest
    rest: int = 0              # the least height (px) the last stack keeps
    least: tuple = ()          # ((stack name, px), ...): stacks never shorter than this, the others giving way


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
    Column(Qt.RightDockWidgetArea, (("text", 0.60), ("pixel", 0.40)), width=0.25,
           least=(("pixel", 352),))))      # the side view and the derivation 300 px tall at 1280 x 800
# A lesson step whole, as a presenter view shows a slide: the image square, 0.535 of the width
# (659 px at 1280 x 800, 826 at 1600 x 1000, measured by window-sizes); beside it one column: the step's notes (title,
# do, point, the next step's title), the clicked pixel's board (its primary hit's lines), each as
# tall as its whole text in the largest type that fits (18 pt down to 11), and under them the
# sliders, the side view, the algorithm and the derivation as tabs. The menus are in the toolbar's
# Menu button; the message line is under the image.
PRESENTATION = Layout("presentation", (Column(Qt.RightDockWidgetArea, (("notes", 0.0), ("board", 0.0), ("column", 1.0)),
                                              image=0.535, fitted=("notes", "board"), rest=160),),
                      points=18, toolbar_points=14, full_screen=True, bars=False)
SMALLEST_FITTED = 11       # pt: the least type of a fitted stack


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
    main.statusBar().setVisible(layout.bars)      # (the message line is under the image in both)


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
    stack's share of its column's height where the window gives it another one); a column's
    fitted stacks as tall as their text."""
    shares = shares or {}
    width, height = main.width(), main.height()
    bars = sum(w.height() for w in (main.menuBar(), main.statusBar()) if w.isVisible())
    bars += sum(bar.height() for bar in main.findChildren(QToolBar) if bar.isVisible()
                and main.toolBarArea(bar) in (Qt.TopToolBarArea, Qt.BottomToolBarArea))
    image_side = height - bars
    firsts, column_widths, heights = [], [], []
    for column in layout.columns:
        groups = [[docks[n] for n, s in stacks.items() if s == stack and not docks[n].isHidden()]
                  for stack, _ in column.stacks]
        heads = [(g[0], stack, shares.get(stack, share)) for g, (stack, share) in zip(groups, column.stacks) if g]
        if not heads:
            continue
        firsts.append(heads[0][0])
        side = min(image_side, column.image * width) if column.image else image_side
        column_width = int(column.width * width) if column.width else max(320, int(width - side - 8))
        column_widths.append(column_width)
        if column.fitted:
            least = max([column.rest] + [d.minimumSizeHint().height() for d in groups[-1]])     # the tabs' floor
            tabs = QFontMetrics(bar_font(layout)).height() + 16 if len(groups[-1]) > 1 else 0    # their tab bar
            sizes = fitted_heights(column, heads, column_width, image_side - tabs, layout.points, least)
        else:
            sizes = floored([int(share * image_side) for _, _, share in heads], [stack for _, stack, _ in heads],
                            dict(column.least))
        heights.append(([d for d, _, _ in heads], sizes))
    if widths:                            # the widths first: a column's new width moves its heights
        main.resizeDocks(firsts, column_widths, Qt.Horizontal)
    for column_docks, sizes in heights:
        main.resizeDocks(column_docks, sizes, Qt.Vertical)


def floored(sizes, stacks, least):
    """`sizes` with each stack at least its `least` px, the other stacks shorter in proportion."""
    sizes = list(sizes)
    for k, stack in enumerate(stacks):
        extra = least.get(stack, 0) - sizes[k]
        others = [i for i in range(len(sizes)) if i != k]
        total = sum(sizes[i] for i in others)
        if extra > 0 and total > extra:
            sizes[k] += extra
            for i in others:
                sizes[i] -= int(extra * sizes[i] / total)
    return sizes


def fitted_heights(column, heads, width, height, points, least):
    """The heights of a column whose fitted stacks show their whole text: the largest type from
    `points` down to SMALLEST_FITTED that leaves the last stack `least` px, set on them."""
    fitted = [dock.widget() for dock, stack, _ in heads if stack in column.fitted]
    room = height - least - 6 * len(heads)
    inner = width - 24                 # the dock's frame and the label's margins, with room to spare

    def total(p):
        return sum(w.height_for(inner, p) for w in fitted)
    size = points
    while size > SMALLEST_FITTED and total(size) > room:
        size -= 0.5
    for w in fitted:
        w.set_points(size)
    sizes = [int(dock.widget().height_for(inner, size)) + 4 if stack in column.fitted else 0
             for dock, stack, _ in heads]
    rest = max(least, height - sum(sizes) - 6 * len(heads))
    return [s or rest for s in sizes]


class Layouts:
    """What the main window (a QMainWindow) does with its layouts: build one, fit its shares to the
    window's size for a moment after a switch or the first show (full screen and the window
    manager resize later), and keep the normal one for the next start."""

    def keep_layouts(self, docks, panels, menu_button, models):
        self.layout_docks, self.layout_panels, self.menu_button = docks, panels, menu_button
        self.layout_models = models           # what a panel's `wanted` asks
        self.layout_now, self.normal_saved = NORMAL, None
        self.fitting = None                   # (layout, stacks) whose shares the next resizes fit
        self.stack_shares = {}                # stack -> its share, where the window gives it another
        self.fit_time = QTimer(self)
        self.fit_time.setSingleShot(True)
        self.refit = QTimer(self)             # a fitted column fitted again once Qt has laid out a change
        self.refit.setSingleShot(True)
        self.refit.setInterval(REFIT_MS)
        self.refit.timeout.connect(self.fit_layout)

    def set_layout(self, layout):
        """Build `layout` from the table of panels; leaving the normal one keeps how it was arranged."""
        if self.layout_now is NORMAL and layout is not NORMAL:
            self.normal_saved = (self.saveGeometry(), self.saveState(STATE_VERSION), self.windowState())
        stacks = {name: getattr(p, layout.name) for name, p in self.layout_panels.items()}
        arrange(self, layout, self.layout_docks, stacks)
        self.layout_now = layout
        self.show_wanted()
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

    def show_wanted(self):
        """The panels shown only while wanted (a lesson's notes, a clicked pixel's board), shown or
        hidden as the models are now, where this layout places them; a fitted column fitted again."""
        for name, panel in self.layout_panels.items():
            if panel.wanted is not None and getattr(panel, self.layout_now.name) is not None:
                self.layout_docks[name].setVisible(panel.wanted(self.layout_models))
        if any(c.fitted for c in self.layout_now.columns):
            self.refit.start()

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
        if self.fit_time.isActive() or self.layout_now is not NORMAL:     # presentation: always fitted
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

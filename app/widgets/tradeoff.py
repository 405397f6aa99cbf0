"""Speed against accuracy for the scene being edited: the time and the error of each method
(precision and intersection, antialiasing, progressive passes, max_trace_level), as `rayscope
bench` charts its fixed scenes, with the window's current method marked.

The numbers come from core.lab.bench.scene_sweep at 64 x 64, measured in a background thread once
the scene has been still for SETTLE_MS (never while a slider is held), and only while the dock is
shown: no work for a chart nobody looks at. Until a new measurement is in, the chart says it is
stale. The chart is matplotlib's own Qt canvas. Each point is named beside it ("textbook
float32", "aa 4x4", ...), the names placed by labels.py as every drawing's labels are: none over
another or over a point, inside the axes, a thin leader where a name had to move.
"""
import threading
import time

from PySide6.QtCore import QThread, QTimer, Signal
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

from rayscope.app.widgets import labels as placer
from rayscope.app.widgets.lazy_canvas import LazyCanvas, LazyChart
from rayscope.app.widgets.plots import on_screen
from rayscope.core.lab.bench import scene_sweep
from rayscope.core.lab.bench_report import ERROR_FLOOR

SETTLE_MS = 1500
DENSITY = 64
COLORS = {"precision": "tab:blue", "antialiasing": "tab:orange", "progressive": "tab:green",
          "max_trace_level": "tab:red"}


class Measure(QThread):
    measured = Signal(int, object)       # generation, rows

    def __init__(self, generation, scene, parent=None):
        super().__init__(parent)
        self.generation, self.scene = generation, scene
        self.stop = threading.Event()

    def run(self):
        rows = scene_sweep(self.scene, DENSITY, self.stop.is_set)
        if rows and not self.stop.is_set():
            self.measured.emit(self.generation, rows)


class Tradeoff(LazyChart, QWidget):
    def __init__(self, document, render, dragging, parent=None):
        super().__init__(parent)
        self.document, self.render, self.dragging = document, render, dragging
        self.note = QLabel("Measured when the scene has been still for a moment")
        self.note.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.addWidget(self.note)
        self.lazy = LazyCanvas(layout, (4, 5))          # matplotlib imported when first drawn
        self.rows, self.generation, self.measured_generation = None, 0, -1
        self.job = None
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(SETTLE_MS)
        self.timer.timeout.connect(self.measure)
        document.sceneChanged.connect(self._scene_changed)
        render.readyChanged.connect(lambda ready: self._stale() and self.timer.start())

    def _scene_changed(self, scene):
        self.generation += 1
        if self.rows is not None:
            self.note.setText("Stale: the scene changed; measuring again once it is still")
        if self.job is not None:
            self.job.stop.set()
        self.timer.start()

    def stop(self):
        """At the window's close: no measurement outlives the window (a running QThread would abort)."""
        self.timer.stop()
        if self.job is not None:
            self.job.stop.set()
            self.job.wait()

    def _stale(self):
        return self.measured_generation != self.generation

    def shown(self):
        """On screen: a dock in a tab that is not selected still says isVisible()."""
        return on_screen(self)

    def visibility_changed(self, visible):
        """The dock's tab was selected (or the dock shown): measure if the chart is stale."""
        if visible and self._stale():
            self.timer.start(200)

    def measure(self):
        scene = self.document.scene
        if scene is None or not self.shown() or not self.render.is_ready:
            return                                  # the tab selected or the kernels ready start it again
        if self.dragging() or (self.job is not None and self.job.isRunning()):
            self.timer.start()
            return
        self.note.setText(f"Measuring {DENSITY} x {DENSITY}…")
        self.job = Measure(self.generation, scene, self)
        self.job.measured.connect(self._measured)
        self.job.start(QThread.LowPriority)

    def _measured(self, generation, rows):
        if generation != self.generation:
            return
        self.rows, self.measured_generation = rows, generation
        self.note.setText(f"This scene at {DENSITY} x {DENSITY}, measured {time.strftime('%H:%M:%S')}; "
                          f"the ring is the window's method")
        self.draw()

    def current(self):
        """The label of the window's method among the rows' ('float64 robust', ...)."""
        method, precision = self.render.method
        return f"{precision} {method}"

    def draw(self):
        self.figure.clear()
        self.figure.set_layout_engine("constrained")
        top, bottom = self.figure.subplots(2, 1)
        panels = ((top, "rmse", "RMSE against float64 robust\n8x8 samples, depth 8", self.rows),
                  (bottom, "rmse_vs_default", "RMSE against the default\n(float64 robust, 1 sample)",
                   [r for r in self.rows if r["group"] != "antialiasing"]))
        for ax, key, title, rows in panels:
            for group in dict.fromkeys(r["group"] for r in rows):
                pts = [r for r in rows if r["group"] == group]
                ax.scatter([r["ms"] for r in pts], [max(r[key], ERROR_FLOOR) for r in pts], s=18,
                           color=COLORS[group], label=group, zorder=3)
            now = [r for r in rows if r["method"] == self.current()]
            ax.scatter([r["ms"] for r in now], [max(r[key], ERROR_FLOOR) for r in now], s=140,
                       facecolors="none", edgecolors="black", linewidths=1.5, zorder=4)
            ax.set_xscale("log")
            ax.set_yscale("log")
            from matplotlib.ticker import NullFormatter
            ax.xaxis.set_minor_formatter(NullFormatter())   # a span under a decade would label its minor ticks
            ax.set_title(title, fontsize=8)
            ax.set_xlabel("kernel time, ms", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(True, which="both", alpha=0.25)
        top.legend(fontsize=7, loc="lower left")
        self.figure.canvas.draw()                  # the layout settles: the points' places are known
        self.figure.set_layout_engine("none")      # and stay where they are while the names are added
        self.named = []
        for ax, key, title, rows in panels:
            self.named += name_points(ax, [(point_name(r["method"]), r["ms"], max(r[key], ERROR_FLOOR), COLORS[r["group"]])
                                           for r in rows])
        self.canvas.draw_idle()


def point_name(method):
    """A method's name as the window's Method menu says it: "float32 naive" is "textbook float32"."""
    parts = method.split()
    if len(parts) == 2 and parts[1] in ("robust", "naive"):
        return f"{'textbook' if parts[1] == 'naive' else 'robust'} {parts[0]}"
    return method


def name_points(ax, points, fontsize=6.5):
    """Each point's name beside it, placed by labels.place in the figure's pixels (y down there);
    a name that finds no room is left out. Returns [(name, (x, y, w, h) in figure pixels)]."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    height = fig.bbox.height
    box = ax.get_window_extent(renderer)
    view = (box.x0, height - box.y1, box.width, box.height)
    legend = ax.get_legend()
    clear = []
    if legend is not None:
        lb = legend.get_window_extent(renderer)
        clear.append((lb.x0, height - lb.y1, lb.width, lb.height))
    anchors, sizes = [], []
    for name, x, y, _ in points:
        px, py = ax.transData.transform((x, y))
        anchors.append((px, height - py))
        clear.append(placer.point_box((px, height - py), 4))
        probe = ax.text(0, 0, name, fontsize=fontsize)
        extent = probe.get_window_extent(renderer)
        probe.remove()
        sizes.append((extent.width + 2, extent.height + 1))
    labels = [placer.Label(w, h, a, prefer=(1, -1), gap=4) for (w, h), a in zip(sizes, anchors)]
    out = []
    for (name, x, y, color), spot in zip(points, placer.place(labels, view, clear)):
        if spot is None:
            continue
        bx, by, bw, bh = spot.box
        centre = (bx + bw / 2, height - (by + bh / 2))
        arrow = dict(arrowstyle="-", color=color, lw=0.6, shrinkA=0, shrinkB=3) if spot.leader else None
        ax.annotate(name, (x, y), xytext=centre, textcoords="figure pixels", fontsize=fontsize, ha="center",
                    va="center", color="black", arrowprops=arrow, zorder=5)
        out.append((name, spot.box))
    return out

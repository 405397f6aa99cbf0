"""Two plots of the clicked pixel, with matplotlib's Qt canvas.

The scanline profile: the clicked pixel's row, the unclamped intensity along x (luminance) split
into the terms, stacked, the clicked column marked and the clamp at 1 drawn: diffuse falls off as
cos θ across a sphere, the highlight is narrow for a large n. It reads the render's own terms
(core.kernels render_terms, the Show views' array).

The Phong lobe: max(cos α, 0)^n against α for the clicked hit's n (a few other n faded), with the
clicked pixel's α, the angle between R and V, marked for each light.
"""
import math

import numpy as np
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

from rayscope.app.widgets.lazy_canvas import LazyCanvas, LazyChart
from rayscope.core.explain.constructions import STACKED, lobe, profile

COLORS = {"ambient": "tab:gray", "diffuse": "tab:green", "specular": "gold", "transmitted": "tab:cyan",
          "mirror": "tab:orange", "background": "tab:blue"}


def on_screen(widget):
    """Shown and not behind another tab (a tabbed dock's widget that is not selected says isVisible)."""
    return widget.isVisible() and not widget.visibleRegion().isEmpty()


class _Plot(LazyChart, QWidget):
    def __init__(self, hint, parent=None):
        super().__init__(parent)
        self.note = QLabel(hint)
        self.note.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.addWidget(self.note)
        self.lazy = LazyCanvas(layout, (4, 3))          # matplotlib imported when first drawn

    def shown(self):
        return on_screen(self)

    def scale(self):
        """Type sizes follow the window's (presentation mode is larger)."""
        return max(1.0, self.window().font().pointSize() / 11)


class Profile(_Plot):
    def __init__(self, parent=None):
        super().__init__("Click a pixel: its row's terms along x", parent)
        self.curves = None

    def show_row(self, terms, pixel):
        i, j = pixel
        self.curves = profile(terms, j)
        size = self.scale()
        self.figure.clear()
        ax = self.figure.subplots()
        xs = np.arange(terms.shape[1])
        ax.stackplot(xs, *[self.curves[t] for t in STACKED], labels=STACKED,
                     colors=[COLORS[t] for t in STACKED], alpha=0.85)
        ax.axhline(1.0, color="black", lw=1, ls="--", label="clamp at 1")
        ax.axvline(i, color="red", lw=1.2, label=f"column {i}")
        ax.set_xlim(0, len(xs) - 1)
        ax.set_xlabel("x (pixel column)", fontsize=8 * size)
        ax.set_ylabel("unclamped luminance", fontsize=8 * size)
        ax.set_title(f"row {j}: the terms stacked", fontsize=9 * size)
        ax.tick_params(labelsize=7 * size)
        ax.legend(fontsize=6 * size, loc="upper right")
        self.note.setText(f"Row {j} of the image, the terms stacked (luminance); the clicked column in red")
        self.canvas.draw_idle()


class Lobe(_Plot):
    def __init__(self, parent=None):
        super().__init__("Click a pixel on a sphere: (R·V)^n against the angle α between R and V", parent)
        self.marks = None

    def show_tree(self, tree):
        hit = tree.ray.hit
        if hit is None:
            return
        n = hit.finish.n
        size = self.scale()
        self.marks = [(light.light, math.degrees(math.acos(max(-1.0, min(1.0, light.RdotV)))))
                      for light in tree.ray.lights if light.RdotV is not None]
        self.figure.clear()
        ax = self.figure.subplots()
        alphas = np.linspace(0, 90, 361)
        for other, height in ((1, 0.8), (10, 0.6), (100, 0.4), (1000, 0.2)):
            if other != n:                       # labelled where the faded curve crosses `height`
                ax.plot(alphas, lobe(other, alphas), color="gray", alpha=0.35, lw=1)
                ax.annotate(f"n = {other}", (math.degrees(math.acos(height ** (1 / other))), height),
                            fontsize=6 * size, color="gray", xytext=(3, 0), textcoords="offset points")
        ax.plot(alphas, lobe(n, alphas), color="tab:orange", lw=2, label=f"n = {n:g}")
        for k, alpha in self.marks:
            ax.axvline(alpha, color="tab:red", lw=1, ls="--")
            ax.annotate(f"light {k}: α = {alpha:.1f}°\n(R·V)^n = {lobe(n, alpha):.3g}", (alpha, lobe(n, alpha)),
                        fontsize=7 * size, xytext=(4, 8), textcoords="offset points")
        ax.set_xlim(0, 90)
        ax.set_ylim(0, 1.05)
        ax.set_xlabel("α, the angle between R and V (degrees)", fontsize=8 * size)
        ax.set_ylabel("max(cos α, 0)^n", fontsize=8 * size)
        ax.tick_params(labelsize=7 * size)
        ax.legend(fontsize=7 * size)
        self.note.setText(f"The Phong lobe of sphere {hit.sphere} (n = {n:g}); the clicked pixel's α per light")
        self.canvas.draw_idle()

"""A chart's matplotlib figure on its Qt canvas, made the first time the chart draws: importing
matplotlib and its Qt backend took 1.1 s of every window's start, and a chart is drawn only when
its tab is on screen. Until then a blank widget holds the canvas's place in the layout."""
from PySide6.QtWidgets import QWidget


class LazyCanvas:
    def __init__(self, layout, figsize):
        self.layout, self.figsize = layout, figsize
        self.place = QWidget()
        layout.addWidget(self.place, 1)
        self.figure = self.canvas = None

    def made(self):
        """(figure, canvas), made now where they are not yet."""
        if self.figure is None:
            from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
            from matplotlib.figure import Figure
            self.figure = Figure(figsize=self.figsize, layout="constrained")
            self.canvas = FigureCanvasQTAgg(self.figure)
            self.layout.replaceWidget(self.place, self.canvas)
            self.place.deleteLater()
        return self.figure, self.canvas


class LazyChart:
    """A chart widget's figure and canvas, from its LazyCanvas `lazy`, made when first asked for."""

    @property
    def figure(self):
        return self.lazy.made()[0]

    @property
    def canvas(self):
        return self.lazy.made()[1]

"""Each preset's swatch: its material on presets.swatch_text's standard ball, SIZE pixels square,
as a menu icon.

A swatch is rendered on a thread of its own by the numpy renderer (core.render.numpy_renderer):
it needs no compiled kernel, and the window's own render may be in flight with the parallel
kernels, of which only one may run at a time. It is kept as a PNG in the app's cache folder,
named by a hash of its scene text (the preset's color and finish on the standard ball), so a
second start reads it from there and renders nothing; a changed preset has a new name.
"""
import hashlib
import os
import queue
import threading

from PySide6.QtCore import QObject, QStandardPaths, Signal
from PySide6.QtGui import QIcon, QImage, QPixmap

from rayscope.core.scene import presets as P

SIZE = 48          # pixels: the density of the swatch scene (a menu icon)
AA = 2             # samples per axis: a smooth edge at a small size


def cache_folder():
    """`swatches/` in the app's cache folder (~/.cache/Rayscope/Rayscope on Linux)."""
    return os.path.join(QStandardPaths.writableLocation(QStandardPaths.CacheLocation), "swatches")


def swatch_file(folder, text):
    """The PNG of the swatch scene `text` in `folder`: named by the text's hash."""
    return os.path.join(folder, hashlib.sha1(text.encode("utf-8")).hexdigest()[:20] + ".png")


def render_swatch(text, path):
    """Render the swatch scene `text` and save it at `path` (whole or not at all)."""
    from rayscope.core.render.numpy_renderer import render_numpy
    from rayscope.core.render.png import save_png
    from rayscope.core.scene.reader import read_scene
    os.makedirs(os.path.dirname(path), exist_ok=True)
    save_png(render_numpy(read_scene(text, "<swatch>").scene, aa=AA), path)


class Swatches(QObject):
    """icon(preset): its swatch icon, or None until it is ready (then `ready` says so)."""
    ready = Signal(str)                 # the name of the preset whose icon is ready
    _loaded = Signal(str, str, object)  # (name, swatch text, QImage or None) from the thread

    def __init__(self, folder=None, parent=None):
        super().__init__(parent)
        self.folder = folder or cache_folder()
        self.icons = {}                 # swatch text -> QIcon
        self.asked = set()              # swatch texts queued or done
        self.rendered = 0               # swatches rendered (not read from the cache) by this object
        self.failed = {}                # swatch text -> why it could not be made
        self.jobs = queue.Queue()
        self.thread = None
        self._loaded.connect(self._arrived)

    def text_of(self, preset):
        return P.swatch_text(preset, density=SIZE)

    def icon(self, preset):
        text = self.text_of(preset)
        if text in self.icons:
            return self.icons[text]
        self.ask(preset)
        return None

    def ask(self, preset):
        """Have the swatch of `preset` read from the cache or rendered, off the GUI thread."""
        text = self.text_of(preset)
        if text in self.asked:
            return
        self.asked.add(text)
        self.jobs.put((preset.name, text))
        if self.thread is None:
            self.thread = threading.Thread(target=self._work, name="rayscope-swatches", daemon=True)
            self.thread.start()

    def pending(self):
        return len(self.asked) - len(self.icons) - len(self.failed)

    # -- the thread ------------------------------------------------------------------------
    def _work(self):
        while True:
            name, text = self.jobs.get()
            path = swatch_file(self.folder, text)
            image = QImage(path) if os.path.exists(path) else QImage()
            if image.isNull():
                try:
                    render_swatch(text, path)
                    self.rendered += 1
                    image = QImage(path)
                except Exception as e:          # a swatch is decoration: its failure is a tooltip, never a crash
                    self.failed[text] = str(e)
                    image = None
            try:
                self._loaded.emit(name, text, image)
            except RuntimeError:                # the object is gone (its window closed): so is the work
                return

    def _arrived(self, name, text, image):
        if image is not None and not image.isNull():
            self.icons[text] = QIcon(QPixmap.fromImage(image))
        self.ready.emit(name)

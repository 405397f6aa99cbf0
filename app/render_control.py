"""Between the document and the render worker: every new scene is packed and requested (the
latest wins), and only the passes of the latest request reach the screen."""
import time

from PySide6.QtCore import QObject, Signal

from rayscope.core.errors import RayscopeError
from rayscope.core.render.limits import check_image_fits, window_bytes_per_pixel
from rayscope.core.render.renderer import REFERENCE

from rayscope.app.render_worker import RenderWorker


def prepare_figure(what):
    """The worker's "compiling, 12 s so far (estimate)" as the status bar says it."""
    return f"{what.removeprefix('compiling, ')}; the inspector answers meanwhile"


class RenderControl(QObject):
    imageReady = Signal(object, object)       # uint8 array, PassInfo (of the current request)
    termsReady = Signal(object)               # float32 terms of the current scene
    differenceReady = Signal(object, object)  # the method's full image and float64 robust's, of the current scene
    finished = Signal()                       # the last planned pass of the current scene is shown
    status = Signal(str, int)                 # a sentence for the message line, how long to show it (ms; 0: until the next)
    readyChanged = Signal(bool)
    # "compiling: k of N kernels ready" while the first start's kernels compile, "" once they are
    # ready: for a permanent widget of the status bar, which no other message replaces
    compileProgress = Signal(str)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self.worker = RenderWorker()
        self.worker.ready.connect(self._ready)
        self.worker.passDone.connect(self._pass_done)
        self.worker.termsDone.connect(self._terms_done)
        self.worker.differenceDone.connect(self._difference_done)
        self.worker.failed.connect(lambda line: self.status.emit(line, 0))
        self.worker.preparing.connect(self._preparing)
        self.compile_text = ""
        self.generation = 0
        self.shown_generation = 0
        self.is_ready = False
        self.want_terms = False
        self.want_difference = False
        self.method = REFERENCE
        self.done = False
        self.requested_at = None       # perf_counter of the latest request (for the benchmark)
        self.last_info = None
        self.last_image = None
        self.scene = None
        self.dragging = lambda: False  # whether a slider is held down (the window sets it)
        document.sceneChanged.connect(self.request)

    def can_inspect(self):
        """Whether a click on a pixel can be answered now: always while there is a scene (before
        the inspector's kernel is compiled, its own code runs uncompiled: core/render/inspect_now.py)."""
        return self.document.scene is not None

    def _preparing(self, k, n, what, compiling):
        from rayscope.core.render.prepare import progress_line
        compiling = compiling and k < n
        self.compile_text = f"{progress_line(k, n)}, {prepare_figure(what)}" if compiling else ""
        self.compileProgress.emit(self.compile_text)        # (the status bar's own label says it)

    def start(self):
        self.worker.start()

    def stop(self):
        self.worker.stop()

    def cancel(self):
        """Stop a long render where it is: the image keeps its last pass until the next edit."""
        self.worker.cancel()
        self.done = True
        self.status.emit("Render stopped: the image is its last pass; the next edit renders again", 0)

    def request(self, scene=None):
        scene = scene if scene is not None else self.document.scene
        if scene is None:
            return
        if self.scene is None or scene.camera.density != self.scene.camera.density:
            try:                 # (it reads the free memory: not at every slider event)
                check_image_fits(scene.camera.density,        # what the window holds, not a command
                                 window_bytes_per_pixel(len(scene.lights), self.want_terms, self.want_difference))
            except RayscopeError as e:
                self.status.emit(str(e), 0)
                return
        self.scene = scene
        self.generation += 1
        self.done = False
        self.requested_at = time.perf_counter()
        # before the kernels are ready the worker answers with numpy previews; it packs the scene
        # itself, once for the request it takes (a drag's edits come faster than its images)
        self.worker.request(self.generation, scene, self.want_terms, self.want_difference, self.dragging())

    def record_ahead(self, moved):
        """A slider was pressed; `moved`: the scene after its first step. Where that step changes
        shading only, or a few spheres, the worker records the rays now (once the render in hand
        is done), so that the drag's first move is shaded, or traced where the sphere moved, at
        once instead of waiting for the record."""
        if self.is_ready and self.scene is not None and moved is not None:
            self.worker.record_ahead(self.scene, moved)

    def set_want_terms(self, on):
        if on != self.want_terms:
            self.want_terms = on
            if on:
                self.request(self.scene)

    def set_want_difference(self, on):
        if on != self.want_difference:
            self.want_difference = on
            if on:
                self.request(self.scene)

    def set_method(self, method, precision):
        """The intersection and precision of every pass from now on (the reference stays float64 robust)."""
        self.method = (method, precision)
        self.worker.method = self.method
        self.request(self.scene)

    def aa(self):
        """None (as the time budget allows), 1 (off) or n."""
        return self.worker.schedule.aa

    def image_aa(self):
        """The antialiasing of the image on screen, samples per axis: the choice, or under auto
        (None) the last pass shown's (1 before any). A sweep from the window is made at it."""
        if self.aa() is not None:
            return self.aa()
        return self.last_info.aa if self.last_info is not None else 1

    def set_aa(self, aa):
        """Antialiasing: None as the time budget allows, 1 off, n an n x n pass after the full one."""
        self.worker.schedule.aa = aa
        self.request(self.scene)

    def _ready(self, seconds):
        self.is_ready = True
        self.compile_text = ""
        self.compileProgress.emit("")
        self.readyChanged.emit(True)
        self.status.emit(f"Renderer ready ({seconds:.1f} s to prepare)", 6000)
        # the kernels' image replaces a numpy preview on screen (a request still waiting is
        # rendered by the kernels anyway)
        if self.scene is not None and self.last_info is not None and self.last_info.preview:
            self.done = False
            self.worker.request(self.generation, self.scene, self.want_terms, self.want_difference)

    def _pass_done(self, image, info):
        # A pass of a request older than the image on screen is never shown; one of a newer
        # request than that is, even when later edits are already queued (a drag shows the
        # freshest full image there is rather than waiting for the last event's).
        if info.generation < self.shown_generation:
            return
        self.shown_generation = info.generation
        self.last_info, self.last_image = info, image
        self.imageReady.emit(image, info)
        if info.final and info.generation == self.generation:
            self.done = True
            self.finished.emit()

    def _difference_done(self, generation, image, reference):
        if generation == self.generation:
            self.differenceReady.emit(image, reference)

    def _terms_done(self, generation, terms):
        if generation == self.generation:
            self.termsReady.emit(terms)

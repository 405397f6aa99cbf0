"""`rayscope [--screenshot OUT.png [--inspect I J]] [SCENE]`: the desktop program.

With --screenshot the window renders offscreen when there is no display, waits for the final
pass, saves a picture of the whole window and exits 0. Errors are one line on stderr, exit 2.
"""
import argparse
import os
import sys
import tempfile

from rayscope.core.errors import RayscopeError, SceneError

SCREENSHOT_TIMEOUT_MS = 180_000
# the panels --view can raise (app/panels.py's table; not imported here, so that --help needs no Qt)
VIEWS = ("inspector", "side", "algorithm", "derivation", "profile", "lobe", "speed")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise RayscopeError(message)


def parse_args(argv):
    p = _Parser(prog="rayscope", description="The Rayscope desktop app.")
    p.add_argument("scene", nargs="?", help="scene file or example name (default: the lecture scene)")
    p.add_argument("--screenshot", metavar="OUT.png", help="save a screenshot of the window after the final pass, then exit")
    p.add_argument("--inspect", nargs=2, type=int, metavar=("I", "J"), help="click pixel (I, J) first (column, row)")
    p.add_argument("--presentation", action="store_true", help="start in presentation mode (large, full screen)")
    p.add_argument("--method", choices=["robust", "naive"], default="robust",
                   help="ray-sphere intersection: robust (default) or naive (the textbook quadratic)")
    p.add_argument("--precision", choices=["float64", "float32"], default="float64", help="geometry precision")
    p.add_argument("--view", choices=sorted(VIEWS), help="raise one panel before the screenshot: "
                   "inspector, side, algorithm, derivation, profile, lobe or speed (with --inspect for the pixel's ones)")
    p.add_argument("--step", type=int, metavar="K", help="with --view algorithm: show step K (from 1)")
    p.add_argument("--show", metavar="VIEW", help="start on one view: diffuse, specular, 'light 0', shadow, normals, depth, ...")
    p.add_argument("--whole-tree", action="store_true", help="draw the vectors at every hit of the clicked "
                   "pixel's tree (the toolbar's Whole tree)")
    p.add_argument("--pin", action="store_true", help="with --inspect: Pin Q at the clicked pixel's surface point")
    p.add_argument("--normalize", action="store_true", help="with --show: brighten the term view to white")
    p.add_argument("--grid", action="store_true", help="draw slide 25's pixel grid over the image")
    p.add_argument("--no-vectors", action="store_true", help="draw no vectors over the image (the pixel stays inspected)")
    p.add_argument("--no-legend", action="store_true", help="draw no legend (the key of what is drawn)")
    p.add_argument("--labels", metavar="LABELS.json", help="with --screenshot: write every text label drawn, "
                   "with its box in the screenshot's pixels, one entry per view drawn")
    p.add_argument("--aa", type=int, metavar="A", help="antialiasing: A x A samples per pixel (1: off; "
                   "default: as the time allows)")
    p.add_argument("--lesson", type=int, metavar="K", help="run the lecture's lesson from step K "
                   "(`rayscope lesson` lists its steps)")
    p.add_argument("--lesson-file", metavar="FILE", help="run a lesson of your own (docs/lesson-format.md), "
                   "from step --lesson K or 1")
    return p.parse_args(argv)


def check_lesson(args):
    """The lesson asked for, read and checked before the window opens: (path, step) or None."""
    if args.lesson is None and args.lesson_file is None:
        return None
    from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson
    path = args.lesson_file or LECTURE_LESSON
    steps = len(read_lesson(path).steps)
    number = args.lesson if args.lesson is not None else 1
    if not 1 <= number <= steps:
        raise RayscopeError(f"--lesson {number}: the lesson has steps 1 to {steps}")
    return path, number


def load_document_text(path):
    from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
    from rayscope.core.scene.reader import read_text
    from rayscope.core.scene.examples import scene_path
    if path is None:
        return LECTURE_TEXT, LECTURE_NAME, ""
    path = scene_path(path)
    return read_text(path), os.path.basename(path), os.path.abspath(path)


def run_app(argv):
    try:
        args = parse_args(list(argv))
        text, name, path = load_document_text(args.scene)
        if args.show:
            from rayscope.core.explain.term_views import resolve_view
            from rayscope.core.scene.reader import read_scene
            args.show = resolve_view(args.show, len(read_scene(text, args.scene or name).scene.lights))
        if args.screenshot:
            from rayscope.core.scene.reader import read_scene
            scene = read_scene(text, args.scene or name).scene      # a broken scene cannot be shot
            if args.inspect:
                from rayscope.core.explain.ray_tree import check_pixel
                check_pixel(scene, *args.inspect)
            if not args.screenshot.lower().endswith(".png"):
                raise RayscopeError(f"--screenshot needs a .png file name, found {args.screenshot!r}")
        elif args.labels:
            raise RayscopeError("--labels needs --screenshot")
        if args.aa is not None and not 1 <= args.aa <= 4:
            raise RayscopeError(f"--aa must be 1, 2, 3 or 4, found {args.aa}")
        args.lesson_at = check_lesson(args)
    except (SceneError, RayscopeError) as e:
        print(f"rayscope: {e}" if isinstance(e, RayscopeError) else str(e), file=sys.stderr)
        return 2
    if args.screenshot and not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        os.environ.setdefault("QT_QPA_PLATFORM", offscreen_screen())
    from rayscope.app.platform_check import platform_problem
    problem = platform_problem()
    if problem:
        print(problem, file=sys.stderr)
        return 2
    return _run(args, text, name, path)


SCREEN = (1600, 1000)      # the offscreen screen of a screenshot (a classroom projector's size)


def offscreen_screen():
    """Qt's offscreen platform with a SCREEN-sized screen, so that screenshots (presentation
    mode's full screen too) look the same on every machine."""
    import json
    config = os.path.join(tempfile.mkdtemp(prefix="rayscope-"), "screen.json")
    with open(config, "w", encoding="utf-8") as f:
        json.dump({"screens": [{"name": "screen", "x": 0, "y": 0, "width": SCREEN[0], "height": SCREEN[1],
                                "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]}, f)
    return f"offscreen:configfile={config}"


def make_app():
    from PySide6.QtGui import QFont
    from PySide6.QtWidgets import QApplication
    sys.setswitchinterval(0.001)      # hand the GIL to the render thread within 1 ms, not 5
    # The kernel's OpenMP threads sleep between passes instead of spinning for the next: spinning
    # took 0.8 of the 2 cores' 6 CPU-seconds in a 3-second drag from the window's own thread
    # (app/lab/bench_gui.py: 61-62 against 52-54 images a second). Read when OpenMP starts: before the
    # first parallel kernel, which in the window comes after this.
    os.environ.setdefault("OMP_WAIT_POLICY", "passive")
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("Rayscope")
    app.setOrganizationName("Rayscope")
    font = QFont(app.font())
    font.setPointSize(max(font.pointSize(), 11))
    app.setFont(font)
    return app


# the views that draw labels: (name in the JSON, how the window holds the widget)
LABELLED = (("image", lambda w: w.view), ("side", lambda w: w.panels["side"]),
            ("derivation", lambda w: w.panels["derivation"]))


def drawn_labels(window):
    """{"views": [{"name", "rect", "labels": [{"text", "box"}]}]}: what each view on screen drew at
    its last paint, in the window's pixels (the screenshot's)."""
    from PySide6.QtCore import QPoint
    views = []
    for name, widget_of in LABELLED:
        widget = widget_of(window)
        if not widget.isVisible() or widget.visibleRegion().isEmpty() or widget.window() is not window:
            continue                               # hidden, behind a tab, or floating outside the screenshot
        at = widget.mapTo(window, QPoint(0, 0))
        labels = [{"text": text, "box": [round(box.x() + at.x(), 2), round(box.y() + at.y(), 2),
                                         round(box.width(), 2), round(box.height(), 2)]}
                  for text, box in widget.drawn_labels]
        views.append({"name": name, "rect": [at.x(), at.y(), widget.width(), widget.height()], "labels": labels})
    return {"views": views}


def write_screenshot(window, path, labels=None):
    """The window's picture as PNG at `path`, and its labels' JSON at `labels` when given: both or
    neither, each written whole (core/files.py: a FIFO or a device is written into, never
    replaced). False, with its one line said, when they cannot be written."""
    import json

    from PySide6.QtCore import QBuffer, QByteArray, QIODevice

    from rayscope.core.files import write_all
    data = QByteArray()
    buffer = QBuffer(data)
    buffer.open(QIODevice.WriteOnly)
    if not window.grab().save(buffer, "PNG"):
        print(f"rayscope: {path}: cannot write the screenshot: it could not be encoded as PNG", file=sys.stderr)
        return False
    outputs = [(path, bytes(data), "the screenshot")]
    if labels:
        outputs.append((labels, json.dumps(drawn_labels(window), indent=1, ensure_ascii=False), "the labels"))
    try:
        write_all(outputs)
    except RayscopeError as e:
        print(f"rayscope: {e}", file=sys.stderr)
        return False
    return True


def command_line_look(args, look):
    """`look` (the window's at its start, or a lesson step's) with what the command line asks."""
    changes = {"method": args.method, "precision": args.precision} if (args.method, args.precision) != (
        "robust", "float64") or not args.lesson_at else {}
    for flag, key, value in ((args.presentation, "presentation", True), (args.whole_tree, "whole_tree", True),
                             (args.pin, "pin", True), (args.normalize, "normalize", True), (args.grid, "grid", True),
                             (args.no_vectors, "vectors", False), (args.no_legend, "legend", False)):
        if flag:
            changes[key] = value
    if args.show:
        changes["view"] = args.show
    if args.aa is not None:
        changes["aa"] = args.aa
    if args.inspect:
        changes["pixel"] = tuple(args.inspect)
    if args.view:
        changes["panel"] = args.view
    if args.step:
        changes["algorithm_step"] = args.step
    return look.but(**changes)


def _run(args, text, name, path):
    from PySide6.QtCore import QSettings, QTimer
    from rayscope.app.document import Document
    from rayscope.app.window import MainWindow
    app = make_app()
    settings = None
    if args.screenshot:             # a fresh layout, so handouts look the same everywhere
        settings = QSettings(os.path.join(tempfile.mkdtemp(prefix="rayscope-"), "s.ini"), QSettings.IniFormat)
    window = MainWindow(Document(text, name, path), settings)
    if args.screenshot:
        from rayscope.app.window import DEFAULT_SIZE
        window.resize(*DEFAULT_SIZE)          # whatever the screen, a handout has the same size
    if args.lesson_at:
        window.lesson.start(*args.lesson_at)      # its step's look; the options below over it
    look = command_line_look(args, window.look.read().but(scene=None))
    window.look.set(look)
    window.show()
    if not args.screenshot:
        from rayscope.app.recovery import offer
        QTimer.singleShot(0, lambda: offer(window.files, window.recovery))      # a crashed run's unsaved text, if any
        return app.exec()
    result = {"code": 1}

    def shoot():
        if not result.get("looked"):              # the panels laid out by now: the look once more
            window.look.set(look)
            result["looked"] = True
        app.processEvents()
        if args.view and not window.panel_drawn(args.view):
            QTimer.singleShot(200, shoot)               # a plot waits for its data (the terms, a measurement)
            return
        result["code"] = 0 if write_screenshot(window, args.screenshot, args.labels) else 2
        window.document.undo_stack.setClean()
        window.close()

    def timeout():
        print("rayscope: the render did not finish in time; no screenshot", file=sys.stderr)
        window.document.undo_stack.setClean()
        window.close()

    def final_pass():
        """Shoot the first final image that shows what was asked: on a first start the numpy
        preview's full-resolution image will do, unless a term view is shown (that needs the
        terms' kernel); a pixel is inspected at once either way."""
        info = window.render.last_info
        needs_kernels = window.display.showing_terms()   # numpy previews have no terms; the inspector runs uncompiled
        if result.get("shot") or (needs_kernels and not window.render.is_ready) or info.step != 1:
            return
        result["shot"] = True
        QTimer.singleShot(50, shoot)

    window.render.finished.connect(final_pass)
    QTimer.singleShot(SCREENSHOT_TIMEOUT_MS, timeout)
    app.exec()
    return result["code"]

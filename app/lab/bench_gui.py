"""Time the real window: `python3 -m rayscope.app.lab.bench_gui [--scene FILE] [--drag PATH]
[--density D]` (under a display or xvfb-run).

Measures (1) slider move -> first coarse image painted, (2) slider move -> full-resolution
image painted, (3) full-resolution images painted per second while a slider is dragged at
60 events per second, (4) the longest the event loop was blocked meanwhile. Without options, on
the lecture scene, three drags: on n (shading only: the window shades recorded rays again,
core/render/relight.py, from rays recorded at the slider's press), on kt (the rays' weights
change: shaded again too) and on eta (the rays change: every image is traced). With --scene the
window opens that file as `rayscope FILE` does, and its opening is timed (window construction
and the process's start -> the first image painted, and -> the first full image); with --drag
the single moves and one drag are made on that parameter path's slider (sphere[3].center[0]:
one sphere moved: its tree refitted, and only the pixels it changes traced, core/render/retrace.py). And where the time goes: the window's traced
full-resolution pass against `rayscope render --stats` on the same scene run in the same run
(a process of its own, one kernel call, as the issue's check takes it) and against the same
kernel call repeated back to back in this process (the machine's best pace), conversion to
QImage, painting, and the CPU time of each thread during the drag (and of the X server's
process, where it is found). Prints the machine and a Markdown table.
"""
import os
import statistics
import sys
import time


LECTURE_DRAGS = (("n", "sphere[0].finish.phong_size"), ("kt", "sphere[0].finish.transparent"),
                 ("eta", "sphere[0].finish.index"))
AXES = {"x": 0, "y": 1, "z": 2}


def parse_args(argv):
    import argparse
    p = argparse.ArgumentParser(prog="python -m rayscope.app.lab.bench_gui", description=(
        "Time the real window (under a display or xvfb-run): slider move -> first coarse image and -> full "
        "image, full images a second while a slider is dragged at 60 events a second, the longest event-loop "
        "block. Without options: the lecture scene at 300, drags on n, kt and eta of sphere[0]."))
    p.add_argument("--scene", metavar="FILE", help="a scene file (or an example's name) to open instead of the "
                   "lecture's; its opening is timed too (process start and window construction -> first image "
                   "painted, first full image painted)")
    p.add_argument("--drag", metavar="PATH", help="the parameter path whose slider is moved and dragged, as the "
                   "Properties rows name them: sphere[3].center[0], sphere[0].finish.index, light_source[0].position[1], "
                   "camera.location[2] (a component also as .x, .y, .z: sphere[3].center.x); default: n, kt and eta "
                   "of sphere[0], one drag each")
    p.add_argument("--open-only", action="store_true", help="with --scene: time the opening only (the first "
                   "image and the first full image), no moves or drags")
    p.add_argument("--density", type=int, metavar="D", help="the scene's density set to D (in the window's text, "
                   "as its field would) before it is timed")
    return p.parse_args(argv)


def slider_path(text):
    """`text` as paths.py writes it: a component named by its axis (center.x) by its index (center[0])."""
    head, dot, axis = text.rpartition(".")
    return f"{head}[{AXES[axis]}]" if dot and axis in AXES else text


def check_drag(scene, path):
    """The path's slider row exists for `scene` (a number with a slider), or a RayscopeError saying why."""
    from rayscope.app.widgets.params import TABLE
    from rayscope.core.errors import RayscopeError
    from rayscope.core.scene import paths
    p = paths.check(scene, path)
    fields = {param.field: param for param in TABLE.get(p.kind, ())}
    below = str(p)[len(p.key) + 1:]
    if below not in fields or fields[below].kind == "color":
        sliders = ", ".join(f for f, param in fields.items() if param.kind != "color")
        raise RayscopeError(f"{p} has no slider in the Properties panel (the {p.kind}'s sliders: {sliders})")
    return str(p)


def since_process_start():
    """Seconds since this process started (Linux, to 10 ms), or None elsewhere."""
    try:
        with open("/proc/self/stat") as f:
            started = int(f.read().rsplit(")", 1)[1].split()[19]) / os.sysconf("SC_CLK_TCK")
        with open("/proc/uptime") as f:
            return float(f.read().split()[0]) - started
    except (OSError, ValueError, AttributeError):
        return None


def open_document(args):
    """(document, the drags {what: path}) for the options; a missing file, a scene that does not
    read or a path it has no slider for is a RayscopeError or SceneError (one line)."""
    from rayscope.app.document import Document
    from rayscope.app.main import load_document_text
    from rayscope.core.errors import RayscopeError
    text, name, path = load_document_text(args.scene)
    document = Document(text, name, path)
    if document.error is not None:
        raise document.error
    if args.density is not None:
        if not 1 <= args.density <= 16384:
            raise RayscopeError(f"--density must be from 1 to 16384, found {args.density}")
        document.set_value("camera.density", args.density)
        document.undo_stack.setClean()            # (closing asks nothing)
    drags = dict(LECTURE_DRAGS) if args.drag is None else \
        {slider_path(args.drag): check_drag(document.scene, slider_path(args.drag))}
    if args.drag is None:
        for what, p in drags.items():
            check_drag(document.scene, p)
    return document, drags


def main(argv=None):
    args = parse_args(argv)
    started, at_start = since_process_start(), time.perf_counter()      # (the window's imports come after)
    from PySide6.QtCore import QSettings
    from rayscope.app.main import make_app
    from rayscope.app.window import MainWindow
    from rayscope.core.errors import RayscopeError, SceneError
    from rayscope.core.lab import machine
    import tempfile
    app = make_app()
    opened = time.perf_counter()
    try:
        document, drags = open_document(args)
    except (RayscopeError, SceneError) as e:
        print(f"bench_gui: {e}", file=sys.stderr)
        return 2
    settings = QSettings(os.path.join(tempfile.mkdtemp(), "s.ini"), QSettings.IniFormat)
    built = time.perf_counter()
    w = MainWindow(document, settings)
    w.show()
    probe = Probe(app, w)
    probe.wait(lambda: probe.paints, timeout=600)
    first_image = time.perf_counter()
    probe.wait(lambda: any(step == 1 for _, step, _ in probe.paints), timeout=600)
    first_full = time.perf_counter()
    print(f"Machine: {machine.describe()}")
    scene = document.scene
    print(f"Scene: {document.name}, {len(scene.spheres)} spheres, {len(scene.lights)} lights, density "
          f"{scene.camera.density}, {len(document.text) / 1e6:.1f} MB of text")
    opening = {"read": built - opened, "first": first_image - built, "full": first_full - built,
               "since start": None if started is None else started + first_image - at_start,
               "ready": w.render.is_ready}
    if args.open_only:
        report_opening(opening)
        w.document.undo_stack.setClean()
        w.close()
        return 0
    probe.wait(lambda: w.render.done and w.render.is_ready, timeout=600)   # the kernels, not numpy previews
    first_path = next(iter(drags.values()))
    row = slider_row(w, first_path)
    coarse, full, handled, arrived = [], [], [], []
    for k in range(30):                               # single slider moves, settled in between
        t0 = time.perf_counter()
        row.slider.setValue(300 + 10 * k)
        handled.append(time.perf_counter() - t0)
        gen = w.render.generation
        probe.wait(lambda: probe.painted_step(gen, 8) or probe.painted_step(gen, 1))
        coarse.append(probe.first_paint(gen) - t0)
        arrived.append(min(t for g, t in probe.arrivals if g == gen) - t0)
        probe.wait(lambda: probe.painted_step(gen, 1))
        full.append(probe.full_paint(gen) - t0)
        probe.wait(lambda: w.render.done)
    settled_infos = list(probe.infos)
    # the kernel alone just before the drag and just after: the machine's speed drifts by
    # up to 2x between minutes here, and the drag lies between the two
    alone_before = kernel_alone(w.render.worker, w.document.scene)
    stats = render_stats_ms(args)
    # one drag a path, each one slider event per display frame for 3 s, while a 1 ms timer watches
    # the loop: on the lecture's n and kt the window shades recorded rays again (relight.py), on
    # eta (and a position) every image is traced
    results = {}
    for what, p in drags.items():
        results[what] = drag(w, probe, slider_row(w, p))
    passes = {}
    for info in settled_infos:
        passes.setdefault((info.step, info.aa), []).append(info.seconds * 1000)
    print("passes (step, aa): median ms, count:",
          {k: (round(statistics.median(v), 1), len(v)) for k, v in sorted(passes.items())})
    print(f"slider event handled in the GUI thread: {statistics.median(handled) * 1000:.1f} ms; "
          f"first pass arrives in the GUI thread: {statistics.median(arrived) * 1000:.1f} ms (medians)")
    probe.wait(lambda: w.render.done, timeout=60)      # the window idle: its passes after the drag done
    alone = (alone_before, kernel_alone(w.render.worker, w.document.scene))
    stats += render_stats_ms(args)
    report(coarse, full, results, probe.convert, probe.paint_ms, alone, stats, first_path, scene,
           opening if args.scene else None)
    for what, d in results.items():
        print(f"CPU seconds of the threads during the {d['seconds']:.1f} s drag on {what}:",
              ", ".join(f"{name} ({n}) {s:.2f}" for name, (s, n) in sorted(d["cpu"].items(), key=lambda x: -x[1][0])
                        if s > 0.005))
    print(f"load average when done: {machine.load()}")
    w.document.undo_stack.setClean()
    w.close()
    return 0


def slider_row(w, path):
    """The Properties row of `path`, its object selected in the list first."""
    from rayscope.core.scene import paths
    w.objects.select_key(paths.parse(path).key)
    return w.properties.rows[path]


def drag(w, probe, row, seconds=3.0):
    """Drag `row`'s slider at one event per display frame; what reached the screen."""
    from PySide6.QtCore import QTimer
    probe.wait(lambda: w.render.done, timeout=60)
    probe.reset()
    probe.max_gap = 0.0
    events, start = [], time.perf_counter()
    timer = QTimer()
    timer.setInterval(16)
    relight, retrace = w.render.worker.relight, w.render.worker.retrace
    relight.record_seconds = retrace.record_seconds = None
    row.slider.setSliderDown(True)              # (a slider on shading: its rays are recorded now)

    def move():
        row.slider.setValue(200 + len(events) % 600)
        events.append(w.render.generation)
    timer.timeout.connect(move)
    before, x_before = thread_seconds(), x_server_seconds()   # (before the watch: finding Xvfb in /proc takes ms)
    timer.start()
    probe.watch_loop(True)
    probe.wait(lambda: time.perf_counter() - start > seconds, timeout=10)
    timer.stop()
    probe.watch_loop(False)
    cpu = {}                                          # name: [CPU seconds, threads of that name]
    for tid, (name, used_seconds) in thread_seconds().items():
        used = cpu.setdefault(name, [0.0, 0])
        used[0] += used_seconds - before.get(tid, (name, 0.0))[1]
        used[1] += 1
    if x_before is not None:                          # the display's own work, in its own process
        cpu["the X server"] = [x_server_seconds() - x_before, 1]
    row.slider.setSliderDown(False)
    took = time.perf_counter() - start
    full_frames = {g for g, step, aa in probe.paints if step == 1}
    full_passes = [info for info in probe.infos if info.step == 1 and info.aa == 1 and info.fraction == 1.0]
    return {"fps": len(full_frames) / took, "events": len(events) / took,
            "shown": len(full_frames & set(events)) / max(1, len(events)), "gap": probe.max_gap,
            "traced": [info.seconds for info in full_passes if not info.relight],
            "recorded": [info.seconds for info in full_passes if info.relight == "recorded"],
            "record": relight.record_seconds or retrace.record_seconds,
            "shaded": [info.seconds for info in full_passes if info.shaded],
            "retraced": [info.seconds for info in full_passes if info.relight == "retraced"], "cpu": cpu, "seconds": took}


def render_stats_ms(args, runs=3):
    """The kernel times `rayscope render --stats` prints (seconds) for the window's scene (the
    lecture's: --default), one process per run, the window idle meanwhile: what the issue
    compares the window with."""
    import re
    import subprocess
    import tempfile
    scene = ["--default"] if args.scene is None else [args.scene]
    density = [] if args.density is None else ["--density", str(args.density)]
    times = []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(runs):
            done = subprocess.run([sys.executable, "-m", "rayscope", "render", *scene, *density, "--stats",
                                   "-o", os.path.join(folder, "scene.png")], capture_output=True, text=True)
            found = re.search(r"samples/pixel, ([0-9.]+) ms,", done.stdout)
            if found:                   # (not when the kernels are not compiled: a numpy image)
                times.append(float(found.group(1)) / 1000)
    return times


def kernel_alone(worker, scene):
    """The full-resolution kernel call for the window's scene, made alone (the window idle) and
    back to back: the median of 15 after one untimed call. A call after a pause, as each of the
    window's passes and `render --stats` come, can take longer on some machines."""
    import numpy as np
    from rayscope.core.render.pack import pack
    from rayscope.core.render.renderer import render_part
    packed = pack(scene)
    image = np.zeros((packed.density, packed.density, 3), np.uint8)
    times = []
    for n in range(16):
        t = time.perf_counter()
        render_part(packed, image, 0, packed.density, 1, 1, *worker.method)
        if n:
            times.append(time.perf_counter() - t)
    return statistics.median(times)


def thread_seconds():
    """{thread id: (name, CPU seconds)} of this process's threads (Linux; else empty)."""
    out, tick = {}, os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    try:
        tids = os.listdir("/proc/self/task")
    except OSError:
        return out
    for tid in tids:
        try:
            with open(f"/proc/self/task/{tid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            with open(f"/proc/self/task/{tid}/comm") as f:
                name = f.read().strip()
        except OSError:
            continue
        out[tid] = (name, (int(fields[11]) + int(fields[12])) / tick)
    return out


def x_server_seconds():
    """The CPU seconds of the X server's process (Xvfb or Xorg; Linux), or None where none is found."""
    tick, total = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100, None
    try:
        pids = [p for p in os.listdir("/proc") if p.isdigit()]
    except OSError:
        return None
    for pid in pids:
        try:
            with open(f"/proc/{pid}/comm") as f:
                if f.read().strip() not in ("Xvfb", "Xorg"):
                    continue
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total = (total or 0.0) + (int(fields[11]) + int(fields[12])) / tick
    return total


class Probe:
    """Records when each pass reaches the screen, and how long the event loop goes unserved."""

    def __init__(self, app, window):
        self.app, self.w = app, window
        self.paints, self.paint_times, self.infos, self.arrivals = [], {}, [], []
        self.convert, self.paint_ms = [], []
        self.current = None
        self.max_gap, self._last_tick = 0.0, None
        self.ticker = None
        window.render.imageReady.connect(self._image)
        view = window.view
        original = view.paintEvent

        def paint(event):
            t = time.perf_counter()
            original(event)
            done = time.perf_counter()
            self.paint_ms.append((done - t) * 1000)
            if self.current is not None:
                self.paints.append(self.current)
                self.paint_times.setdefault(self.current, done)
                self.current = None
        view.paintEvent = paint
        set_array = view.set_array

        def timed(array):
            t = time.perf_counter()
            set_array(array)
            self.convert.append((time.perf_counter() - t) * 1000)
        view.set_array = timed

    def _image(self, image, info):
        self.infos.append(info)
        self.arrivals.append((info.generation, time.perf_counter()))
        self.current = (info.generation, info.step, info.aa)

    def reset(self):
        self.paints, self.paint_times, self.infos = [], {}, []

    def painted_step(self, gen, step):
        return any(g == gen and s == step for g, s, _ in self.paints)

    def first_paint(self, gen):
        return min(t for (g, _, _), t in self.paint_times.items() if g == gen)

    def full_paint(self, gen):
        return min(t for (g, s, _), t in self.paint_times.items() if g == gen and s == 1)

    def wait(self, condition, timeout=30):
        """Run the event loop (sleeping when idle, as the app does) until condition() holds."""
        from PySide6.QtCore import QEventLoop, QTimer
        if condition():
            return
        loop, end = QEventLoop(), time.perf_counter() + timeout
        check = QTimer()
        check.setInterval(1)
        check.timeout.connect(lambda: (self._tick(), (condition() or time.perf_counter() > end) and loop.quit()))
        check.start()
        loop.exec()
        check.stop()

    def watch_loop(self, on):
        self._last_tick = time.perf_counter() if on else None

    def _tick(self):
        """Called by a 1 ms timer: the gap between two calls is how long the loop was busy."""
        if self._last_tick is not None:
            now = time.perf_counter()
            self.max_gap = max(self.max_gap, now - self._last_tick)
            self._last_tick = now


def opening_rows(opening):
    """(measure, value) of the opening's table rows."""
    start = "" if opening["since start"] is None else \
        f"; from the process's start (Python's and the window's imports too) {opening['since start']:.2f} s"
    return [("opening: reading the file into the document", f"{opening['read']:.2f} s"),
            ("opening: window construction -> first image painted (any pass)", f"{opening['first']:.2f} s{start}"
             + ("" if opening["ready"] else " (a numpy preview: the kernels were not ready)")),
            ("opening: window construction -> first full-resolution image painted", f"{opening['full']:.2f} s")]


def report_opening(opening):
    print("| measure | opening | target |\n|---|---|---|")
    for measure, value in opening_rows(opening):
        print(f"| {measure} | {value} | {'3 s (with the reading)' if 'any pass' in measure else ''} |")


def report(coarse, full, drags, convert, paint, alone, stats, moved, scene, opening=None):
    ms = lambda xs: f"{statistics.median(xs) * 1000:.1f} ms (median), {max(xs) * 1000:.1f} ms (max)"
    passes = lambda xs: f"{statistics.median(xs) * 1000:.1f} ms (median of {len(xs)})" if xs else "none"
    traced = next((d for d in reversed(list(drags.values())) if d["traced"]), None)
    blank = " |" * (len(drags) - 1)
    names = {"n": "drag on n (shading only)", "kt": "drag on kt (weights)", "eta": "drag on eta (rays change)"}
    d = scene.camera.density

    def row(measure, show, target=""):
        print(f"| {measure} | {' | '.join(show(d) for d in drags.values())} | {target} |")
    print(f"| measure | {' | '.join(names.get(what, f'drag on {what}') for what in drags)} | target |")
    print("|---" * (len(drags) + 2) + "|")
    first = lambda measure, value: print(f"| {measure} | {value} |{blank} |")         # under the first drag
    last = lambda measure, value, target="": print(f"| {measure} |{blank} {value} | {target} |")   # under the last
    if opening is not None:
        for measure, value in opening_rows(opening):
            first(measure, value)
    print(f"| slider move -> first coarse image painted (single moves of {moved}) | {ms(coarse)} |{blank} 16 ms |")
    print(f"| slider move -> full {d} x {d} image painted (single moves of {moved}) | {ms(full)} |{blank} 50 ms |")
    row("full-resolution images painted per second while dragging",
        lambda d: f"{d['fps']:.1f} (slider events {d['events']:.1f}/s)", "58" if opening is None else "30")
    row("slider events shown at full resolution", lambda d: f"{100 * d['shown']:.0f} %", "95 %")
    row("longest event-loop block while rendering", lambda d: f"{d['gap'] * 1000:.1f} ms", "12 ms")
    row("full passes shaded again from recorded rays (relight.py)", lambda d: passes(d["shaded"]))
    row("full passes traced only where the spheres moved (retrace.py)", lambda d: passes(d["retraced"]))
    row("the rays recorded (relight.py, retrace.py: at the slider's press; none: the record held served)",
        lambda d: f"{d['record'] * 1000:.1f} ms" if d["record"] else "none")
    row("full passes traced, their rays recorded", lambda d: passes(d["recorded"]))
    row("full passes traced", lambda d: passes(d["traced"]))
    command = "--default" if opening is None else "SCENE"
    if stats:
        first(f"`rayscope render {command} --stats` (the kernel alone), {len(stats)} runs before and after the drags",
              f"{statistics.median(stats) * 1000:.1f} ms (median), {min(stats) * 1000:.1f} to {max(stats) * 1000:.1f}")
    first("the same kernel call back to back in this process, before / after the drags",
          f"{alone[0] * 1000:.1f} / {alone[1] * 1000:.1f} ms (medians)")
    if traced is not None:
        window = statistics.median(traced["traced"])
        if stats:
            last("the window's traced pass against `render --stats`", f"{window / statistics.median(stats):.2f} x", "1.3 x")
        last("the window's traced pass against the kernel back to back (the mean of the two)",
             f"{window / statistics.mean(alone):.2f} x")
    first("numpy -> QImage", f"{statistics.median(convert):.3f} ms (median)")
    first("painting the image view", f"{statistics.median(paint):.2f} ms (median), {max(paint):.1f} ms (max)")


if __name__ == "__main__":
    sys.exit(main())

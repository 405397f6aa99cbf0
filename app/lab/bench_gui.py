"""Time the real window on the lecture scene: `python3 -m rayscope.app.lab.bench_gui` (under a display or xvfb-run).

Measures (1) slider move -> first coarse image painted, (2) slider move -> full-resolution
image painted, (3) full-resolution images painted per second while a slider is dragged at
60 events per second, three times: on n (shading only: the window shades recorded rays again,
core/render/relight.py, from rays recorded at the slider's press), on kt (the rays' weights
change: shaded again too) and on eta (the rays change: every image is traced), (4) the longest
the event loop was blocked meanwhile; and where the time goes: the window's traced
full-resolution pass against `rayscope render --default --stats` run in
the same run (a process of its own, one kernel call, as the issue's check takes it) and against
the same kernel call repeated back to back in this process (the machine's best pace),
conversion to QImage, painting, and the CPU time of each thread during the drag (and of the X
server's process, where it is found). Prints the
machine and a Markdown table.
"""
import os
import statistics
import sys
import time


def main(argv=None):
    from PySide6.QtCore import QSettings
    from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
    from rayscope.app.document import Document
    from rayscope.app.main import make_app
    from rayscope.app.window import MainWindow
    from rayscope.core.lab import machine
    import tempfile
    print(f"Machine: {machine.describe()}")
    app = make_app()
    settings = QSettings(os.path.join(tempfile.mkdtemp(), "s.ini"), QSettings.IniFormat)
    w = MainWindow(Document(LECTURE_TEXT, LECTURE_NAME), settings)
    w.show()
    probe = Probe(app, w)
    probe.wait(lambda: w.render.done and w.render.is_ready, timeout=600)   # the kernels, not numpy previews
    row = w.properties.rows["sphere[0].finish.phong_size"]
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
    stats = render_stats_ms()
    # three drags, each one slider event per display frame for 3 s, while a 1 ms timer watches
    # the loop: on n and kt, where the window shades recorded rays again (relight.py), and on
    # eta, where every image is traced
    drags = {what: drag(w, probe, w.properties.rows[key]) for what, key in
             (("n", "sphere[0].finish.phong_size"), ("kt", "sphere[0].finish.transparent"),
              ("eta", "sphere[0].finish.index"))}
    passes = {}
    for info in settled_infos:
        passes.setdefault((info.step, info.aa), []).append(info.seconds * 1000)
    print("passes (step, aa): median ms, count:",
          {k: (round(statistics.median(v), 1), len(v)) for k, v in sorted(passes.items())})
    print(f"slider event handled in the GUI thread: {statistics.median(handled) * 1000:.1f} ms; "
          f"first pass arrives in the GUI thread: {statistics.median(arrived) * 1000:.1f} ms (medians)")
    probe.wait(lambda: w.render.done, timeout=60)      # the window idle: its passes after the drag done
    alone = (alone_before, kernel_alone(w.render.worker, w.document.scene))
    stats += render_stats_ms()
    report(coarse, full, drags, probe.convert, probe.paint_ms, alone, stats)
    for what, d in drags.items():
        print(f"CPU seconds of the threads during the {d['seconds']:.1f} s drag on {what}:",
              ", ".join(f"{name} ({n}) {s:.2f}" for name, (s, n) in sorted(d["cpu"].items(), key=lambda x: -x[1][0])
                        if s > 0.005))
    print(f"load average when done: {machine.load()}")
    w.document.undo_stack.setClean()
    w.close()
    return 0


def drag(w, probe, row, seconds=3.0):
    """Drag `row`'s slider at one event per display frame; what reached the screen."""
    from PySide6.QtCore import QTimer
    probe.wait(lambda: w.render.done, timeout=60)
    probe.reset()
    probe.max_gap = 0.0
    events, start = [], time.perf_counter()
    timer = QTimer()
    timer.setInterval(16)
    relight = w.render.worker.relight
    relight.record_seconds = None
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
            "record": relight.record_seconds,
            "shaded": [info.seconds for info in full_passes if info.shaded], "cpu": cpu, "seconds": took}


def render_stats_ms(runs=3):
    """The kernel times `rayscope render --default --stats` prints (seconds), one process per run,
    the window idle meanwhile: what the issue compares the window with."""
    import re
    import subprocess
    import tempfile
    times = []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(runs):
            done = subprocess.run([sys.executable, "-m", "rayscope", "render", "--default", "--stats",
                                   "-o", os.path.join(folder, "lecture.png")], capture_output=True, text=True)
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


def report(coarse, full, drags, convert, paint, alone, stats):
    ms = lambda xs: f"{statistics.median(xs) * 1000:.1f} ms (median), {max(xs) * 1000:.1f} ms (max)"
    passes = lambda xs: f"{statistics.median(xs) * 1000:.1f} ms (median of {len(xs)})" if xs else "none"
    traced = drags["eta"]
    blank = " |" * (len(drags) - 1)

    def row(measure, show, target=""):
        print(f"| {measure} | {' | '.join(show(d) for d in drags.values())} | {target} |")
    print("| measure | drag on n (shading only) | drag on kt (weights) | drag on eta (rays change) | target |")
    print("|---|---|---|---|---|")
    print(f"| slider move -> first coarse image painted (single moves of n) | {ms(coarse)} |{blank} 16 ms |")
    print(f"| slider move -> full 300 x 300 image painted (single moves of n) | {ms(full)} |{blank} 50 ms |")
    row("full-resolution images painted per second while dragging",
        lambda d: f"{d['fps']:.1f} (slider events {d['events']:.1f}/s)", "58")
    row("slider events shown at full resolution", lambda d: f"{100 * d['shown']:.0f} %", "95 %")
    row("longest event-loop block while rendering", lambda d: f"{d['gap'] * 1000:.1f} ms", "12 ms")
    row("full passes shaded again from recorded rays (relight.py)", lambda d: passes(d["shaded"]))
    row("the rays recorded (relight.py: at the slider's press; none: the record held served)",
        lambda d: f"{d['record'] * 1000:.1f} ms" if d["record"] else "none")
    row("full passes traced, their rays recorded", lambda d: passes(d["recorded"]))
    row("full passes traced", lambda d: passes(d["traced"]))
    first = lambda measure, value: print(f"| {measure} | {value} |{blank} |")         # under the first drag
    last = lambda measure, value, target="": print(f"| {measure} |{blank} {value} | {target} |")   # under eta's
    if stats:
        first(f"`rayscope render --default --stats`, {len(stats)} runs before and after the drags",
              f"{statistics.median(stats) * 1000:.1f} ms (median), {min(stats) * 1000:.1f} to {max(stats) * 1000:.1f}")
    first("the same kernel call back to back in this process, before / after the drags",
          f"{alone[0] * 1000:.1f} / {alone[1] * 1000:.1f} ms (medians)")
    if traced["traced"]:
        window = statistics.median(traced["traced"])
        if stats:
            last("the window's traced pass against `render --stats`", f"{window / statistics.median(stats):.2f} x", "1.3 x")
        last("the window's traced pass against the kernel back to back (the mean of the two)",
             f"{window / statistics.mean(alone):.2f} x")
    first("numpy -> QImage", f"{statistics.median(convert):.3f} ms (median)")
    first("painting the image view", f"{statistics.median(paint):.2f} ms (median), {max(paint):.1f} ms (max)")


if __name__ == "__main__":
    sys.exit(main())

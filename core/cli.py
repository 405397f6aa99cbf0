"""The commands of `rayscope` (app/launch.py opens the window when no command is named):

    rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--presentation]   the window
    rayscope render SCENE -o OUT.png          render to PNG  (--default for the lecture scene)
    rayscope inspect SCENE I J                the ray tree behind pixel (I, J)
    rayscope accuracy OUTDIR                  the accuracy charts
    rayscope bench [--out DIR]                speed against accuracy, every method
    rayscope export-pov SCENE OUT.pov         the scene in POV-Ray's language
    rayscope examples                         the bundled scenes, and what each teaches
    rayscope prepare                          compile every kernel now (once, before a class)
    rayscope lesson [--file FILE]             a lesson's steps (the lecture's by default)
    rayscope sweep SCENE PARAM ...            one image per value of a parameter: GIF, filmstrip, frames
    rayscope presets [--show NAME]            the material presets (render --preset, --compare: A/B)

Every failure is one line on stderr and a non-zero exit; never a traceback.
"""
import argparse
import os
import sys

from rayscope.core.errors import RayscopeError, SceneError

COMMANDS = ("render", "inspect", "accuracy", "bench", "export-pov", "examples", "prepare", "lesson", "sweep",
            "presets")
# A first render whose work (samples x (spheres + 1) x (lights + 1)) is at most this comes from the
# numpy renderer while the kernels compile in the background: about 10 s at most, against the
# compile's minutes; a larger one waits for the render kernel.
NUMPY_FIRST_RUN_WORK = 1.2e7
WINDOW_USAGE = """\
the window:
  rayscope [SCENE] [options]
      opens the app on SCENE (a file, or an example's name; default: the lecture scene)
  --screenshot OUT.png     save a picture of the window once its final pass is shown, and exit
  --inspect I J            click pixel (I, J) first (column, row; 0, 0 at the top left)
  --view PANEL             raise one panel: inspector, side, algorithm, derivation, profile,
                           lobe or speed (with --inspect for the pixel's ones)
  --step K                 with --view algorithm: show step K (from 1)
  --show VIEW              start on one view: diffuse, specular, 'light 0', shadow, normals, ...
  --method M               ray-sphere intersection: robust (default) or naive (the textbook one)
  --precision P            geometry precision: float64 (default) or float32
  --presentation           start in presentation mode (large, full screen)
  --aa A                   antialiasing: A x A samples per pixel (1: off; default: as time allows)
  --whole-tree             draw the vectors at every hit (the toolbar's Whole tree)
  --labels LABELS.json     with --screenshot: every text label drawn, with its box
  --lesson K               run the lecture's lesson from step K (`rayscope lesson` lists them)
  --lesson-file FILE       run a lesson of your own (docs/lesson-format.md), from --lesson K or 1
"""


def load(args):
    """The scene a command names: a file, or the lecture scene with --default."""
    from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
    from rayscope.core.scene.reader import read_file, read_scene
    if getattr(args, "default", False):
        if args.scene is not None:
            raise RayscopeError("give either a scene file or --default, not both")
        return read_scene(LECTURE_TEXT, LECTURE_NAME).scene
    if args.scene is None:
        raise RayscopeError("no scene given (name a scene file, or use --default for the lecture scene)")
    from rayscope.core.scene.examples import scene_path
    return read_file(scene_path(args.scene)).scene


def density_override(scene, density):
    from rayscope.core.scene.keywords import MAX_DENSITY
    if density is None:
        return scene
    if not 1 <= density <= MAX_DENSITY:
        raise RayscopeError(f"--density must be an integer from 1 to {MAX_DENSITY}, found {density}")
    return scene.with_density(density)


def check_writable(path, what="the image"):
    """Refuse, before any rendering, an output that cannot be written: say why."""
    full = os.path.abspath(path)
    folder = os.path.dirname(full)
    if os.path.isdir(full):
        raise RayscopeError(f"{path}: cannot write {what}: it is a folder")
    if not os.path.isdir(folder):
        up = folder
        while up and not os.path.exists(up):
            up = os.path.dirname(up)
        if up and not os.path.isdir(up):
            raise RayscopeError(f"{path}: cannot write {what}: {up} is a file, not a folder")
        raise RayscopeError(f"{path}: cannot write {what}: no such folder {folder}")
    if not os.access(folder, os.W_OK) or (os.path.exists(full) and not os.access(full, os.W_OK)):
        raise RayscopeError(f"{path}: cannot write {what}: permission denied")


def wait_for_kernels(kernels):
    """Make `kernels` ready (compiled in the background children, or loaded), saying how far the
    compile is while it lasts."""
    from rayscope.core.render import prepare
    if prepare.missing(kernels):
        prepare.wait_for(kernels)


def say_preview(what):
    """A first run's line: what answered instead of the compiled kernels, and the compile's state;
    the missing kernels are compiled in the background from now on (once the answer is out, so
    that they do not take the cores from it)."""
    from rayscope.core.render import prepare
    ready = len(prepare.KERNELS) - len(prepare.missing())
    prepare.start_missing()
    print(f"rayscope: first run: {what}; {prepare.progress_line(ready)} (they compile in the background, "
          f"{prepare.FIRST_COMPILE}; `rayscope prepare` waits for them)", file=sys.stderr, flush=True)


def numpy_first_run(scene, args):
    """Whether this render is better served by the numpy renderer: the kernel is not compiled
    yet, the method is the reference (numpy has no other) and the scene is small enough that
    numpy takes seconds where the compile takes minutes."""
    from rayscope.core.render.kernel_cache import is_cached
    work = scene.camera.density ** 2 * args.aa ** 2 * (len(scene.spheres) + 1) * (len(scene.lights) + 1)
    return (not is_cached("render_rows") and (args.method, args.precision) == ("robust", "float64")
            and work <= NUMPY_FIRST_RUN_WORK)


def cmd_render(args):
    from rayscope.core import materials_cli as M
    from rayscope.core.render import renderer as R
    from rayscope.core.render.png import save_png
    from rayscope.core.render.limits import check_image_fits
    M.check_render_args(args)
    scene = density_override(M.load_with_presets(args, load), args.density)
    other = None if args.compare is None else density_override(M.compare_scene(args, load), args.density)
    M.check_same_density(scene, other, args)
    R.check_aa(args.aa)
    R.options(args.method, args.precision)
    check_image_fits(scene.camera.density)
    check_scale(args, scene.camera.density)
    check_writable(args.output)
    if args.show:
        if other is not None:
            raise RayscopeError("--show and --compare: give one of them")
        return show_view(scene, args)
    image, seconds, rays = render_image(scene, args)
    if other is not None:
        image = M.compare_image(image, render_image(other, args)[0], args.split)
    save_png(image, args.output)
    if rays is None:
        say_preview("this image comes from the numpy renderer (the same model in float64, within 1/255 of the kernels)")
    if args.stats:
        d = scene.camera.density
        if rays is None:
            print(f"{d}x{d} pixels, {args.aa * args.aa} samples/pixel, {seconds * 1000:.1f} ms with the numpy "
                  f"renderer (the kernels were not compiled yet)")
        else:
            mrays = rays / seconds / 1e6 if seconds > 0 else float("inf")
            print(f"{d}x{d} pixels, {args.aa * args.aa} samples/pixel, {seconds * 1000:.1f} ms, {mrays:.1f} Mrays/s "
                  f"({rays} rays)")


def render_image(scene, args):
    """(image, seconds, rays) of `scene` as `rayscope render` draws it: the render kernel, or on a
    first run of a small scene the numpy renderer (rays None) while the kernels compile."""
    from rayscope.core.render import renderer as R
    if numpy_first_run(scene, args):
        return numpy_render(scene, args)
    wait_for_kernels(["render_rows"])
    R.warm_up(args.method, args.precision)          # compile (or load) before the clock starts
    result = R.render(scene, args.aa, args.method, args.precision)
    return result.image, result.seconds, result.rays


def show_view(scene, args):
    """`render --show TERM`: one view of the window's Show list, made by the kernels with the
    chosen method; `difference` against float64 robust's image, with --stats its count. --scale
    enlarges it by whole pixels and --legend writes its key under it."""
    from rayscope.core.explain import difference as D
    from rayscope.core.explain.legend_image import scaled, with_legend
    from rayscope.core.explain.term_views import DIFFERENCE, legend, resolve_view, terms_of, view
    from rayscope.core.render import renderer as R
    from rayscope.core.render.png import save_png
    name = resolve_view(args.show, len(scene.lights))
    wait_for_kernels(["render_rows"] if name == DIFFERENCE else ["render_terms"])
    title = name
    if name != DIFFERENCE:
        image = view(terms_of(scene, args.method, args.precision), name, scene.max_trace_level)
    else:
        diff = D.difference(R.render(scene, args.aa, args.method, args.precision).image, R.render(scene, args.aa).image)
        image = D.heat(diff)
        n, total, worst = D.off(diff)
        title = f"{args.method} {args.precision} against float64 robust: {n} of {total} pixels off by more than 1/255"
        if args.stats:
            print(f"pixels off by more than 1/255: {n} of {total} (the largest difference {worst}/255)")
    image = scaled(image, args.scale)
    if args.legend:
        image = with_legend(image, title, legend(name, scene.max_trace_level))
    save_png(image, args.output)


def check_scale(args, density):
    """--scale K: a whole number from 1, the enlarged image within the largest density."""
    from rayscope.core.scene.keywords import MAX_DENSITY
    if args.scale < 1 or density * args.scale > MAX_DENSITY:
        raise RayscopeError(f"--scale must be a whole number from 1 to {max(1, MAX_DENSITY // density)} "
                            f"for a {density} x {density} image, found {args.scale}")
    if (args.scale > 1 or args.legend) and not args.show:
        raise RayscopeError(f"--{'scale' if args.scale > 1 else 'legend'} needs --show VIEW (the view it enlarges or keys)")


def numpy_render(scene, args):
    import time

    from rayscope.core.render.numpy_renderer import render_numpy
    start = time.perf_counter()
    image = render_numpy(scene, args.aa)
    return image, time.perf_counter() - start, None


def cmd_examples(args):
    """Name and what it teaches on one line, wrapped to the terminal; the paths below each group:
    they are long, and all in one folder."""
    import shutil
    import textwrap
    from rayscope.core.scene.examples import SCENES, examples
    width = max(60, min(120, shutil.get_terminal_size((100, 24)).columns))
    print("The bundled scenes: `rayscope NAME` opens one, `rayscope render NAME -o OUT.png` renders it.\n"
          f"Each is the file NAME.pov in\n  {SCENES}")
    group = None
    for g, name, path, what in examples():
        if g != group:
            print(f"\n{g}:")
            group = g
        lines = textwrap.wrap(what, width - 30) or [""]
        print(f"  {name:26s}  {lines[0]}")
        for more in lines[1:]:
            print(f"  {'':26s}  {more}")


def pixel_args(args):
    """`inspect SCENE I J` or `inspect --default I J`: the scene slot may hold I."""
    words = ([args.scene] if args.scene is not None else []) + args.pixel
    if args.default:
        args.scene = None
    else:
        args.scene, words = (words[0], words[1:]) if words else (None, words)
    if len(words) != 2:
        raise RayscopeError("inspect needs a pixel: I (column) and J (row)")
    try:
        return int(words[0]), int(words[1])
    except ValueError:
        raise RayscopeError(f"pixel coordinates must be integers, found {words[0]!r} {words[1]!r}") from None


def cmd_inspect(args):
    from rayscope.core.explain.ray_tree import format_tree, inspect_pixel, tree_to_json
    from rayscope.core.render.renderer import check_aa
    args.i, args.j = pixel_args(args)
    scene = density_override(load(args), args.density)
    check_aa(args.aa)                   # (inspect_pixel checks the pixel and the method's names)
    from rayscope.core.render.inspect_now import compiled_ready
    uncompiled = not compiled_ready()
    tree = inspect_pixel(scene, args.i, args.j, aa=args.aa, sample=None,
                         method=args.method, precision=args.precision)
    print(tree_to_json(tree) if args.json else format_tree(tree), flush=True)
    if uncompiled:
        say_preview("this answer is the inspector kernel's own code run uncompiled (the same numbers)")


def cmd_accuracy(args):
    from rayscope.core.lab.accuracy_charts import run
    run(args.outdir, quick=args.quick)


def cmd_bench(args):
    from rayscope.core.lab.bench import run
    run(args.out, quick=args.quick)


def cmd_prepare(args):
    from rayscope.core.render import prepare
    prepare.run()


def cmd_export_pov(args):
    from rayscope.core.scene.povray import export
    export(load(args), args.output)


def add_scene_args(p, default_flag=True):
    p.add_argument("scene", nargs="?", help="scene file")
    if default_flag:
        p.add_argument("--default", action="store_true", help="use the built-in lecture scene")
    p.add_argument("--density", type=int, help="override the camera's density")
    p.add_argument("--aa", type=int, default=1, help="a x a antialiasing samples per pixel (default 1)")
    p.add_argument("--method", default="robust", help="ray-sphere intersection: robust (default) or naive")
    p.add_argument("--precision", default="float64", help="geometry precision: float64 (default) or float32")


class _Parser(argparse.ArgumentParser):
    def error(self, message):           # one line, no usage block
        raise RayscopeError(message)


def parser():
    from rayscope import __version__
    from rayscope.core import lesson_cli, materials_cli as M, sweep
    p = _Parser(prog="rayscope", description="A ray tracer for teaching photorealistic shading.",
                usage="rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--view PANEL] [--show VIEW] ...\n"
                      "       rayscope {" + ",".join(COMMANDS) + "} ...",
                epilog=WINDOW_USAGE, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"rayscope {__version__}")
    sub = p.add_subparsers(dest="command", parser_class=_Parser, title="commands")
    r = sub.add_parser("render", help="render a scene to PNG")
    add_scene_args(r)
    r.add_argument("-o", "--output", required=True, help="output PNG file")
    r.add_argument("--stats", action="store_true", help="print size, samples, kernel time and Mrays/s")
    r.add_argument("--show", metavar="TERM", help="write one view instead: ambient, diffuse, specular, transmitted, "
                   "mirror, background, light0 ..., normals, shadows, depth, or difference (to float64 robust)")
    r.add_argument("--legend", action="store_true", help="with --show: write the view's key under it")
    r.add_argument("--scale", type=int, default=1, metavar="K",
                   help="with --show: each pixel a K x K block (a 40 x 40 map for a slide)")
    M.add_render_args(r)
    r.set_defaults(run=cmd_render)
    i = sub.add_parser("inspect", help="the ray tree behind one pixel",
                       usage="rayscope inspect (SCENE | --default) I J [--aa A] [--json]")
    add_scene_args(i)
    i.add_argument("pixel", nargs="*", help="pixel column I (0 at the left) and row J (0 at the top)")
    i.add_argument("--json", action="store_true", help="print the tree as JSON")
    i.set_defaults(run=cmd_inspect)
    a = sub.add_parser("accuracy", help="draw the accuracy charts (PNG) into OUTDIR")
    a.add_argument("outdir")
    a.add_argument("--quick", action="store_true", help="coarse sweeps (seconds, not a minute)")
    a.set_defaults(run=cmd_accuracy)
    b = sub.add_parser("bench", help="time every method against the float64 reference; table and chart")
    b.add_argument("--out", default="bench-out", help="output folder (default bench-out)")
    b.add_argument("--quick", action="store_true", help="small images, one run each: checks the bench runs")
    b.set_defaults(run=cmd_bench)
    e = sub.add_parser("export-pov", help="write the scene in POV-Ray's own language")
    e.add_argument("scene", nargs="?")
    e.add_argument("--default", action="store_true", help="use the built-in lecture scene")
    e.add_argument("output")
    e.set_defaults(run=cmd_export_pov)
    x = sub.add_parser("examples", help="list the bundled scenes: name, installed path, what it teaches")
    x.set_defaults(run=cmd_examples)
    c = sub.add_parser("prepare", help="compile every kernel now, with a progress line (once, before a class)")
    c.set_defaults(run=cmd_prepare)
    lesson_cli.add_parser(sub)
    sweep.add_parser(sub)
    M.add_presets_parser(sub)
    return p


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = parser().parse_args(argv)
        if args.command is None:
            raise RayscopeError(f"name a command: {', '.join(COMMANDS)} (the window is `rayscope` itself)")
        args.run(args)
        return 0
    except (SceneError, RayscopeError) as e:
        print(f"rayscope: {e}" if isinstance(e, RayscopeError) else str(e), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:             # `rayscope examples | head`
        sys.stderr.close()
        return 0
    except MemoryError:
        print("rayscope: out of memory", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

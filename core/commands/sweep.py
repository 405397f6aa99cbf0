"""`rayscope sweep SCENE PARAM ...`: one image per value of a parameter (core/teaching/sweep.py
makes it): an animated GIF, a filmstrip, or frames."""
import os
import sys
import time

from rayscope.core.errors import RayscopeError


def add_parser(sub):
    p = sub.add_parser("sweep", help="one image per value of a parameter: an animated GIF, a filmstrip, or frames",
                       usage="rayscope sweep SCENE PARAM (--values V1,V2,... | --from A --to B --steps N [--log]) "
                             "[-o OUT.gif | -o OUT.png] [--frames DIR]",
                       description="Render SCENE once for each value of PARAM, a parameter path such as "
                                   "sphere[0].finish.phong_size (docs/scene-language.md, section 7).")
    p.add_argument("scene", help="a scene file, or an example's name")
    p.add_argument("param", help="the parameter path: sphere[0].finish.phong_size, camera.location[2], ...")
    p.add_argument("--values", metavar="V1,V2,...", help="the values, separated by commas")
    p.add_argument("--from", dest="start", metavar="A", help="the first value")
    p.add_argument("--to", dest="stop", metavar="B", help="the last value")
    p.add_argument("--steps", type=int, metavar="N", help="how many values from A to B")
    p.add_argument("--log", action="store_true", help="space the values geometrically (for n, say)")
    p.add_argument("-o", "--output", action="append", default=[], metavar="OUT",
                   help="OUT.gif: an animated GIF; OUT.png: a filmstrip (may be given twice)")
    p.add_argument("--frames", metavar="DIR", help="write DIR/frame-000.png, ...: the plain images")
    p.add_argument("--columns", type=int, metavar="C", help="frames per row of the filmstrip (default: up to 6)")
    p.add_argument("--seconds", type=float, default=0.8, metavar="S", help="seconds per frame of the GIF (default 0.8)")
    p.add_argument("--density", type=int, help="override the camera's density")
    p.add_argument("--aa", type=int, default=1, help="a x a antialiasing samples per pixel (default 1)")
    p.add_argument("--method", default="robust", help="ray-sphere intersection: robust (default) or naive")
    p.add_argument("--precision", default="float64", help="geometry precision: float64 (default) or float32")
    p.set_defaults(run=run)
    return p


def run(args):
    from rayscope.core.scene.examples import scene_path
    from rayscope.core.teaching.sweep import make_sweep, parse_number, sweep_values
    from rayscope.core.scene.reader import read_file
    outputs = list(args.output)
    if not outputs and args.frames is None:
        raise RayscopeError("a sweep needs an output: -o OUT.gif, -o OUT.png or --frames DIR")
    start = None if args.start is None else parse_number(args.start, "--from")
    stop = None if args.stop is None else parse_number(args.stop, "--to")
    values = sweep_values(args.values, start, stop, args.steps, args.log)
    path = scene_path(args.scene)
    parsed = read_file(path)

    def progress(k, total, seconds, label):
        print(f"sweep: frame {k} of {total} ({label}) in {seconds:.2f} s", file=sys.stderr, flush=True)

    began = time.perf_counter()
    written = make_sweep(parsed, args.param, values, outputs, args.frames, filename=os.path.basename(path),
                         aa=args.aa, method=args.method, precision=args.precision, density=args.density,
                         columns=args.columns, seconds=args.seconds, rounded=args.values is None, progress=progress,
                         announce=lambda sentence: print(f"sweep: a long sweep: {sentence}; Ctrl+C stops it",
                                                         file=sys.stderr, flush=True))
    n = len(values)
    print(f"sweep: {n} frame{'s' if n != 1 else ''} of {args.param} in {time.perf_counter() - began:.1f} s: "
          f"{', '.join(written)}", file=sys.stderr)

"""`rayscope render SCENE -o OUT.png`: the image as an 8-bit PNG, or one view of it (--show), with
presets written in (--preset) or beside another scene (--compare)."""

import sys

from rayscope.core.commands import presets as M
from rayscope.core.commands.common import (add_scene_args, check_writable, density_override, load,
                                           numpy_first_run, say_preview, wait_for_kernels)
from rayscope.core.errors import RayscopeError


def add_parser(sub):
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
    r.set_defaults(run=run)
    return r


def run(args):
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
    from rayscope.core.render import long_work as W
    from rayscope.core.render.pack import pack
    wait_for_kernels(["render_rows"])
    R.warm_up(args.method, args.precision)          # compile (or load) before the clock starts
    packed = pack(scene)                            # once, for the estimate and the render
    estimate = W.estimate(scene, args.aa, args.method, args.precision, packed)
    if not estimate.long:
        result = R.render_packed(packed, args.aa, args.method, args.precision)
    else:                                           # said before it starts, then followed
        print(f"rayscope: a long render: {estimate.sentence()}; Ctrl+C stops it", file=sys.stderr, flush=True)
        line = W.ProgressLine(sys.stderr)
        try:
            result = W.render(scene, args.aa, args.method, args.precision, progress=line, packed=packed)
        finally:
            line.done()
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

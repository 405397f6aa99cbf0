"""`rayscope inspect SCENE I J`: the ray tree behind pixel (I, J), every ray, both roots of each
hit, every term with its numbers (--json: the same as JSON)."""
from rayscope.core.commands.common import add_scene_args, density_override, load, say_preview
from rayscope.core.errors import RayscopeError


def add_parser(sub):
    i = sub.add_parser("inspect", help="the ray tree behind one pixel",
                       usage="rayscope inspect (SCENE | --default) I J [--aa A] [--json]")
    add_scene_args(i)
    i.add_argument("pixel", nargs="*", help="pixel column I (0 at the left) and row J (0 at the top)")
    i.add_argument("--json", action="store_true", help="print the tree as JSON")
    i.set_defaults(run=run)
    return i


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


def run(args):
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

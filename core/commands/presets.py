"""The material commands: `rayscope presets`, and `rayscope render`'s --preset, --compare and --split.

    rayscope presets                      the presets, one a line: its name, then what it shows
    rayscope presets --show NAME          its color and finish, in the scene language
    rayscope render SCENE --preset 'sphere[K]=NAME' -o OUT.png     (repeatable)
    rayscope render A.pov --compare B.pov [--split F] -o OUT.png

commands/render.py adds add_render_args to its parser and calls load_with_presets, compare_scene,
check_same_density and compare_image.
The presets are the shipped ones and the user's own, in presets.user_path() (the app's data folder).
"""
import argparse
import sys

from rayscope.core.errors import RayscopeError

# numpy, the presets' library and the parameter paths are imported where they are used: every
# command's parser is built from this module, and `rayscope render` without --preset needs none
# of them.

SPLIT = 0.5                 # the compare's default: the line in the middle
LINE_RUN = 4                # the line alternates white and black every LINE_RUN rows: seen on any image


# -- the parsers --------------------------------------------------------------------------------

def add_parser(sub):
    """`rayscope presets [--show NAME]` on the commands' subparsers."""
    p = sub.add_parser("presets", help="the material presets: name, then what each shows (--show NAME: its text)")
    p.add_argument("--show", metavar="NAME", help="print the preset's color and finish in the scene language")
    p.set_defaults(run=cmd_presets)
    return p


def add_render_args(r):
    """--preset, --compare and --split on the render command's parser."""
    r.add_argument("--preset", action="append", default=[], metavar="'sphere[K]=NAME'",
                   help="render with sphere K's color and finish those of preset NAME (repeatable; "
                        "`rayscope presets` lists them)")
    r.add_argument("--compare", metavar="B.pov", help="write SCENE left of a split line and B.pov right of it, "
                   "each as `rayscope render` gives it (the same density)")
    r.add_argument("--split", metavar="F", help=f"with --compare: where the line is, as a fraction of the "
                   f"width (default {SPLIT})")


def library():
    """The shipped presets and the user's own (presets.user_path(), when it exists). A broken
    user file blocks nothing: each mistake is a warning line on stderr (a command reads the
    library once, so says it once), and its good presets are read."""
    from rayscope.core.scene import presets as P
    lib = P.load(P.user_path(), lenient=True)
    for line in lib.warnings():
        print(f"rayscope: {line}", file=sys.stderr, flush=True)
    return lib


# -- rayscope presets ---------------------------------------------------------------------------

def cmd_presets(args):
    lib = library()
    if args.show is not None:
        print(lib.preset_text(args.show))
        return
    width = max(len(name) for name in lib.names())
    for preset in lib:
        what = preset.description or "(no description)"
        print(f"{preset.name:{width}s}  {what}{' (your own)' if preset.user else ''}")


# -- rayscope render --preset -------------------------------------------------------------------

def parse_spec(spec, scene=None):
    """(sphere index, preset name) of a --preset 'sphere[K]=NAME', K checked against `scene`
    when given; a bad one is one line naming the nearest valid path."""
    from rayscope.core.scene import paths
    target, eq, name = str(spec).partition("=")
    target, name = target.strip(), name.strip()
    if not eq or not target or not name:
        raise RayscopeError(f"--preset {spec!r}: write it as 'sphere[K]=NAME' (as in 'sphere[0]=glass')")
    try:
        path = paths.parse(target)
        if path.kind != "sphere" or path.field is not None:
            raise paths.PathError(f"{target!r} is not a sphere (name one as 'sphere[0]')")
        if scene is not None:
            paths.check(scene, path)
    except paths.PathError as e:
        raise RayscopeError(f"--preset {spec!r}: {e}") from None
    return path.index, name


def apply_presets(scene_text, specs, filename="<text>", lib=None):
    """The scene text with each --preset 'sphere[K]=NAME' of `specs` applied in turn (only those
    spheres' color and finish change). A scene error is file:line:col; a bad sphere or name one line."""
    from rayscope.core.scene import presets as P
    from rayscope.core.scene.reader import read_scene
    lib = library() if lib is None and specs else lib
    text, seen = scene_text, {}
    for spec in specs:
        parsed = read_scene(text, filename)
        k, name = parse_spec(spec, parsed.scene)
        if k in seen:
            raise RayscopeError(f"--preset {spec!r}: sphere[{k}] is given a preset twice (first {seen[k]!r})")
        seen[k] = spec
        try:
            preset = lib.get(name)
        except P.PresetError as e:
            raise RayscopeError(f"--preset {spec!r}: {e}") from None
        text = P.apply(parsed, k, preset, filename)
    return text


def scene_source(args):
    """(text, name) of the scene a render names: a file or an example, or the lecture scene."""
    from rayscope.core.scene.examples import scene_path
    from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
    from rayscope.core.scene.reader import read_text
    if getattr(args, "default", False):
        return LECTURE_TEXT, LECTURE_NAME
    path = scene_path(args.scene)
    return read_text(path), path


def load_with_presets(args, load):
    """The Scene of a render: `load(args)` (cli.load: its errors as they are), with --preset applied."""
    from rayscope.core.scene.reader import read_scene
    scene = load(args)
    specs = getattr(args, "preset", None) or []
    if not specs:
        return scene
    text, name = scene_source(args)
    return read_scene(apply_presets(text, specs, name), name).scene


# -- rayscope render --compare ------------------------------------------------------------------

def check_render_args(args):
    """--split only with --compare, and a fraction from 0 to 1: args.split becomes the float."""
    split = getattr(args, "split", None)
    if split is not None and getattr(args, "compare", None) is None:
        raise RayscopeError("--split needs --compare B.pov (it places the line between the two)")
    if getattr(args, "compare", None) is None:
        return
    args.split = check_split(SPLIT if split is None else split)


def check_split(split):
    try:
        f = float(split)
    except (TypeError, ValueError):
        f = None
    if f is None or not 0 <= f <= 1:
        raise RayscopeError(f"--split must be a fraction of the width from 0 to 1, found {split}")
    return f


def compare_scene(args, load):
    """The Scene of --compare B.pov, loaded as `load` loads SCENE (without SCENE's --preset)."""
    other = argparse.Namespace(**vars(args))
    other.scene, other.default, other.preset = args.compare, False, []
    return load(other)


def check_same_density(a, b, args):
    """The two scenes of a compare have the same density, or one line says so."""
    if b is None or a.camera.density == b.camera.density:
        return
    a_name = "the lecture scene" if getattr(args, "default", False) else args.scene
    da, db = a.camera.density, b.camera.density
    raise RayscopeError(f"--compare: {a_name} is {da} x {da} pixels and {args.compare} is {db} x {db}: "
                        f"both need the same density (--density D renders both at D)")


def split_columns(width, split=SPLIT):
    """(c0, c1): the line's columns are c0 <= i < c1; A's are left of c0, B's from c1 on. The line
    is 1 pixel wide up to 599 pixels, then 1 more every 300, centred at split·width."""
    split = check_split(split)
    w = min(width, max(1, width // 300))
    c0 = min(max(int(round(split * width)) - w // 2, 0), width - w)
    return c0, c0 + w


def compare_image(a_image, b_image, split=SPLIT):
    """A's pixels left of the split line, B's right of it, each where it stands in its own image,
    and the line between (white and black by turns, so it shows on any image)."""
    import numpy as np
    a, b = np.asarray(a_image), np.asarray(b_image)
    if a.shape != b.shape:
        raise RayscopeError(f"--compare: the images differ in size ({a.shape[1]} x {a.shape[0]} and "
                            f"{b.shape[1]} x {b.shape[0]}): both scenes need the same density")
    c0, c1 = split_columns(a.shape[1], split)
    out = a.copy()
    out[:, c1:] = b[:, c1:]
    rows = np.arange(a.shape[0])
    out[:, c0:c1] = np.where(((rows // LINE_RUN) % 2 == 0)[:, None, None], 255, 0).astype(out.dtype)
    return out

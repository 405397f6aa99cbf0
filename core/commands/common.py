"""What the commands share: the scene a command names, the checks made before any work, the
compile's state said on stderr, the common scene options, and an argument parser whose errors are
one line."""
import argparse
import os
import sys

from rayscope.core.errors import RayscopeError

# A first render whose work (samples x (spheres + 1) x (lights + 1)) is at most this comes from the
# numpy renderer while the kernels compile in the background: about 10 s at most, against the
# compile's minutes; a larger one waits for the render kernel.
NUMPY_FIRST_RUN_WORK = 1.2e7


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
    """Refuse, before any rendering, an output that cannot be written: say why (core.files)."""
    from rayscope.core.files import check_output
    if os.path.isdir(path):
        raise RayscopeError(f"{path}: cannot write {what}: it is a folder")
    check_output(path, what)


def wait_for_kernels(kernels):
    """Make `kernels` ready (compiled in the background children, or loaded), saying how far the
    compile is while it lasts."""
    from rayscope.core.render.kernel_cache import is_cached
    if all(is_cached(k) for k in kernels):      # the usual case: no need of prepare's children and locks
        return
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
          f"{prepare.estimate_text()}; `rayscope prepare` waits for them)", file=sys.stderr, flush=True)


def numpy_first_run(scene, args):
    """Whether this render is better served by the numpy renderer: the kernel is not compiled
    yet, the method is the reference (numpy has no other) and the scene is small enough that
    numpy takes seconds where the compile takes minutes."""
    from rayscope.core.render.kernel_cache import is_cached
    work = scene.camera.density ** 2 * args.aa ** 2 * (len(scene.spheres) + 1) * (len(scene.lights) + 1)
    return (not is_cached("render_rows") and (args.method, args.precision) == ("robust", "float64")
            and work <= NUMPY_FIRST_RUN_WORK)


def add_scene_args(p, default_flag=True):
    p.add_argument("scene", nargs="?", help="scene file")
    if default_flag:
        p.add_argument("--default", action="store_true", help="use the built-in lecture scene")
    p.add_argument("--density", type=int, help="override the camera's density")
    p.add_argument("--aa", type=int, default=1, help="a x a antialiasing samples per pixel (default 1)")
    p.add_argument("--method", default="robust", help="ray-sphere intersection: robust (default) or naive")
    p.add_argument("--precision", default="float64", help="geometry precision: float64 (default) or float32")


class Parser(argparse.ArgumentParser):
    def error(self, message):           # one line, no usage block
        raise RayscopeError(message)

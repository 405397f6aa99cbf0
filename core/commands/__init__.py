"""The commands of `rayscope` (app/launch.py opens the window when no command is named);
one module per subcommand in this folder, each with add_parser(sub) and run(args):

    rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--presentation]   the window
    rayscope render SCENE -o OUT.png          render to PNG  (--default for the lecture scene)
    rayscope inspect SCENE I J                the ray tree behind pixel (I, J)
    rayscope accuracy OUTDIR                  the accuracy charts
    rayscope bench [--out DIR] [--scale]      speed against accuracy, every method; --scale: against the sphere count
    rayscope export-pov SCENE OUT.pov         the scene in POV-Ray's language
    rayscope examples                         the bundled scenes, and what each teaches
    rayscope prepare                          compile every kernel now (once, before a class)
    rayscope lesson [--file FILE]             a lesson's steps (the lecture's by default)
    rayscope sweep SCENE PARAM ...            one image per value of a parameter: GIF, filmstrip, frames
    rayscope presets [--show NAME]            the material presets (render --preset, --compare: A/B)
    rayscope exercise list|start|check        students write the lecture's formulas, checked pixel by pixel

Every failure is one line on stderr and a non-zero exit; never a traceback.
"""
import argparse
import atexit
import gc
import sys

from rayscope.core.commands import (accuracy, bench, examples, exercise, export_pov, inspect, lesson, prepare,
                                    presets, render, sweep)
from rayscope.core.commands.common import Parser
from rayscope.core.errors import RayscopeError, SceneError

# In the order `rayscope --help` lists them.
SUBCOMMANDS = {"render": render, "inspect": inspect, "accuracy": accuracy, "bench": bench,
               "export-pov": export_pov, "examples": examples, "prepare": prepare, "lesson": lesson,
               "sweep": sweep, "presets": presets, "exercise": exercise}
COMMANDS = tuple(SUBCOMMANDS)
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


def parser():
    from rayscope import __version__
    p = Parser(prog="rayscope", description="A ray tracer for teaching photorealistic shading.",
               usage="rayscope [SCENE] [--screenshot OUT.png [--inspect I J]] [--view PANEL] [--show VIEW] ...\n"
                     "       rayscope {" + ",".join(COMMANDS) + "} ...",
               epilog=WINDOW_USAGE, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"rayscope {__version__}")
    sub = p.add_subparsers(dest="command", parser_class=Parser, title="commands", prog="rayscope")
    for module in SUBCOMMANDS.values():
        module.add_parser(sub)
    for choice in sub._choices_actions:         # `rayscope X --help`: its usage line, then what it does
        command = sub.choices[choice.dest]
        command.description = command.description or (choice.help[0].upper() + choice.help[1:] + ".")
    return p


_FREEZE_AT_EXIT = []


def freeze_at_exit():
    """Move every object out of the collector's reach when the process ends: the interpreter's
    teardown collects again and again as it clears the modules, and numba's and the kernels'
    hundreds of thousands of objects made that 0.25-0.45 s of every command here (after the
    freeze, 0.04-0.1 s). Nothing is left uncollected that mattered: the process is ending, and
    the other exit handlers (registered earlier) run after this one, as before."""
    if not _FREEZE_AT_EXIT:
        _FREEZE_AT_EXIT.append(atexit.register(gc.freeze))


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    freeze_at_exit()
    try:
        args = parser().parse_args(argv)
        if args.command is None:
            raise RayscopeError(f"name a command: {', '.join(COMMANDS)} (the window is `rayscope` itself)")
        return args.run(args) or 0           # a run() may return its exit code (exercise check: 1)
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

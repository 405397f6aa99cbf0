"""One look of the window, as data: what the image shows, what is drawn over it, which pixel is
explained, which panel is in front. A lesson step is a Look (core/teaching/lesson.py), and so are
the window's command line (`--show`, `--inspect`, `--presentation`, ...) and a look recorded with
Lesson > Add this look as a step. The window has one function that makes it look so and one that
reads its look back (app/window_look.py); nothing learns the window's state from a widget's text.
"""
from dataclasses import dataclass, replace
from typing import Optional, Tuple

from rayscope.core.explain.term_views import FULL

AUTO = None                      # antialiasing as the time allows (the window's "auto")


@dataclass(frozen=True)
class SceneSource:
    """A scene and its edits: the text the window holds, its name, and the file it came from ("" for
    an untitled copy: a lesson step's scene, an example, the built-in lecture)."""
    text: str
    name: str
    path: str = ""


@dataclass(frozen=True)
class Look:
    scene: Optional[SceneSource] = None     # None: the scene the window holds stays
    view: str = FULL                        # the image, or a term view's full name (term_views.view_names)
    normalize: bool = False                 # a term view brightened to white
    aa: Optional[int] = AUTO                # antialiasing: AUTO, 1 off, n for n x n
    method: str = "robust"
    precision: str = "float64"
    whole_tree: bool = False                # the vectors at every hit of the tree
    vectors: bool = True                    # the vectors and the lights' markers drawn over the image
    legend: bool = True                     # the key of what is drawn (and of a term view's colors)
    grid: bool = False                      # slide 25's pixel grid
    pixel: Optional[Tuple[int, int]] = None  # the clicked pixel (column, row from the top left)
    pin: bool = False                       # Pin Q at the clicked pixel
    presentation: bool = False
    panel: Optional[str] = None             # the panel in front (a --view name), None: the window's choice
    algorithm_step: Optional[int] = None    # with panel "algorithm": its step, from 1

    def but(self, **changes):
        return replace(self, **changes)

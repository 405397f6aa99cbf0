"""Help > Rayscope Help (F1): what each part of the window does; Help > About: the version."""
import platform

from PySide6.QtCore import Qt, qVersion
from PySide6.QtWidgets import QDialog, QMessageBox, QTextBrowser, QVBoxLayout

import rayscope

HELP = """
<h2>Rayscope: what each part of the window does</h2>
<p>Rayscope renders the lecture's lighting model,
<b>I = ka·Ia·O + Σ<sub>lights</sub> [kd·Ip·O·(N·L) + ks·Ip·O·(R·V)<sup>n</sup>] + kt·T + kr·M</b>,
and shows the numbers behind every pixel.</p>
<table cellpadding="6">
<tr><td><b>The image</b> (middle)</td><td>Click a pixel: its ray tree opens in the inspector and the
vectors at the hit are drawn over the image: <b>N</b> the normal, <b>V</b> toward the eye, <b>L</b> toward
each light, <b>R</b> = 2N(N·L) − L, the refracted and mirror rays, and a blocked shadow ray in red to
the sphere that blocks it.</td></tr>
<tr><td><b>Show</b> (toolbar)</td><td>The full image, or one term alone: ambient, diffuse,
specular, each light, the shadow mask (lit, blocked, facing away), depth, normals, the
transmitted and mirror terms, each with a legend. <i>Normalize</i> brightens a dim term (its
factor is shown); <i>Antialiasing</i> chooses the passes; <i>Pixel grid</i> (Ctrl+G) draws the
canvas of slide 25 with Δw and the clicked pixel's P(i, j).</td></tr>
<tr><td><b>Method</b> (menu and toolbar)</td><td>The intersection (robust, or the textbook quadratic
of slide 22) and the precision (float64, float32). <i>Show: difference</i> maps how far the image
is from float64 robust's; the inspector gives both roots of the quadratic. The <i>Speed and
accuracy</i> tab charts every method's time and error for this scene.</td></tr>
<tr><td><b>Pin Q</b> (toolbar)</td><td>Keeps the inspector on the clicked surface point while the
eye moves: watch R·V and the specular term change at one point (slides 11-14). Without it the
inspector stays on the pixel (on the same canvas point when the density changes).</td></tr>
<tr><td><b>Objects</b> (left, top)</td><td>The camera, the lights and the spheres; select one to edit it.
Clicking the image selects the sphere the pixel sees. <i>+ Sphere</i>, <i>+ Light</i>,
<i>Duplicate</i> and <i>Delete</i> (or a right click) edit the scene text; Undo takes them back.</td></tr>
<tr><td><b>Properties</b> (left)</td><td>A slider and a number field per value (ka, kd, ks, n, kt,
η, kr, positions, colors). The image follows while you drag; the scene text changes with it.
The number fields keep every digit you type.</td></tr>
<tr><td><b>Scene text</b> (right)</td><td>The scene file itself. Typing renders at once; an error
is underlined with its line, column and a suggestion, and the last good image stays.</td></tr>
<tr><td><b>Inspector</b> (right)</td><td>The clicked pixel's ray tree as it would be written on the
board: Q, N0 = (Q − C)/r, each light's N·L, R·V and terms, refraction (with total internal
reflection), the sum and the 8-bit color. <i>Copy as text</i> copies it.</td></tr>
<tr><td><b>Side view</b> (right, tab)</td><td>The plane of the clicked ray as slide 5 draws it: the
eye, the canvas upright, the spheres cut as circles, the rays, the lights, and slide 22's two
roots on the ray.</td></tr>
<tr><td><b>Algorithm</b> (tab)</td><td>The lecture's pseudo-code; Next / Previous (or Right / Left)
step through the clicked pixel's computation, each step with its numbers and only its vectors
drawn over the image.</td></tr>
<tr><td><b>Derivation of R</b> (tab)</td><td>Slides 15-19 at the clicked hit: N' = N(N·L), S = N' − L,
R = N' + S = 2N(N·L) − L, θ and α, with the numbers. <i>Whole tree</i> (toolbar) draws the vectors
at every hit of the ray tree.</td></tr>
<tr><td><b>Scanline profile</b>, <b>Phong lobe</b> (tabs)</td><td>The clicked row's terms stacked
along x (diffuse falls off as cos θ, the highlight is narrow for a large n); (R·V)^n against the
angle α between R and V, with the clicked pixel's α marked.</td></tr>
<tr><td><b>Exercise</b> (menu)</td><td>A student's Python file of the lecture's formulas
(<i>Start a file to fill in…</i> writes one), checked against Rayscope's own pixel by pixel and again
at each save: per function how many pixels agree; the image shows theirs, the lecture's, or the
difference (disagreeing pixels in magenta); click a pixel for its inputs and both values
(docs/exercises.md).</td></tr>
</table>
<h3>Keys</h3>
<table cellpadding="4">
<tr><td>F11</td><td>presentation mode: full screen, large type, the room to the image (again: back)</td></tr>
<tr><td>Ctrl+Z, Ctrl+Shift+Z</td><td>undo, redo: every edit, typed or from a slider (one drag is one step)</td></tr>
<tr><td>Ctrl+O, Ctrl+S, Ctrl+Shift+S</td><td>open, save, save as (a name without an extension gets .pov)</td></tr>
<tr><td>Ctrl+E</td><td>export the image as PNG</td></tr>
<tr><td>F1</td><td>this page</td></tr>
</table>
<h3>Your work is kept</h3>
<p>Unsaved text is copied every few seconds to a recovery file; if Rayscope is killed or the power
goes, the next start offers it back. Saves never leave a half-written file. If the scene file is
changed by another program, Rayscope offers to reload it.</p>
<p>File &gt; Examples has a scene for each idea of the lecture; the lesson guide
(docs/lesson.md) walks through the lecture slide by slide.</p>
"""


def show_help(parent):
    dialog = QDialog(parent)
    dialog.setWindowTitle("Rayscope Help")
    dialog.setAttribute(Qt.WA_DeleteOnClose)
    text = QTextBrowser()
    text.setHtml(HELP)
    layout = QVBoxLayout(dialog)
    layout.addWidget(text)
    dialog.resize(820, 680)
    dialog.show()
    return dialog


def about_text():
    import numba
    import numpy
    return (f"<h3>Rayscope {rayscope.__version__}</h3>"
            "<p>A ray tracer for teaching photorealistic shading: the lecture's model, exact to an "
            "independent float64 reference, with every pixel's numbers on screen.</p>"
            f"<p>Python {platform.python_version()} · numpy {numpy.__version__} · numba {numba.__version__} · "
            f"Qt {qVersion()}</p>")


def show_about(parent):
    QMessageBox.about(parent, "About Rayscope", about_text())

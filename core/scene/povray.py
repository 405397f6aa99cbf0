"""The scene in POV-Ray 3.7's own language, and POV-Ray run on it (when it is installed).

Mapping, measured against POV-Ray 3.7.0.10: POV-Ray is left-handed, so every z is negated;
the canvas (side s in the plane z = 0, centred on the origin) becomes `direction` from the
eye to the canvas centre with `up` and `right` of length s; Ia is `ambient_light`; ka, kd,
ks and n are `ambient`, `diffuse`, `phong` and `phong_size`; kt is the pigment's `transmit`
(unfiltered, as Rayscope's kt·T), eta the interior's `ior`, kr `reflection`.
"""
import re
import shutil
import subprocess

import numpy as np

from rayscope.core.files import write_whole
from rayscope.core.scene.writer import number

DIFFERENCES = """\
// Where POV-Ray's model differs from Rayscope's (docs/scene-language.md, section 5):
// - POV-Ray dims ambient and diffuse by the transmitted share (1 - kt); Rayscope does not.
// - POV-Ray lets light through transparent spheres to the surfaces behind them; Rayscope's
//   shadow rays are blocked by every sphere, transparent ones included.
// - On total internal reflection POV-Ray adds the reflected ray without the kt weight.
// - phong matches Rayscope's specular for white objects only; for colored ones `metallic`
//   colors the highlight as Rayscope does, but not exactly (up to 2 levels of 255 off).
// Render linear and without antialiasing to compare with `rayscope render`:
//   povray +I{name} +O{stem}.png +W{d} +H{d} -A +WT2 File_Gamma=1.0 Display=off
"""


def num(x):
    return number(float(x) + 0.0)          # + 0.0: no "-0"


def vec(v, mirror_z=False):
    x, y, z = v
    return f"<{num(x)}, {num(y)}, {num(-float(z) if mirror_z else z)}>"


def is_white(O):
    return all(float(c) == 1.0 for c in O)


def to_pov(scene, name="scene.pov"):
    """The POV-Ray text of `scene`, with the model differences as a comment."""
    c = scene.camera
    s = c.screen_size
    E = c.location
    stem = name[:-4] if name.endswith(".pov") else name
    lines = ["// Written by `rayscope export-pov` (POV-Ray 3.7).",
             DIFFERENCES.format(name=name, stem=stem, d=c.density).rstrip("\n"),
             "#version 3.7;",
             "global_settings {",
             "  assumed_gamma 1.0",
             f"  ambient_light rgb {vec(scene.Ia)}",
             f"  max_trace_level {scene.max_trace_level}",
             f"  adc_bailout {num(scene.adc_bailout)}",
             "}",
             "camera {",
             "  perspective",
             f"  location {vec(E, True)}",
             f"  direction {vec((-E[0], -E[1], -E[2]), True)}",
             f"  up <0, {num(s)}, 0>",
             f"  right <{num(s)}, 0, 0>",
             "}",
             f"background {{ color rgb {vec(scene.background)} }}"]
    for light in scene.lights:
        lines.append(f"light_source {{ {vec(light.P, True)} color rgb {vec(light.Ip)} }}")
    lines += sphere_lines(scene.spheres)
    return "\n".join(lines) + "\n"


def sphere_columns(spheres):
    """The spheres in the packed layout (kernels/layout.py), as an (n, 14) array: the reader's own
    where it kept one (fast_reader.Spheres), else made from the Sphere objects."""
    packed = getattr(spheres, "packed", None)
    if packed is not None:
        return packed
    return np.array([[*sp.center, sp.radius, *sp.O, sp.finish.ka, sp.finish.kd, sp.finish.ks, sp.finish.n,
                      sp.finish.kt, sp.finish.eta, sp.finish.kr] for sp in spheres], dtype=np.float64).reshape(-1, 14)


def texts(column):
    """num() of every value of a column at once: repr's shortest round trip, no "-0", no trailing ".0"."""
    joined = " ".join(map(repr, (column + 0.0).tolist()))
    return re.sub(r"\.0(?= |$)", "", joined).split(" ") if len(column) else []


def column_texts(column):
    """texts() of a column whose values repeat (a color's): each distinct value written once."""
    values, which = np.unique(column + 0.0, return_inverse=True)
    written = texts(values)
    return [written[k] for k in which.tolist()]


def look_texts(columns):
    """For each sphere, what its line has before and after "R, G, B": the pigment's keyword, and
    its transmit, finish and interior to the closing brace; each distinct look written once."""
    R, G, B, ka, kd, ks, n, kt, eta, kr = (columns[:, k] for k in range(4, 14))
    white = (R == 1.0) & (G == 1.0) & (B == 1.0)
    # each row's bytes as one value (+ 0.0: -0 is 0, as num() writes it): numpy's unique over rows
    # took 1.2 s for 100,000 spheres, a dict of tuples 0.37 s, this 0.03 s
    rows = np.ascontiguousarray(np.column_stack([kt, ka, kd, ks, n, kr, eta, white]) + 0.0)
    _, first, which = np.unique(rows.view(np.dtype((np.void, rows.shape[1] * 8))).reshape(-1),
                                return_index=True, return_inverse=True)
    heads, tails = [], []
    for kt, ka, kd, ks, n, kr, eta, white in rows[first].tolist():
        finish = f"ambient {num(ka)} diffuse {num(kd)}"
        if ks > 0:
            finish += f" phong {num(ks)} phong_size {num(n)}"
            if not white:
                finish += " metallic"
        if kr > 0:
            finish += f" reflection {num(kr)}"
        interior = f"\n  interior {{ ior {num(eta)} }}" if kt > 0 else ""
        heads.append("rgbt <" if kt > 0 else "rgb <")
        tails.append(f"{f', {num(kt)}' if kt > 0 else ''}> }}\n  finish {{ {finish} }}{interior}\n}}")
    which = which.reshape(-1).tolist()
    return [heads[k] for k in which], [tails[k] for k in which]


def sphere_lines(spheres):
    """The spheres' POV-Ray lines. 100,000 spheres in about a second here, most of it repr: a
    column's numbers are written in one pass (a color's distinct values once each), and the rest
    of a line, a function of the finish and kt (few distinct), once for each."""
    columns = sphere_columns(spheres)
    if not len(columns):
        return []
    X, Y, Z, RAD = texts(columns[:, 0]), texts(columns[:, 1]), texts(-columns[:, 2]), texts(columns[:, 3])
    R, G, B = (column_texts(columns[:, k]) for k in (4, 5, 6))
    heads, tails = look_texts(columns)
    return [f"sphere {{ <{x}, {y}, {z}>, {r}\n  pigment {{ color {head}{red}, {green}, {blue}{tail}"
            for x, y, z, r, red, green, blue, head, tail in zip(X, Y, Z, RAD, R, G, B, heads, tails)]


def export(scene, path):
    path = str(path)
    write_whole(path, to_pov(scene, path.replace("\\", "/").rsplit("/", 1)[-1]), "the POV-Ray scene")


def povray_path():
    return shutil.which("povray")


TRACE_TIME = re.compile(r"Trace Time:.*?\(\s*([0-9.]+) seconds\)")


def run_povray(pov_path, png_path, density, threads=2):
    """Render with POV-Ray, linear, no antialiasing; return its own printed trace time in
    seconds (which leaves out parsing and start-up), or None when it printed none."""
    cmd = [povray_path(), f"+I{pov_path}", f"+O{png_path}", f"+W{density}", f"+H{density}", "-A",
           f"+WT{threads}", "File_Gamma=1.0", "Display=off", "-V", "-P"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    match = TRACE_TIME.search(done.stdout + done.stderr)
    return float(match.group(1)) if match else None

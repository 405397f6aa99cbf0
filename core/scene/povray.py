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
    for sp in scene.spheres:
        f = sp.finish
        pigment = (f"rgbt <{', '.join(num(x) for x in sp.O)}, {num(f.kt)}>"
                   if f.kt > 0 else f"rgb {vec(sp.O)}")
        finish = f"ambient {num(f.ka)} diffuse {num(f.kd)}"
        if f.ks > 0:
            finish += f" phong {num(f.ks)} phong_size {num(f.n)}"
            if not is_white(sp.O):
                finish += " metallic"
        if f.kr > 0:
            finish += f" reflection {num(f.kr)}"
        lines.append(f"sphere {{ {vec(sp.center, True)}, {num(sp.radius)}")
        lines.append(f"  pigment {{ color {pigment} }}")
        lines.append(f"  finish {{ {finish} }}")
        if f.kt > 0:
            lines.append(f"  interior {{ ior {num(f.eta)} }}")
        lines.append("}")
    return "\n".join(lines) + "\n"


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

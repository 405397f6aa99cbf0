"""Write a Scene as text that reads back to an equal Scene.

Floats are written with repr(), Python's shortest form that round-trips exactly.
"""
from rayscope.core.scene import keywords as kw
from rayscope.core.scene.model import Finish


def number(x):
    if isinstance(x, int):
        return str(x)
    text = repr(float(x))
    return text[:-2] if text.endswith(".0") else text


def vector(v):
    return "<" + ", ".join(number(c) for c in v) + ">"


def write_scene(scene):
    c = scene.camera
    lines = [
        f"camera {{ location {vector(c.location)}  screen_size {number(c.screen_size)}  density {c.density} }}",
        f"light_ambient {{ rgb {vector(scene.Ia)} }}",
        f"background {{ rgb {vector(scene.background)} }}",
        f"global_settings {{ max_trace_level {scene.max_trace_level}  adc_bailout {number(scene.adc_bailout)} }}",
    ]
    lines += [f"light_source {{ {vector(light.P)}, rgb {vector(light.Ip)} }}" for light in scene.lights]
    for sphere in scene.spheres:
        lines.append(f"sphere {{ {vector(sphere.center)}, {number(sphere.radius)}")
        lines.append(f"  color {{ rgb {vector(sphere.O)} }}")
        lines.append(f"  finish {{ {finish_fields(sphere.finish)} }}")
        lines.append("}")
    return "\n".join(lines) + "\n"


def finish_fields(finish: Finish):
    return " ".join(f"{keyword} {number(getattr(finish, attribute))}"
                    for keyword, (attribute, _) in kw.FINISH_FIELDS.items())

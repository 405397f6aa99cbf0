"""The editable parameters of each scene object: the controls' table, and reading a value
from the model by its path. No Qt: the properties panel builds its widgets from this."""
from dataclasses import dataclass

from rayscope.core.scene import keywords as kw
from rayscope.core.scene import paths


@dataclass(frozen=True)
class Param:
    label: str
    field: str          # path below the object: "finish.phong_size", "center[1]", "rgb"
    lo: float           # slider range (the number field allows more, see spin_lo/spin_hi)
    hi: float
    spin_lo: float
    spin_hi: float
    decimals: int = 3
    log: bool = False
    integer: bool = False
    kind: str = "number"    # "number", or "color" for a whole rgb vector (a color button)
    tip: str = ""
    position: bool = False  # a coordinate: the slider spans the scene's size around the value
    mark: float = None      # a value the slider marks with a tick (eta = 1: no refraction)


def _xyz(name, field, lo, hi):
    return [Param(f"{name} {axis}", f"{field}[{k}]", lo, hi, -1e6, 1e6, 2, position=True,
                  tip="Shift-drag, the arrow keys or the wheel (once clicked) for fine steps")
            for k, axis in enumerate("xyz")]


def _rgb(name, field):
    return [Param(name, field, 0, 1, 0, 100, kind="color", tip="click to choose a color")] + \
        [Param(f"  {c}", f"{field}[{k}]", 0, 1, 0, 100) for k, c in enumerate("RGB")]


def _finish(word):
    """A finish field's label: the lecture's symbol, then the keyword ('η  index')."""
    return f"{paths.SYMBOLS[('sphere', f'finish.{word}')]}  {word}"


def _named(word, kind, field):
    """'color O', 'location E': a word and the lecture's symbol for the field."""
    return f"{word} {paths.SYMBOLS[(kind, field)]}"


FINISH = [
    Param(_finish("ambient"), "finish.ambient", 0, 1, 0, 100, tip="ka: ambient term ka·Ia·O"),
    Param(_finish("diffuse"), "finish.diffuse", 0, 1, 0, 100, tip="kd: diffuse term kd·Ip·O·(N·L)"),
    Param(_finish("specular"), "finish.specular", 0, 1, 0, 100, tip="ks: specular term ks·Ip·O·(R·V)^n"),
    Param(_finish("phong_size"), "finish.phong_size", 1, 10000, 0.001, 1e9, 3, log=True,
          tip="n: the specular exponent (logarithmic slider)"),
    Param(_finish("transparent"), "finish.transparent", 0, 1, 0, 100, tip="kt: weight of the refracted ray"),
    Param(_finish("index"), "finish.index", 0.25, 4, 0.001, 100, log=True, mark=1.0,
          tip="eta: index of refraction; the tick is eta = 1 (no refraction), below it the sphere is "
              "less dense than its surroundings (total internal reflection from outside)"),
    Param(_finish("reflection"), "finish.reflection", 0, 1, 0, 100, tip="kr: weight of the mirror ray"),
]

TABLE = {
    "sphere": _xyz("center", "center", -100, 100) + [Param("radius", "radius", 0.1, 100, 1e-9, 1e9, 2)]
    + _rgb(_named("color", "sphere", "color.rgb"), "color.rgb") + FINISH,
    "light_source": _xyz(_named("position", "light_source", "position"), "position", -300, 300)
    + _rgb(_named("color", "light_source", "rgb"), "rgb"),
    "light_ambient": _rgb(_named("color", "light_ambient", "rgb"), "rgb"),
    "background": _rgb("color", "rgb"),
    "camera": _xyz(_named("location", "camera", "location"), "location", -200, 200)
    + [Param(_named("screen_size", "camera", "screen_size"), "screen_size", 1, 200, 1e-6, 1e9, 2),
       Param("density", "density", 8, 1000, 1, 1e9, 0, integer=True,
             tip=f"pixels per side (at most {kw.MAX_DENSITY}; a larger one is said under the scene text)")],
    "global_settings": [Param("max_trace_level", "max_trace_level", 1, 20, 1, 1000, 0, integer=True),
                        Param("adc_bailout", "adc_bailout", 0, 0.1, 0, 1, 5)],
}

TITLES = {"camera": "Camera", "light_ambient": "Ambient light", "background": "Background",
          "global_settings": "Global settings"}


def scene_size(scene):
    """How far a position slider moves an object from end to end: about the scene's size (the
    canvas window, or the spheres' extent where larger)."""
    size = scene.camera.screen_size
    packed = getattr(scene.spheres, "packed", None)      # a large scene's spheres, one array (C, r first)
    if packed is not None and len(packed):
        reach = packed[:, 3:4]
        lo, hi = (packed[:, 0:3] - reach).min(axis=0).tolist(), (packed[:, 0:3] + reach).max(axis=0).tolist()
        size = max(size, max(h - l for h, l in zip(hi, lo)))
    elif scene.spheres:
        lo = [min(s.center[k] - s.radius for s in scene.spheres) for k in range(3)]
        hi = [max(s.center[k] + s.radius for s in scene.spheres) for k in range(3)]
        size = max(size, max(h - l for h, l in zip(hi, lo)))
    return size


def kind_of(key):
    """'sphere[2]' -> 'sphere'."""
    return paths.parse(key).kind


def title(key):
    p = paths.parse(key)
    if p.index is not None:
        return f"{'Sphere' if p.kind == 'sphere' else 'Light'} {p.index}"
    return TITLES[key]


def object_keys(scene):
    return paths.objects(scene)


def value_at(scene, path):
    """The model's value for a parameter path (a number or a 3-tuple)."""
    return paths.value(scene, path)

"""The editable parameters of each scene object: the controls' table, and reading a value
from the model by its path. No Qt: the properties panel builds its widgets from this."""
from dataclasses import dataclass

from rayscope.core.scene import keywords as kw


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


def _xyz(name, field, lo, hi):
    return [Param(f"{name} {axis}", f"{field}[{k}]", lo, hi, -1e6, 1e6, 2) for k, axis in enumerate("xyz")]


def _rgb(name, field):
    return [Param(name, field, 0, 1, 0, 100, kind="color", tip="click to choose a color")] + \
        [Param(f"  {c}", f"{field}[{k}]", 0, 1, 0, 100) for k, c in enumerate("RGB")]


FINISH = [
    Param("ka  ambient", "finish.ambient", 0, 1, 0, 100, tip="ka: ambient term ka·Ia·O"),
    Param("kd  diffuse", "finish.diffuse", 0, 1, 0, 100, tip="kd: diffuse term kd·Ip·O·(N·L)"),
    Param("ks  specular", "finish.specular", 0, 1, 0, 100, tip="ks: specular term ks·Ip·O·(R·V)^n"),
    Param("n  phong_size", "finish.phong_size", 1, 10000, 0.001, 1e9, 3, log=True,
          tip="n: the specular exponent (logarithmic slider)"),
    Param("kt  transparent", "finish.transparent", 0, 1, 0, 100, tip="kt: weight of the refracted ray"),
    Param("η  index", "finish.index", 1, 3, 0.001, 100, tip="eta: index of refraction"),
    Param("kr  reflection", "finish.reflection", 0, 1, 0, 100, tip="kr: weight of the mirror ray"),
]

TABLE = {
    "sphere": _xyz("center", "center", -100, 100) + [Param("radius", "radius", 0.1, 100, 1e-9, 1e9, 2)]
    + _rgb("color O", "color.rgb") + FINISH,
    "light_source": _xyz("position P", "position", -300, 300) + _rgb("color Ip", "rgb"),
    "light_ambient": _rgb("color Ia", "rgb"),
    "background": _rgb("color", "rgb"),
    "camera": _xyz("location E", "location", -200, 200)
    + [Param("screen_size s", "screen_size", 1, 200, 1e-6, 1e9, 2),
       Param("density", "density", 8, 1000, 1, kw.MAX_DENSITY, 0, integer=True, tip="pixels per side")],
    "global_settings": [Param("max_trace_level", "max_trace_level", 1, 20, 1, 1000, 0, integer=True),
                        Param("adc_bailout", "adc_bailout", 0, 0.1, 0, 1, 5)],
}

TITLES = {"camera": "Camera", "light_ambient": "Ambient light", "background": "Background",
          "global_settings": "Global settings"}


def kind_of(key):
    """'sphere[2]' -> 'sphere'."""
    return key.split("[")[0]


def title(key):
    if "[" in key:
        name, index = key[:-1].split("[")
        return f"{'Sphere' if name == 'sphere' else 'Light'} {index}"
    return TITLES[key]


def object_keys(scene):
    return (["camera", "light_ambient", "background", "global_settings"]
            + [f"light_source[{i}]" for i in range(len(scene.lights))]
            + [f"sphere[{k}]" for k in range(len(scene.spheres))])


def value_at(scene, path):
    """The model's value for a parameter path (a number or a 3-tuple)."""
    key, _, field = path.partition(".")
    index = None
    if field.endswith("]"):
        field, index = field[:-3], int(field[-2])
    value = _field(scene, key, field)
    return value[index] if index is not None else value


def _field(scene, key, field):
    if key == "camera":
        return getattr(scene.camera, field)
    if key in ("light_ambient", "background"):
        return scene.Ia if key == "light_ambient" else scene.background
    if key == "global_settings":
        return getattr(scene, field)
    k = int(key[key.index("[") + 1:-1])
    if key.startswith("light_source"):
        return scene.lights[k].P if field == "position" else scene.lights[k].Ip
    sphere = scene.spheres[k]
    if field.startswith("finish."):
        return getattr(sphere.finish, kw.FINISH_FIELDS[field[7:]][0])
    return {"center": sphere.center, "radius": sphere.radius, "color.rgb": sphere.O}[field]

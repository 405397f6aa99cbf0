"""Parameter paths: the one name of every value of a scene, as the reader's spans, the editor,
the window's sliders and the undo names use it (docs/scene-language.md, "Parameter paths").

A path names an object, then optionally a field below it, then optionally one component (0, 1,
2) of a vector field; the field's words are the scene language's own keywords:

    sphere[2]                      an object (sphere and light_source count from 0)
    sphere[2].finish.diffuse       a field (kd)
    sphere[1].center[0]            one component of a vector field
    camera.location[2]   light_source[0].position[1]   light_ambient.rgb[0]   sphere[0].color.rgb[1]

    p = parse("sphere[2].finish.diffuse")   # Path(kind='sphere', index=2, field='finish.diffuse', component=None)
    str(p) == "sphere[2].finish.diffuse"    # format(p) gives the same text
    value(scene, p)                         # scene.spheres[2].finish.kd; a bad path is a PathError

Every path that `parse` accepts formats back to the same text, and `all_paths(scene)` lists every
valid path of a scene: exactly the spans the reader records for that scene as `write_scene`
writes it. A bad path is a one-line PathError that names the nearest valid one.
"""
import difflib
import re
from dataclasses import dataclass
from functools import lru_cache

from rayscope.core.errors import RayscopeError
from rayscope.core.scene import keywords as kw

# the types a path's value has: a whole object, a block inside a sphere (color, finish), a
# vector (3-tuple), a number (float) or an integer
OBJECT, BLOCK, VECTOR, NUMBER, INTEGER = "object", "block", "vector", "number", "integer"

INDEXED = ("light_source", "sphere")          # the statements that occur 0 or more times
SINGLE = ("camera", "light_ambient", "background", "global_settings")
KINDS = SINGLE + INDEXED                      # in the order all_paths lists them


def _table():
    """kind -> {field: (attributes from the object to the value, type)}, in the writer's order."""
    finish = {f"finish.{word}": (("finish", attribute), kind) for word, (attribute, kind) in kw.FINISH_FIELDS.items()}
    return {
        "camera": {word: ((attribute,), kind) for word, (attribute, kind) in kw.CAMERA_FIELDS.items()},
        "light_ambient": {"rgb": (("Ia",), VECTOR)},
        "background": {"rgb": (("background",), VECTOR)},
        "global_settings": {word: ((attribute,), kind) for word, (attribute, kind) in kw.GLOBAL_FIELDS.items()},
        "light_source": {"position": (("P",), VECTOR), "rgb": (("Ip",), VECTOR)},
        "sphere": {"center": (("center",), VECTOR), "radius": (("radius",), NUMBER),
                   "color": (("O",), BLOCK), "color.rgb": (("O",), VECTOR),
                   "finish": (("finish",), BLOCK), **finish},
    }


FIELDS = _table()

# The lecture's names of the fields, where it has one: the sliders' labels (app/widgets/params.py)
# and the sweep's frames (core/teaching/sweep.py) say `η = 1.33`, not `sphere[0].finish.index`.
SYMBOLS = {
    ("sphere", "finish.ambient"): "ka", ("sphere", "finish.diffuse"): "kd", ("sphere", "finish.specular"): "ks",
    ("sphere", "finish.phong_size"): "n", ("sphere", "finish.transparent"): "kt", ("sphere", "finish.index"): "η",
    ("sphere", "finish.reflection"): "kr", ("sphere", "color.rgb"): "O", ("sphere", "radius"): "r",
    ("light_source", "position"): "P", ("light_source", "rgb"): "Ip", ("light_ambient", "rgb"): "Ia",
    ("camera", "location"): "E", ("camera", "screen_size"): "s",
}
AXES = {"position": "xyz", "location": "xyz", "center": "xyz", "rgb": "RGB", "color.rgb": "RGB"}


def symbol(path):
    """The lecture's name of a path's field ('η' for sphere[0].finish.index, 'E' for
    camera.location[2]: the vector's), or None where it has none (center, density, ...)."""
    p = parse(path)
    return SYMBOLS.get((p.kind, p.field))


def lecture_name(path):
    """A path's field as the lecture names it, its component by axis: 'η', 'kd', 'E z', 'O G',
    'center x'; the keyword where the lecture has no symbol ('density', 'max_trace_level')."""
    p = parse(path)
    if p.field is None:
        return p.key
    name = symbol(p) or (p.kind if p.field == "rgb" else p.keyword)        # background.rgb: 'background'
    return name if p.component is None else f"{name} {AXES[p.field][p.component]}"


_PATH = re.compile(r"(?P<kind>[A-Za-z_]\w*)(?:\[(?P<index>0|[1-9]\d*)\])?"
                   r"(?:\.(?P<field>[A-Za-z_]\w*(?:\.[A-Za-z_]\w*)?))?(?:\[(?P<component>[0-2])\])?")


class PathError(RayscopeError):
    """A parameter path that names nothing (in the language, or in this scene): one line."""


@dataclass(frozen=True)
class Path:
    kind: str                   # the statement: "sphere", "light_source", "camera", ...
    index: int = None           # which sphere or light (from 0); None for the other statements
    field: str = None           # below the object: "center", "finish.diffuse", "color.rgb", "rgb", ...
    component: int = None       # 0, 1 or 2 of a vector field; None for the whole value

    def __str__(self):
        return format(self)

    @property
    def key(self):
        """The object's own path: 'sphere[2]' for 'sphere[2].finish.diffuse'."""
        return self.kind if self.index is None else f"{self.kind}[{self.index}]"

    @property
    def type(self):
        """OBJECT, BLOCK, VECTOR, NUMBER or INTEGER."""
        if self.field is None:
            return OBJECT
        if self.component is not None:
            return NUMBER
        return FIELDS[self.kind][self.field][1]

    @property
    def vector(self):
        """The whole vector's path, for a component; None otherwise."""
        return None if self.component is None else Path(self.kind, self.index, self.field)

    def component_path(self, k):
        """The path of component k of this vector field."""
        return Path(self.kind, self.index, self.field, k)

    @property
    def block(self):
        """'finish' or 'color' for a field inside a sphere's block, else None."""
        head, dot, _ = (self.field or "").partition(".")
        return head if dot else None

    @property
    def keyword(self):
        """The field's last word as the text writes it: 'diffuse' for 'finish.diffuse'."""
        return None if self.field is None else self.field.rpartition(".")[2]


def format(path):
    """The text of a path (a Path or a text already): parse(format(p)) == p."""
    if isinstance(path, str):
        return path
    text = path.key
    if path.field is not None:
        text += f".{path.field}"
    if path.component is not None:
        text += f"[{path.component}]"
    return text


def parse(text):
    """The Path a text names, checked against the language (not yet against a scene: see
    `check`). A Path is returned as it is. PathError names the nearest valid path."""
    if isinstance(text, Path):
        return text
    return _parse(text)


@lru_cache(maxsize=4096)
def _parse(text):
    m = _PATH.fullmatch(text) if isinstance(text, str) else None
    if m is None:
        raise _unknown(text)
    kind, index, field, component = m.group("kind", "index", "field", "component")
    if kind not in FIELDS or (index is None) != (kind not in INDEXED):
        raise _unknown(text)
    index = None if index is None else int(index)
    if field is None:
        if component is not None:
            raise _unknown(text)
        return Path(kind, index)
    if field not in FIELDS[kind] or (component is not None and FIELDS[kind][field][1] != VECTOR):
        raise _unknown(text)
    return Path(kind, index, field, None if component is None else int(component))


def _unknown(text):
    """PathError for a text the language does not name, with the nearest path it does name (a
    model's name for a field, as 'finish.kd' or 'O', leads to its keyword)."""
    text = str(text)
    m = re.search(r"\[(\d+)\]", text)
    index = int(m.group(1)) if m else 0
    candidates = {}
    for kind in KINDS:
        for p in _paths_of(kind, index if kind in INDEXED else None):
            candidates[str(p)] = str(p)
            if p.field is not None and p.type != BLOCK:
                for name in {_model_name(p), _model_name(p).rpartition(".")[2]}:     # finish.kd, kd
                    candidates.setdefault(format(Path(p.kind, p.index, name, p.component)), str(p))
    nearest = difflib.get_close_matches(text, candidates, n=1, cutoff=0.1) or ["camera"]
    return PathError(f"no parameter path {text!r} (did you mean '{candidates[nearest[0]]}'?)")


def _model_name(p):
    """The field's name in the model and the lecture: 'finish.kd' for 'finish.diffuse', 'O' for 'color.rgb'."""
    attributes = FIELDS[p.kind][p.field][0]
    return ".".join(attributes)


def _paths_of(kind, index):
    """Every Path of one object, the object first, each vector before its components."""
    out = [Path(kind, index)]
    for field, (_, type_) in FIELDS[kind].items():
        out.append(Path(kind, index, field))
        if type_ == VECTOR:
            out += [Path(kind, index, field, k) for k in range(3)]
    return out


def _count(scene, kind):
    return len(scene.spheres) if kind == "sphere" else len(scene.lights)


def exists(scene, path):
    """True where `path` (a text or Path) names a value of `scene`."""
    try:
        check(scene, path)
    except PathError:
        return False
    return True


def check(scene, path):
    """The Path, checked against the language and against `scene` (its sphere or light exists)."""
    p = parse(path)
    if p.index is not None and p.index >= _count(scene, p.kind):
        n = _count(scene, p.kind)
        what = f"{n} {p.kind}{'' if n == 1 else 's'}"
        if n == 0:
            raise PathError(f"no {p.key} in the scene (it has no {p.kind})")
        nearest = Path(p.kind, n - 1, p.field, p.component)
        raise PathError(f"no {p.key} in the scene (it has {what}; did you mean '{nearest}'?)")
    return p


def value(scene, path):
    """The model's value at `path`: a number, a 3-tuple, or for an object path the model's object
    (Camera, Light, Sphere; light_ambient and background their color; global_settings a dict)."""
    p = check(scene, path)
    if p.field is None:
        return _object(scene, p)
    attributes, _ = FIELDS[p.kind][p.field]
    target = scene if p.index is None and p.kind != "camera" else _object(scene, p)
    for attribute in attributes:
        target = getattr(target, attribute)
    return target if p.component is None else target[p.component]


def _object(scene, p):
    if p.kind == "camera":
        return scene.camera
    if p.kind == "light_ambient":
        return scene.Ia
    if p.kind == "background":
        return scene.background
    if p.kind == "global_settings":
        return {word: getattr(scene, attribute) for word, (attribute, _) in kw.GLOBAL_FIELDS.items()}
    return (scene.spheres if p.kind == "sphere" else scene.lights)[p.index]


def objects(scene):
    """The object paths of `scene`: the single statements, then each light, then each sphere."""
    return list(SINGLE) + [f"light_source[{i}]" for i in range(len(scene.lights))] \
        + [f"sphere[{k}]" for k in range(len(scene.spheres))]


def all_paths(scene):
    """Every valid path of `scene` as text, each object followed by its fields."""
    out = []
    for kind in SINGLE:
        out += [str(p) for p in _paths_of(kind, None)]
    for kind in INDEXED:
        for i in range(_count(scene, kind)):
            out += [str(p) for p in _paths_of(kind, i)]
    return out

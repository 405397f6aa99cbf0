"""Change one value of a scene's text and leave everything else as the person wrote it.

`set_value(parsed, path, value)` returns the new text. `path` is a parameter path (core/scene/paths.py:
"sphere[0].finish.phong_size", "sphere[0].center[1]", "camera.density", "light_source[1].rgb");
`value` is a number, or a 3-tuple for a vector.
A number present in the text is replaced in place; a field that is absent is inserted where
a person would write it (into its block before the '}', creating the block if need be).
"""
from rayscope.core.errors import RayscopeError
from rayscope.core.scene import paths, placement
from rayscope.core.scene.reader import read_scene
from rayscope.core.scene.writer import number, vector

# statements that may be created when absent (a sphere's or light's fields are always present)
_CREATED = ("camera", "light_ambient", "background", "global_settings")


def format_value(value, integer=False):
    if isinstance(value, (tuple, list)):
        return vector(value)
    return str(int(round(value))) if integer else number(float(value))


def set_value(parsed, path, value):
    """The text of `parsed` with the value at `path` (a text or paths.Path) set to `value`; a
    path the scene has no value at is a PathError (a RayscopeError) naming the nearest one."""
    p = paths.check(parsed.scene, path)
    if p.type in (paths.OBJECT, paths.BLOCK):
        raise paths.PathError(f"{p} is not a value: name one of its fields (as in '{_first_field(p)}')")
    text, spans, name = parsed.text, parsed.spans, str(p)
    if isinstance(value, (tuple, list)) and str(p.component_path(0)) in spans:
        for k in (2, 1, 0):               # from the back, so earlier offsets stay valid
            start, end = spans[str(p.component_path(k))]
            text = text[:start] + number(float(value[k])) + text[end:]
        return text
    if name in spans:
        start, end = spans[name]
        return text[:start] + format_value(value, p.type == paths.INTEGER) + text[end:]
    if p.component is not None:           # one component of an absent vector: write the vector
        current = list(paths.value(parsed.scene, p.vector))
        current[p.component] = float(value)
        return set_value(parsed, p.vector, tuple(current))
    return _insert(parsed, p, format_value(value, p.type == paths.INTEGER))


def _first_field(p):
    """The path of the first value below the object or block `p`."""
    return next(f"{p.key}.{field}" for field, (_, type_) in paths.FIELDS[p.kind].items()
                if type_ != paths.BLOCK and (p.field is None or field.startswith(p.field + ".")))


def _insert(parsed, p, value_text):
    """The text with the absent field `p` written into its block (the block, or the statement,
    created where it is absent too)."""
    text, spans, head = parsed.text, parsed.spans, p.key
    if p.kind == "sphere" and p.block == "color":      # "color.rgb"
        return _into_block(text, spans[head], f"color {{ rgb {value_text} }}", own_line=True)
    if p.kind == "sphere" and p.block == "finish":
        entry = f"{p.keyword} {value_text}"
        if f"{head}.finish" in spans:
            return _into_block(text, spans[f"{head}.finish"], entry)
        return _into_block(text, spans[head], f"finish {{ {entry} }}", own_line=True)
    if p.kind in _CREATED:
        entry = f"{p.field} {value_text}"
        if head in spans:
            return _into_block(text, spans[head], entry)
        return _new_statement(parsed, f"{head} {{ {entry} }}", head)
    raise RayscopeError(f"cannot add {str(p)!r}")


def _into_block(text, span, entry, own_line=False):
    """Insert `entry` just before the block's closing '}' (span ends after it)."""
    close = span[1] - 1
    line_start = text.rfind("\n", 0, close) + 1
    before = text[line_start:close]
    if own_line and before.strip() == "" and line_start > span[0]:
        indent = before + "  "             # the '}' stands alone: a new line above it
        return text[:line_start] + indent + entry + "\n" + text[line_start:]
    pad = "" if text[close - 1:close].isspace() else " "
    return text[:close] + pad + entry + " " + text[close:]


def _new_statement(parsed, statement, head):
    """A new statement line: the camera before the first statement, the others after the camera."""
    text, spans = parsed.text, parsed.spans
    if head == "camera":
        first = min((s for p, s in spans.items() if "." not in p), default=(len(text), len(text)))[0]
        return text[:first] + statement + "\n" + text[first:]
    anchor = spans.get("camera")
    if anchor is None:
        sep = "" if text == "" or text.endswith("\n") else "\n"
        return text + sep + statement + "\n"
    line_end = text.find("\n", anchor[1])
    line_end = len(text) if line_end < 0 else line_end
    return text[:line_end] + "\n" + statement + text[line_end:]


# -- whole objects: add, duplicate, delete (the Objects list's buttons) ------------------------

NEW = {"sphere": "sphere { <0, 0, 0>, 10  color { rgb <1, 1, 1> }  finish { diffuse 0.6 } }",
       "light_source": "light_source { <0, 100, 100>, rgb <1, 1, 1> }"}


def _count(scene, kind):
    return len(scene.spheres) if kind == "sphere" else len(scene.lights)


def _line_after(text, offset):
    end = text.find("\n", offset)
    return len(text) if end < 0 else end


def _new_text(scene, kind):
    """A new object's statement, placed where the eye sees it (placement.py)."""
    if kind == "sphere":
        center, radius = placement.new_sphere(scene)
        return (f"sphere {{ {vector(_round(center))}, {number(_round([radius])[0])}  color {{ rgb <1, 1, 1> }}"
                f"  finish {{ diffuse 0.6 }} }}")
    return f"light_source {{ {vector(_round(placement.new_light(scene)))}, rgb <1, 1, 1> }}"


def _round(values):
    """To 3 significant digits: a number a person would write."""
    return tuple(float(f"{v:.3g}") for v in values)


def add_object(parsed, kind):
    """(text, key): a new sphere or light, on its own line after the last of its kind (or at
    the end), where the eye sees it."""
    n = _count(parsed.scene, kind)
    last = parsed.spans.get(f"{kind}[{n - 1}]")
    text, new = parsed.text, _new_text(parsed.scene, kind)
    if last is None:
        sep = "" if text == "" or text.endswith("\n") else "\n"
        return text + sep + new + "\n", f"{kind}[{n}]"
    at = _line_after(text, last[1])
    return text[:at] + "\n" + new + text[at:], f"{kind}[{n}]"


def duplicate_object(parsed, key):
    """(text, key of the copy): the object's text again on the next line, moved aside (a sphere
    by its radius to the right, a light by 20) so that both can be seen."""
    start, end = parsed.spans[key]
    text = parsed.text
    at = _line_after(text, end)
    copy = text[start:end]
    p = paths.parse(key)
    kind, k = p.kind, p.index
    new_text = text[:at] + "\n" + copy + text[at:]
    new_key = f"{kind}[{k + 1}]"
    again = read_scene(new_text, "<duplicate>")
    if kind == "sphere":
        sphere = again.scene.spheres[k + 1]
        return set_value(again, f"{new_key}.center[0]", sphere.center[0] + sphere.radius), new_key
    light = again.scene.lights[k + 1]
    return set_value(again, f"{new_key}.position[0]", light.P[0] + 20), new_key


def delete_object(parsed, key):
    """The text without the object's statement (and without its line, when it had one alone)."""
    start, end = parsed.spans[key]
    text = parsed.text
    line_start = text.rfind("\n", 0, start) + 1
    line_end = _line_after(text, end)
    if text[line_start:start].strip() == "" and text[end:line_end].strip() == "":
        return text[:line_start] + text[min(len(text), line_end + 1):]
    return text[:start] + text[end:]

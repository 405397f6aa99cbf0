"""Change one value of a scene's text and leave everything else as the person wrote it.

`set_value(parsed, path, value)` returns the new text. `path` is a parameter path as the
reader's spans name them ("sphere[0].finish.phong_size", "sphere[0].center[1]",
"camera.density", "light_source[1].rgb"); `value` is a number, or a 3-tuple for a vector.
A number present in the text is replaced in place; a field that is absent is inserted where
a person would write it (into its block before the '}', creating the block if need be).
"""
import re

from rayscope.core.scene import keywords as kw
from rayscope.core.errors import RayscopeError
from rayscope.core.scene.reader import read_scene
from rayscope.core.scene.writer import number, vector

_INDEXED = re.compile(r"^(.*)\[(\d)\]$")

# statements that may be created when absent, with the field keyword their value sits under
_SINGLE = {"light_ambient": "rgb", "background": "rgb"}


def format_value(value, integer=False):
    if isinstance(value, (tuple, list)):
        return vector(value)
    return str(int(round(value))) if integer else number(float(value))


def _is_integer(path):
    last = path.rsplit(".", 1)[-1]
    return last in ("density", "max_trace_level")


def set_value(parsed, path, value):
    """The text of `parsed` with the value at `path` set to `value`."""
    text, spans = parsed.text, parsed.spans
    m = _INDEXED.match(path)
    if isinstance(value, (tuple, list)) and f"{path}[0]" in spans:
        for k in (2, 1, 0):               # from the back, so earlier offsets stay valid
            start, end = spans[f"{path}[{k}]"]
            text = text[:start] + number(float(value[k])) + text[end:]
        return text
    if path in spans:
        start, end = spans[path]
        return text[:start] + format_value(value, _is_integer(path)) + text[end:]
    if m:                                 # one component of an absent vector: write the vector
        vec_path, k = m.group(1), int(m.group(2))
        current = list(current_vector(parsed.scene, vec_path))
        current[k] = float(value)
        return set_value(parsed, vec_path, tuple(current))
    return _insert(parsed, path, format_value(value, _is_integer(path)))


def current_vector(scene, path):
    """The model's vector at `path` (for an absent field, its default)."""
    head, _, field = path.partition(".")
    if head == "camera":
        return scene.camera.location
    if head == "light_ambient":
        return scene.Ia
    if head == "background":
        return scene.background
    index = int(head[head.index("[") + 1:-1])
    if head.startswith("light_source"):
        light = scene.lights[index]
        return light.P if field == "position" else light.Ip
    sphere = scene.spheres[index]
    return sphere.center if field == "center" else sphere.O


def _insert(parsed, path, value_text):
    text, spans = parsed.text, parsed.spans
    head, _, rest = path.partition(".")
    if head.startswith("sphere["):
        if head not in spans:
            raise RayscopeError(f"no {head} in the scene")
        part, _, field = rest.partition(".")
        if part == "color":               # "color.rgb"
            return _into_block(text, spans[head], f"color {{ rgb {value_text} }}", own_line=True)
        if part == "finish" and field in kw.FINISH_FIELDS:
            entry = f"{field} {value_text}"
            if f"{head}.finish" in spans:
                return _into_block(text, spans[f"{head}.finish"], entry)
            return _into_block(text, spans[head], f"finish {{ {entry} }}", own_line=True)
        raise RayscopeError(f"cannot add {path!r}")
    if head in _SINGLE or head in ("camera", "global_settings"):
        entry = f"{rest} {value_text}"
        if head in spans:
            return _into_block(text, spans[head], entry)
        return _new_statement(parsed, f"{head} {{ {entry} }}", head)
    raise RayscopeError(f"cannot add {path!r}")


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


def add_object(parsed, kind):
    """(text, key): a new sphere or light, on its own line after the last of its kind (or at
    the end), at a place the default camera sees."""
    n = _count(parsed.scene, kind)
    last = parsed.spans.get(f"{kind}[{n - 1}]")
    text = parsed.text
    if last is None:
        sep = "" if text == "" or text.endswith("\n") else "\n"
        return text + sep + NEW[kind] + "\n", f"{kind}[{n}]"
    at = _line_after(text, last[1])
    return text[:at] + "\n" + NEW[kind] + text[at:], f"{kind}[{n}]"


def duplicate_object(parsed, key):
    """(text, key of the copy): the object's text again on the next line, moved aside (a sphere
    by its radius to the right, a light by 20) so that both can be seen."""
    start, end = parsed.spans[key]
    text = parsed.text
    at = _line_after(text, end)
    copy = text[start:end]
    kind, k = key.split("[")[0], int(key[key.index("[") + 1:-1])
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

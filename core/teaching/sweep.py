"""`rayscope sweep SCENE PARAM (--values V1,V2,... | --from A --to B --steps N [--log])
[-o OUT.gif | -o OUT.png] [--frames DIR]`: one image per value of one parameter, for slides and
handouts.

PARAM is a parameter path (core/scene/paths.py, docs/scene-language.md section 7):
`sphere[0].finish.phong_size`, `sphere[1].center[0]`, `camera.location[2]`, ... Each value is
written into the scene's text as a slider writes it (core/scene/edit.py set_value) and the text is
read again, so a value the language refuses is the reader's one-line error. Every frame comes
from the compiled render kernel, as `rayscope render` draws it (renderer.render, png.save_png): a
frame of `--frames DIR` is byte for byte the PNG `rayscope render` writes for the scene with that
value written in. (A first `rayscope render` of a small scene before the kernels are compiled draws
with the numpy renderer instead, within 1/255; the sweep waits for the kernel, saying so, so that
its frames are always the kernel's.)

    -o OUT.gif     an animated GIF, one frame per value, the value written in a strip under the image
                   as the lecture names it, rounded: `η = 1.33`, `n = 60`, `E z = 12.5`
    -o OUT.png     a filmstrip: the frames side by side (in rows when many), each value under its frame,
                   the parameter's name and path over them (`η: sphere[0].finish.index`)
                   (in both, a sweep of camera.density shows every frame at the largest one's size,
                   each pixel a block)
    --frames DIR   DIR/frame-000.png, frame-001.png, ...: the plain images

Frames are rendered one after the other: the kernel already runs the rows of one image on every
core (numba prange), so frames side by side would only share the same cores.
"""
import io
import math
import os
import time

from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.render.typeface import fitted

MAX_FRAMES = 500
FRAME_NAME = "frame-{:03d}.png"
COLUMNS = 6                      # a filmstrip's widest row; more frames go on in rows


# -- the values -------------------------------------------------------------------------------

def parse_number(text, what):
    """A number in the scene language's syntax ('3', '-2.5', '1e3', '.5')."""
    from rayscope.core.scene.lexer import NUMBER, Source, tokenize
    try:
        tokens = tokenize(Source(text.strip(), what))[:-1]
    except SceneError:
        tokens = []
    if len(tokens) != 1 or tokens[0].kind != NUMBER or not math.isfinite(float(tokens[0].text)):
        raise RayscopeError(f"{what}: {text.strip()!r} is not a number")
    return float(tokens[0].text)


def sweep_values(values=None, start=None, stop=None, steps=None, log=False):
    """The values of a sweep: `values` as given (a list, or the text '3,12,60,700'), or `steps`
    values from `start` to `stop`, evenly spaced (geometrically with `log`)."""
    if values is not None:
        if start is not None or stop is not None or steps is not None or log:
            raise RayscopeError("give either --values or --from/--to/--steps, not both")
        if isinstance(values, str):
            values = [parse_number(v, "--values") for v in values.split(",")] if values.strip() else []
        if not values:
            raise RayscopeError("--values needs at least one value, as in --values 3,12,60,700")
        out = [float(v) for v in values]
    else:
        missing = [name for name, v in (("--from", start), ("--to", stop), ("--steps", steps)) if v is None]
        if missing:
            raise RayscopeError(f"a sweep needs --values V1,V2,... or --from A --to B --steps N (missing {', '.join(missing)})")
        if not 1 <= steps <= MAX_FRAMES:
            raise RayscopeError(f"--steps must be from 1 to {MAX_FRAMES}, found {steps}")
        start, stop = float(start), float(stop)
        if log and (start <= 0 or stop <= 0):
            raise RayscopeError(f"--log needs --from and --to above 0, found {start:g} and {stop:g}")
        if steps == 1:
            out = [start]
        elif log:
            out = [math.exp(math.log(start) + (math.log(stop) - math.log(start)) * k / (steps - 1)) for k in range(steps)]
        else:
            out = [start + (stop - start) * k / (steps - 1) for k in range(steps)]
        # the values between the ends to 4 significant digits, so that each reads as it is written
        if steps > 1:
            out = [start] + [float(f"{v:.4g}") for v in out[1:-1]] + [stop]
    if len(out) > MAX_FRAMES:
        raise RayscopeError(f"a sweep has at most {MAX_FRAMES} values, found {len(out)}")
    return out


def value_text(value, integer=False):
    """A value as the scene's text writes it: '60', '0.25', '1e-05'."""
    from rayscope.core.scene.writer import number
    return str(int(round(value))) if integer else number(float(value))


def rounded(value, digits=3):
    """A value for a frame's label, to `digits` significant digits: '1.33' for 1.3300000000000001,
    '0.25', '700', '0.000123', '1.5e-07'; a whole number as it is."""
    value = float(value)
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    e = math.floor(math.log10(abs(value)))
    if -4 <= e < 15:
        text = f"{value:.{max(0, digits - 1 - e)}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    mantissa, exponent = f"{value:.{digits - 1}e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.') if '.' in mantissa else mantissa}e{int(exponent)}"


def frame_labels(param, values):
    """Each frame's label: the parameter as the lecture names it and its value rounded, 'η = 1.33',
    'n = 60', 'E z = 12.5'; with as many digits (3 to 6) as tell every two different values apart."""
    from rayscope.core.scene import paths
    name = paths.lecture_name(param)
    for digits in range(3, 7):
        texts = [rounded(v, digits) for v in values]
        if len(set(texts)) == len(set(float(v) for v in values)):
            break
    return [f"{name} = {text}" for text in texts]


def sweep_title(param):
    """A filmstrip's heading: the lecture's name and the path it sweeps, 'η: sphere[0].finish.index'."""
    from rayscope.core.scene import paths
    return f"{paths.lecture_name(param)}: {paths.format(paths.parse(param))}"


def sweep_scenes(parsed, param, values, filename="<scene>"):
    """[(value, text, Scene)] of the sweep: each value written into `parsed` (a reader.Parsed) at
    `param` and read again. A path that is not a number of this scene, or a value the language
    refuses, is one line; nothing is rendered before every value reads."""
    from rayscope.core.scene import paths
    from rayscope.core.scene.edit import set_value
    from rayscope.core.scene.reader import read_scene
    p = paths.check(parsed.scene, param)
    if p.type == paths.VECTOR:
        raise paths.PathError(f"{p} is a vector: sweep one component, as in '{p.component_path(0)}'")
    if p.type in (paths.OBJECT, paths.BLOCK):
        raise paths.PathError(f"{p} is not a number: sweep one of its fields, as in '{_first_number(p)}'")
    integer = p.type == paths.INTEGER
    out = []
    for v in values:
        if integer:
            if v != int(v):
                raise RayscopeError(f"{p} is a whole number: {value_text(v)} is not one")
            v = int(v)
        try:
            scene = read_scene(set_value(parsed, p, v), filename)
        except SceneError as e:
            raise RayscopeError(f"{p} = {value_text(v, integer)}: {e.message}") from None
        out.append((v, scene.text, scene.scene))
    return out


def _first_number(p):
    from rayscope.core.scene import paths
    return next(f"{p.key}.{field}" for field, (_, type_) in paths.FIELDS[p.kind].items()
                if type_ in (paths.NUMBER, paths.INTEGER) and (p.field is None or field.startswith(p.field + ".")))


# -- the frames -------------------------------------------------------------------------------

def render_frames(scenes, aa=1, method="robust", precision="float64", progress=None, cancelled=None,
                  announce=None):
    """The 8-bit image of each Scene, from the compiled render kernel (renderer.render, as
    `rayscope render` calls it). progress(k, n, seconds) after each frame; None where
    `cancelled()` turns true before the last frame."""
    from rayscope.core.render import prepare
    from rayscope.core.render import renderer as R
    from rayscope.core.render.limits import check_image_fits
    for scene in scenes:                 # (aa and the method are checked by make_sweep, its caller)
        check_image_fits(scene.camera.density)
    if prepare.missing(["render_rows"]):
        prepare.wait_for(["render_rows"])
    R.warm_up(method, precision)
    if announce is not None:             # a long sweep is said before it starts (render/long_work.py)
        from rayscope.core.render import long_work as W
        estimate = W.total(W.estimate(scene, aa, method, precision) for scene in scenes)
        if estimate.long:
            announce(estimate.sentence())
    images = []
    for k, scene in enumerate(scenes):
        if cancelled is not None and cancelled():
            return None
        start = time.perf_counter()
        images.append(R.render(scene, aa, method, precision).image)
        if progress:
            progress(k + 1, len(scenes), time.perf_counter() - start)
    return images


def frame_outputs(folder, images):
    """(folder/frame-000.png, its PNG bytes, what) of each image: as `rayscope render` writes it."""
    from rayscope.core.render.png import png_bytes
    return [(os.path.join(folder, FRAME_NAME.format(k)), png_bytes(image), "the frames") for k, image in enumerate(images)]


def write_frames(folder, images):
    """folder/frame-000.png, ...: each image as `rayscope render` writes it, all or none."""
    from rayscope.core.files import write_all
    outputs = frame_outputs(folder, images)
    write_all(outputs)
    return [path for path, _, _ in outputs]


def _labelled(image, label, strip, size=None, background=(255, 255, 255), ink=(20, 20, 20)):
    """The image (scaled to `size` pixels square, each pixel a block, when given: a sweep of the
    density) with a strip of `strip` pixels under it, `label` centred in it."""
    from PIL import Image, ImageDraw
    picture = Image.fromarray(image, "RGB")
    if size is not None and picture.size != (size, size):
        picture = picture.resize((size, size), Image.NEAREST)
    w, h = picture.size
    out = Image.new("RGB", (w, h + strip), background)
    out.paste(picture, (0, 0))
    draw = ImageDraw.Draw(out)
    font = fitted(draw, label, w - 4, max(9, int(strip * 0.62)))
    draw.text((w / 2, h + strip / 2), label, fill=ink, font=font, anchor="mm")
    return out


def strip_height(width):
    return max(18, round(width * 0.09))


def write_gif(path, images, labels, seconds_per_frame=0.8):
    """An animated GIF (looping), one frame per image with its label in a strip under it."""
    from rayscope.core.files import write_whole
    write_whole(path, gif_bytes(images, labels, seconds_per_frame), "the GIF")


def gif_bytes(images, labels, seconds_per_frame=0.8):
    """The bytes of write_gif's GIF."""
    size = max(image.shape[1] for image in images)
    frames = [_labelled(image, label, strip_height(size), size) for image, label in zip(images, labels)]
    encoded = io.BytesIO()
    frames[0].save(encoded, format="GIF", save_all=True, append_images=frames[1:], loop=0,
                   duration=round(seconds_per_frame * 1000), disposal=1)
    return encoded.getvalue()


def filmstrip_layout(n, columns=None):
    """(columns, rows) of a filmstrip of n frames: one row of up to COLUMNS frames, else rows as
    even as can be."""
    if columns is None:
        rows = math.ceil(n / COLUMNS)
        columns = math.ceil(n / rows)
    columns = max(1, min(columns, n))
    return columns, math.ceil(n / columns)


def write_filmstrip(path, images, labels, title="", columns=None, gap=8):
    """One PNG for a handout: `title` on top, the frames side by side (in rows when many), each
    label under its frame. Returns its size."""
    from rayscope.core.files import write_whole
    data, size = filmstrip_bytes(images, labels, title, columns, gap)
    write_whole(path, data, "the filmstrip")
    return size


def filmstrip_bytes(images, labels, title="", columns=None, gap=8):
    """(the PNG bytes of write_filmstrip's sheet, its size)."""
    from PIL import Image, ImageDraw
    h = w = max(image.shape[1] for image in images)
    strip = strip_height(w)
    cols, rows = filmstrip_layout(len(images), columns)
    head = strip + gap if title else 0
    width = cols * w + (cols + 1) * gap
    sheet = Image.new("RGB", (width, head + rows * (h + strip) + (rows + 1) * gap), (255, 255, 255))
    if title:
        draw = ImageDraw.Draw(sheet)
        font = fitted(draw, title, width - 2 * gap, max(10, int(strip * 0.7)))
        draw.text((width / 2, gap + strip / 2), title, fill=(20, 20, 20), font=font, anchor="mm")
    for k, (image, label) in enumerate(zip(images, labels)):
        r, c = divmod(k, cols)
        sheet.paste(_labelled(image, label, strip, w), (gap + c * (w + gap), head + gap + r * (h + strip + gap)))
    encoded = io.BytesIO()
    sheet.save(encoded, format="PNG")
    return encoded.getvalue(), sheet.size


def output_kind(out):
    """What -o OUT writes: "the GIF" or "the filmstrip"; another name is one line."""
    from rayscope.core.files import check_output
    if out == "":
        check_output(out, "the sweep's output")         # says the name is empty
    if not out.lower().endswith((".gif", ".png")):
        raise RayscopeError(f"{out}: -o needs OUT.gif (an animated GIF) or OUT.png (a filmstrip)")
    return "the GIF" if out.lower().endswith(".gif") else "the filmstrip"


def check_folder(path):
    """The frames' folder: made where absent, and a frame tried in it (core.files.check_output)."""
    from rayscope.core.files import check_output
    if path == "":
        raise RayscopeError("cannot write the frames: the folder's name (--frames) is empty")
    if os.path.exists(path) and not os.path.isdir(path):
        raise RayscopeError(f"{path}: cannot write the frames: it is a file, not a folder")
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        raise RayscopeError(f"{path}: cannot write the frames: {(e.strerror or str(e)).lower()}") from None
    if not os.access(path, os.W_OK):
        raise RayscopeError(f"{path}: cannot write the frames: permission denied")
    check_output(os.path.join(path, FRAME_NAME.format(0)), "the frames")


def make_sweep(parsed, param, values, outputs=(), frames=None, filename="<scene>", aa=1, method="robust",
               precision="float64", density=None, columns=None, seconds=0.8, rounded=False, progress=None,
               cancelled=None, announce=None):
    """The whole sweep of `parsed` (a reader.Parsed: a file's, or the window's current text): every
    value and output checked first, then the frames rendered and `outputs` (OUT.gif, OUT.png)
    and the `frames` folder written. progress(k, n, seconds, label) after each frame; a
    `cancelled()` that turns true stops before the next frame and writes nothing (returns None).
    `rounded`: whole-number paths take the nearest whole number of each value (for --from/--to).
    Returns what was written, as the command names it."""
    from rayscope.core.render import renderer as R
    from rayscope.core.scene import paths
    from rayscope.core.scene.keywords import MAX_DENSITY
    from rayscope.core.files import check_outputs, write_all
    outputs = list(outputs)
    check_outputs([(out, output_kind(out)) for out in outputs])     # every output, before any work
    R.check_aa(aa)
    R.options(method, precision)
    p = paths.check(parsed.scene, param)
    integer = p.type == paths.INTEGER
    if integer and rounded:
        values = [float(round(v)) for v in values]
    if columns is not None and columns < 1:
        raise RayscopeError(f"--columns must be 1 or more, found {columns}")
    if density is not None:
        if str(p) == "camera.density":
            raise RayscopeError("--density and a sweep of camera.density: give one of them")
        if not 1 <= density <= MAX_DENSITY:
            raise RayscopeError(f"--density must be an integer from 1 to {MAX_DENSITY}, found {density}")
    swept = sweep_scenes(parsed, p, values, filename)
    scenes = [scene if density is None else scene.with_density(density) for _, _, scene in swept]
    if frames is not None:
        check_folder(frames)
    labels = frame_labels(p, [v for v, _, _ in swept])
    n = len(scenes)
    images = render_frames(scenes, aa, method, precision,
                           (lambda k, total, t: progress(k, total, t, labels[k - 1])) if progress else None,
                           cancelled, announce)
    if images is None:
        return None
    written, files = [], []                 # written all or none (core.files.write_all)
    if frames is not None:
        files += frame_outputs(frames, images)
        written.append(os.path.join(frames, FRAME_NAME.format(0)) + (f" .. {FRAME_NAME.format(n - 1)}" if n > 1 else ""))
    for out in outputs:
        if out.lower().endswith(".gif"):
            files.append((out, gif_bytes(images, labels, seconds), "the GIF"))
        else:
            data, _ = filmstrip_bytes(images, labels, sweep_title(p), columns)
            files.append((out, data, "the filmstrip"))
        written.append(out)
    write_all(files)
    return written

"""The type of the images Rayscope writes with words on them (a sweep's values, a view's legend):
DejaVu Sans, as the window draws it."""
import importlib.util
import os


def font(size):
    """DejaVu Sans (matplotlib's copy, or the system's) at `size` pixels; Pillow's own otherwise."""
    from PIL import ImageFont
    places = []
    spec = importlib.util.find_spec("matplotlib")
    if spec and spec.submodule_search_locations:
        places.append(os.path.join(list(spec.submodule_search_locations)[0], "mpl-data", "fonts", "ttf", "DejaVuSans.ttf"))
    places += ["/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf"]
    for place in places:
        if os.path.isfile(place):
            try:
                return ImageFont.truetype(place, size)
            except OSError:
                pass
    return ImageFont.load_default(size)


def fitted(draw, text, width, size):
    """The largest font, at most `size`, in which `text` fits `width` pixels."""
    while True:
        f = font(size)
        if size <= 8 or draw.textlength(text, font=f) <= width:
            return f
        size -= 1

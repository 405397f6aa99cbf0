"""A view written by `rayscope render --show VIEW` as a slide needs it: enlarged by whole pixels
(--scale K, so a 40 x 40 map stays sharp), with its key under it (--legend): the view's name, then
each color and what it means, laid out in rows so that no entry covers another."""
import numpy as np

from rayscope.core.render.typeface import font

MIN_WIDTH = 360          # a key narrower than this would not hold its entries
TYPE = 15                # pixels
GAP = 8
SWATCH = 13


def scaled(image, scale):
    """Each pixel a scale x scale block."""
    return np.repeat(np.repeat(image, scale, axis=0), scale, axis=1) if scale > 1 else image


def entries_layout(draw, entries, width, f):
    """(x, y) of each (rgb or None, text) entry: left to right, a new row where the next would
    pass the right edge; and the height they take."""
    places, x, y, row = [], GAP, 0, TYPE + GAP
    for rgb, text in entries:
        w = (SWATCH + 6 if rgb is not None else 0) + draw.textlength(text, font=f)
        if x > GAP and x + w > width - GAP:
            x, y = GAP, y + row
        places.append((x, y))
        x += w + 2 * GAP
    return places, (y + row if entries else 0)


def wrapped(draw, text, width, f):
    """`text` in lines of whole words, each within `width` pixels."""
    lines = []
    for word in text.split():
        if lines and draw.textlength(lines[-1] + " " + word, font=f) <= width:
            lines[-1] += " " + word
        else:
            lines.append(word)
    return lines


def with_legend(image, title, entries):
    """The image (uint8, h x w x 3) on white, centred above its key: `title`, then `entries`,
    [(rgb in 0..1 or None, text)] as term_views.legend gives them."""
    from PIL import Image, ImageDraw
    h, w = image.shape[:2]
    width = max(w, MIN_WIDTH)
    f = font(TYPE)
    measure = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    places, rows = entries_layout(measure, entries, width, f)
    heading = wrapped(measure, title, width - 2 * GAP, f)
    top = h + GAP
    below = top + len(heading) * (TYPE + GAP)
    sheet = Image.new("RGB", (width, below + rows + GAP), (255, 255, 255))
    sheet.paste(Image.fromarray(image, "RGB"), ((width - w) // 2, 0))
    draw = ImageDraw.Draw(sheet)
    for k, line in enumerate(heading):
        draw.text((GAP, top + k * (TYPE + GAP)), line, fill=(20, 20, 20), font=f)
    for (rgb, text), (x, y) in zip(entries, places):
        y += below
        if rgb is not None:
            color = tuple(int(round(255 * c)) for c in rgb)
            draw.rectangle([x, y + 1, x + SWATCH, y + 1 + SWATCH], fill=color, outline=(120, 120, 120))
            x += SWATCH + 6
        draw.text((x, y), text, fill=(20, 20, 20), font=f)
    return np.asarray(sheet)

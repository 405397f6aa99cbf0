"""A FunctionResult as a notebook shows it (_repr_html_): a table of the verdict and the worst
disagreeing pixel, beside the lecture's image and the same with the disagreeing pixels marked."""
import base64
import html

from rayscope.core.teaching.exercises.images import enlarged, lecture_image, marked, png_bytes
from rayscope.core.teaching.exercises.values import short

SCALE = 6                   # screen pixels per image pixel


def img(image, title):
    data = base64.b64encode(png_bytes(enlarged(image, SCALE))).decode("ascii")
    return (f'<figure style="display:inline-block;margin:4px"><img src="data:image/png;base64,{data}" '
            f'style="image-rendering:pixelated"/><figcaption>{html.escape(title)}</figcaption></figure>')


def row(name, value):
    return f"<tr><th style='text-align:left'>{html.escape(name)}</th><td>{html.escape(value)}</td></tr>"


def result_html(r):
    rows = [row("function", r.name), row("scene", r.scene),
            row("pixels that agree", f"{r.agree} of {r.total} (within {r.tolerance:g})")]
    if r.error is not None:
        rows.append(row("error", r.error))
    if r.worst is not None:
        i, j = r.worst.pixel
        rows.append(row("worst pixel", f"({i}, {j})"))
        rows += [row(name, short(value)) for name, value in r.worst.inputs]
        rows += [row("yours", short(r.worst.yours)), row("lecture's", short(r.worst.lecture))]
    verdict = "agrees at every pixel" if r.ok else "does not agree"
    table = f"<table><caption>{html.escape(r.name)} {verdict}</caption>{''.join(rows)}</table>"
    images = img(lecture_image(r.scene), "the lecture's") + img(marked(r.scene, r.wrong), "disagreeing pixels marked")
    return f"<div>{table}{images}</div>"

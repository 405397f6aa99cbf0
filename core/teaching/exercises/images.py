"""The pictures of a check: the lecture's image of the exercise scene, and the same with the
pixels at which the student's function disagrees marked."""
from functools import lru_cache

import numpy as np

from rayscope.core.teaching.exercises.pixels import scene_of
from rayscope.core.teaching.notebook import png_bytes  # noqa: F401  (html.py's import)

MARK = (255, 0, 255)        # a disagreeing pixel: magenta, a color no exercise scene has


@lru_cache(maxsize=None)
def lecture_image(scene):
    """The exercise scene as the numpy renderer draws it (no compile; the kernels' image within
    1/255), uint8 (n, n, 3)."""
    from rayscope.core.render.numpy_renderer import render_numpy
    image = render_numpy(scene_of(scene))
    image.setflags(write=False)
    return image


def marked(scene, wrong):
    """The lecture's image with the pixels `wrong` ((i, j): column, row) in MARK."""
    image = lecture_image(scene).copy()
    for i, j in wrong:
        image[j, i] = MARK
    return image


def enlarged(image, k):
    return np.repeat(np.repeat(image, k, axis=0), k, axis=1)


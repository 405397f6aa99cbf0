"""The top-level API as a notebook uses it: `rayscope.load(...)` a scene, `rayscope.render(scene)`
an image, each shown by Jupyter through _repr_png_. No Qt.

    import rayscope
    scene = rayscope.load("mirror")          # a file, an example's name, or the scene's text
    scene                                    # shown: its image
    image = rayscope.render(scene, aa=2)
    image.pixels                             # uint8 (density, density, 3)
    image.save("mirror.png")
"""
from dataclasses import dataclass

import numpy as np


def png_bytes(pixels):
    import io

    from PIL import Image as PILImage
    out = io.BytesIO()
    PILImage.fromarray(np.ascontiguousarray(pixels), "RGB").save(out, format="PNG")
    return out.getvalue()


@dataclass(frozen=True, eq=False)
class Image:
    """A rendered image: pixels uint8 (rows, columns, 3), row 0 at the top."""
    pixels: np.ndarray

    @property
    def shape(self):
        return self.pixels.shape

    def save(self, path):
        from rayscope.core.render.png import save_png
        save_png(self.pixels, path)

    def _repr_png_(self):
        return png_bytes(self.pixels)


@dataclass(frozen=True)
class Scene:
    """A scene read from the language (core/scene/model.py's Scene as `.model`)."""
    model: object
    name: str = "<text>"

    def with_density(self, density):
        return Scene(self.model.with_density(density), self.name)

    def _repr_png_(self):
        return render(self)._repr_png_()


def load(source):
    """A Scene from a file, a bundled example's name (`rayscope examples`), or scene text."""
    from rayscope.core.scene.examples import scene_path
    from rayscope.core.scene.reader import read_file, read_scene
    text = str(source)
    if "{" in text:                                    # the language's text itself
        return Scene(read_scene(text).scene)
    path = scene_path(text)
    return Scene(read_file(path).scene, str(path))


def render(scene, aa=1):
    """The Image of `scene` (a Scene, or what load() takes): the compiled kernels where numba has
    them cached, else the numpy renderer (no compile; within 1/255 of the kernels)."""
    from rayscope.core.render.kernel_cache import is_cached
    from rayscope.core.render.renderer import check_aa
    scene = scene if isinstance(scene, Scene) else load(scene)
    check_aa(aa)
    if is_cached("render_rows"):
        from rayscope.core.render.renderer import render as render_kernels
        return Image(render_kernels(scene.model, aa).image)
    from rayscope.core.render.numpy_renderer import render_numpy
    return Image(render_numpy(scene.model, aa))

"""Rayscope: a desktop ray tracer for teaching photorealistic shading.

The package, as installed: `rayscope.core` (the scene language, rendering, the explanation of a
pixel and the lab's tools; no Qt), `rayscope.app` (the Qt window) and the classroom scenes
(`scenes/`, package data). `python -m rayscope` is the `rayscope` command.

In a notebook or a script (core/teaching/notebook.py; Jupyter shows scenes and images):

    import rayscope
    scene = rayscope.load("mirror")          # a file, an example's name, or the scene's text
    image = rayscope.render(scene)           # .pixels, .save(path)
    import rayscope.exercise                 # the exercises: rayscope.exercise.check(fn)
"""
__version__ = "0.2.0"

API = ("load", "render", "Scene", "Image")


def __getattr__(name):
    """load, render, Scene and Image, imported when first asked for: `import rayscope` stays
    light, and core/scene (which imports `rayscope` for its folder) depends on nothing above it
    (the import is by name, so import-linter does not count the package as importing teaching)."""
    import importlib
    if name in API:
        return getattr(importlib.import_module("rayscope.core.teaching.notebook"), name)
    if name == "exercise":
        return importlib.import_module("rayscope.exercise")
    raise AttributeError(f"module 'rayscope' has no attribute {name!r}")

"""Rayscope: a desktop ray tracer for teaching photorealistic shading.

The package, as installed: `rayscope.core` (the scene language, rendering, the explanation of a
pixel and the lab's tools; no Qt), `rayscope.app` (the Qt window) and the classroom scenes
(`scenes/`, package data). `python -m rayscope` is the `rayscope` command.
"""
__version__ = "0.2.0"

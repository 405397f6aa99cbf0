"""The inspector's kernel as the explain layer calls it (core/explain/ray_tree.py).

One name for the one-sample recorder, so that how it is run (compiled, or its own code
uncompiled while the compile is under way) is decided here and nowhere else.
"""
from rayscope.core.render.kernels.render import inspect_sample

__all__ = ["inspect_sample"]

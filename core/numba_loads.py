"""numba's cached code loaded without a refresh of numba's registries first (quick_loads()).

Here, under rayscope.core and in no layer, since both the scene layer (fast_scan.py's scanners)
and the render layer (the kernels, through renderer.py) load cached code and call it first.
"""


def quick_loads():
    """Load a cached kernel without numba's refresh of its registries first: numba's
    Cache.load_overload refreshes the target context (imports two dozen of numba's modules and
    installs every typing and lowering registry, 0.45 s of a 3 s `rayscope render` of 10,000
    spheres) although a load only unpickles machine code and links it against numba's runtime.
    The runtime is initialized here as refresh() would have; whatever compiles later refreshes
    for itself (numba's CompilerBase does, and get_function on a miss). Installed once, and only
    over the method this was written against (its names as numba 0.59 to 0.68 have them): another
    numba keeps its own."""
    from numba.core import caching
    original = caching.Cache.load_overload
    if getattr(original, "quick", False):
        return
    if original.__code__.co_names != ("refresh", "_guard_against_spurious_io_errors", "_load_overload"):
        return
    from numba.core.runtime import rtsys

    def load_overload(self, sig, target_context):
        rtsys.initialize(target_context)            # what the loaded code calls: refresh()'s first step
        with self._guard_against_spurious_io_errors():
            return self._load_overload(sig, target_context)

    load_overload.quick = True
    caching.Cache.load_overload = load_overload

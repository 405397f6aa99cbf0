"""Refuse an image before allocating it when the machine cannot hold it."""
import os

from rayscope.core.errors import RayscopeError

BYTES_PER_PIXEL = 3 * 3   # the 8-bit image, plus what PNG encoding and display copy of it


def available_memory():
    """Bytes of memory available now (MemAvailable), or the physical size where unknown."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (AttributeError, ValueError, OSError):      # no sysconf (Windows): nothing to refuse on
        return float("inf")


def check_image_fits(density, bytes_per_pixel=BYTES_PER_PIXEL):
    need = density * density * bytes_per_pixel
    have = available_memory()
    if need > have:
        raise RayscopeError(f"an image of {density} x {density} pixels needs {need / 2**30:.1f} GiB, "
                            f"but only {have / 2**30:.1f} GiB of memory is available")
    return need

"""Refuse an image before allocating it when the machine cannot hold it.

The free memory is read from /proc/meminfo (Linux), GlobalMemoryStatusEx (Windows, through
ctypes) or sysconf's physical size (macOS and other POSIX systems).
"""
import os
import sys

from rayscope.core.errors import RayscopeError

BYTES_PER_PIXEL = 3 * 3   # a command's image: the 8-bit image, plus what PNG encoding copies of it

# What the window holds for each pixel of its scene's image, part by part: more than a command's
# (a check of 9 bytes a pixel let a 16384 x 16384 window grow to 3-4 GB, 12 to 15 bytes a pixel).
WINDOW_PARTS = {
    "the pass image the kernel fills": 3,
    "the copy handed to the window's thread": 3,
    "the image on screen (the view's own array)": 3,
    "the image held as A, or the compare view's": 3,
    "PNG export's encoding": 3,
}
WINDOW_BYTES_PER_PIXEL = sum(WINDOW_PARTS.values())
TERM_ROW_BYTES = 3 * 4                     # the Show views' float32 terms: 3 floats a row a pixel


def window_bytes_per_pixel(lights=1, terms=False, difference=False):
    """The bytes a pixel takes in the window: WINDOW_PARTS, plus the term views' float32 rows
    (explain/term_views.py: A_LIGHTS rows and one per light) when a Show view is on, plus float64
    robust's image when the difference view is."""
    from rayscope.core.render.kernels.layout import A_LIGHTS
    extra = (A_LIGHTS + lights) * TERM_ROW_BYTES if terms else 0
    return WINDOW_BYTES_PER_PIXEL + extra + (3 if difference else 0)


def available_memory():
    """Bytes of memory available now (MemAvailable; on Windows ullAvailPhys), or the physical
    size where only that is known."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    if sys.platform == "win32":
        windows = _windows_available()
        if windows is not None:
            return windows
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (AttributeError, ValueError, OSError):      # nothing known: nothing to refuse on
        return float("inf")


def _windows_available():
    """ullAvailPhys of kernel32's GlobalMemoryStatusEx, or None."""
    try:
        import ctypes
        from ctypes import wintypes

        class MEMORYSTATUSEX(ctypes.Structure):
            _fields_ = [("dwLength", wintypes.DWORD), ("dwMemoryLoad", wintypes.DWORD),
                        ("ullTotalPhys", ctypes.c_ulonglong), ("ullAvailPhys", ctypes.c_ulonglong),
                        ("ullTotalPageFile", ctypes.c_ulonglong), ("ullAvailPageFile", ctypes.c_ulonglong),
                        ("ullTotalVirtual", ctypes.c_ulonglong), ("ullAvailVirtual", ctypes.c_ulonglong),
                        ("ullAvailExtendedVirtual", ctypes.c_ulonglong)]

        status = MEMORYSTATUSEX()
        status.dwLength = ctypes.sizeof(MEMORYSTATUSEX)
        if not ctypes.windll.kernel32.GlobalMemoryStatusEx(ctypes.byref(status)):
            return None
        return int(status.ullAvailPhys)
    except (ImportError, AttributeError, OSError, ValueError):
        return None


def check_image_fits(density, bytes_per_pixel=BYTES_PER_PIXEL):
    need = density * density * bytes_per_pixel
    have = available_memory()
    if need > have:
        raise RayscopeError(f"an image of {density} x {density} pixels needs {need / 2**30:.1f} GiB, "
                            f"but only {have / 2**30:.1f} GiB of memory is available")
    return need

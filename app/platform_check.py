"""Before Qt starts: can it load its X11 platform plugin? Qt's own message ("could not load the
Qt platform plugin xcb") does not say which library is missing; this names it and the apt line."""
import ctypes
import os
import re
import sys
from pathlib import Path

# The libraries PySide6's libqxcb.so needs beyond a bare Debian 12, and their packages
# (ldd on the plugin, both levels of its dependencies)
PACKAGES = {
    "libGL.so.1": "libgl1", "libEGL.so.1": "libegl1", "libGLX.so.0": "libglx0",
    "libGLdispatch.so.0": "libglvnd0", "libfontconfig.so.1": "libfontconfig1",
    "libfreetype.so.6": "libfreetype6", "libglib-2.0.so.0": "libglib2.0-0", "libdbus-1.so.3": "libdbus-1-3",
    "libX11.so.6": "libx11-6", "libX11-xcb.so.1": "libx11-xcb1", "libxkbcommon.so.0": "libxkbcommon0",
    "libxkbcommon-x11.so.0": "libxkbcommon-x11-0", "libxcb.so.1": "libxcb1",
    "libxcb-cursor.so.0": "libxcb-cursor0", "libxcb-icccm.so.4": "libxcb-icccm4",
    "libxcb-image.so.0": "libxcb-image0", "libxcb-keysyms.so.1": "libxcb-keysyms1",
    "libxcb-randr.so.0": "libxcb-randr0", "libxcb-render.so.0": "libxcb-render0",
    "libxcb-render-util.so.0": "libxcb-render-util0", "libxcb-shape.so.0": "libxcb-shape0",
    "libxcb-shm.so.0": "libxcb-shm0", "libxcb-sync.so.1": "libxcb-sync1", "libxcb-util.so.1": "libxcb-util1",
    "libxcb-xfixes.so.0": "libxcb-xfixes0", "libxcb-xkb.so.1": "libxcb-xkb1",
}
APT_LINE = "apt-get install " + " ".join(sorted(set(PACKAGES.values())) + ["fonts-dejavu-core"])


def missing_library_message(error):
    """The one line for a failed load of the plugin: which library, and what to install."""
    found = re.search(r"(lib[\w.+-]+\.so[\w.]*)", str(error))
    lib = found.group(1) if found else str(error)
    package = PACKAGES.get(lib)
    what = f"{lib} is missing (Debian/Ubuntu package {package})" if package else f"{lib} cannot be loaded"
    return f"rayscope: the window cannot start: {what}; the window needs: {APT_LINE}"


def platform_problem():
    """None when Qt's X11 plugin can load (or another platform is chosen), else the line to print."""
    platform = os.environ.get("QT_QPA_PLATFORM", "")
    if not sys.platform.startswith("linux") or (platform and not platform.startswith("xcb")):
        return None
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return ("rayscope: no display to open the window on (DISPLAY is not set); "
                "`rayscope --screenshot OUT.png` works without one")
    import PySide6
    plugin = Path(PySide6.__file__).parent / "Qt" / "plugins" / "platforms" / "libqxcb.so"
    if not plugin.exists():
        return None
    try:
        ctypes.CDLL(str(plugin))
    except OSError as e:
        return missing_library_message(e)
    if os.environ.get("DISPLAY") and not platform.startswith("wayland"):
        return x_server_problem(os.environ["DISPLAY"])
    return None


def x_server_problem(display):
    """None when an X server answers at `display`, else the line to print (Qt itself aborts
    there, exit 134, with a message that blames a missing xcb-cursor library)."""
    try:
        xcb = ctypes.CDLL("libxcb.so.1")
    except OSError:
        return None                          # (the plugin loaded: it will say what it needs)
    xcb.xcb_connect.restype = ctypes.c_void_p
    xcb.xcb_connect.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
    xcb.xcb_connection_has_error.argtypes = [ctypes.c_void_p]
    xcb.xcb_disconnect.argtypes = [ctypes.c_void_p]
    connection = xcb.xcb_connect(display.encode(), None)
    try:
        failed = xcb.xcb_connection_has_error(connection) if connection else 1
    finally:
        if connection:
            xcb.xcb_disconnect(connection)
    if not failed:
        return None
    return (f"rayscope: no X server answers at DISPLAY={display} (none running there, or it refuses this "
            "user); start one, or unset DISPLAY: `rayscope --screenshot OUT.png` works without one")

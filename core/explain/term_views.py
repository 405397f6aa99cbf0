"""The teaching views: the image split into the lighting model's terms, from one render of all
terms together (core.kernels.render.render_terms), so switching views costs no rendering.
No Qt: each view is a uint8 image made from the float32 terms array (density x density x k x 3)."""
import re

import numpy as np

from rayscope.core.errors import RayscopeError
from rayscope.core.explain import difference

from rayscope.core.render.kernels.layout import (A_INFO, A_LIGHTS, A_NORMAL, A_SHADE, INFO_DEPTH, INFO_HIT, INFO_LIT,
                                                 SHADE_AWAY, SHADE_BLOCKED)

TERMS = ["ambient", "diffuse", "specular", "transmitted", "mirror", "background"]   # rows 0..5
NORMAL, INFO, SHADE, LIGHTS = A_NORMAL, A_INFO, A_SHADE, A_LIGHTS
FULL = "full image"


DIFFERENCE = "difference"    # to float64 robust's image (core.explain.difference), not from the terms
ALIASES = {"shadows": "shadow mask", "shadow": "shadow mask", "full": FULL, "image": FULL}


def view_names(n_lights):
    return [FULL] + [f"{t} term" for t in TERMS] + [f"light {i} alone" for i in range(n_lights)] \
        + ["normals N", "shadow mask", "depth reached", DIFFERENCE]


def terms_of(scene, method="robust", precision="float64"):
    """Every term of every pixel of `scene` (float32, density x density x k x 3), one sample each."""
    from rayscope.core.render.pack import pack
    return packed_terms(pack(scene), method, precision)


def packed_terms(packed, method="robust", precision="float64"):
    """terms_of for a scene already packed (the render thread's)."""
    from rayscope.core.render.kernels.render import render_terms
    from rayscope.core.render.renderer import KERNEL_LOCK, options
    m, p = options(method, precision)
    d = packed.density
    terms = np.zeros((d, d, LIGHTS + packed.lights.shape[0], 3), np.float32)
    with KERNEL_LOCK:
        render_terms(packed, m, p, 0, d, terms)
    return terms


def resolve_view(name, n_lights):
    """A view named as a user types it: 'diffuse', 'light0', 'shadows', 'depth', 'difference',
    'full', or a whole name."""
    names = view_names(n_lights)
    wanted = " ".join(name.lower().split())
    wanted = ALIASES.get(wanted, re.sub(r"^light\s*(\d+)$", r"light \1", wanted))     # light0 = light 0
    lower = [v.lower() for v in names]          # ('normals N' typed as it is shown reads too)
    found = [v for v, low in zip(names, lower) if low == wanted] or \
        [v for v, low in zip(names, lower) if low.startswith(wanted)] or [v for v, low in zip(names, lower) if wanted in low]
    if len(found) != 1:
        raise RayscopeError(f"--show: no single view called {name!r}; the views of this scene: " + ", ".join(names))
    return found[0]


def to_8bit(values):
    return np.floor(255.0 * np.clip(values, 0.0, 1.0) + 0.5).astype(np.uint8)


def unclamped(terms):
    """The sum of the six terms: the image before clamping."""
    return terms[:, :, :6, :].astype(np.float64).sum(axis=2)


# the shadow mask's colors (slide 28 names both reasons a light does not count)
LIT, BLOCKED, FACES_AWAY = (1.0, 1.0, 1.0), (0.9, 0.15, 0.1), (0.15, 0.25, 0.8)


def scalable(name):
    """Views of light values (a term, a light), which a factor can brighten for the class."""
    return name.endswith(" term") or name.startswith("light ")


def values(terms, name):
    """The float values of a term or light view."""
    if name.endswith(" term"):
        return terms[:, :, TERMS.index(name[:-5]), :]
    return terms[:, :, LIGHTS + int(name.split()[1]), :]


def normalizing_factor(terms, name):
    """1 / the view's largest value (so its brightest pixel is white), or 1 when it is black."""
    peak = float(values(terms, name).max()) if scalable(name) else 0.0
    return 1.0 / peak if peak > 0 else 1.0


def view(terms, name, max_trace_level=5, factor=1.0):
    """The uint8 image of one view (FULL: the terms' sum, clamped, as the renderer shows it);
    a term or light view multiplied by `factor` (1: its true values)."""
    if name == FULL:
        return to_8bit(unclamped(terms))
    if scalable(name):
        return to_8bit(factor * values(terms, name))
    hit = terms[:, :, INFO, INFO_HIT:INFO_HIT + 1] > 0
    if name == "normals N":                       # N mapped from [-1, 1] to [0, 1]; misses black
        return to_8bit(np.where(hit, (terms[:, :, NORMAL, :] + 1.0) / 2.0, 0.0))
    if name == "shadow mask":                     # each light's share: lit, blocked or facing away
        n_lights = max(1, terms.shape[2] - LIGHTS)
        shares = [terms[:, :, INFO, INFO_LIT:INFO_LIT + 1], terms[:, :, SHADE, SHADE_BLOCKED:SHADE_BLOCKED + 1],
                  terms[:, :, SHADE, SHADE_AWAY:SHADE_AWAY + 1]]
        color = sum(share / n_lights * np.array(rgb) for share, rgb in zip(shares, (LIT, BLOCKED, FACES_AWAY)))
        return to_8bit(np.where(hit, color, 0.0))
    if name == "depth reached":                   # the deepest ray of each pixel's tree
        depth = terms[:, :, INFO, INFO_DEPTH:INFO_DEPTH + 1] / max(1, max_trace_level)
        return to_8bit(np.repeat(depth, 3, axis=2))
    raise ValueError(f"unknown view {name!r}")


def legend(name, max_trace_level=5, factor=1.0):
    """What the colors of a view mean: [(rgb in 0..1 or None, text)]."""
    if scalable(name):
        return [] if factor == 1.0 else [(None, f"values × {factor:.3g}: normalized, the brightest pixel white")]
    if name == "normals N":
        return [((1.0, 0.5, 0.5), "N toward +x (right): red"), ((0.5, 1.0, 0.5), "N toward +y (up): green"),
                ((0.5, 0.5, 1.0), "N toward +z (the eye): blue"), ((0.0, 0.0, 0.0), "no hit")]
    if name == "shadow mask":
        return [(LIT, "the light reaches Q"), (BLOCKED, "blocked by a sphere"),
                (FACES_AWAY, "faces away: N·L <= 0"), ((0.0, 0.0, 0.0), "no hit")]
    if name == DIFFERENCE:
        return difference.legend()
    if name == "depth reached":
        m = max(1, max_trace_level)
        depths = range(1, m + 1) if m <= 6 else sorted({1, (m + 1) // 2, m})
        return [((k / m,) * 3, f"depth {k}" + (" = max_trace_level" if k == m else "")) for k in depths]
    return []

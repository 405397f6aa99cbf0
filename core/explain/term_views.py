"""The teaching views: the image split into the lighting model's terms, from one render of all
terms together (core.kernels.render.render_terms), so switching views costs no rendering.
No Qt: each view is a uint8 image made from the float32 terms array (density x density x k x 3)."""
import numpy as np

from rayscope.core.errors import RayscopeError

from rayscope.core.render.kernels.layout import A_INFO, A_LIGHTS, A_NORMAL, INFO_DEPTH, INFO_HIT, INFO_LIT

TERMS = ["ambient", "diffuse", "specular", "transmitted", "mirror", "background"]   # rows 0..5
NORMAL, INFO, LIGHTS = A_NORMAL, A_INFO, A_LIGHTS
FULL = "full image"


def view_names(n_lights):
    return [FULL] + [f"{t} term" for t in TERMS] + [f"light {i} alone" for i in range(n_lights)] \
        + ["normals N", "shadow mask", "depth reached"]


def resolve_view(name, n_lights):
    """A view named as a user types it: 'diffuse', 'light 0', 'shadow', 'full', or a whole name."""
    names = view_names(n_lights)
    wanted = " ".join(name.lower().split())
    found = [v for v in names if v == wanted] or [v for v in names if v.startswith(wanted)] \
        or [v for v in names if wanted in v]
    if len(found) != 1:
        raise RayscopeError(f"--show: no single view called {name!r}; the views of this scene: " + ", ".join(names))
    return found[0]


def to_8bit(values):
    return np.floor(255.0 * np.clip(values, 0.0, 1.0) + 0.5).astype(np.uint8)


def unclamped(terms):
    """The sum of the six terms: the image before clamping."""
    return terms[:, :, :6, :].astype(np.float64).sum(axis=2)


def view(terms, name, max_trace_level=5):
    """The uint8 image of one view (FULL: the terms' sum, clamped, as the renderer shows it)."""
    if name == FULL:
        return to_8bit(unclamped(terms))
    if name.endswith(" term"):
        return to_8bit(terms[:, :, TERMS.index(name[:-5]), :])
    if name.startswith("light "):
        return to_8bit(terms[:, :, LIGHTS + int(name.split()[1]), :])
    hit = terms[:, :, INFO, INFO_HIT:INFO_HIT + 1] > 0
    if name == "normals N":                       # N mapped from [-1, 1] to [0, 1]; misses black
        return to_8bit(np.where(hit, (terms[:, :, NORMAL, :] + 1.0) / 2.0, 0.0))
    if name == "shadow mask":                     # white: every light reaches the hit point
        n_lights = max(1, terms.shape[2] - LIGHTS)
        lit = terms[:, :, INFO, INFO_LIT:INFO_LIT + 1] / n_lights
        return to_8bit(np.where(hit, np.repeat(lit, 3, axis=2), 0.0))
    if name == "depth reached":                   # the deepest ray of each pixel's tree
        depth = terms[:, :, INFO, INFO_DEPTH:INFO_DEPTH + 1] / max(1, max_trace_level)
        return to_8bit(np.repeat(depth, 3, axis=2))
    raise ValueError(f"unknown view {name!r}")

"""The records that the kernels pass around instead of long lists of arrays, and the reads and
writes of a 3-vector in a row of a flat array.

numba takes a NamedTuple of arrays as one argument (a tuple type, its fields by name); a kernel
that gets one gets all of its arrays, so no kernel takes more than a dozen arguments.
"""
from typing import NamedTuple

import numpy as np
from numba import njit

from .borrow import borrowed


class PackedScene(NamedTuple):
    """The scene as the kernels read it (core/render/pack.py packs it): E (3,), s, density,
    spheres (n, SPHERE_W), nodes (BVH nodes, NODE_W columns; none below BVH_MIN_SPHERES),
    lights (m, LIGHT_W), Ia (3,), bg (3,), max_level, bailout, the canvas bands' lists
    (bands, band_spheres: bands.py) and the light buffer: cell c of light i lists spheres
    buffer_spheres[buffer_start[i, c]:buffer_start[i, c + 1]], their distances from the light
    at least buffer_near[...]; buffer_side cells along a cube face's edge (0: no buffer, the
    shadow rays walk the BVH; light_buffer.py); buffer_moved: spheres moved since the buffer was
    built (a drag), which every shadow ray tries. Columns: layout.py. (Flat: numba's parallel
    loops take no record inside a record.)"""
    E: np.ndarray
    s: float
    density: int
    spheres: np.ndarray
    nodes: np.ndarray
    lights: np.ndarray
    Ia: np.ndarray
    bg: np.ndarray
    max_level: int
    bailout: float
    bands: np.ndarray
    band_spheres: np.ndarray
    buffer_start: np.ndarray
    buffer_spheres: np.ndarray
    buffer_near: np.ndarray
    buffer_side: int
    buffer_moved: np.ndarray


class Ray(NamedTuple):
    """A ray of a sample's tree (children.py): origin, unit direction, weight (the product of the
    kt and kr factors on its path), depth, kind (layout.py; -1: no ray), its parent's recorder row,
    and the teaching views' row it adds to (-1: the primary ray's own terms)."""
    o: tuple
    d: tuple
    w: float
    depth: int
    kind: int
    parent: int
    branch: int


class Hit(NamedTuple):
    """A ray's interaction record (hit.interaction): the sphere k, the point Q on it, the outward
    normal N0, the shading normal N (facing the ray) and whether the ray is inside."""
    k: int
    Q: tuple
    N0: tuple
    N: tuple
    inside: bool


class Verdict(NamedTuple):
    """Light i at a hit (shading.shadow_test): its status (layout.py: REACHES, BLOCKED, ...), the
    sphere that blocks it (-1: none), L, |P - Q|, N·L and the shadow ray's origin."""
    status: int
    blocker: int
    L: tuple
    dist: float
    NdotL: float
    origin: tuple


class RowRays(NamedTuple):
    """The row pass's records for a chunk of a row (primary.py), generation 0 (the primary rays)
    and 1 (the rays they spawn first): org, dirs (2, 3, w) origins and unit directions, hits
    (2, HIT_W, w) their hits, lits (2, lights, LIGHT0_W, w) each light at those hits."""
    org: np.ndarray
    dirs: np.ndarray
    hits: np.ndarray
    lits: np.ndarray


class Tape(NamedTuple):
    """What trace_sample writes besides the color: with `record`, every ray into rec (RAY_W
    columns) and every light verdict into rec_lights (LREC_W); with `want_aux`, the teaching
    views' terms into aux (A_LIGHTS + lights rows, 3)."""
    rec: np.ndarray
    rec_lights: np.ndarray
    record: bool
    aux: np.ndarray
    want_aux: bool


# Inlined: a function of its own would take a reference to every array it is passed.
@njit(cache=True, error_model="numpy", inline="always")
def borrowed_scene(sc):
    """sc with borrowed views of its arrays (borrow.py): reading them takes no reference counts."""
    return PackedScene(borrowed(sc.E), sc.s, sc.density, borrowed(sc.spheres), borrowed(sc.nodes),
                       borrowed(sc.lights), borrowed(sc.Ia), borrowed(sc.bg), sc.max_level, sc.bailout,
                       borrowed(sc.bands), borrowed(sc.band_spheres),
                       borrowed(sc.buffer_start), borrowed(sc.buffer_spheres), borrowed(sc.buffer_near), sc.buffer_side,
                       borrowed(sc.buffer_moved))


# Rows are written and read by index, never through a row view: a view of a shared
# array takes a reference count, an atomic operation that both threads would contend for.
@njit(cache=True, error_model="numpy", inline="always")
def put3(a, m, col, v):
    a[m, col], a[m, col + 1], a[m, col + 2] = v[0], v[1], v[2]


@njit(cache=True, error_model="numpy", inline="always")
def get3(a, m, col):
    return (a[m, col], a[m, col + 1], a[m, col + 2])


@njit(cache=True, error_model="numpy", inline="always")
def col3(a, g, row, m):
    return (a[g, row, m], a[g, row + 1, m], a[g, row + 2, m])

"""The canvas bands of a drag (core/render/bands.py): moved in place, they are the lists a build
makes of the new geometry."""
import numpy as np

from rayscope.core.render import bands as B
from rayscope.core.render.kernels.layout import CX, RADIUS, SPHERE_W


def spheres(rng, n):
    s = np.zeros((n, SPHERE_W))
    s[:, CX:CX + 3] = rng.uniform([-30, -30, -80], [30, 30, 10], (n, 3))
    s[:, RADIUS] = rng.uniform(0.2, 6, n)
    return s


def test_a_drag_moves_the_spheres_in_the_bands_as_a_build_would_list_them():
    rng = np.random.default_rng(3)
    E, s = np.array([0.0, 5.0, 80.0]), 60.0
    geometry = spheres(rng, 300)
    B.bands(E, s, geometry)
    for step in range(60):
        geometry = geometry.copy()
        moved = rng.choice(len(geometry), rng.integers(1, B.MOVED_MAX + 1), replace=False)
        kind = step % 4
        if kind == 0:                                   # a small step up or down: a band or two
            geometry[moved, CX + 1] += rng.uniform(-0.2, 0.2, len(moved))
        elif kind == 1:                                 # across the picture, and its size
            geometry[moved, CX:CX + 3] = rng.uniform([-30, -30, -80], [30, 30, 10], (len(moved), 3))
            geometry[moved, RADIUS] = rng.uniform(0.2, 10, len(moved))
        elif kind == 2:                                 # around the eye, huge, or behind it
            geometry[moved, CX:CX + 3] = E + rng.uniform(-1, 1, (len(moved), 3))
            geometry[moved, RADIUS] = rng.choice([0.5, 1e300, 3.0], len(moved))
        else:                                           # sideways: the same bands
            geometry[moved, CX] += 0.5
        start, items = B.bands(E, s, geometry)
        want_start, want_items = B.build_bands(E, s, geometry)
        assert np.array_equal(start, want_start) and np.array_equal(items, want_items)
        assert items.dtype == want_items.dtype


def test_more_spheres_moved_or_another_eye_build_them_again():
    rng = np.random.default_rng(4)
    E, s = np.array([0.0, 0.0, 80.0]), 60.0
    geometry = spheres(rng, 50)
    B.bands(E, s, geometry)
    many = geometry.copy()
    many[:B.MOVED_MAX + 1, CX + 1] += 3.0
    for e, g in ((E, many), (E + 1.0, many), (E + 1.0, geometry)):
        start, items = B.bands(e, s, g)
        want = B.build_bands(e, s, g)
        assert np.array_equal(start, want[0]) and np.array_equal(items, want[1])

"""The shadow packets' cone (core/render/kernels/packets.py): a box that any ray of the packet
meets is never ruled out, and a box far from every ray is."""
import numpy as np
from numba import njit

from rayscope.core.render.kernels.layout import SD, SDIST, SHADOW_W, SO
from rayscope.core.render.kernels.packets import PACKET, cone_meets_box, packet_cone


@njit
def cone_says(rays, size, blocked, P, box):
    cone = packet_cone(rays, 0, size, blocked, P)
    return cone_meets_box(box[0], box[1], box[2], box[3], box[4], box[5], P, cone)


def segment_meets_box(o, P, box):
    """The slab test of the segment o -> P against box, in exact rational steps on floats (slow, plain)."""
    t0, t1 = 0.0, 1.0
    for a in range(3):
        lo, hi, d = box[2 * a], box[2 * a + 1], P[a] - o[a]
        if d == 0:
            if not lo <= o[a] <= hi:
                return False
            continue
        u, v = sorted(((lo - o[a]) / d, (hi - o[a]) / d))
        t0, t1 = max(t0, u), min(t1, v)
    return t0 <= t1


def packet(rng, P, size, flat_axis=None):
    """Rays from a patch of origins to the light P; with flat_axis, every origin level with P on that axis."""
    rays = np.zeros((SHADOW_W, PACKET))
    centre = rng.uniform(-50, 50, 3)
    for m in range(size):
        o = centre + rng.normal(0, rng.choice([0.01, 1.0, 10.0]), 3)
        if flat_axis is not None:
            o[flat_axis] = P[flat_axis]
        d = P - o
        rays[SO:SO + 3, m], rays[SD:SD + 3, m], rays[SDIST, m] = o, d / np.linalg.norm(d), np.linalg.norm(d)
    return rays


def test_every_box_a_ray_meets_is_kept_and_far_boxes_are_not():
    rng = np.random.default_rng(7)
    kept = ruled_out = 0
    for case in range(3000):
        P = rng.uniform(-100, 100, 3)
        size = int(rng.integers(1, PACKET + 1))
        rays = packet(rng, P, size, flat_axis=int(rng.integers(3)) if case % 5 == 0 else None)
        blocked = np.full(PACKET, -1, np.int64)
        blocked[rng.random(PACKET) < 0.2] = 3                   # some rays already blocked: out of the cone
        if (blocked[:size] >= 0).all():
            blocked[0] = -1
        m = int(rng.integers(size))                              # a box near some ray, met or not
        near = rays[SO:SO + 3, m] + rng.uniform(0, 1) * (P - rays[SO:SO + 3, m])
        lo = near + rng.uniform(-12, 2, 3)
        box = np.ravel(np.column_stack((lo, lo + rng.uniform(0.01, 10, 3))))
        meets = any(segment_meets_box(rays[SO:SO + 3, m], P, box) for m in range(size) if blocked[m] < 0)
        says = cone_says(rays, size, blocked, (P[0], P[1], P[2]), box)
        if meets:
            assert says, f"case {case}: a ray meets the box and the cone rules it out"
            kept += 1
        ruled_out += not says
    assert kept > 500 and ruled_out > 500           # both kinds of box occur, and the cone prunes

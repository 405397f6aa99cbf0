"""The light buffer (core/render/light_buffer.py, kernels/light_buffer.py) gives every shadow
ray the verdict of the loop over all spheres: blocked or not, for rays from sphere surfaces and
from anywhere, lights inside a sphere, next to one, far away, and on a cube face's edge."""
import numpy as np
import pytest

from rayscope.core.render.bvh import build
from rayscope.core.render.kernels.hit import occluder
from rayscope.core.render.kernels.layout import CX, FLOAT64, RADIUS, ROBUST
from rayscope.core.render.kernels.light_buffer import FACES, cell_of
from rayscope.core.render.kernels.vec import normalize
from rayscope.core.render.pack import packed
from rayscope.core.render.light_buffer import light_buffer
from test_primary import BUFFER_FIELDS, lights_array, spheres_array

NO_BVH = np.zeros((0, 12))


def scene(spheres, lights):
    """(with the buffer, the loop over all spheres) for these arrays."""
    nodes = build(spheres[:, CX:CX + 3], spheres[:, RADIUS])
    args = (np.array([0.0, 0.0, 50.0]), 40.0, 8, spheres)
    rest = (lights, np.zeros(3), np.zeros(3), 5, 1 / 255)
    buffered = packed(*args, nodes, *rest)._replace(**dict(zip(BUFFER_FIELDS, light_buffer(spheres, lights))))
    return buffered, packed(*args, NO_BVH, *rest)


def clustered(rng, n):
    rows = [(tuple(rng.normal(0, 8, 3)), rng.uniform(0.2, 2.0)) for _ in range(n)]
    rows.append(((0.0, -1e4 - 10, 0.0), 1e4))                        # a ground sphere
    rows.append(((30.0, 30.0, 0.0), 3.0))                            # holds light 0
    rows.append(((-30.0, 25.0, 5.0), 4.0))                           # beside light 1, filling its view
    return rows


LIGHTS = ((30.5, 30.0, 0.0), (-30.0, 30.0, 5.0), (200.0, 300.0, 100.0), (40.0, 40.0, 40.0))


def verdicts_agree(buffered, plain, rng, rays=4000):
    """Shadow rays from points on the spheres (just off them) and from random points, to each light."""
    spheres = plain.spheres
    blocked = [0, 0]
    for _ in range(rays):
        k = rng.integers(len(spheres))
        if rng.random() < 0.7:
            u, _ = normalize(tuple(rng.normal(0, 1, 3)))
            r = spheres[k, RADIUS] * (1 + 1e-9)
            o = tuple(spheres[k, CX:CX + 3] + np.array(u) * r)
        else:
            o = tuple(rng.uniform(-40, 40, 3))
        i = rng.integers(len(plain.lights))
        P = plain.lights[i, :3]
        d, dist = normalize(tuple(P - np.array(o)))
        want = occluder(plain, i, o, d, dist, ROBUST, FLOAT64)
        got = occluder(buffered, i, o, d, dist, ROBUST, FLOAT64)
        assert (got >= 0) == (want >= 0), (o, i)
        blocked[want >= 0] += 1
    return blocked


@pytest.mark.parametrize("seed", range(4))
def test_the_buffer_gives_the_loops_verdict(seed):
    rng = np.random.default_rng(seed)
    buffered, plain = scene(spheres_array(clustered(rng, 300)), lights_array(LIGHTS))
    assert buffered.buffer_side > 0
    free, blocked = verdicts_agree(buffered, plain, rng)
    assert free > 200 and blocked > 200                        # both verdicts were put to the test


def test_rays_along_the_cube_edges_and_through_one_point():
    """Spheres strung along the directions where cube faces meet, seen from the light."""
    rng = np.random.default_rng(7)
    rows = [((t * a, t * b, t * c), 0.3) for t in (5.0, 9.0, 14.0) for a in (-1, 1) for b in (-1, 1) for c in (-1, 0, 1)]
    rows += [(tuple(rng.normal(0, 10, 3)), 0.5) for _ in range(60)]
    buffered, plain = scene(spheres_array(rows), lights_array(((0.0, 0.0, 0.0),)))
    assert buffered.buffer_side > 0
    for k in range(24):                                         # the rays through the strung spheres' centres
        far = np.array(rows[k][0]) * 2.0
        d, dist = normalize(tuple(-far))
        assert (occluder(buffered, 0, tuple(far), d, dist, ROBUST, FLOAT64) >= 0)
        assert occluder(plain, 0, tuple(far), d, dist, ROBUST, FLOAT64) >= 0
    verdicts_agree(buffered, plain, rng, rays=1500)


def test_a_light_inside_many_spheres_walks_the_tree_instead():
    rng = np.random.default_rng(3)
    rows = [((0.0, 0.0, 0.0), 1.0 + k) for k in range(40)] + clustered(rng, 60)
    buffered, plain = scene(spheres_array(rows), lights_array(((0.1, 0.0, 0.0),)))
    assert buffered.buffer_side == 0 and buffered.nodes.shape[0] > 0
    verdicts_agree(buffered, plain, rng, rays=500)


def test_each_direction_has_one_cell_of_its_face():
    side = 16
    for a, face in (((1.0, 0.2, -0.3), 0), ((-2.0, 0.2, 1.0), 1), ((0.1, 3.0, 0.0), 2), ((0.0, -1.0, 0.5), 3),
                    ((0.2, 0.3, 0.9), 4), ((0.0, 0.0, -5.0), 5)):
        assert cell_of(a, side) // (side * side) == face
    assert cell_of((0.0, 0.0, 0.0), side) == FACES * side * side       # every ray's list


def test_a_moved_light_or_sphere_gets_buffers_of_its_own():
    """The buffers are kept by geometry and lights: a color keeps them, a move does not."""
    rng = np.random.default_rng(9)
    spheres, lights = spheres_array(clustered(rng, 100)), lights_array(LIGHTS[2:])
    first = light_buffer(spheres, lights)
    recolored = spheres.copy()
    recolored[:, CX + 4] = 0.25                                  # O (red) of every sphere
    assert light_buffer(recolored, lights) is first
    moved_light, moved_sphere = lights.copy(), spheres.copy()
    moved_light[0, 0] += 50.0
    moved_sphere[5, CX] += 3.0
    for s, l in ((spheres, moved_light), (moved_sphere, lights)):
        buffers = light_buffer(s, l)
        assert buffers is not first
        buffered, plain = scene(s, l)
        verdicts_agree(buffered, plain, rng, rays=300)


def test_a_drag_keeps_the_buffers_with_the_moved_spheres_tried_by_every_ray():
    """A few spheres moved from the geometry the newest buffers were built for: those buffers
    serve, the moved spheres in buffer_moved, and every verdict is still the loop's (a sphere
    moved into a ray's way, one moved out of it, one moved across the cube's faces); more moved
    spheres than MOVED_MAX build the buffers again."""
    from rayscope.core.render.light_buffer import MOVED_MAX
    rng = np.random.default_rng(13)
    spheres, lights = spheres_array(clustered(rng, 200)), lights_array(LIGHTS[:3])
    first = light_buffer(spheres, lights)
    dragged = spheres.copy()
    dragged[10, CX:CX + 3] = lights[2, :3] * 0.5                 # into the way of light 2's rays
    dragged[11, CX:CX + 3] += 40.0                               # out of the clusters
    dragged[12, CX:CX + 3] = -dragged[12, CX:CX + 3]             # across the faces
    again = light_buffer(dragged, lights)
    assert again[0] is first[0] and list(again[4]) == [10, 11, 12]
    buffered, plain = scene(dragged, lights)
    assert list(buffered.buffer_moved) == [10, 11, 12]
    verdicts_agree(buffered, plain, rng, rays=3000)
    many = spheres.copy()
    many[:MOVED_MAX + 1, CX] += 1.0
    rebuilt = light_buffer(many, lights)
    assert rebuilt[0] is not first[0] and len(rebuilt[4]) == 0

"""One sample's ray tree, shaded with the lecture's model (docs/scene-language.md, section 5).

    I = ka·Ia·O + Σ_i visible [ kd·Ip_i·O·(N·L_i) + ks·Ip_i·O·max(R_i·V, 0)^n ] + kt·T + kr·M

The tree is walked with an explicit stack: a ray of weight w (the product of the kt and kr
factors on its path) adds w times its local color (shading.py), and its children (children.py)
follow. The same walk serves the renderer and the inspector: with tape.record it also writes
every ray and every light verdict into tape.rec and tape.rec_lights, so the inspector shows the
renderer's own arithmetic; with tape.want_aux it splits the color into the teaching views' terms.
A ray is a records.Ray, a hit a records.Hit.
"""
import math

from numba import njit

from .bvh import nearest_walk
from .children import children
from .hit import interaction, nearest_hit
from .intersect import sphere_roots
from .layout import (A_BACKGROUND, A_INFO, CX, H_INSIDE, H_K, H_N, H_N0, H_Q, H_T, NOT_NEEDED, PRIMARY, R_AMBIENT,
                     R_D, R_DEPTH, R_INSIDE, R_KIND, R_LOCAL, R_M_STOP, R_N, R_N0, R_O, R_PARENT, R_Q, R_SPHERE,
                     R_T, R_T_STOP, R_W, RADIUS, S_BRANCH, S_D, S_DEPTH, S_KIND, S_O, S_PARENT, S_W)
from .records import Hit, Ray, col3, get3, put3
from .shading import shade


# Inlined into the callers that call it per sample (render_row, terms_row), and so are its
# steps: a separate function would take and drop a reference to each of its arrays every time
# (atomic calls, about 150 ns a sample, measured), and the render took 2.4 times as long on the
# lecture scene; the callers also pass borrowed views (borrow.py, records.borrowed_scene) so the
# inlined copy takes none either. The inspector's one-sample recorder calls trace_one (below).
@njit(cache=True, error_model="numpy", nogil=True, inline="always")
def trace_sample(origin, direction, sc, method, precision, stack, tape, row, m0, j1):
    """Trace the ray origin + t·direction (unit) of scene sc and its tree. Returns (r, g, b, rays,
    n_rec, n_rec_lights): the unclamped color, the number of rays cast (primary, shadow,
    secondary), and how many rows of tape.rec and tape.rec_lights were written. stack: room for
    max_level + 2 rays waiting. m0 >= 0: the ray is sample m0 of a row for which the row pass
    (primary.py) has found the primary hit, its interaction record and its lights' L (column m0
    of row's generation 0) and, where j1 >= 0, the ray taken next and the same records for it
    (column j1 of generation 1); m0 = -1: the one-ray path computes them all here."""
    if tape.want_aux:
        tape.aux[:, :] = 0.0
    # the ray in hand; a second child waits on the stack while the first is followed
    ray = Ray((origin[0], origin[1], origin[2]), (direction[0], direction[1], direction[2]), 1.0, 1, PRIMARY, -1, -1)
    within = -1                                  # a sphere that the ray in hand starts inside
    top = rays = n_rec = n_lrec = 0
    cr = cg = cb = 0.0
    gen = 0                                      # rays taken in hand so far
    while True:
        if ray.kind < 0:                         # nothing in hand: take the next waiting ray
            if top == 0:
                break
            top, ray = pop(stack, top)
            within = -1                          # (not kept on the stack)
        w = ray.w
        g, gen = gen, gen + 1
        pre = (m0 if g == 0 else j1) if m0 >= 0 and g < 2 else -1     # its column in the row pass's records
        k, t = nearest_of(sc, row, g, pre, ray, within, method, precision)
        rays += 1
        me, n_rec = note_ray(tape, n_rec, ray, k, t)
        if k < 0:                                # a miss sees the background
            bg = background(sc, tape, me, ray)
            cr, cg, cb = cr + w * bg[0], cg + w * bg[1], cb + w * bg[2]
            ray = Ray(ray.o, ray.d, w, ray.depth, -1, ray.parent, ray.branch)
            continue
        hit = interaction_of(sc, row, g, pre, ray, k, t)
        local, ambient, cast, n_lrec = shade(sc, row, (g, pre), ray, hit, tape, me, n_lrec, method, precision)
        rays += cast
        cr, cg, cb = cr + w * local[0], cg + w * local[1], cb + w * local[2]
        if me >= 0:
            note_hit(tape.rec, me, hit, ambient, local)
        at = j1 if pre >= 0 and g == 0 else -1   # the row pass spawned this child already (row_children)
        top, ray, within = children(sc, ray, hit, row, at, stack, top, tape.rec, me, precision)
    return cr, cg, cb, rays, n_rec, n_lrec


@njit(cache=True, error_model="numpy", inline="always")
def pop(stack, top):
    """The new top of the stack, and the ray that waited there."""
    top -= 1
    return top, Ray(get3(stack, top, S_O), get3(stack, top, S_D), stack[top, S_W], int(stack[top, S_DEPTH]),
                    int(stack[top, S_KIND]), int(stack[top, S_PARENT]), int(stack[top, S_BRANCH]))


@njit(cache=True, error_model="numpy", inline="always")
def nearest_of(sc, row, g, pre, ray, within, method, precision):
    """(k, t) of the ray's nearest hit ((-1, inf): none): the row pass's where it traced the ray
    (pre >= 0: its column in generation g), else searched here."""
    if pre >= 0:
        return int(row.hits[g, H_K, pre]), row.hits[g, H_T, pre]
    o, d = ray.o, ray.d
    spheres, nodes = sc.spheres, sc.nodes
    k, t = -1, math.inf
    if within >= 0 and nodes.shape[0] > 0:
        # a ray inside a sphere leaves it at its far side: only what lies nearer can be hit
        # instead, so the walk starts with that hit in hand and skips every box beyond it
        t0, t1 = sphere_roots(o, d, get3(spheres, within, CX), spheres[within, RADIUS], method, precision)
        t_exit = t0 if t0 > 0 else t1
        if 0 < t_exit < math.inf:
            k, t = nearest_walk(spheres, nodes, o, d, t_exit, within, method, precision)
    if k < 0:
        k, t = nearest_hit(spheres, nodes, o, d, method, precision)
    return k, t


@njit(cache=True, error_model="numpy", inline="always")
def interaction_of(sc, row, g, pre, ray, k, t):
    """The hit (a Hit): the row pass's interaction record where it traced the ray."""
    if pre >= 0:
        hits = row.hits
        return Hit(k, col3(hits, g, H_Q, pre), col3(hits, g, H_N0, pre), col3(hits, g, H_N, pre),
                   hits[g, H_INSIDE, pre] > 0)
    Q, N0, Nn, inside = interaction(sc.spheres, k, ray.o, ray.d, t)
    return Hit(k, Q, N0, Nn, inside)


@njit(cache=True, error_model="numpy", inline="always")
def note_ray(tape, n_rec, ray, k, t):
    """The ray into the recorder (tape.record, while it has room): (its row or -1, n_rec); its
    depth into the teaching views' deepest (want_aux)."""
    me = -1
    if tape.record and n_rec < tape.rec.shape[0]:
        me, n_rec, rec = n_rec, n_rec + 1, tape.rec
        rec[me, :] = 0.0
        rec[me, R_KIND], rec[me, R_DEPTH], rec[me, R_PARENT], rec[me, R_W] = ray.kind, ray.depth, ray.parent, ray.w
        rec[me, R_SPHERE], rec[me, R_T] = k, t
        put3(rec, me, R_O, ray.o)
        put3(rec, me, R_D, ray.d)
    if tape.want_aux and ray.depth > tape.aux[A_INFO, 1]:
        tape.aux[A_INFO, 1] = ray.depth
    return me, n_rec


@njit(cache=True, error_model="numpy", inline="always")
def background(sc, tape, me, ray):
    """The color a miss sees: the background's, into the recorder and the teaching views too."""
    bg = sc.bg
    if me >= 0:
        put3(tape.rec, me, R_LOCAL, (bg[0], bg[1], bg[2]))
    if tape.want_aux:
        row_a = A_BACKGROUND if ray.branch < 0 else ray.branch
        for c in range(3):
            tape.aux[row_a, c] += ray.w * bg[c]
    return (bg[0], bg[1], bg[2])


@njit(cache=True, error_model="numpy", inline="always")
def note_hit(rec, me, hit, ambient, local):
    """The hit into recorder row me; no child yet (children() writes their verdicts)."""
    put3(rec, me, R_Q, hit.Q)
    put3(rec, me, R_N0, hit.N0)
    put3(rec, me, R_N, hit.N)
    put3(rec, me, R_AMBIENT, ambient)
    put3(rec, me, R_LOCAL, local)
    rec[me, R_INSIDE], rec[me, R_T_STOP], rec[me, R_M_STOP] = hit.inside, NOT_NEEDED, NOT_NEEDED


# trace_sample compiled as a function of its own, for the inspector's recorder (inspect_sample_in:
# one pixel, or one call a pixel in the shading record, whose time is its recording's). Each
# inlined copy of trace_sample is a large part of the first compile (docs/performance.md, "The
# first compile"); inspect_sample_in is compiled twice (the record's constant aa = 1 and the
# inspector's), and called, trace_sample is compiled once for both. Its caller passes `record`
# and `want_aux` as values, not constants: numba would compile one copy per constant.
trace_one = njit(cache=True, error_model="numpy", nogil=True)(getattr(trace_sample, "py_func", trace_sample))

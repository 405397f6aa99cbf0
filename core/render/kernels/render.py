"""The image kernels: rows of pixels, each the mean of a x a clamped samples
(docs/scene-language.md, section 6, "Pixels"), and one pixel's samples with the recorder on, for
the inspector."""
import math

import numpy as np
from numba import njit, prange

from .atomic import fetch_add, load_flag
from .borrow import borrowed, keep_alive
from .layout import A_LIGHTS, FLOAT64, H_K, HIT_W, LIGHT0_W, LREC_W, RAY_W, ROBUST, SHADOW_W, STACK_W
from .local import LC_B, LC_DONE, LC_G, LC_R, LC_RAYS, LOCAL_W, row_local
from .primary import row_pass
from .records import RowRays, Tape, borrowed_scene
from .packets import PACKET
from .trace import trace_one, trace_sample
from .vec import normalize

ROW_CHUNK = 1024          # samples the row pass takes at once, at most


@njit(cache=True, error_model="numpy")
def spread_stride(n):
    """A stride coprime to n near n/φ: rows (jb·stride) mod n visit every row once, and any
    run of consecutive jb spreads over the whole image, so that the rows left at the end of a
    pass are as busy as the rest: the threads run out of work together."""
    if n < 3:
        return 1
    stride = int(n * 0.6180339887498949)
    while math.gcd(stride, n) != 1:
        stride += 1
    return stride


@njit(cache=True, error_model="numpy", inline="always")
def primary_direction(E, s, density, i, j, aa, p, q):
    """Unit direction from the eye E to the centre of sub-sample (p, q) of pixel (i, j) on the canvas."""
    x = -s / 2 + (i + (p + 0.5) / aa) * s / density
    y = s / 2 - (j + (q + 0.5) / aa) * s / density
    d, _ = normalize((x - E[0], y - E[1], -E[2]))
    return d


@njit(cache=True, error_model="numpy", inline="always")
def pixel_of(sample, aa):
    """sample // aa, through a float division: exact below 2**52 (a non-integer quotient lies at
    least 1/aa from the next integer, far more than its rounding); the integer division takes 40
    to 90 cycles and does not vectorize."""
    return int(sample / aa)


@njit(cache=True, error_model="numpy", inline="always")
def to_8bit(v):
    return np.uint8(math.floor(255.0 * v + 0.5))


@njit(cache=True, error_model="numpy", inline="always")
def clamp01(x):
    return min(1.0, max(0.0, x))


@njit(cache=True, error_model="numpy", inline="always")
def chunk_width(n):
    """The row pass takes a row's n samples in chunks of this width (the last one may reach past
    the row): small at any density, and in the cache."""
    chunks = (n + ROW_CHUNK - 1) // ROW_CHUNK
    return (n + chunks - 1) // chunks


@njit(cache=True, error_model="numpy", nogil=True)
def row_scratch(density, step, aa, max_level, n_lights):
    """One thread's working arrays for render_row() at this density, step and aa, allocated once
    per pass: allocated per row, their 16 allocations and frees took 4 % of the lecture scene's time."""
    count = (density + step - 1) // step
    w = chunk_width(count * aa)
    return (np.empty((max_level + 2, STACK_W)), np.empty((1, RAY_W)), np.empty((1, LREC_W)), np.empty((1, 3)),
            np.empty(w), np.empty(w, np.int64), np.empty(w), np.empty(w, np.int64),
            np.empty((2, 3, w)), np.empty((2, 3, w)), np.empty((2, HIT_W, w)),
            np.empty((2, n_lights, LIGHT0_W, w)), np.empty((SHADOW_W, w)), np.empty(PACKET, np.int64),
            np.empty((LOCAL_W, w)), np.empty((count, 3)))


@njit(cache=True, error_model="numpy", nogil=True)
def add_samples(acc, local, hit0, bg, rowwise, start, used, aa):
    """Samples start + i, i < used, of a sub-row into their pixels' sums acc, in the samples'
    order: the background where the row pass found a miss (rowwise; hit0: its generation 0),
    else their color in `local` (row_local()'s or trace_sample()'s). Returns the rays cast.
    A function of its own: in the loop that holds the inlined trace_sample(), a miss or a sample
    that row_local() shaded took 15 ns (bench_20: a quarter of its time)."""
    rays = 0
    for i in range(used):
        if rowwise and hit0[H_K, i] < 0:
            r, g, b, nr = 0.0 + 1.0 * bg[0], 0.0 + 1.0 * bg[1], 0.0 + 1.0 * bg[2], 1   # trace_sample()'s sum for a miss
        else:
            r, g, b, nr = local[LC_R, i], local[LC_G, i], local[LC_B, i], int(local[LC_RAYS, i])
        c = start + i if aa == 1 else pixel_of(start + i, aa)
        acc[c, 0] += clamp01(r)
        acc[c, 1] += clamp01(g)
        acc[c, 2] += clamp01(b)
        rays += nr
    return rays


@njit(cache=True, error_model="numpy", nogil=True)
def render_row(sc, method, precision, aa, j, step, out, scratch):
    """Pixels i = 0, step, 2·step, ... of row j of scene sc, each filling its step x step block of
    `out`. scratch: row_scratch(density, step, aa, max_level, lights). Returns the rays cast."""
    # all of a row's primary rays at once (primary.py) for the reference method; the others
    # (float32, the textbook roots) keep the one-ray path that they are measured by
    rowwise = method == ROBUST and precision == FLOAT64
    s, density = sc.s, sc.density
    count = (density + step - 1) // step
    n = count * aa                                  # samples along one sub-row
    (stack_, rec_, rec_lights_, aux_, xs_, best_k_, best_t_, child_, org_, dirs_, hits_, lits_,
     shadow_rays_, blocked_, local_, acc_) = scratch
    stack = borrowed(stack_)
    tape = Tape(borrowed(rec_), borrowed(rec_lights_), False, borrowed(aux_), False)
    sc = borrowed_scene(sc)
    E, bg = sc.E, sc.bg
    # the row pass's arrays (primary.py): the primary rays (generation 0) and the rays they
    # spawn first (generation 1), one row per quantity (structure of arrays), for a chunk of
    # the row at a time
    w = chunk_width(n)
    xs, child = borrowed(xs_), borrowed(child_)
    row = RowRays(borrowed(org_), borrowed(dirs_), borrowed(hits_), borrowed(lits_))
    dirs, hits = row.dirs, row.hits
    work = (borrowed(best_k_), borrowed(best_t_), borrowed(shadow_rays_), borrowed(blocked_))
    # the samples whose tree ends at the primary hit, shaded from the row pass's records (local.py)
    local = borrowed(local_)
    # the spawned rays against every sphere: below the BVH's threshold only (else the tree's walk, one
    # ray at a time: gathering them through the tree in the row pass measured no faster)
    children = rowwise and sc.nodes.shape[0] == 0
    acc = borrowed(acc_)
    for c in range(count):
        acc[c, 0] = acc[c, 1] = acc[c, 2] = 0.0
    rays = 0
    for q in range(aa):
        y = s / 2 - (j + (q + 0.5) / aa) * s / density
        for start in range(0, n, w):
            # primary_direction's arithmetic, with what does not change along the row taken out
            # of the loop; past the row's end, rays just beyond the canvas (computed, not used)
            if aa == 1:                             # p = 0: (0 + 0.5) / 1 is 0.5 exactly
                for i in range(w):
                    xs[i] = -s / 2 + ((start + i) * step + 0.5) * s / density
            else:
                for i in range(w):
                    c = pixel_of(start + i, aa)
                    p = start + i - c * aa
                    xs[i] = -s / 2 + (c * step + (p + 0.5) / aa) * s / density
            used = min(w, n - start)
            lo, hi = 0, used
            if rowwise:
                lo, hi = row_pass(sc, xs, y, children, row, child, work)
                row_local(sc, dirs[0], hits[0], row.lits[0], lo, hi, local)
            # trace_sample() where the row pass and row_local() leave the sample open, its color
            # into `local`; then every sample into its pixel (add_samples)
            for i in range(lo, min(hi, used)):
                if rowwise and (hits[0, H_K, i] < 0 or local[LC_DONE, i] > 0):
                    continue
                if rowwise:
                    d, m0, j1 = (dirs[0, 0, i], dirs[0, 1, i], dirs[0, 2, i]), i, child[i]
                else:
                    (d, _), m0, j1 = normalize((xs[i] - E[0], y - E[1], -E[2])), -1, -1
                r, g, b, nr, _, _ = trace_sample(E, d, sc, method, precision, stack, tape, row, m0, j1)
                local[LC_R, i], local[LC_G, i], local[LC_B, i], local[LC_RAYS, i] = r, g, b, nr
            rays += add_samples(acc, local, hits[0], bg, rowwise, start, used, aa)
    samples = aa * aa
    if step == 1:                                   # the full image: a pixel per sample group, no block
        for c in range(count):
            for ch in range(3):
                out[j, c, ch] = to_8bit(acc[c, ch] / samples)
    else:
        for c in range(count):
            R, G, B = to_8bit(acc[c, 0] / samples), to_8bit(acc[c, 1] / samples), to_8bit(acc[c, 2] / samples)
            i = c * step
            for y in range(j, min(j + step, density)):
                for x in range(i, min(i + step, density)):
                    out[y, x, 0], out[y, x, 1], out[y, x, 2] = R, G, B
    return rays


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def render_rows(sc, method, precision, aa, j0, j1, step, out, rays_per_row, stop, threads):
    """Render rows j0 <= j < j1 of scene sc's image, one pixel in `step` along both axes; each
    rendered pixel fills its step x step block of `out` (uint8, density x density x 3),
    as a mosaic preview. rays_per_row[j] receives the rays cast for row j. Rows not yet begun
    are left as they are once another thread sets stop[0] (a newer edit in the window).
    threads: numba's thread count (numba.get_num_threads(); called in here, it would keep the
    kernel out of the cache)."""
    n = (j1 - j0 + step - 1) // step
    stride = spread_stride(n)
    # Each thread takes the next row not yet taken, until none is left: a thread that the
    # system lends to another program for a while (the window's own thread, while a slider is
    # dragged) leaves its rows to the others instead of holding up the pass by its share.
    taken = np.zeros(1, np.int64)
    for _ in prange(threads):
        scratch = row_scratch(sc.density, step, aa, sc.max_level, sc.lights.shape[0])
        while True:
            jb = fetch_add(taken)
            if jb >= n:
                break
            j = j0 + (jb * stride) % n * step
            if load_flag(stop) != 0:
                rays_per_row[j] = 0
                continue
            rays_per_row[j] = render_row(sc, method, precision, aa, j, step, out, scratch)


@njit(cache=True, error_model="numpy", nogil=True)
def terms_row(sc, method, precision, j, terms):
    stack_, rec_, rec_lights_, aux_ = (np.empty((sc.max_level + 2, STACK_W)), np.empty((1, RAY_W)),
                                       np.empty((1, LREC_W)), np.empty((A_LIGHTS + sc.lights.shape[0], 3)))
    stack, aux = borrowed(stack_), borrowed(aux_)
    tape = Tape(borrowed(rec_), borrowed(rec_lights_), False, aux, True)
    hits_, lits_, rays_ = np.empty((2, HIT_W, 1)), np.empty((2, 1, LIGHT0_W, 1)), np.empty((2, 3, 1))   # unused: no row pass
    row = RowRays(borrowed(rays_), borrowed(rays_), borrowed(hits_), borrowed(lits_))
    sc = borrowed_scene(sc)
    for i in range(sc.density):
        d = primary_direction(sc.E, sc.s, sc.density, i, j, 1, 0, 0)
        trace_sample(sc.E, d, sc, method, precision, stack, tape, row, -1, -1)
        for a in range(aux.shape[0]):
            for c in range(3):
                terms[j, i, a, c] = aux[a, c]
    keep_alive((stack_, rec_, rec_lights_, aux_, hits_, lits_, rays_))


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def render_terms(sc, method, precision, j0, j1, terms):
    """One centre sample per pixel of scene sc, split into the teaching views' terms: terms[j, i, a, :]
    is row a of trace_sample's aux (ambient, diffuse, specular, transmitted, mirror,
    background, normal, info, then each light), unclamped, float32."""
    for j in prange(j0, j1):
        terms_row(sc, method, precision, j, terms)


@njit(cache=True, error_model="numpy", nogil=True)
def inspect_sample(sc, method, precision, aa, i, j, p, q, rec, rec_lights):
    """Trace sample (p, q) of pixel (i, j) of scene sc with the recorder on. Returns
    (r, g, b, rays, n_rec, n_rec_lights) as trace_sample does."""
    return inspect_sample_in(sc, method, precision, aa, i, j, p, q, rec, rec_lights, inspect_scratch(sc.max_level))


@njit(cache=True, error_model="numpy", nogil=True)
def inspect_scratch(max_level):
    """inspect_sample_in's working arrays: the stack, aux, and the row pass's records (unused: the
    one-ray path)."""
    rays = np.empty((2, 3, 1))
    return (np.empty((max_level + 2, STACK_W)), np.empty((1, 3)),
            RowRays(rays, rays, np.empty((2, HIT_W, 1)), np.empty((2, 1, LIGHT0_W, 1))))


@njit(cache=True, error_model="numpy", nogil=True)
def inspect_sample_in(sc, method, precision, aa, i, j, p, q, rec, rec_lights, work):
    """inspect_sample with its working arrays given (work: inspect_scratch's): the record of a
    whole image (relight.py) calls it for every pixel."""
    stack, aux, row = work
    d = primary_direction(sc.E, sc.s, sc.density, i, j, aa, p, q)
    tape = Tape(rec, rec_lights, i >= 0, aux, i < 0)                  # (True, False)
    return trace_one(sc.E, d, sc, method, precision, stack, tape, row, -1, -1)

"""One sample's ray tree, shaded with the lecture's model (SPEC section 3).

    I = ka·Ia·O + Σ_i visible [ kd·Ip_i·O·(N·L_i) + ks·Ip_i·O·max(R_i·V, 0)^n ] + kt·T + kr·M

The tree is walked with an explicit stack: a ray of weight w (the product of the kt and
kr factors on its path) adds w times its local color, and its children follow. The same
function serves the renderer and the inspector: with `record` set it also writes every
ray and every light verdict into `rec` and `rec_lights`, so the inspector shows the
renderer's own arithmetic. With `want_aux` it splits the color into the teaching views' terms.
"""
import math

from numba import njit

from .bvh import bvh_walk
from .hit import interaction, nearest_hit, occluder, offset_origin
from .intersect import sphere_roots
from .layout import (A_AMBIENT, CX, A_BACKGROUND, A_DIFFUSE, A_INFO, A_LIGHTS, A_MIRROR, A_NORMAL, A_SHADE,
                     SHADE_AWAY, SHADE_BLOCKED,
                     A_SPECULAR, A_TRANSMITTED, ADC_BAILOUT, BLOCKED, ETA, FACES_AWAY, G_BLOCKER, G_DIST, G_L,
                     G_NDOTL, H_INSIDE, H_K, H_N, H_N0, H_Q, H_T, IR,
                     KA, KD, KR, KS, KT, L_BLOCKER, L_DIFFUSE, L_DIST, L_L, L_LIGHT, L_NDOTL,
                     L_ORIGIN, L_R, L_RAY, L_RDOTV, L_SPECULAR, L_STATUS, LIGHT_AT_Q,
                     MAX_TRACE_LEVEL, MIRROR, N, NOT_NEEDED, NOT_NEEDED_LIGHT, NOT_SEARCHED, OR, PRIMARY,
                     PX, R_AMBIENT, R_COS_I, R_D, R_DEPTH, R_ETA, R_INSIDE, R_K, R_KIND,
                     R_LOCAL, R_M_STOP, R_MU, R_N, R_N0, R_O, R_PARENT, R_Q, R_SPHERE, R_T,
                     R_T_STOP, R_W, RADIUS, REACHES, REFRACTED, S_BRANCH, S_D, S_DEPTH, S_KIND,
                     S_O, S_PARENT, S_W, TIR, TRACED)
from .vec import add, dot, normalize, scale, sub


UNIT_SLACK = 2.0 ** -50        # |T|² - 1 beyond this (8 roundoffs) is drift, not rounding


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


@njit(cache=True, error_model="numpy", inline="always")
def push(stack, top, o, d, w, depth, kind, parent, branch):
    put3(stack, top, S_O, o)
    put3(stack, top, S_D, d)
    stack[top, S_W], stack[top, S_DEPTH], stack[top, S_KIND] = w, depth, kind
    stack[top, S_PARENT], stack[top, S_BRANCH] = parent, branch
    return top + 1


@njit(cache=True, error_model="numpy", inline="always")
def child_verdict(w, depth, max_level, bailout):
    """Whether a child ray of weight w and depth `depth` is traced (SPEC: depth, adc_bailout)."""
    if depth > max_level:
        return MAX_TRACE_LEVEL
    if w < bailout:
        return ADC_BAILOUT
    return TRACED


@njit(cache=True, error_model="numpy", inline="always")
def snell(d, N, inside, eta):
    """(mu, cos_i, k) at the surface: k < 0 is total internal reflection. N faces the incoming ray."""
    cos_i = min(1.0, -dot(d, N))            # |d·N| can exceed 1 by an ulp
    mu = eta if inside else 1.0 / eta       # leaving: eta/1; entering: 1/eta
    return mu, cos_i, 1.0 - mu * mu * (1.0 - cos_i * cos_i)


@njit(cache=True, error_model="numpy", inline="always")
def refract(d, N, inside, eta):
    """Snell at the surface: (direction, is_tir, mu, cos_i, k). N faces the incoming ray."""
    mu, cos_i, k = snell(d, N, inside, eta)
    if k < 0:                                # total internal reflection: the mirror direction
        return add(d, scale(N, 2.0 * cos_i)), True, mu, cos_i, k
    T = add(scale(d, mu), scale(N, mu * cos_i - math.sqrt(k)))
    # SPEC's formula is unit to rounding, except where mu·d and mu·cos_i·N cancel (a large mu, or
    # cos_t = sqrt(k) near the critical angle): renormalized only there, as normalize() costs 15 %
    # of the lecture scene's time
    if abs(dot(T, T) - 1.0) > UNIT_SLACK:
        T, _ = normalize(T)
    return T, False, mu, cos_i, k


# s < d·2**-54 lies under half an ulp of d > 0 (d < 2**(e+1), its ulp is 2**(e-52)): d + s rounds to d
UNDER_HALF_ULP = 2.0 ** -54


@njit(cache=True, error_model="numpy", inline="always")
def phong_adds_nothing(x, n, a, diffuse):
    """Whether diffuse[c] + a[c]·pow(x, n) rounds to diffuse[c] in every channel (x = min(1, R·V)
    in (0, 1]; a[c] = ks·Ip·O, the specular term's factor), so that the sum is the same without
    calling pow() (libm's pow is 6-9 % of a render). For x <= 1 and n >= 1, x^n <= x^k <= B with
    k = floor(min(n, 1024)): B from square-and-multiply on k (relative error under 2100 roundings,
    2.4e-13, inside the 1e-12 of slack; 1e-300 more for underflow), and pow() lies within an ulp of
    x^n. |a·pow(x, n)| then rounds no higher than |a|·B does."""
    if not n >= 1.0:
        return False
    k, y, base = int(min(n, 1024.0)), 1.0, x
    while k > 0:
        if k & 1:
            y *= base
        base *= base
        k >>= 1
    B = (y + 1e-300) * (1.0 + 1e-12)
    for c in range(3):
        if a[c] != 0 and not abs(a[c]) * B < diffuse[c] * UNDER_HALF_ULP:
            return False
    return True


# Inlined into the callers that call it per sample (render_row, terms_row): a separate function
# would take and drop a reference to each of its arrays every time (atomic calls, about 150 ns a
# sample, measured), and the render took 2.4 times as long on the lecture scene; the callers also
# pass borrowed views (borrow.py) so the inlined copy takes none either. The inspector's
# one-sample recorder calls trace_one (below).
@njit(cache=True, error_model="numpy", nogil=True, inline="always")
def trace_sample(origin, direction, spheres, nodes, lights, Ia, bg, max_level, bailout, method, precision,
                 stack, rec, rec_lights, record, aux, want_aux, hits, lits, m0, j1, org, dirs):
    """Trace the ray origin + t·direction (unit) and its tree. Returns (r, g, b, rays, n_rec, n_rec_lights):
    the unclamped color, the number of rays cast (primary, shadow, secondary), and how many
    rows of rec and rec_lights were written. m0 >= 0: the ray is sample m0 of a row for which
    the row pass (primary.py) has found the primary hit, its interaction record and its lights'
    L (hits[0, :, m0], lits[0, :, :, m0]), and, where j1 >= 0, the ray taken next (org[1, :, j1],
    dirs[1, :, j1]) and the same records for it (hits[1, :, j1], lits[1, :, :, j1]); m0 = -1:
    the one-ray path computes them all here."""
    o = (origin[0], origin[1], origin[2])
    d = (direction[0], direction[1], direction[2])
    if want_aux:
        aux[:, :] = 0.0
    # The ray in hand; a second child waits on the stack while the first is followed.
    w, depth, kind, parent, branch = 1.0, 1, PRIMARY, -1, -1
    within = -1                                              # a sphere that the ray in hand starts inside
    top = 0
    cr = cg = cb = 0.0
    rays = 0
    n_rec = n_lrec = 0
    gen = 0                                                  # rays taken in hand so far
    while True:
        if kind < 0:                                         # nothing in hand: take the next waiting ray
            if top == 0:
                break
            top -= 1
            o = get3(stack, top, S_O)
            d = get3(stack, top, S_D)
            w, depth, kind = stack[top, S_W], int(stack[top, S_DEPTH]), int(stack[top, S_KIND])
            parent, branch = int(stack[top, S_PARENT]), int(stack[top, S_BRANCH])
            within = -1                                      # (not kept on the stack)
        g, gen = gen, gen + 1
        pre = -1                                             # its column in the row pass's arrays
        if m0 >= 0 and g < 2:
            pre = m0 if g == 0 else j1
        if pre >= 0:
            k, t = int(hits[g, H_K, pre]), hits[g, H_T, pre]
        else:
            k, t = -1, math.inf
            if within >= 0 and nodes.shape[0] > 0:
                # a ray inside a sphere leaves it at its far side: only what lies nearer can be hit
                # instead, so the walk starts with that hit in hand and skips every box beyond it
                t0, t1 = sphere_roots(o, d, get3(spheres, within, CX), spheres[within, RADIUS], method, precision)
                t_exit = t0 if t0 > 0 else t1
                if 0 < t_exit < math.inf:
                    k, t = bvh_walk(spheres, nodes, o, d, t_exit, within, method, precision)
            if k < 0:
                k, t = nearest_hit(spheres, nodes, o, d, method, precision)
        rays += 1
        me = -1
        if record and n_rec < rec.shape[0]:
            me = n_rec
            n_rec += 1
            rec[me, :] = 0.0
            rec[me, R_KIND], rec[me, R_DEPTH], rec[me, R_PARENT], rec[me, R_W] = kind, depth, parent, w
            rec[me, R_SPHERE], rec[me, R_T] = k, t
            put3(rec, me, R_O, o)
            put3(rec, me, R_D, d)
        if want_aux and depth > aux[A_INFO, 1]:
            aux[A_INFO, 1] = depth
        if k < 0:                                            # a miss sees the background
            cr += w * bg[0]
            cg += w * bg[1]
            cb += w * bg[2]
            if me >= 0:
                put3(rec, me, R_LOCAL, (bg[0], bg[1], bg[2]))
            if want_aux:
                row_a = A_BACKGROUND if branch < 0 else branch
                aux[row_a, 0] += w * bg[0]
                aux[row_a, 1] += w * bg[1]
                aux[row_a, 2] += w * bg[2]
            kind = -1
            continue

        if pre >= 0:
            Q, N0, Nn = col3(hits, g, H_Q, pre), col3(hits, g, H_N0, pre), col3(hits, g, H_N, pre)
            inside = hits[g, H_INSIDE, pre] > 0
        else:
            Q, N0, Nn, inside = interaction(spheres, k, o, d, t)
        r = spheres[k, RADIUS]
        C = get3(spheres, k, CX)
        O = get3(spheres, k, OR)
        ka, kd, ks, n = spheres[k, KA], spheres[k, KD], spheres[k, KS], spheres[k, N]
        kt, eta, kr = spheres[k, KT], spheres[k, ETA], spheres[k, KR]
        V = scale(d, -1.0)
        ambient = (ka * Ia[0] * O[0], ka * Ia[1] * O[1], ka * Ia[2] * O[2])
        lr, lg, lb = ambient
        if want_aux:
            row_a = A_AMBIENT if branch < 0 else branch
            aux[row_a, 0] += w * ambient[0]
            aux[row_a, 1] += w * ambient[1]
            aux[row_a, 2] += w * ambient[2]
            if branch < 0:
                aux[A_NORMAL, 0], aux[A_NORMAL, 1], aux[A_NORMAL, 2] = Nn
                aux[A_INFO, 2] = 1.0

        for i in range(lights.shape[0]):
            status, blocker = REACHES, -1
            L, dist = (0.0, 0.0, 0.0), 0.0
            NdotL = RdotV = 0.0
            R = (0.0, 0.0, 0.0)
            origin = Q
            diffuse = (0.0, 0.0, 0.0)
            specular = (0.0, 0.0, 0.0)
            Ip = get3(lights, i, IR)
            P = get3(lights, i, PX)
            hidden = inside and dot(sub(P, C), sub(P, C)) > r * r    # an outside light, Q's own sphere between
            if kd == 0 and ks == 0:                          # no shadow ray where it cannot matter
                status = NOT_NEEDED_LIGHT
                if me >= 0:                                  # the inspector still shows L, N·L and R
                    L, dist = normalize(sub(P, Q))
                    NdotL = dot(Nn, L)
            elif hidden and not record:                      # (below): adds 0
                rays += 1
                if want_aux and branch < 0:
                    aux[A_SHADE, SHADE_BLOCKED] += 1.0
            else:
                if pre >= 0:
                    L = (lits[g, i, G_L, pre], lits[g, i, G_L + 1, pre], lits[g, i, G_L + 2, pre])
                    dist, NdotL = lits[g, i, G_DIST, pre], lits[g, i, G_NDOTL, pre]
                else:
                    L, dist = normalize(sub(P, Q))
                    NdotL = dot(Nn, L)
                if dist == 0:
                    status = LIGHT_AT_Q
                elif NdotL <= 0:
                    status = FACES_AWAY
                else:
                    # L and N·L are those at Q (SPEC 3); the shadow ray starts just off the
                    # surface and aims at the light, so that near the light it runs where Q→P does
                    # (computed only where it is cast here or recorded: the row's shadow pass has its own)
                    rays += 1
                    if hidden:
                        blocker = k                          # from inside, Q's own sphere hides an outside light
                    elif spheres.shape[0] > 1:
                        # (alone, Q's own sphere could block nothing: convex, it meets neither a ray
                        # leaving it outward nor a chord to a light inside it)
                        blocker = int(lits[g, i, G_BLOCKER, pre]) if pre >= 0 else NOT_SEARCHED
                    if blocker == NOT_SEARCHED or me >= 0:
                        origin = offset_origin(Q, Nn, r, 1.0, precision)
                    if blocker == NOT_SEARCHED:                  # not found by the row's shadow pass (shadow.py)
                        blocker = -1
                        Ls, dist_s = normalize(sub(P, origin))
                        if dot(Nn, Ls) > 0:                  # else the light lies within the offset of Q
                            blocker = occluder(spheres, nodes, origin, Ls, dist_s, method, precision)
                    if blocker >= 0:
                        status = BLOCKED
                    else:
                        R = sub(scale(Nn, 2.0 * NdotL), L)                 # R = 2N(N·L) - L
                        RdotV = dot(R, V)
                        diffuse = (kd * Ip[0] * O[0] * NdotL, kd * Ip[1] * O[1] * NdotL, kd * Ip[2] * O[2] * NdotL)
                        a = (ks * Ip[0] * O[0], ks * Ip[1] * O[1], ks * Ip[2] * O[2])
                        # max(R·V, 0)^n (n > 0), R·V <= 1; not computed where it cannot change the
                        # color (the inspector and the term views show it all the same)
                        x = min(1.0, RdotV)
                        if not RdotV > 0 or (not record and not want_aux and phong_adds_nothing(x, n, a, diffuse)):
                            phong = 0.0
                        else:
                            phong = x ** n
                        specular = (a[0] * phong, a[1] * phong, a[2] * phong)
                        lr += diffuse[0] + specular[0]
                        lg += diffuse[1] + specular[1]
                        lb += diffuse[2] + specular[2]
                        if want_aux:
                            if branch < 0:
                                aux[A_INFO, 0] += 1.0
                                for c in range(3):
                                    aux[A_DIFFUSE, c] += w * diffuse[c]
                                    aux[A_SPECULAR, c] += w * specular[c]
                            else:
                                for c in range(3):
                                    aux[branch, c] += w * (diffuse[c] + specular[c])
                            for c in range(3):
                                aux[A_LIGHTS + i, c] += w * (diffuse[c] + specular[c])
            if me >= 0 and status != REACHES and dist > 0:   # R is defined wherever L is: the inspector shows it
                R = sub(scale(Nn, 2.0 * NdotL), L)
                RdotV = dot(R, V)
            if want_aux and branch < 0:                      # the shadow mask tells the two causes apart
                if status == BLOCKED:
                    aux[A_SHADE, SHADE_BLOCKED] += 1.0
                elif status == FACES_AWAY:
                    aux[A_SHADE, SHADE_AWAY] += 1.0
            if me >= 0 and n_lrec < rec_lights.shape[0]:
                m = n_lrec
                n_lrec += 1
                rec_lights[m, :] = 0.0
                rec_lights[m, L_RAY], rec_lights[m, L_LIGHT] = me, i
                rec_lights[m, L_STATUS], rec_lights[m, L_BLOCKER] = status, blocker
                rec_lights[m, L_NDOTL], rec_lights[m, L_RDOTV], rec_lights[m, L_DIST] = NdotL, RdotV, dist
                put3(rec_lights, m, L_L, L)
                put3(rec_lights, m, L_R, R)
                put3(rec_lights, m, L_DIFFUSE, diffuse)
                put3(rec_lights, m, L_SPECULAR, specular)
                put3(rec_lights, m, L_ORIGIN, origin)

        cr += w * lr
        cg += w * lg
        cb += w * lb
        if me >= 0:
            put3(rec, me, R_Q, Q)
            put3(rec, me, R_N0, N0)
            put3(rec, me, R_N, Nn)
            put3(rec, me, R_AMBIENT, ambient)
            put3(rec, me, R_LOCAL, (lr, lg, lb))
            rec[me, R_INSIDE], rec[me, R_T_STOP], rec[me, R_M_STOP] = inside, NOT_NEEDED, NOT_NEEDED

        next_kind = -1
        # the row pass spawned the primary hit's first child already (row_children): taken from it,
        # not computed a second time
        spawned = pre >= 0 and g == 0 and j1 >= 0
        if kt > 0:                                           # transmission, or total internal reflection
            verdict = child_verdict(w * kt, depth + 1, max_level, bailout)
            if spawned and verdict == TRACED:
                mu, cos_i, kk = snell(d, Nn, inside, eta)
                tir = kk < 0
            elif verdict == TRACED or me >= 0:
                T, tir, mu, cos_i, kk = refract(d, Nn, inside, eta)
            if verdict == TRACED:
                if spawned:
                    next_o, next_d = col3(org, 1, 0, j1), col3(dirs, 1, 0, j1)
                else:                                        # a refracted ray crosses the surface
                    next_o, next_d = offset_origin(Q, Nn, r, 1.0 if tir else -1.0, precision), T
                next_w = w * kt
                next_kind = TIR if tir else REFRACTED
                next_branch = A_TRANSMITTED if branch < 0 else branch
            if me >= 0:
                rec[me, R_T_STOP], rec[me, R_ETA], rec[me, R_MU] = verdict, eta, mu
                rec[me, R_COS_I], rec[me, R_K] = cos_i, kk
        if kr > 0:                                           # mirror: d - 2(d·N)N
            verdict = child_verdict(w * kr, depth + 1, max_level, bailout)
            if verdict == TRACED:
                M = sub(d, scale(Nn, 2.0 * dot(d, Nn)))
                mirror_o = offset_origin(Q, Nn, r, 1.0, precision)
                mirror_branch = A_MIRROR if branch < 0 else branch
                if next_kind >= 0:                           # the transmitted ray goes first
                    top = push(stack, top, mirror_o, M, w * kr, depth + 1, MIRROR, me, mirror_branch)
                else:
                    next_o, next_d, next_w, next_kind, next_branch = mirror_o, M, w * kr, MIRROR, mirror_branch
            if me >= 0:
                rec[me, R_M_STOP] = verdict
        if next_kind >= 0:
            o, d, w, depth, kind, parent, branch = next_o, next_d, next_w, depth + 1, next_kind, me, next_branch
            # a refracted ray crosses the surface; a reflected one stays on the side it came from
            within = k if (next_kind == REFRACTED) != inside else -1
        else:
            kind = -1
    return cr, cg, cb, rays, n_rec, n_lrec


# trace_sample compiled as a function of its own, for the inspector's recorder (inspect_sample_in:
# one pixel, or one call a pixel in the shading record, whose time is its recording's). Each
# inlined copy of trace_sample is a large part of the first compile (docs/performance.md, "The
# first compile"); inspect_sample_in is compiled twice (the record's constant aa = 1 and the
# inspector's), and called, trace_sample is compiled once for both. Its caller passes `record`
# and `want_aux` as values, not constants: numba would compile one copy per constant.
trace_one = njit(cache=True, error_model="numpy", nogil=True)(getattr(trace_sample, "py_func", trace_sample))

"""Local shading at a hit (docs/scene-language.md, section 5): the ambient term and, for each
light, the shadow test and light_term (phong.py) where the light reaches the hit,

    local = ka·Ia·O + Σ_i visible [ kd·Ip_i·O·(N·L_i) + ks·Ip_i·O·max(R_i·V, 0)^n ].

A hit is a records.Hit, a ray a records.Ray, a light's verdict a records.Verdict. col = (g, pre):
the ray's generation and its column in the row pass's records (pre = -1: the row pass did not
trace it, and everything is computed here).
"""
from numba import njit

from .hit import occluder, offset_origin
from .layout import (A_AMBIENT, A_DIFFUSE, A_INFO, A_LIGHTS, A_NORMAL, A_SHADE, A_SPECULAR, BLOCKED, CX,
                     FACES_AWAY, G_BLOCKER, G_DIST, G_L, G_NDOTL, IR, KA, KD, KS, L_BLOCKER, L_DIFFUSE, L_DIST,
                     L_L, L_LIGHT, L_NDOTL, L_ORIGIN, L_R, L_RAY, L_RDOTV, L_SPECULAR, L_STATUS, LIGHT_AT_Q, N,
                     NOT_NEEDED_LIGHT, NOT_SEARCHED, OR, PX, RADIUS, REACHES, SHADE_AWAY, SHADE_BLOCKED)
from .phong import light_term
from .records import Verdict, get3, put3
from .vec import dot, normalize, scale, sub


@njit(cache=True, error_model="numpy", inline="always")
def shade(sc, row, col, ray, hit, tape, me, n_lrec, method, precision):
    """The hit's local color. Returns ((r, g, b), the ambient term, the shadow rays cast, n_lrec):
    each light's verdict and terms go to tape.rec_lights (me >= 0: the ray's recorder row; n_lrec:
    the rows written so far), its share of the teaching views to tape.aux (want_aux)."""
    d, w, branch = ray.d, ray.w, ray.branch
    k, Nn = hit.k, hit.N
    spheres, lights, Ia = sc.spheres, sc.lights, sc.Ia
    O = get3(spheres, k, OR)
    ka, kd, ks, n = spheres[k, KA], spheres[k, KD], spheres[k, KS], spheres[k, N]
    V = scale(d, -1.0)
    ambient = (ka * Ia[0] * O[0], ka * Ia[1] * O[1], ka * Ia[2] * O[2])
    if tape.want_aux:
        aux_ambient(tape.aux, w, branch, ambient, Nn)
    lr, lg, lb = ambient
    rays = 0
    for i in range(lights.shape[0]):
        verdict, cast = shadow_test(sc, row, col, hit, i, tape.record, me >= 0, method, precision)
        rays += cast
        status, L, dist, NdotL = verdict.status, verdict.L, verdict.dist, verdict.NdotL
        R, RdotV = (0.0, 0.0, 0.0), 0.0
        if status == REACHES or (me >= 0 and dist > 0):      # the inspector shows R wherever L is defined
            R = sub(scale(Nn, 2.0 * NdotL), L)                 # R = 2N(N·L) - L
            RdotV = dot(R, V)
        diffuse = specular = (0.0, 0.0, 0.0)
        if status == REACHES:
            diffuse, specular = light_term(kd, ks, n, get3(lights, i, IR), O, NdotL, RdotV,
                                           tape.record or tape.want_aux)
            lr += diffuse[0] + specular[0]
            lg += diffuse[1] + specular[1]
            lb += diffuse[2] + specular[2]
        if tape.want_aux:
            aux_light(tape.aux, w, branch, i, status, diffuse, specular)
        if me >= 0 and n_lrec < tape.rec_lights.shape[0]:
            record_light(tape.rec_lights, n_lrec, me, i, verdict, (R, RdotV, diffuse, specular))
            n_lrec += 1
    return (lr, lg, lb), ambient, rays, n_lrec


@njit(cache=True, error_model="numpy", inline="always")
def shadow_test(sc, row, col, hit, i, record, recording, method, precision):
    """Whether light i reaches the hit (N·L > 0 and no sphere on the way, Q's own included).
    Returns (a Verdict, shadow rays cast). L and N·L
    are those at Q; the shadow ray starts just off the surface and aims at the light, so that near
    the light it runs where Q→P does. `recording`: the inspector's record of this hit."""
    k, Q, Nn, inside = hit.k, hit.Q, hit.N, hit.inside
    spheres = sc.spheres
    r, C, P = spheres[k, RADIUS], get3(spheres, k, CX), get3(sc.lights, i, PX)
    L, dist, NdotL, origin = (0.0, 0.0, 0.0), 0.0, 0.0, Q
    hidden = inside and dot(sub(P, C), sub(P, C)) > r * r    # an outside light, Q's own sphere between
    if spheres[k, KD] == 0 and spheres[k, KS] == 0:         # no shadow ray where it cannot matter
        if recording:                                        # the inspector still shows L, N·L and R
            L, dist = normalize(sub(P, Q))
            NdotL = dot(Nn, L)
        return Verdict(NOT_NEEDED_LIGHT, -1, L, dist, NdotL, origin), 0
    if hidden and not record:                                # cast, and blocked by Q's own sphere (below)
        return Verdict(BLOCKED, k, L, dist, NdotL, origin), 1
    L, dist, NdotL, blocker = handed_light(sc, row, col, i, Q, Nn)
    if dist == 0:
        return Verdict(LIGHT_AT_Q, -1, L, dist, NdotL, origin), 0
    if NdotL <= 0:
        return Verdict(FACES_AWAY, -1, L, dist, NdotL, origin), 0
    if hidden:
        blocker = k                          # from inside, Q's own sphere hides an outside light
    elif spheres.shape[0] < 2:
        # alone, Q's own sphere could block nothing: convex, it meets neither a ray leaving it
        # outward nor a chord to a light inside it
        blocker = -1
    if blocker == NOT_SEARCHED or recording:
        origin = offset_origin(Q, Nn, r, 1.0, precision)
    if blocker == NOT_SEARCHED:              # not found by the row's shadow pass (shadow.py)
        blocker = -1
        Ls, dist_s = normalize(sub(P, origin))
        if dot(Nn, Ls) > 0:                  # else the light lies within the offset of Q
            blocker = occluder(sc, i, origin, Ls, dist_s, method, precision)
    return Verdict(BLOCKED if blocker >= 0 else REACHES, blocker, L, dist, NdotL, origin), 1


@njit(cache=True, error_model="numpy", inline="always")
def handed_light(sc, row, col, i, Q, Nn):
    """Light i at the hit: (L, |P - Q|, N·L, a sphere the row's shadow pass found blocking it or
    -1, NOT_SEARCHED where it did not look), from the row pass's records where it has them."""
    g, pre = col
    if pre >= 0:
        lits = row.lits
        L = (lits[g, i, G_L, pre], lits[g, i, G_L + 1, pre], lits[g, i, G_L + 2, pre])
        return L, lits[g, i, G_DIST, pre], lits[g, i, G_NDOTL, pre], int(lits[g, i, G_BLOCKER, pre])
    L, dist = normalize(sub(get3(sc.lights, i, PX), Q))
    return L, dist, dot(Nn, L), NOT_SEARCHED


@njit(cache=True, error_model="numpy", inline="always")
def aux_ambient(aux, w, branch, ambient, Nn):
    """The ambient term into the teaching views' row of the ray; N at the primary hit."""
    row_a = A_AMBIENT if branch < 0 else branch
    for c in range(3):
        aux[row_a, c] += w * ambient[c]
    if branch < 0:
        aux[A_NORMAL, 0], aux[A_NORMAL, 1], aux[A_NORMAL, 2] = Nn
        aux[A_INFO, 2] = 1.0


@njit(cache=True, error_model="numpy", inline="always")
def aux_light(aux, w, branch, i, status, diffuse, specular):
    """Light i's terms into the teaching views' rows; at the primary hit, the shadow mask, which
    tells the two causes apart."""
    if status == REACHES:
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
    if branch < 0:
        if status == BLOCKED:
            aux[A_SHADE, SHADE_BLOCKED] += 1.0
        elif status == FACES_AWAY:
            aux[A_SHADE, SHADE_AWAY] += 1.0


@njit(cache=True, error_model="numpy", inline="always")
def record_light(rec_lights, m, me, i, verdict, terms):
    """Row m of the recorder's lights: light i at the hit of recorder row me."""
    R, RdotV, diffuse, specular = terms
    rec_lights[m, :] = 0.0
    rec_lights[m, L_RAY], rec_lights[m, L_LIGHT] = me, i
    rec_lights[m, L_STATUS], rec_lights[m, L_BLOCKER] = verdict.status, verdict.blocker
    rec_lights[m, L_NDOTL], rec_lights[m, L_RDOTV], rec_lights[m, L_DIST] = verdict.NdotL, RdotV, verdict.dist
    put3(rec_lights, m, L_L, verdict.L)
    put3(rec_lights, m, L_R, R)
    put3(rec_lights, m, L_DIFFUSE, diffuse)
    put3(rec_lights, m, L_SPECULAR, specular)
    put3(rec_lights, m, L_ORIGIN, verdict.origin)

"""The color of a primary sample whose ray tree ends at its first hit, straight from the row
pass's records: the local model of docs/scene-language.md and nothing else,

    I = ka·Ia·O + Σ_i visible [ kd·Ip_i·O·(N·L_i) + ks·Ip_i·O·max(R_i·V, 0)^n ],

for a hit that spawns no ray (kt and kr zero, or their rays cut by the depth or the bailout),
with the shadow verdicts of the row's shadow pass (shadow.py) where it ran, else found here as
trace_sample() finds them. Such samples are most of a large scene's image (the ground, the matte
spheres); trace_sample() would take each through its ray stack, its recorder's branches and its
generic reads. The arithmetic is trace_sample()'s, operation for operation (tests/test_primary.py
holds it to the same bits and the same rays counted); any other sample keeps trace_sample().
For the reference method only (float64, robust roots), as the row pass.
"""
from numba import njit

from .hit import occluder, offset_origin
from .layout import (CX, CY, CZ, FLOAT64, G_BLOCKER, G_DIST, G_L, G_NDOTL, H_INSIDE, H_K, H_N, H_Q, IB, IG, IR,
                     KA, KD, KR, KS, KT, N, NOT_SEARCHED, OB, OG, OR, PX, PY, PZ, RADIUS, ROBUST, TRACED)
from .children import child_verdict
from .phong import light_term
from .vec import dot, normalize, sub

# local[:, m]: the sample's color, the rays it casts, and whether it was computed here (1) or is
# left to trace_sample() (0)
LC_R, LC_G, LC_B, LC_RAYS, LC_DONE, LOCAL_W = 0, 1, 2, 3, 4, 5


@njit(cache=True, error_model="numpy", inline="always")
def ends_here(spheres, k, max_level, bailout):
    """Whether the primary hit on sphere k spawns no ray (trace_sample()'s child verdicts, w = 1, depth 1)."""
    kt, kr = spheres[k, KT], spheres[k, KR]
    return ((kt <= 0 or child_verdict(kt, 2, max_level, bailout) != TRACED)
            and (kr <= 0 or child_verdict(kr, 2, max_level, bailout) != TRACED))


@njit(cache=True, error_model="numpy", nogil=True)
def row_local(sc, dirs, hit, lit, lo, hi, local):
    """local[:, m], lo <= m < hi, for scene sc's primary hits hit[:, m] (lit: their lights) that
    end there (LC_DONE 0 for the others; outside lo..hi, where the row pass found no hit, unset)."""
    spheres, lights, Ia = sc.spheres, sc.lights, sc.Ia
    for m in range(lo, hi):
        local[LC_DONE, m] = 0.0
        k = int(hit[H_K, m])
        if k < 0 or not ends_here(spheres, k, sc.max_level, sc.bailout):
            continue
        r = spheres[k, RADIUS]
        C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
        O = (spheres[k, OR], spheres[k, OG], spheres[k, OB])
        ka, kd, ks, n = spheres[k, KA], spheres[k, KD], spheres[k, KS], spheres[k, N]
        Nn = (hit[H_N, m], hit[H_N + 1, m], hit[H_N + 2, m])
        V = (dirs[0, m] * -1.0, dirs[1, m] * -1.0, dirs[2, m] * -1.0)
        inside = hit[H_INSIDE, m] > 0
        lr, lg, lb = ka * Ia[0] * O[0], ka * Ia[1] * O[1], ka * Ia[2] * O[2]
        rays = 1
        known = True                                  # False: a case left to trace_sample()
        for i in range(lights.shape[0]):
            P = (lights[i, PX], lights[i, PY], lights[i, PZ])
            if kd == 0 and ks == 0:                   # no shadow ray where it cannot matter
                continue
            PC = (P[0] - C[0], P[1] - C[1], P[2] - C[2])
            if inside and PC[0] * PC[0] + PC[1] * PC[1] + PC[2] * PC[2] > r * r:   # hidden by Q's own sphere
                rays += 1
                continue
            dist, NdotL = lit[i, G_DIST, m], lit[i, G_NDOTL, m]
            if NdotL != NdotL:                        # nan: trace_sample()'s branches, not these
                known = False
                break
            if dist == 0 or NdotL <= 0:               # the light at Q, or behind the surface
                continue
            rays += 1
            blocker = -1
            if spheres.shape[0] > 1:
                blocker = int(lit[i, G_BLOCKER, m])
            if blocker == NOT_SEARCHED:                # no shadow pass ran (no tree): trace_sample()'s own search
                Q = (hit[H_Q, m], hit[H_Q + 1, m], hit[H_Q + 2, m])
                origin = offset_origin(Q, Nn, r, 1.0, FLOAT64)
                Ls, dist_s = normalize(sub(P, origin))
                blocker = -1
                if dot(Nn, Ls) > 0:
                    blocker = occluder(sc, i, origin, Ls, dist_s, ROBUST, FLOAT64)
            if blocker >= 0:
                continue
            L = (lit[i, G_L, m], lit[i, G_L + 1, m], lit[i, G_L + 2, m])
            R = (Nn[0] * (2.0 * NdotL) - L[0], Nn[1] * (2.0 * NdotL) - L[1], Nn[2] * (2.0 * NdotL) - L[2])
            RdotV = R[0] * V[0] + R[1] * V[1] + R[2] * V[2]
            Ip = (lights[i, IR], lights[i, IG], lights[i, IB])
            diffuse, specular = light_term(kd, ks, n, Ip, O, NdotL, RdotV, False)
            lr += diffuse[0] + specular[0]
            lg += diffuse[1] + specular[1]
            lb += diffuse[2] + specular[2]
        if known:
            # trace_sample()'s sum: c = 0 + w·local with w = 1
            local[LC_R, m], local[LC_G, m], local[LC_B, m] = 0.0 + 1.0 * lr, 0.0 + 1.0 * lg, 0.0 + 1.0 * lb
            local[LC_RAYS, m], local[LC_DONE, m] = rays, 1.0

"""The lecture's model as a plain vectorized numpy renderer. It needs no compiling, so it gives a
first start its first images while the numba kernels compile (within 1/255 of them, a test
checks on every bundled scene); and it is the yardstick of the benchmark's "numpy ratio".

Whole arrays of rays at a time, one generation of the ray tree after the other, float64,
the robust roots and the same offset of spawned rays as the kernels (docs/scene-language.md).
"""
import numpy as np

from rayscope.core.render.kernels.layout import CX, ETA, IR, KA, KD, KR, KS, KT, OR, PX, RADIUS
from rayscope.core.render.kernels.layout import N as PHONG_N
from rayscope.core.render.pack import pack

U64 = 2.0 ** -53
OFFSET_ULPS = 64.0
CHUNK = 1 << 16          # primary rays per batch
PAIRS = 1 << 21          # ray-sphere pairs per batch of nearest(): bounds its temporaries


def unit(v):
    n = np.sqrt(np.einsum("ij,ij->i", v, v))
    return v / np.where(n > 0, n, 1.0)[:, None], n


def nearest(o, d, C, r, dist=None):
    """Per ray the nearest sphere hit (k, t) at t > 0, (0, inf) on a miss; or, with dist,
    whether any sphere is hit at 0 < t < dist."""
    step = max(1, PAIRS // max(1, len(C)))
    parts = [nearest_batch(o[a:a + step], d[a:a + step], C, r, None if dist is None else dist[a:a + step])
             for a in range(0, len(o), step)]
    if dist is not None:
        return np.concatenate(parts) if parts else np.zeros(0, bool)
    if not parts:
        return np.zeros(0, np.int64), np.zeros(0)
    return np.concatenate([k for k, _ in parts]), np.concatenate([t for _, t in parts])


def nearest_batch(o, d, C, r, dist):
    f = o[:, None, :] - C[None, :, :]
    b = np.einsum("rsk,rk->rs", f, d)
    c = np.einsum("rsk,rsk->rs", f, f) - r * r
    l = f - b[..., None] * d[:, None, :]
    disc = r * r - np.einsum("rsk,rsk->rs", l, l)
    ok = (disc >= 0) & ~((c > 0) & (b > 0))
    root = np.sqrt(np.where(ok, disc, 0.0))
    q = np.where(b >= 0, -(b + root), -(b - root))
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = np.where(q != 0, c / q, 0.0)
    lo, hi = np.minimum(t0, q), np.maximum(t0, q)
    if dist is not None:
        return (ok & (((lo > 0) & (lo < dist[:, None])) | ((hi > 0) & (hi < dist[:, None])))).any(axis=1)
    t = np.where(ok, np.where(lo > 0, lo, hi), np.inf)
    t = np.where(t > 0, t, np.inf)
    k = np.argmin(t, axis=1)
    return k, t[np.arange(len(k)), k]


def offset(Q, N, r, side):
    delta = OFFSET_ULPS * U64 * (np.abs(Q).max(axis=1) + r)
    return Q + N * (side * delta)[:, None]


def light_terms(kd, ks, n, Ip, O, NdotL, RdotV):
    """One light's diffuse + specular at hits it reaches: kernels/phong.py's light_term, vectorised
    in its order of operations (tests/test_light_term.py holds them equal). kd, ks, n, N·L, R·V: one
    per hit; Ip (3,); O (hits, 3)."""
    diffuse = kd[:, None] * Ip * O * NdotL[:, None]
    phong = np.where(RdotV > 0, np.clip(RdotV, 0.0, 1.0) ** n, 0.0)
    return diffuse + ks[:, None] * Ip * O * phong[:, None]


def shade(P, o, d, w, depth):
    """The color of rays (o, d) of weights w, their children traced generation by generation."""
    S, L = P.spheres, P.lights
    C, r = S[:, CX:CX + 3], S[:, RADIUS]
    color = np.zeros((len(o), 3))
    idx = np.arange(len(o))
    while len(idx) and depth <= P.max_level:
        k, t = nearest(o, d, C, r)
        miss = ~np.isfinite(t)
        # np.add.at, not color[idx] += ...: a pixel whose ray split in two (kt and kr) has two
        # rays in this generation, and a buffered += would keep only one of them
        np.add.at(color, idx[miss], w[miss, None] * P.bg)
        hit = ~miss
        idx, o, d, w, k, t = idx[hit], o[hit], d[hit], w[hit], k[hit], t[hit]
        sp = S[k]
        N0, _ = unit(o + d * t[:, None] - sp[:, CX:CX + 3])
        Q = sp[:, CX:CX + 3] + N0 * sp[:, RADIUS:RADIUS + 1]
        inside = np.einsum("ij,ij->i", d, N0) >= 0
        N = np.where(inside[:, None], -N0, N0)
        O = sp[:, OR:OR + 3]
        local = sp[:, KA:KA + 1] * P.Ia * O
        need = (sp[:, KD] != 0) | (sp[:, KS] != 0)
        for i in range(len(L)):
            Ld, dist = unit(L[i, PX:PX + 3] - Q)                  # L and N·L at Q
            NL = np.einsum("ij,ij->i", N, Ld)
            lit = need & (dist > 0) & (NL > 0)
            so = offset(Q, N, sp[:, RADIUS], 1.0)                # the shadow ray starts off the surface
            Ls, dist_s = unit(L[i, PX:PX + 3] - so)
            test = lit & (np.einsum("ij,ij->i", N, Ls) > 0)
            if test.any():
                blocked = np.zeros(len(Q), bool)
                blocked[test] = nearest(so[test], Ls[test], C, r, dist_s[test])
                lit &= ~blocked
            R = N * (2.0 * NL)[:, None] - Ld
            term = light_terms(sp[:, KD], sp[:, KS], sp[:, PHONG_N], L[i, IR:IR + 3], O, NL, np.einsum("ij,ij->i", R, -d))
            local += np.where(lit[:, None], term, 0.0)
        np.add.at(color, idx, w[:, None] * local)
        kids = []
        kt, eta, kr = sp[:, KT], sp[:, ETA], sp[:, KR]
        cos_i = np.minimum(1.0, -np.einsum("ij,ij->i", d, N))
        mu = np.where(inside, eta, 1.0 / eta)
        kk = 1.0 - mu * mu * (1.0 - cos_i * cos_i)
        tir = kk < 0
        T, _ = unit(d * mu[:, None] + N * (mu * cos_i - np.sqrt(np.maximum(kk, 0.0)))[:, None])
        T = np.where(tir[:, None], d + N * (2.0 * cos_i)[:, None], T)
        go = (kt > 0) & (w * kt >= P.bailout)
        kids.append((go, offset(Q, N, sp[:, RADIUS], np.where(tir, 1.0, -1.0)), T, w * kt))
        M = d - N * (2.0 * np.einsum("ij,ij->i", d, N))[:, None]
        go = (kr > 0) & (w * kr >= P.bailout)
        kids.append((go, offset(Q, N, sp[:, RADIUS], 1.0), M, w * kr))
        idx = np.concatenate([idx[g] for g, *_ in kids])
        o = np.concatenate([ko[g] for g, ko, _, _ in kids])
        d = np.concatenate([kd[g] for g, _, kd, _ in kids])
        w = np.concatenate([kw[g] for g, _, _, kw in kids])
        depth += 1
    return color


def clamped(P, x, y):
    """The colors, clamped to [0, 1], of the primary rays through the canvas points (x, y, 0)."""
    E = P.E
    d, _ = unit(np.stack([x - E[0], y - E[1], np.full_like(x, -E[2])], axis=1))
    out = np.empty((len(x), 3))
    for a in range(0, len(x), CHUNK):
        dd = d[a:a + CHUNK]
        out[a:a + CHUNK] = shade(P, np.broadcast_to(E, dd.shape).copy(), dd, np.ones(len(dd)), 1)
    return np.clip(out, 0.0, 1.0)


def to_8bit(v):
    return np.floor(255.0 * v + 0.5).astype(np.uint8)


def colors(P, x, y):
    """The uint8 colors of the primary rays through the canvas points (x, y, 0), 1 sample each."""
    return to_8bit(clamped(P, x, y))


def render_numpy(scene, aa=1):
    """The uint8 image of `scene`, each pixel the mean of aa x aa clamped samples at the kernels'
    sub-sample centres (docs/scene-language.md, "Pixels")."""
    P = pack(scene, bvh=False)
    image = np.zeros((P.density, P.density, 3), np.uint8)
    if aa == 1:
        render_part(P, image, 0, P.density)
        return image
    n, s = P.density, P.s
    rows = max(1, CHUNK // (n * aa * aa))
    sub = (np.arange(aa) + 0.5) / aa
    for j0 in range(0, n, rows):
        j1 = min(n, j0 + rows)
        j, q, i, p = np.meshgrid(np.arange(j0, j1), sub, np.arange(n), sub, indexing="ij")
        x = -s / 2 + (i.ravel() + p.ravel()) * s / n
        y = s / 2 - (j.ravel() + q.ravel()) * s / n
        samples = clamped(P, x, y).reshape(j1 - j0, aa, n, aa, 3)
        image[j0:j1] = to_8bit(samples.sum(axis=(1, 3)) / (aa * aa))
    return image


def render_part(P, out, j0, j1, step=1, aa=1, rays_per_row=None, stop=None):
    """What the kernels' render_part does, for a first start before they are compiled: rows
    j0, j0 + step, ... < j1 of `out`, one pixel in `step` along both axes, each filling its
    step x step block (centre samples only: aa is ignored). The canvas points are computed
    with the kernels' arithmetic. Returns 0: the rays are not counted. `stop` is not looked at:
    the preview's bands are short (passes.py)."""
    n, s = P.density, P.s
    rows, cols = np.arange(j0, j1, step), np.arange(0, n, step)
    j, i = np.meshgrid(rows, cols, indexing="ij")
    x = -s / 2 + (i.ravel() + 0.5) * s / n
    y = s / 2 - (j.ravel() + 0.5) * s / n
    block = colors(P, x, y).reshape(len(rows), len(cols), 3)
    block = np.repeat(np.repeat(block, step, axis=0), step, axis=1)
    height = min(n, j0 + len(rows) * step) - j0
    out[j0:j0 + height] = block[:height, :n]
    return 0

"""The ray tree behind one pixel (docs/inspect-json.md), from the renderer's own arithmetic.

The kernel's trace_sample runs once more for the pixel with its recorder on; this module only
reads the recorder's rows back into the records of pixel_tree (a PixelTree), whose JSON is
docs/inspect-json.md. The board that writes it out as a teacher would is board.py.
"""
import json
import math

import numpy as np

from rayscope.core.errors import RayscopeError
from rayscope.core.explain.board import format_tree  # noqa: F401  (the inspect command's import)
from rayscope.core.explain.pixel_tree import (Hit, LightAtHit, LightStatus, PixelTree, Ray, RayKind, Reference,
                                              Reflection, Sample, Transmission)
from rayscope.core.render.kernels import layout as K
from rayscope.core.render.kernels.intersect import sphere_roots
from rayscope.core.render.inspect_now import inspect_sample
from rayscope.core.render.pack import pack
from rayscope.core.render.renderer import options

KINDS = {K.PRIMARY: RayKind.PRIMARY, K.REFRACTED: RayKind.REFRACTED, K.TIR: RayKind.TOTAL_INTERNAL_REFLECTION,
         K.MIRROR: RayKind.MIRROR}
STATUS = {K.REACHES: LightStatus.REACHES, K.FACES_AWAY: LightStatus.FACES_AWAY, K.BLOCKED: LightStatus.BLOCKED,
          K.LIGHT_AT_Q: LightStatus.LIGHT_AT_Q, K.NOT_NEEDED_LIGHT: LightStatus.NOT_NEEDED}
MAX_RECORDED_RAYS = 1 << 16


def _vec(row, col):
    return (float(row[col]), float(row[col + 1]), float(row[col + 2]))


def _first_hit(sphere, origin, d):
    """Where the ray origin + t·d (|d| = 1) first meets the sphere: the point the overlay draws a
    blocked shadow ray to. The roots as q and c/q, so that neither is a difference of near-equal
    numbers (ACCURACY-NOTES)."""
    oc = [origin[k] - sphere.center[k] for k in range(3)]
    b = sum(oc[k] * d[k] for k in range(3))
    c = sum(x * x for x in oc) - sphere.radius ** 2
    disc = b * b - c
    if disc < 0:
        return None
    q = -b - math.copysign(math.sqrt(disc), b)
    roots = sorted(t for t in (q, c / q if q != 0 else q) if t > 0)
    return tuple(origin[k] + roots[0] * d[k] for k in range(3)) if roots else None


def _record(packed, m, p, aa, i, j, sp, sq):
    """Run the kernel for one sample with the recorder, growing it until the tree fits."""
    capacity = 256
    n_lights = max(1, packed.lights.shape[0])
    while True:
        rec = np.zeros((capacity, K.RAY_W))
        rec_lights = np.zeros((capacity * n_lights, K.LREC_W))
        r, g, b, rays, n_rec, n_lrec = inspect_sample(packed, m, p, aa, i, j, sp, sq, rec, rec_lights)
        if n_rec < capacity or capacity >= MAX_RECORDED_RAYS:
            return (r, g, b), rays, rec[:n_rec], rec_lights[:n_lrec], n_rec >= capacity
        capacity *= 16


def _child_stop(code, kind, w_child, depth_child, scene):
    if code == K.MAX_TRACE_LEVEL:
        return f"{kind} ray not traced: depth {depth_child} > max_trace_level {scene.max_trace_level}"
    if code == K.ADC_BAILOUT:
        return f"{kind} ray not traced: weight {w_child:.4g} < adc_bailout {scene.adc_bailout:.4g}"
    return None


def quadratic(sphere, o, d, m, p):
    """Slide 22 for one ray and one sphere, as method m in precision p computes it: (t0, t1, the
    discriminant). The roots are the kernels' own (intersect.sphere_roots); the discriminant is
    that method's: b² - c for the textbook quadratic, r² - |f - b·d|² for the robust form."""
    t0, t1 = sphere_roots(tuple(o), tuple(d), tuple(sphere.center), sphere.radius, m, p)
    real = np.float32 if p == K.FLOAT32 else np.float64
    f = [real(o[k]) - real(sphere.center[k]) for k in range(3)]
    dd = [real(x) for x in d]
    r = real(sphere.radius)
    b = f[0] * dd[0] + f[1] * dd[1] + f[2] * dd[2]
    if m == K.NAIVE:
        disc = b * b - ((f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) - r * r)
    else:
        lx, ly, lz = f[0] - b * dd[0], f[1] - b * dd[1], f[2] - b * dd[2]
        disc = r * r - (lx * lx + ly * ly + lz * lz)
    return float(t0), float(t1), float(disc)


def _hit(scene, row, m, p):
    """The hit record of one recorder row: where, both roots of slide 22 and which was taken, and,
    for another method than float64 robust, the reference's roots at the same ray."""
    k = int(row[K.R_SPHERE])
    sphere = scene.spheres[k]
    o, d, t = _vec(row, K.R_O), _vec(row, K.R_D), float(row[K.R_T])
    t0, t1, disc = quadratic(sphere, o, d, m, p)
    reference = None
    if (m, p) != (K.ROBUST, K.FLOAT64):
        r0, r1, rdisc = quadratic(sphere, o, d, K.ROBUST, K.FLOAT64)
        missed = not math.isfinite(r1)           # the reference misses this sphere
        reference = Reference(roots=None if missed else (r0, r1), discriminant=rdisc,
                              error_radii=None if missed else (t - (r0 if r0 > 0 else r1)) / sphere.radius)
    return Hit(sphere=k, C=tuple(sphere.center), r=sphere.radius, t=t, roots=(t0, t1), discriminant=disc,
               root_taken="t0" if t0 > 0 else "t1", Q=_vec(row, K.R_Q), N0=_vec(row, K.R_N0), N=_vec(row, K.R_N),
               inside=bool(row[K.R_INSIDE]), V=tuple(-c for c in d), O=tuple(sphere.O), Ia=tuple(scene.Ia),
               finish=sphere.finish, reference=reference)


def _light(scene, lrow, hit):
    status = STATUS[int(lrow[K.L_STATUS])]
    blocker = int(lrow[K.L_BLOCKER])
    light = scene.lights[int(lrow[K.L_LIGHT])]
    direction = status is not LightStatus.LIGHT_AT_Q     # a light sitting on Q has no L, hence no R
    origin = _vec(lrow, K.L_ORIGIN)
    return LightAtHit(
        light=int(lrow[K.L_LIGHT]), P=tuple(light.P), Ip=tuple(light.Ip),
        L=_vec(lrow, K.L_L) if direction else None, NdotL=float(lrow[K.L_NDOTL]) if direction else None,
        R=_vec(lrow, K.L_R) if direction else None, RdotV=float(lrow[K.L_RDOTV]) if direction else None,
        V=hit.V, status=status,
        blocked_by=blocker if blocker >= 0 else None,
        blocker_kt=scene.spheres[blocker].finish.kt if blocker >= 0 else None,
        blocked_at=_first_hit(scene.spheres[blocker], origin, _vec(lrow, K.L_L)) if blocker >= 0 else None,
        shadow_origin=origin, distance=float(lrow[K.L_DIST]),
        diffuse=_vec(lrow, K.L_DIFFUSE), specular=_vec(lrow, K.L_SPECULAR))


def _stop(hit, transmission, reflection):
    if hit is None:
        return "miss: the background"
    if transmission is None and reflection is None:
        return "nothing to trace (kt = kr = 0)"
    reasons = [part.stop for part in (transmission, reflection) if part is not None and part.stop]
    return "; ".join(reasons) or None


def _build(scene, rec, rec_lights, m, p):
    """The recorder's rows as a tree of Rays, children under their parents (row 0 is the primary
    ray), each ray's total its local color plus kt·T and kr·M of its children."""
    children_of = [[] for _ in rec]
    for n, row in enumerate(rec):
        if int(row[K.R_PARENT]) >= 0:
            children_of[int(row[K.R_PARENT])].append(n)
    lights_of = [[] for _ in rec]
    for lrow in rec_lights:
        lights_of[int(lrow[K.L_RAY])].append(lrow)

    def ray(n):
        row = rec[n]
        depth, weight = int(row[K.R_DEPTH]), float(row[K.R_W])
        children = tuple(sorted((ray(c) for c in children_of[n]), key=lambda c: c.kind is RayKind.MIRROR))
        local = _vec(row, K.R_LOCAL)
        total = list(local)
        colors = {}
        hit = _hit(scene, row, m, p) if int(row[K.R_SPHERE]) >= 0 else None
        for child in children:                            # the transmitted first, then the mirror
            factor = hit.finish.kr if child.kind is RayKind.MIRROR else hit.finish.kt
            colors[child.kind is RayKind.MIRROR] = tuple(factor * c for c in child.total)
            total = [a + factor * c for a, c in zip(total, child.total)]
        transmission = reflection = None
        if hit is not None and hit.finish.kt > 0:
            transmission = Transmission(
                kt=hit.finish.kt, eta=float(row[K.R_ETA]), mu=float(row[K.R_MU]), cos_i=float(row[K.R_COS_I]),
                k=float(row[K.R_K]), color=colors.get(False),
                stop=_child_stop(int(row[K.R_T_STOP]), "transmitted", weight * hit.finish.kt, depth + 1, scene))
        if hit is not None and hit.finish.kr > 0:
            reflection = Reflection(
                kr=hit.finish.kr, color=colors.get(True),
                stop=_child_stop(int(row[K.R_M_STOP]), "mirror", weight * hit.finish.kr, depth + 1, scene))
        return Ray(kind=KINDS[int(row[K.R_KIND])], depth=depth, weight=weight, origin=_vec(row, K.R_O),
                   direction=_vec(row, K.R_D), hit=hit,
                   ambient=_vec(row, K.R_AMBIENT) if hit else (0.0, 0.0, 0.0),
                   lights=tuple(_light(scene, lrow, hit) for lrow in lights_of[n]), local=local,
                   transmission=transmission, reflection=reflection, children=children,
                   stop=_stop(hit, transmission, reflection), total=tuple(total))
    return ray(0)


def to_8bit(v):
    return int(math.floor(255.0 * v + 0.5))


def check_pixel(scene, i, j):
    density = scene.camera.density
    if not (0 <= i < density and 0 <= j < density):
        raise RayscopeError(f"pixel ({i}, {j}) is outside the {density} x {density} image "
                            f"(columns and rows run from 0 to {density - 1})")


def inspect_pixel(scene, i, j, aa=1, sample=None, method="robust", precision="float64"):
    """The PixelTree of pixel (i, j): with aa > 1, of one sample (p, q), or of all when sample is None.
    aa as its callers checked it (the command line's check_aa; the window's choices are 1 to 4); the
    pixel and the names are checked here, since the window asks for pixels unchecked (a lesson's
    step, the pixel kept across an edit)."""
    check_pixel(scene, i, j)
    density = scene.camera.density
    m, p = options(method, precision)
    if sample is not None and not all(0 <= s < aa for s in sample):
        raise RayscopeError(f"sample {tuple(sample)} is outside the {aa} x {aa} grid")
    packed = pack(scene)
    grid = [sample] if sample is not None else [(sp, sq) for sq in range(aa) for sp in range(aa)]
    samples = []
    for sp, sq in grid:
        color, rays, rec, rec_lights, truncated = _record(packed, m, p, aa, i, j, sp, sq)
        samples.append(Sample(sample=(sp, sq), unclamped=tuple(color),
                              clamped=tuple(min(1.0, max(0.0, c)) for c in color),
                              rays=rays, truncated=truncated, ray=_build(scene, rec, rec_lights, m, p)))
    clamped = tuple(sum(s.clamped[c] for s in samples) / len(samples) for c in range(3))
    return PixelTree(pixel=(i, j), image=(density, density), aa=aa, method=method, precision=precision,
                     unclamped=tuple(sum(s.unclamped[c] for s in samples) / len(samples) for c in range(3)),
                     clamped=clamped, rgb8=tuple(to_8bit(c) for c in clamped),
                     rays=sum(s.rays for s in samples), samples=tuple(samples))


def tree_to_json(tree):
    """docs/inspect-json.md: the records written out."""
    return json.dumps(tree.to_json_dict(), indent=2)

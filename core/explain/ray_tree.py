"""The ray tree behind one pixel (SPEC section 6), from the renderer's own arithmetic.

The kernel's trace_sample runs once more for the pixel with its recorder on; this module
only reads the records back into a tree of plain dicts (JSON-ready, see docs/inspect-json.md)
and prints it as a teacher would write it on the board.
"""
import json
import math

import numpy as np

from rayscope.core.errors import RayscopeError
from rayscope.core.render.kernels import layout as K
from rayscope.core.render.kernels.intersect import sphere_roots
from rayscope.core.render.inspect_now import inspect_sample
from rayscope.core.render.pack import pack
from rayscope.core.render.renderer import check_aa, options

KINDS = {K.PRIMARY: "primary", K.REFRACTED: "refracted", K.TIR: "total internal reflection",
         K.MIRROR: "mirror"}
STATUS = {K.REACHES: "reaches", K.FACES_AWAY: "faces away", K.BLOCKED: "blocked",
          K.LIGHT_AT_Q: "light at Q", K.NOT_NEEDED_LIGHT: "not needed (kd = ks = 0)"}
STOPS = {K.MAX_TRACE_LEVEL: "max_trace_level", K.ADC_BAILOUT: "adc_bailout"}
MAX_RECORDED_RAYS = 1 << 16


def _vec(row, col):
    return [float(row[col]), float(row[col + 1]), float(row[col + 2])]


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
    return [origin[k] + roots[0] * d[k] for k in range(3)] if roots else None


def _record(packed, m, p, aa, i, j, sp, sq):
    """Run the kernel for one sample with the recorder, growing it until the tree fits."""
    capacity = 256
    n_lights = max(1, packed.lights.shape[0])
    while True:
        rec = np.zeros((capacity, K.RAY_W))
        rec_lights = np.zeros((capacity * n_lights, K.LREC_W))
        r, g, b, rays, n_rec, n_lrec = inspect_sample(*packed, m, p, aa, i, j, sp, sq, rec, rec_lights)
        if n_rec < capacity or capacity >= MAX_RECORDED_RAYS:
            return (r, g, b), rays, rec[:n_rec], rec_lights[:n_lrec], n_rec >= capacity
        capacity *= 16


def _child_stop(code, kind, w_child, depth_child, scene):
    if code == K.MAX_TRACE_LEVEL:
        return f"{kind} ray not traced: depth {depth_child} > max_trace_level {scene.max_trace_level}"
    if code == K.ADC_BAILOUT:
        return f"{kind} ray not traced: weight {w_child:.4g} < adc_bailout {scene.adc_bailout:.4g}"
    return None


def _build(scene, rec, rec_lights):
    """Turn the recorder's rows into nested ray dicts, children under their parents."""
    rays = []
    for row in rec:
        ray = {"kind": KINDS[int(row[K.R_KIND])], "depth": int(row[K.R_DEPTH]), "weight": float(row[K.R_W]),
               "origin": _vec(row, K.R_O), "direction": _vec(row, K.R_D), "hit": None,
               "ambient": [0.0, 0.0, 0.0], "lights": [], "children": [], "stop": None,
               "local": _vec(row, K.R_LOCAL)}
        k = int(row[K.R_SPHERE])
        if k >= 0:
            sphere = scene.spheres[k]
            f = sphere.finish
            ray["hit"] = {"sphere": k, "C": list(sphere.center), "r": sphere.radius,
                          "t": float(row[K.R_T]), "Q": _vec(row, K.R_Q), "N0": _vec(row, K.R_N0),
                          "N": _vec(row, K.R_N), "inside": bool(row[K.R_INSIDE]),
                          "V": [-c for c in _vec(row, K.R_D)], "O": list(sphere.O), "Ia": list(scene.Ia),
                          "finish": {"ka": f.ka, "kd": f.kd, "ks": f.ks, "n": f.n, "kt": f.kt, "eta": f.eta, "kr": f.kr}}
            ray["ambient"] = _vec(row, K.R_AMBIENT)
            w_t, w_m = ray["weight"] * f.kt, ray["weight"] * f.kr
            if f.kt > 0:
                ray["transmission"] = {"kt": f.kt, "eta": float(row[K.R_ETA]), "mu": float(row[K.R_MU]),
                                       "cos_i": float(row[K.R_COS_I]), "k": float(row[K.R_K]),
                                       "tir": bool(row[K.R_K] < 0),
                                       "stop": _child_stop(int(row[K.R_T_STOP]), "transmitted", w_t, ray["depth"] + 1, scene)}
            if f.kr > 0:
                ray["reflection"] = {"kr": f.kr,
                                     "stop": _child_stop(int(row[K.R_M_STOP]), "mirror", w_m, ray["depth"] + 1, scene)}
        rays.append(ray)
    for lrow in rec_lights:
        ray = rays[int(lrow[K.L_RAY])]
        status = int(lrow[K.L_STATUS])
        blocker = int(lrow[K.L_BLOCKER])
        direction = status != K.LIGHT_AT_Q        # a light sitting on Q has no L, hence no R: null
        ray["lights"].append({
            "light": int(lrow[K.L_LIGHT]), "P": list(scene.lights[int(lrow[K.L_LIGHT])].P),
            "Ip": list(scene.lights[int(lrow[K.L_LIGHT])].Ip),
            "L": _vec(lrow, K.L_L) if direction else None, "NdotL": float(lrow[K.L_NDOTL]) if direction else None,
            "R": _vec(lrow, K.L_R) if direction else None, "RdotV": float(lrow[K.L_RDOTV]) if direction else None,
            "V": ray["hit"]["V"],
            "reaches": status == K.REACHES, "status": STATUS[status],
            "blocked_by": blocker if blocker >= 0 else None,
            "blocker_kt": scene.spheres[blocker].finish.kt if blocker >= 0 else None,
            "blocked_at": _first_hit(scene.spheres[blocker], _vec(lrow, K.L_ORIGIN), _vec(lrow, K.L_L)) if blocker >= 0 else None,
            "shadow_origin": _vec(lrow, K.L_ORIGIN), "distance": float(lrow[K.L_DIST]),
            "diffuse": _vec(lrow, K.L_DIFFUSE), "specular": _vec(lrow, K.L_SPECULAR)})
    for m, row in enumerate(rec):
        parent = int(row[K.R_PARENT])
        if parent >= 0:
            rays[parent]["children"].append(rays[m])
    for ray in rays:
        ray["children"].sort(key=lambda c: c["kind"] == "mirror")   # transmitted first, then mirror
        _set_stop(ray)
    root = rays[0]
    _total(root)
    return root


def _set_stop(ray):
    if ray["hit"] is None:
        ray["stop"] = "miss: the background"
        return
    reasons = [part["stop"] for part in (ray.get("transmission"), ray.get("reflection")) if part and part["stop"]]
    if "transmission" not in ray and "reflection" not in ray:
        ray["stop"] = "nothing to trace (kt = kr = 0)"
    elif reasons:
        ray["stop"] = "; ".join(reasons)


def _total(ray):
    """This ray's unclamped color: its local color plus kt·T and kr·M of its children."""
    total = list(ray["local"])
    f = ray["hit"]["finish"] if ray["hit"] else None
    for child in ray["children"]:
        factor = f["kr"] if child["kind"] == "mirror" else f["kt"]
        child_total = _total(child)
        key = "reflection" if child["kind"] == "mirror" else "transmission"
        ray[key]["color"] = [factor * c for c in child_total]
        total = [a + factor * c for a, c in zip(total, child_total)]
    ray["total"] = total
    return total


def to_8bit(v):
    return int(math.floor(255.0 * v + 0.5))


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


def _add_roots(ray, scene, m, p):
    """Each hit's two roots and discriminant; which root was taken and why; and, for another
    method than float64 robust, the reference's roots at the same ray."""
    hit = ray["hit"]
    if hit is not None:
        sphere = scene.spheres[hit["sphere"]]
        t0, t1, disc = quadratic(sphere, ray["origin"], ray["direction"], m, p)
        hit["roots"], hit["discriminant"] = [t0, t1], disc
        hit["root_taken"] = "t0" if t0 > 0 else "t1"
        if (m, p) != (K.ROBUST, K.FLOAT64):
            r0, r1, rdisc = quadratic(sphere, ray["origin"], ray["direction"], K.ROBUST, K.FLOAT64)
            missed = not math.isfinite(r1)           # the reference misses this sphere (JSON: null)
            hit["reference_roots"] = None if missed else [r0, r1]
            hit["reference_discriminant"] = rdisc
            hit["root_error_radii"] = None if missed else (hit["t"] - (r0 if r0 > 0 else r1)) / sphere.radius
    for child in ray["children"]:
        _add_roots(child, scene, m, p)


def check_pixel(scene, i, j):
    density = scene.camera.density
    if not (0 <= i < density and 0 <= j < density):
        raise RayscopeError(f"pixel ({i}, {j}) is outside the {density} x {density} image "
                            f"(columns and rows run from 0 to {density - 1})")


def inspect_pixel(scene, i, j, aa=1, sample=None, method="robust", precision="float64"):
    """The ray tree of pixel (i, j): with aa > 1, of one sample (p, q), or of all when sample is None."""
    check_pixel(scene, i, j)
    density = scene.camera.density
    check_aa(aa)
    m, p = options(method, precision)
    if sample is not None and not all(0 <= s < aa for s in sample):
        raise RayscopeError(f"sample {tuple(sample)} is outside the {aa} x {aa} grid")
    packed = pack(scene)
    grid = [sample] if sample is not None else [(sp, sq) for sq in range(aa) for sp in range(aa)]
    samples = []
    for sp, sq in grid:
        color, rays, rec, rec_lights, truncated = _record(packed, m, p, aa, i, j, sp, sq)
        tree = _build(scene, rec, rec_lights)
        _add_roots(tree, scene, m, p)
        samples.append({"sample": [sp, sq], "unclamped": list(color),
                        "clamped": [min(1.0, max(0.0, c)) for c in color],
                        "rays": rays, "truncated": truncated, "ray": tree})
    clamped = [sum(s["clamped"][c] for s in samples) / len(samples) for c in range(3)]
    return {"pixel": [i, j], "image": [density, density], "aa": aa, "method": method, "precision": precision,
            "unclamped": [sum(s["unclamped"][c] for s in samples) / len(samples) for c in range(3)],
            "clamped": clamped, "rgb8": [to_8bit(c) for c in clamped],
            "rays": sum(s["rays"] for s in samples), "ray": samples[0]["ray"],
            "samples": samples}


def tree_to_json(tree):
    return json.dumps(tree, indent=2)


# -- the board ------------------------------------------------------------------------------
def num(x):
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e5:
        return f"{x:.3f}"
    return f"{x:.3g}"


def vec(v):
    return "(" + ", ".join(num(c) for c in v) + ")"


def format_tree(tree):
    lines = []
    i, j = tree["pixel"]
    n = tree["image"][0]
    lines.append(f"pixel ({i}, {j}) of the {n} x {n} image")
    for s in tree["samples"]:
        if tree["aa"] > 1:
            lines.append(f"sample {tuple(s['sample'])} of {tree['aa']} x {tree['aa']}:")
        _format_ray(s["ray"], lines, "  " if tree["aa"] > 1 else "")
        if tree["aa"] > 1:
            lines.append(f"  sample color: unclamped {vec(s['unclamped'])}, clamped {vec(s['clamped'])}")
    lines.append(f"color: unclamped {vec(tree['unclamped'])}, clamped {vec(tree['clamped'])}, "
                 f"8-bit ({', '.join(str(c) for c in tree['rgb8'])})")
    return "\n".join(lines)


def _format_ray(ray, lines, pad):
    lines.append(f"{pad}{ray['kind']} ray, depth {ray['depth']}, weight {num(ray['weight'])}: "
                 f"from {vec(ray['origin'])} along {vec(ray['direction'])}")
    pad2 = pad + "  "
    hit = ray["hit"]
    if hit is None:
        lines.append(f"{pad2}misses every sphere: background {vec(ray['local'])}")
        lines.append(f"{pad2}I = {vec(ray['total'])}")
        return
    f = hit["finish"]
    side = "from inside, N = -N0" if hit["inside"] else "from outside, N = N0"
    t0, t1 = hit["roots"]
    why = "the nearer root, in front of the ray" if hit["root_taken"] == "t0" else \
        "t0 <= 0 is behind the ray's start: it starts inside the sphere (or on it)"
    lines.append(f"{pad2}slide 22: |O + t·d - C|² = r²: discriminant {num(hit['discriminant'])}, "
                 f"roots t0 = {num(t0)}, t1 = {num(t1)}; takes {hit['root_taken']}: {why}")
    if "reference_roots" in hit and hit["reference_roots"] is None:
        lines.append(f"{pad2}float64 robust: discriminant {num(hit['reference_discriminant'])} < 0, the ray misses "
                     f"sphere {hit['sphere']}: this hit is the method's error")
    elif "reference_roots" in hit:
        r0, r1 = hit["reference_roots"]
        lines.append(f"{pad2}float64 robust: t0 = {num(r0)}, t1 = {num(r1)}, discriminant "
                     f"{num(hit['reference_discriminant'])}; t here is off by {hit['root_error_radii']:.3g} radii")
    lines.append(f"{pad2}hits sphere {hit['sphere']} at t = {num(hit['t'])}: Q = O + t·d = {vec(hit['Q'])}")
    lines.append(f"{pad2}N0 = (Q - C) / r = ({vec(hit['Q'])} - {vec(hit['C'])}) / {num(hit['r'])} = {vec(hit['N0'])} "
                 f"({side}), V = -d = {vec(hit['V'])}")
    lines.append(f"{pad2}ambient = ka·Ia·O = {num(f['ka'])} × {vec(hit['Ia'])} × {vec(hit['O'])} = {vec(ray['ambient'])}")
    for light in ray["lights"]:
        k = light["light"]
        head = f"{pad2}light {k}: "
        if light["status"] == "light at Q":
            lines.append(head + "sits on Q itself: no direction, no L and no R, no light")
            continue
        lines.append(f"{head}L = {vec(light['L'])}, N·L = {num(light['NdotL'])}")
        pad3 = pad2 + "  "
        r_line = f"{pad3}R = 2N(N·L) - L = {vec(light['R'])}, R·V = {num(light['RdotV'])}"
        if light["status"] != "reaches":
            lines.append(r_line)
            why = {"faces away": "it faces away (N·L <= 0)",
                   "blocked": f"the shadow ray from Q toward light {k} is blocked by sphere {light['blocked_by']}"}
            lines.append(f"{pad3}diffuse = specular = 0: " + why.get(light["status"], "kd = ks = 0, so no shadow ray is cast"))
            if light["status"] == "blocked" and light["blocker_kt"]:
                lines.append(f"{pad3}(sphere {light['blocked_by']} is transparent, kt = {num(light['blocker_kt'])}, but in "
                             f"this model every sphere blocks light: a black shadow under glass is expected)")
            continue
        lines.append(f"{pad3}shadow ray from Q toward light {k} reaches it (distance {num(light['distance'])})")
        lines.append(f"{pad3}diffuse = kd·Ip·O·(N·L) = {num(f['kd'])} × {vec(light['Ip'])} × {vec(hit['O'])} × "
                     f"{num(light['NdotL'])} = {vec(light['diffuse'])}")
        lines.append(r_line)
        lines.append(f"{pad3}specular = ks·Ip·O·max(R·V, 0)^n = {num(f['ks'])} × {vec(light['Ip'])} × {vec(hit['O'])} × "
                     f"{num(max(0.0, min(1.0, light['RdotV'])))}^{num(f['n'])} = {vec(light['specular'])}")
    t = ray.get("transmission")
    if t:
        how = "leaving: mu = eta" if hit["inside"] else "entering: mu = 1/eta"
        lines.append(f"{pad2}transmission: kt = {num(t['kt'])}, eta = {num(t['eta'])}, {how} = {num(t['mu'])}, "
                     f"cos_i = -d·N = {num(t['cos_i'])}, k = 1 - mu²(1 - cos_i²) = {num(t['k'])}"
                     + (" < 0: total internal reflection" if t["tir"] else ""))
    r = ray.get("reflection")
    if r:
        lines.append(f"{pad2}mirror: kr = {num(r['kr'])}, M along d - 2(d·N)N")
    for child in ray["children"]:
        _format_ray(child, lines, pad2 + "  ")
    if ray["stop"]:
        lines.append(f"{pad2}stop: {ray['stop']}")
    parts = ["ambient", "Σ lights"] + (["kt·T"] if t else []) + (["kr·M"] if r else [])
    lines.append(f"{pad2}I = {' + '.join(parts)} = {vec(ray['total'])}")

"""The slides' constructions for one pixel, from its ray tree (no Qt: the widgets draw these).

- construction(tree): slides 15-19, the derivation of R in the plane of N and L;
- CODE, steps(scene, tree): slides 5, 21, 26, 27, the algorithm walked for the pixel;
- profile(terms, j): a scanline's terms (luminance), lobe(n, alphas): the Phong lobe.
"""
import math

import numpy as np

from rayscope.core.explain.projection import canvas_point
from rayscope.core.explain.board import num, ray_name, vec
from rayscope.core.explain.term_views import TERMS


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def construction(tree):
    """The drawing in plane coordinates (x across N, y along N), from the first hit and the first
    light with a direction, or None: {'N', 'L', "N'", 'S', 'R', 'V', 'theta', 'alpha', 'n', ...}."""
    hit = tree.ray.hit
    lights = [lt for lt in tree.ray.lights if lt.L is not None] if hit else []
    if not lights:
        return None
    light = lights[0]
    N, L, V, R = hit.N, light.L, hit.V, light.R
    NdotL = light.NdotL
    across = [L[k] - NdotL * N[k] for k in range(3)]          # L's part perpendicular to N
    size = math.sqrt(_dot(across, across))
    if size < 1e-12:                                          # L along N: any direction across will do
        across = [1.0, 0.0, 0.0] if abs(N[0]) < 0.9 else [0.0, 1.0, 0.0]
        across = [across[k] - _dot(across, N) * N[k] for k in range(3)]
        size = math.sqrt(_dot(across, across))
    e = [c / size for c in across]

    def flat(v):
        return (_dot(v, e), _dot(v, N))
    n = hit.finish.n
    RdotV = light.RdotV
    return {"light": light.light, "N": (0.0, 1.0), "L": flat(L), "N'": (0.0, NdotL),
            "S": (-flat(L)[0], 0.0), "R": flat(R), "V": flat(V), "NdotL": NdotL, "RdotV": RdotV,
            "theta": math.degrees(math.acos(max(-1.0, min(1.0, NdotL)))),
            "alpha": math.degrees(math.acos(max(-1.0, min(1.0, RdotV)))), "n": n,
            "phong": max(RdotV, 0.0) ** n, "R3": R, "N3": N, "L3": L}


CODE = ["For each pixel P in the canvas:",
        "    shoot a ray V from the eye E to P",
        "    find intersection point Q with the closest object",
        "    find surface normal N at intersection point Q",
        "    for each light source S visible from Q:",
        "        find the directions L (Q to S), R (reflected L), V (Q to eye)",
        "        compute intensity for S: IS = Diffuse + Specular",
        "    Itotal = Ambient + Sum IS (+ kt·T + kr·M: the secondary rays)",
        "    set pixel P to Itotal"]


def factor(ray, child):
    """The weight of a child ray's returned color in its parent's: kr for the mirror ray, else kt."""
    return ray.hit.finish.kr if child.kind.value == "mirror" else ray.hit.finish.kt


def secondary_sum(ray):
    """[(child, weight, returned color, weight × color)] of the ray's secondary rays."""
    out = []
    for child in ray.children:
        k = factor(ray, child)
        out.append((child, k, child.total, tuple(k * c for c in child.total)))
    return out


def steps(scene, tree):
    """[(line of CODE, what the step says, arrow names to draw)] for the clicked pixel."""
    i, j = tree.pixel
    ray = tree.ray
    P = canvas_point(scene.camera, i, j)
    out = [(0, f"P({i}, {j}) = {vec(P)}: the centre of the pixel on the canvas", set()),
           (1, f"from E = {vec(ray.origin)} along d = normalize(P - E) = {vec(ray.direction)}", {"ray"})]
    hit = ray.hit
    if hit is None:
        out.append((2, "it meets no sphere: the background's color", set()))
    else:
        t0, t1 = hit.roots
        out.append((2, f"sphere {hit.sphere}: roots t0 = {num(t0)}, t1 = {num(t1)}, takes {hit.root_taken}; "
                       f"Q = E + t·d = {vec(hit.Q)}", {"Q"}))
        out.append((3, f"N = (Q - C) / r = {vec(hit.N)}", {"N"}))
        for light in ray.lights:
            k = light.light
            if light.L is None:
                out.append((4, f"light {k} sits on Q: no direction", set()))
                continue
            if light.reaches:
                seen = "is visible from Q: its shadow ray reaches it"
            elif light.blocked_by is not None:
                seen = f"is not counted: its shadow ray is blocked by sphere {light.blocked_by}"
            else:
                seen = f"is not counted: {light.status.value}"
            out.append((4, f"light {k} {seen}", {f"shadow{k}", "Q"}))
            out.append((5, f"L = {vec(light.L)}, R = 2N(N·L) - L = {vec(light.R)}, V = -d = {vec(hit.V)}",
                        {f"L{k}", f"R{k}", "V"}))
            out.append((6, f"I{k} = diffuse {vec(light.diffuse)} + specular {vec(light.specular)}",
                        {f"L{k}", f"R{k}", "V", "N"}))
        lit = tuple(sum(lt.diffuse[c] + lt.specular[c] for lt in ray.lights) for c in range(3))
        parts = [f"{ray_name(child.kind)} returns {vec(color)} × {'kr' if child.kind.value == 'mirror' else 'kt'} "
                 f"{num(k)} = {vec(weighted)}" for child, k, color, weighted in secondary_sum(ray)]
        secondary = ("; + " + "; + ".join(parts)) if parts else "; no secondary rays"
        out.append((7, f"Itotal = ambient {vec(ray.ambient)} + Σ IS {vec(lit)}{secondary}; "
                       f"sum = {vec(ray.total)}", {"children", "Q"}))
    out.append((8, f"clamped {vec(tree.clamped)} = 8-bit {tuple(tree.rgb8)}", set()))
    return out


LUMA = np.array([0.2126, 0.7152, 0.0722])          # Rec. 709: one curve per term instead of three
STACKED = ["ambient", "diffuse", "specular", "transmitted", "mirror", "background"]


def profile(terms, j):
    """{term: luminance along row j} of the unclamped terms."""
    return {name: terms[j, :, TERMS.index(name), :].astype(np.float64) @ LUMA for name in STACKED}


def lobe(n, alphas):
    """max(cos α, 0)^n for α in degrees."""
    return np.maximum(np.cos(np.radians(alphas)), 0.0) ** n

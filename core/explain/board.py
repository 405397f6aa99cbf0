"""The ray tree of one pixel written out as a teacher would on the board: every ray, both roots
of each hit, every term of the lighting formula with its numbers (`rayscope inspect`, the
inspector's panel). It reads the records of pixel_tree."""
from typing import NamedTuple, Optional

from rayscope.core.explain.pixel_tree import LightStatus


def num(x):
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e5:
        return f"{x:.3f}"
    return f"{x:.3g}"


def vec(v):
    return "(" + ", ".join(num(c) for c in v) + ")"


class Row(NamedTuple):
    """One line of the board: its depth (two spaces each), its text, and the color it ends in
    (a term's, or a ray's I), or None."""
    depth: int
    text: str
    color: Optional[tuple] = None


def format_tree(tree):
    return "\n".join("  " * row.depth + row.text for row in board_rows(tree))


def board_rows(tree):
    """The board of `tree` as Rows, in order."""
    lines = []
    i, j = tree.pixel
    n = tree.image[0]
    lines.append(f"pixel ({i}, {j}) of the {n} x {n} image")
    for s in tree.samples:
        if tree.aa > 1:
            lines.append(f"sample {tuple(s.sample)} of {tree.aa} x {tree.aa}:")
        _format_ray(s.ray, lines, "  " if tree.aa > 1 else "")
        if tree.aa > 1:
            lines.append(f"  sample color: unclamped {vec(s.unclamped)}, clamped {vec(s.clamped)}")
    lines.append(f"color: unclamped {vec(tree.unclamped)}, clamped {vec(tree.clamped)}, "
                 f"8-bit ({', '.join(str(c) for c in tree.rgb8)})")
    return [line if isinstance(line, Row) else _row(line) for line in lines]


def _row(text, color=None):
    stripped = text.lstrip(" ")
    return Row((len(text) - len(stripped)) // 2, stripped, None if color is None else tuple(color))


RAY_NAMES = {"total internal reflection": "totally reflected ray (total internal reflection)"}


def ray_name(kind):
    """What a ray of this kind is called on the board and in the drawings."""
    return RAY_NAMES.get(kind.value, f"{kind.value} ray")


def _format_ray(ray, lines, pad):
    lines.append(f"{pad}{ray_name(ray.kind)}, depth {ray.depth}, weight {num(ray.weight)}: "
                 f"from {vec(ray.origin)} along {vec(ray.direction)}")
    pad2 = pad + "  "
    hit = ray.hit
    if hit is None:
        lines.append(f"{pad2}misses every sphere: background {vec(ray.local)}")
        lines.append(_row(f"{pad2}I = {vec(ray.total)}", ray.total))
        return
    _format_hit(hit, ray, lines, pad2)
    for light in ray.lights:
        _format_light(light, hit, lines, pad2)
    t = ray.transmission
    if t:
        how = "leaving: mu = eta" if hit.inside else "entering: mu = 1/eta"
        lines.append(f"{pad2}transmission: kt = {num(t.kt)}, eta = {num(t.eta)}, {how} = {num(t.mu)}, "
                     f"cos_i = -d·N = {num(t.cos_i)}, k = 1 - mu²(1 - cos_i²) = {num(t.k)}"
                     + (" < 0: total internal reflection" if t.tir else ""))
    r = ray.reflection
    if r:
        lines.append(f"{pad2}mirror: kr = {num(r.kr)}, M along d - 2(d·N)N")
    for child in ray.children:
        _format_ray(child, lines, pad2 + "  ")
    if ray.stop:
        lines.append(f"{pad2}stop: {ray.stop}")
    parts = ["ambient", "Σ lights"] + (["kt·T"] if t else []) + (["kr·M"] if r else [])
    lines.append(_row(f"{pad2}I = {' + '.join(parts)} = {vec(ray.total)}", ray.total))


def _format_hit(hit, ray, lines, pad2):
    side = "from inside, N = -N0" if hit.inside else "from outside, N = N0"
    t0, t1 = hit.roots
    why = "the nearer root, in front of the ray" if hit.root_taken == "t0" else \
        "t0 <= 0 is behind the ray's start: it starts inside the sphere (or on it)"
    lines.append(f"{pad2}slide 22: |O + t·d - C|² = r²: discriminant {num(hit.discriminant)}, "
                 f"roots t0 = {num(t0)}, t1 = {num(t1)}; takes {hit.root_taken}: {why}")
    ref = hit.reference
    if ref is not None and ref.roots is None:
        lines.append(f"{pad2}float64 robust: discriminant {num(ref.discriminant)} < 0, the ray misses "
                     f"sphere {hit.sphere}: this hit is the method's error")
    elif ref is not None:
        r0, r1 = ref.roots
        lines.append(f"{pad2}float64 robust: t0 = {num(r0)}, t1 = {num(r1)}, discriminant "
                     f"{num(ref.discriminant)}; t here is off by {ref.error_radii:.3g} radii")
    lines.append(f"{pad2}hits sphere {hit.sphere} at t = {num(hit.t)}: Q = O + t·d = {vec(hit.Q)}")
    lines.append(f"{pad2}N0 = (Q - C) / r = ({vec(hit.Q)} - {vec(hit.C)}) / {num(hit.r)} = {vec(hit.N0)} "
                 f"({side}), V = -d = {vec(hit.V)}")
    lines.append(_row(f"{pad2}ambient = ka·Ia·O = {num(hit.finish.ka)} × {vec(hit.Ia)} × {vec(hit.O)} = "
                      f"{vec(ray.ambient)}", ray.ambient))


WHY_DARK = {LightStatus.FACES_AWAY: "it faces away (N·L <= 0)",
            LightStatus.NOT_NEEDED: "kd = ks = 0, so no shadow ray is cast"}


def _format_light(light, hit, lines, pad2):
    f = hit.finish
    k = light.light
    head = f"{pad2}light {k}: "
    if light.status is LightStatus.LIGHT_AT_Q:
        lines.append(head + "sits on Q itself: no direction, no L and no R, no light")
        return
    lines.append(f"{head}L = {vec(light.L)}, N·L = {num(light.NdotL)}")
    pad3 = pad2 + "  "
    r_line = f"{pad3}R = 2N(N·L) - L = {vec(light.R)}, R·V = {num(light.RdotV)}"
    if not light.reaches:
        lines.append(r_line)
        why = f"the shadow ray from Q toward light {k} is blocked by sphere {light.blocked_by}" \
            if light.status is LightStatus.BLOCKED else WHY_DARK[light.status]
        lines.append(f"{pad3}diffuse = specular = 0: " + why)
        if light.status is LightStatus.BLOCKED and light.blocker_kt:
            lines.append(f"{pad3}(sphere {light.blocked_by} is transparent, kt = {num(light.blocker_kt)}, but in "
                         f"this model every sphere blocks light: a black shadow under glass is expected)")
        return
    lines.append(f"{pad3}shadow ray from Q toward light {k} reaches it (distance {num(light.distance)})")
    lines.append(_row(f"{pad3}diffuse = kd·Ip·O·(N·L) = {num(f.kd)} × {vec(light.Ip)} × {vec(hit.O)} × "
                      f"{num(light.NdotL)} = {vec(light.diffuse)}", light.diffuse))
    lines.append(r_line)
    lines.append(_row(f"{pad3}specular = ks·Ip·O·max(R·V, 0)^n = {num(f.ks)} × {vec(light.Ip)} × {vec(hit.O)} × "
                      f"{num(max(0.0, min(1.0, light.RdotV)))}^{num(f.n)} = {vec(light.specular)}", light.specular))


class Term(NamedTuple):
    """One line of the primary hit's summary: a name (Q, N, L, diffuse, ...), how it is made,
    its value as written, and its color where it is one."""
    name: str
    formula: str
    value: str
    color: Optional[tuple] = None


def primary_terms(tree):
    """The primary ray's hit in the lines a class reads first: Q, N and V, each light's L, N·L, R
    and R·V, and every term with its numbers, then I and the pixel's color. [] on a miss."""
    ray = tree.ray
    hit = ray.hit
    if hit is None:
        return [Term("I", "background", vec(ray.total), tuple(ray.total))]
    f = hit.finish
    rows = [Term("Q", "O + t·d", vec(hit.Q)),
            Term("N", "-(Q - C) / r, inside" if hit.inside else "(Q - C) / r", vec(hit.N)),
            Term("V", "-d", vec(hit.V)),
            Term("ambient", "ka·Ia·O", vec(ray.ambient), tuple(ray.ambient))]
    several = len(ray.lights) > 1
    for light in ray.lights:
        k = f" {light.light}" if several else ""
        if light.L is None:
            rows.append(Term(f"light{k}", "sits on Q", "no L, no R"))
            continue
        rows.append(Term(f"L{k}", f"N·L = {num(light.NdotL)}", vec(light.L)))
        rows.append(Term(f"R{k}", f"R·V = {num(light.RdotV)}", vec(light.R)))
        if not light.reaches:
            why = f"blocked by sphere {light.blocked_by}" if light.status is LightStatus.BLOCKED else \
                "faces away: N·L <= 0" if light.status is LightStatus.FACES_AWAY else "kd = ks = 0"
            rows.append(Term(f"diffuse{k}", why, vec(light.diffuse), tuple(light.diffuse)))
            rows.append(Term(f"specular{k}", why, vec(light.specular), tuple(light.specular)))
            continue
        rows.append(Term(f"diffuse{k}", "kd·Ip·O·(N·L)", vec(light.diffuse), tuple(light.diffuse)))
        rows.append(Term(f"specular{k}", f"ks·Ip·O·max(R·V, 0)^{f.n:g}", vec(light.specular), tuple(light.specular)))
    t = ray.transmission
    if t:
        how = "total internal reflection" if t.tir else f"η = {num(t.eta)}"
        rows.append(Term("transmitted", f"kt·T, {how}", vec(t.color) if t.color is not None else "not traced",
                         None if t.color is None else tuple(t.color)))
    r = ray.reflection
    if r:
        rows.append(Term("mirror", "kr·M", vec(r.color) if r.color is not None else "not traced",
                         None if r.color is None else tuple(r.color)))
    rows.append(Term("I", "the sum", vec(ray.total), tuple(ray.total)))
    return rows

"""The explained pixel as records: the ray tree behind one pixel (docs/inspect-json.md), typed.

ray_tree builds these from the kernel's recorder; the board (board.py), the widgets and
`rayscope inspect --json` read them. Names follow the lecture: Q the hit point, N the normal,
L toward a light, R its mirror about N, V toward the eye; O the sphere's color, Ia the ambient
light, Ip a light's color; ka kd ks n kt eta kr the sphere's finish. Vectors and colors are
tuples of floats. Each record's to_json_dict() is its part of docs/inspect-json.md, key for key.
"""
from dataclasses import asdict, dataclass
from enum import Enum
from typing import Optional

from rayscope.core.scene.model import Finish

Vec = tuple     # (x, y, z) or (r, g, b), floats


class RayKind(Enum):
    """What cast the ray; the value is the JSON's `kind`."""
    PRIMARY = "primary"
    REFRACTED = "refracted"
    TOTAL_INTERNAL_REFLECTION = "total internal reflection"
    MIRROR = "mirror"


class LightStatus(Enum):
    """Whether a light counts at Q, and if not why; the value is the JSON's `status`."""
    REACHES = "reaches"
    FACES_AWAY = "faces away"                    # N·L <= 0
    BLOCKED = "blocked"                          # a sphere between Q and the light
    LIGHT_AT_Q = "light at Q"                    # the light sits on Q: no L, no R
    NOT_NEEDED = "not needed (kd = ks = 0)"      # no shadow ray is cast


def _list(v):
    return None if v is None else list(v)


@dataclass(frozen=True)
class Reference:
    """float64 robust at the same ray, for a hit found by another method or precision."""
    roots: Optional[Vec]            # (t0, t1), or None: the reference misses this sphere
    discriminant: float
    error_radii: Optional[float]    # (t - t_reference) / r, None with roots


@dataclass(frozen=True)
class Hit:
    sphere: int                     # index in file order
    C: Vec
    r: float
    t: float
    roots: Vec                      # slide 22's (t0, t1), t0 <= t1
    discriminant: float
    root_taken: str                 # "t0", or "t1" when t0 <= 0 (the ray starts inside)
    Q: Vec
    N0: Vec                         # (Q - C) / r
    N: Vec                          # N0, or -N0 from inside
    inside: bool
    V: Vec                          # -d
    O: Vec
    Ia: Vec
    finish: Finish
    reference: Optional[Reference] = None     # only when the method is not float64 robust

    def to_json_dict(self):
        out = {"sphere": self.sphere, "C": list(self.C), "r": self.r, "t": self.t, "Q": list(self.Q),
               "N0": list(self.N0), "N": list(self.N), "inside": self.inside, "V": list(self.V),
               "O": list(self.O), "Ia": list(self.Ia), "finish": asdict(self.finish),
               "roots": list(self.roots), "discriminant": self.discriminant, "root_taken": self.root_taken}
        if self.reference is not None:
            out.update(reference_roots=_list(self.reference.roots),
                       reference_discriminant=self.reference.discriminant,
                       root_error_radii=self.reference.error_radii)
        return out


@dataclass(frozen=True)
class LightAtHit:
    light: int                      # index in file order
    P: Vec
    Ip: Vec
    L: Optional[Vec]                # unit, Q toward P; None for a light at Q (and so NdotL, R, RdotV)
    NdotL: Optional[float]
    R: Optional[Vec]                # 2N(N·L) - L, whether the light reaches or not
    RdotV: Optional[float]          # unclamped
    V: Vec
    status: LightStatus
    blocked_by: Optional[int]       # the blocking sphere
    blocker_kt: Optional[float]
    blocked_at: Optional[Vec]       # where the shadow ray first meets it
    shadow_origin: Vec
    distance: float
    diffuse: Vec                    # kd·Ip·O·(N·L), zeros unless it reaches
    specular: Vec                   # ks·Ip·O·max(R·V, 0)^n, zeros unless it reaches

    @property
    def reaches(self):
        return self.status is LightStatus.REACHES

    def to_json_dict(self):
        return {"light": self.light, "P": list(self.P), "Ip": list(self.Ip), "L": _list(self.L),
                "NdotL": self.NdotL, "R": _list(self.R), "RdotV": self.RdotV, "V": list(self.V),
                "reaches": self.reaches, "status": self.status.value, "blocked_by": self.blocked_by,
                "blocker_kt": self.blocker_kt, "blocked_at": _list(self.blocked_at),
                "shadow_origin": list(self.shadow_origin), "distance": self.distance,
                "diffuse": list(self.diffuse), "specular": list(self.specular)}


@dataclass(frozen=True)
class Transmission:
    """Snell at the hit, where kt > 0."""
    kt: float
    eta: float
    mu: float                       # 1/eta entering, eta leaving
    cos_i: float                    # -d·N
    k: float                        # 1 - mu²(1 - cos_i²)
    stop: Optional[str]             # why the transmitted ray was not traced
    color: Optional[Vec]            # kt·T, when it was traced

    @property
    def tir(self):
        return self.k < 0           # total internal reflection

    def to_json_dict(self):
        out = {"kt": self.kt, "eta": self.eta, "mu": self.mu, "cos_i": self.cos_i, "k": self.k,
               "tir": bool(self.tir), "stop": self.stop}
        if self.color is not None:
            out["color"] = list(self.color)
        return out


@dataclass(frozen=True)
class Reflection:
    """The mirror term, where kr > 0."""
    kr: float
    stop: Optional[str]
    color: Optional[Vec]            # kr·M, when it was traced

    def to_json_dict(self):
        out = {"kr": self.kr, "stop": self.stop}
        if self.color is not None:
            out["color"] = list(self.color)
        return out


@dataclass(frozen=True)
class Ray:
    kind: RayKind
    depth: int                      # 1 for the primary ray
    weight: float                   # the product of kt and kr on the path from the pixel
    origin: Vec
    direction: Vec                  # unit
    hit: Optional[Hit]              # None on a miss
    ambient: Vec                    # ka·Ia·O
    lights: tuple                   # LightAtHit per light, in file order (empty on a miss)
    local: Vec                      # ambient + Σ lights; on a miss the background
    transmission: Optional[Transmission]
    reflection: Optional[Reflection]
    children: tuple                 # traced child Rays: the transmitted (or totally reflected) first
    stop: Optional[str]             # why nothing more was traced from this ray
    total: Vec                      # local + kt·T + kr·M

    def walk(self):
        """This ray and every ray under it, parents first."""
        yield self
        for child in self.children:
            yield from child.walk()

    def to_json_dict(self):
        out = {"kind": self.kind.value, "depth": self.depth, "weight": self.weight, "origin": list(self.origin),
               "direction": list(self.direction), "hit": self.hit.to_json_dict() if self.hit else None,
               "ambient": list(self.ambient), "lights": [light.to_json_dict() for light in self.lights],
               "children": [child.to_json_dict() for child in self.children], "stop": self.stop,
               "local": list(self.local)}
        if self.transmission is not None:
            out["transmission"] = self.transmission.to_json_dict()
        if self.reflection is not None:
            out["reflection"] = self.reflection.to_json_dict()
        out["total"] = list(self.total)
        return out


@dataclass(frozen=True)
class Sample:
    sample: tuple                   # (p, q) in the aa x aa grid
    unclamped: Vec
    clamped: Vec
    rays: int                       # rays cast: primary, shadow and secondary
    truncated: bool                 # the tree had more rays than were recorded
    ray: Ray

    def to_json_dict(self):
        return {"sample": list(self.sample), "unclamped": list(self.unclamped), "clamped": list(self.clamped),
                "rays": self.rays, "truncated": self.truncated, "ray": self.ray.to_json_dict()}


@dataclass(frozen=True)
class PixelTree:
    pixel: tuple                    # (i, j): column from the left, row from the top
    image: tuple                    # (density, density)
    aa: int                         # samples per axis
    method: str
    precision: str
    unclamped: Vec                  # the mean of the samples' unclamped colors
    clamped: Vec                    # the mean of the samples' clamped colors
    rgb8: tuple                     # what `rayscope render` writes
    rays: int
    samples: tuple                  # Sample per sample

    @property
    def ray(self):
        """The first sample's primary ray (the only one when aa = 1)."""
        return self.samples[0].ray

    def to_json_dict(self):
        samples = [s.to_json_dict() for s in self.samples]
        return {"pixel": list(self.pixel), "image": list(self.image), "aa": self.aa, "method": self.method,
                "precision": self.precision, "unclamped": list(self.unclamped), "clamped": list(self.clamped),
                "rgb8": list(self.rgb8), "rays": self.rays, "ray": samples[0]["ray"], "samples": samples}

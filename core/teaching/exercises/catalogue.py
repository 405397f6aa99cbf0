"""The exercises, in the lecture's order: each a function of fixed signature on plain numbers and
3-tuples, with what it asks, the slide its formula is on, a hint, the kind of value it returns
(values.py) and the scene it is checked on (scenes/exercise_*.pov)."""
from dataclasses import dataclass

SHADING, GLASS = "exercise_shading", "exercise_glass"


@dataclass(frozen=True)
class Exercise:
    name: str
    params: tuple
    returns: str            # a kind of values.KINDS
    asks: str               # one line: what to write
    slide: str
    hint: str
    scene: str
    doc: str                # the docstring the started file gives the function

    @property
    def signature(self):
        return f"{self.name}({', '.join(self.params)})"


EXERCISES = (
    Exercise("canvas_point", ("i", "j", "screen_size", "density"), "point",
             "the point (x, y) on the canvas at the centre of pixel (i, j)", "slide 25",
             "the canvas runs from -s/2 to +s/2, density pixels across; row j = 0 is the top, and y grows upward",
             SHADING,
             "i is the column (0 at the left), j the row (0 at the top); the canvas is the square of side\n"
             "screen_size in the plane z = 0, centred on the origin, cut into density x density pixels.\n"
             "Return (x, y), the centre of the pixel."),
    Exercise("hit_sphere", ("origin", "d", "center", "r"), "t",
             "the nearest t > 0 at which the ray origin + t·d meets the sphere, or None", "slide 22",
             "put the ray into the sphere's equation: a quadratic in t; of its two roots take the smallest "
             "that is > 0 (the ray may start inside the sphere, or the sphere may be behind it)",
             GLASS,
             "d is a unit vector. Solve |origin + t·d - center|² = r² for t and return the nearest\n"
             "root with t > 0, or None when there is none (a miss, or both roots behind the origin)."),
    Exercise("normal", ("Q", "center", "r"), "vector",
             "the unit outward normal N at the point Q on the sphere", "slide 23",
             "N has the direction of CQ (from the centre to Q) and length 1", SHADING,
             "Q lies on the sphere of the given center and radius r. Return the unit normal pointing\n"
             "out of the sphere."),
    Exercise("ambient", ("ka", "Ia", "O"), "rgb",
             "the ambient term ka·Ia·O, per channel", "slide 8",
             "each channel λ on its own: ka·Ia_λ·O_λ", SHADING,
             "ka is a number; Ia (the ambient light) and O (the sphere's color) are (r, g, b).\n"
             "Return the ambient term (r, g, b)."),
    Exercise("diffuse", ("kd", "Ip", "O", "N", "L"), "rgb",
             "the diffuse term kd·Ip·O·(N·L), per channel", "slide 10",
             "cos θ between the unit vectors N and L is their dot product", SHADING,
             "N is the unit normal at Q, L the unit vector from Q toward the light (which reaches Q:\n"
             "N·L > 0); Ip is the light's color. Return the diffuse term (r, g, b)."),
    Exercise("specular", ("ks", "Ip", "O", "R", "V", "n"), "rgb",
             "the specular term ks·Ip·O·max(R·V, 0)^n, per channel", "slides 14 and 19",
             "where R points away from the eye (R·V < 0) there is no highlight: max(R·V, 0)", SHADING,
             "R is the light's direction mirrored about N, V the unit vector from Q toward the eye,\n"
             "n the phong_size. Return the specular term (r, g, b)."),
    Exercise("reflect", ("N", "L"), "vector",
             "R, the mirror of L about N: R = 2N(N·L) - L", "slide 18",
             "N' = N(N·L) is L's shadow on N; R = N' + (N' - L)", SHADING,
             "N and L are unit vectors, L pointing from Q toward the light. Return R, L mirrored about N\n"
             "(also a unit vector, pointing away from Q)."),
    Exercise("refract", ("d", "N", "mu"), "vector or None",
             "the refracted direction of d at a surface of normal N (Snell), or None for total internal reflection",
             "slide 7's kt and η; Snell's law as SPEC section 3 writes it",
             "cos_i = -d·N, k = 1 - mu²(1 - cos_i²); k < 0 is total internal reflection, "
             "else T = mu·d + (mu·cos_i - sqrt(k))·N",
             GLASS,
             "d is the ray's unit direction, N the unit normal facing the ray (d·N < 0), mu = n1/n2 the\n"
             "ratio of the indices (1/eta entering a sphere, eta leaving it). Return the unit refracted\n"
             "direction, or None when the ray is totally reflected."),
    Exercise("local", ("ka", "kd", "ks", "n", "O", "Ia", "N", "V", "lights"), "rgb",
             "the local color at Q: ambient plus, for each light that reaches Q, diffuse + specular",
             "slides 26-28",
             "a light counts only if S = 1 (no other sphere in the way) and N·L > 0 (Q's own sphere is "
             "not in the way); R = 2N(N·L) - L for each light; your own ambient, diffuse, specular and "
             "reflect may be called",
             SHADING,
             "lights is a list of (Ip, L, S): a light's color, the unit vector from Q toward it, and S = 1\n"
             "if no other sphere blocks the way from Q to it, 0 if one does. N is the unit normal, V the\n"
             "unit vector toward the eye. Return I = ka·Ia·O + Σ S_i [kd·Ip_i·O·(N·L_i) +\n"
             "ks·Ip_i·O·max(R_i·V, 0)^n] over the lights that reach Q, unclamped, as (r, g, b)."),
)

BY_NAME = {e.name: e for e in EXERCISES}
NAMES = tuple(BY_NAME)


def exercise(name):
    """The exercise `name`, or a one-line error naming the nearest."""
    from rayscope.core.errors import RayscopeError
    if name in BY_NAME:
        return BY_NAME[name]
    import difflib
    near = difflib.get_close_matches(name, NAMES, n=1, cutoff=0.5)
    hint = f" (did you mean '{near[0]}'?)" if near else f" (the exercises: {', '.join(NAMES)})"
    raise RayscopeError(f"no exercise named '{name}'{hint}")

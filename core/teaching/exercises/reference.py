"""The lecture's answer to each exercise, as the renderer computes it: each function calls the
kernels' own code (run uncompiled, core/render/inspect_now.py), or where the kernel computes
the term inline, repeats its expression operation for operation (the file and function named);
tests/test_exercises.py holds them to the renderer's images and to the inspector."""
from rayscope.core.render.inspect_now import uncompiled
from rayscope.core.render.kernels.layout import FLOAT64, ROBUST


def K(name):
    return uncompiled(name)


def canvas_point(i, j, screen_size, density):
    """kernels/render.py primary_direction's canvas point, one sample per pixel (aa = 1, p = q = 0)."""
    s = screen_size
    x = -s / 2 + (i + (0 + 0.5) / 1) * s / density
    y = s / 2 - (j + (0 + 0.5) / 1) * s / density
    return (x, y)


def hit_sphere(origin, d, center, r):
    """kernels/hit.py nearest_hit for one sphere: the nearest root t > 0 of intersect.py's robust form."""
    t0, t1 = K("intersect").sphere_roots(tuple(origin), tuple(d), tuple(center), r, ROBUST, FLOAT64)
    t = t0 if t0 > 0 else t1
    return float(t) if 0 < t < float("inf") else None


def normal(Q, center, r):
    """N0 = (Q - C)/r: kernels/hit.py interaction's normalize(Q - C), which for Q on the sphere is
    (Q - C)/r to rounding."""
    v = K("vec")
    N0, _ = v.normalize(v.sub(tuple(Q), tuple(center)))
    return tuple(float(c) for c in N0)


def ambient(ka, Ia, O):
    """kernels/shading.py shade's ambient term: ka·Ia·O per channel."""
    return (ka * Ia[0] * O[0], ka * Ia[1] * O[1], ka * Ia[2] * O[2])


def diffuse(kd, Ip, O, N, L):
    """kernels/phong.py light_term's diffuse term: kd·Ip·O·(N·L)."""
    NdotL = K("vec").dot(tuple(N), tuple(L))
    return tuple(K("phong").light_term(kd, 0.0, 1.0, tuple(Ip), tuple(O), NdotL, 0.0, True)[0])


def specular(ks, Ip, O, R, V, n):
    """kernels/phong.py light_term's specular term: ks·Ip·O·max(R·V, 0)^n."""
    RdotV = K("vec").dot(tuple(R), tuple(V))
    return tuple(float(c) for c in K("phong").light_term(0.0, ks, n, tuple(Ip), tuple(O), 1.0, RdotV, True)[1])


def reflect(N, L):
    """kernels/shading.py shade's R = 2N(N·L) - L."""
    v = K("vec")
    N, L = tuple(N), tuple(L)
    return tuple(float(c) for c in v.sub(v.scale(N, 2.0 * v.dot(N, L)), L))


def refract(d, N, mu):
    """kernels/children.py refract with the index ratio mu = n1/n2 given (inside: mu = eta): the
    direction, or None for total internal reflection (k < 0)."""
    T, tir, _, _, _ = K("children").refract(tuple(d), tuple(N), True, mu)
    return None if tir else tuple(float(c) for c in T)


def local(ka, kd, ks, n, O, Ia, N, V, lights):
    """kernels/shading.py shade's local color: the ambient term, then each light that reaches Q
    (N·L > 0 and S = 1) adds light_term's diffuse + specular, in the lights' order."""
    v, phong = K("vec"), K("phong")
    color = list(ambient(ka, Ia, O))
    for Ip, L, S in lights:
        NdotL = v.dot(tuple(N), tuple(L))
        if S and NdotL > 0:
            R = v.sub(v.scale(tuple(N), 2.0 * NdotL), tuple(L))
            dif, spec = phong.light_term(kd, ks, n, tuple(Ip), tuple(O), NdotL, v.dot(R, tuple(V)), True)
            for c in range(3):
                color[c] += dif[c] + spec[c]
    return tuple(float(c) for c in color)


LECTURE = {f.__name__: f for f in (canvas_point, hit_sphere, normal, ambient, diffuse, specular, reflect, refract,
                                   local)}

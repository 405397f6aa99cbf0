"""For each exercise, the calls the renderer makes at each pixel of its scene: (pixel, arguments)
pairs, the arguments those the renderer's own formula takes there (pixels.py). A pixel agrees
when every call made at it agrees."""
from rayscope.core.teaching.exercises.pixels import facts, scene_of


def canvas_point(scene, px):
    c = scene.camera
    yield (px.i, px.j, float(c.screen_size), int(c.density))


def hit_sphere(scene, px):
    for sp in scene.spheres:                     # the view ray against every sphere
        yield (px.E, px.d, tuple(sp.center), float(sp.radius))
    if px.crossing is not None and px.crossing.middle is not None:
        h = px.hit                               # the refracted ray, from inside the sphere
        yield (px.crossing.middle, px.crossing.T, h.C, h.r)


def normal(scene, px):
    if px.hit:
        yield (px.hit.Q, px.hit.C, px.hit.r)


def finish(scene, px):
    return scene.spheres[px.hit.sphere].finish


def color(scene, px):
    return tuple(scene.spheres[px.hit.sphere].O)


def ambient(scene, px):
    if px.hit:
        yield (finish(scene, px).ka, tuple(scene.Ia), color(scene, px))


def diffuse(scene, px):
    for light in px.lights:
        if light.reaches:
            yield (finish(scene, px).kd, light.Ip, color(scene, px), px.hit.N, light.L)


def specular(scene, px):
    for light in px.lights:
        if light.reaches:
            f = finish(scene, px)
            yield (f.ks, light.Ip, color(scene, px), light.R, px.hit.V, f.n)


def reflect(scene, px):
    for light in px.lights:
        yield (px.hit.N, light.L)


def refract(scene, px):
    c = px.crossing
    if c is None:
        return
    yield (px.d, px.hit.N, c.mu_in)              # entering
    if c.T is not None:
        yield (c.exit_d, c.exit_N, c.mu_out)     # leaving at the far side


def local(scene, px):
    if px.hit:
        f = finish(scene, px)
        lights = tuple((light.Ip, light.L, light.S) for light in px.lights)
        yield (f.ka, f.kd, f.ks, f.n, color(scene, px), tuple(scene.Ia), px.hit.N, px.hit.V, lights)


CASES = {f.__name__: f for f in (canvas_point, hit_sphere, normal, ambient, diffuse, specular, reflect, refract,
                                 local)}


def pixel_cases(exercise):
    """[((i, j), [args, ...]), ...] for every pixel of the exercise's scene at which it is called."""
    scene = scene_of(exercise.scene)
    out = []
    for px in facts(exercise.scene):
        calls = list(CASES[exercise.name](scene, px))
        if calls:
            out.append(((px.i, px.j), calls))
    return out

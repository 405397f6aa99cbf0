"""The classroom scenes that come with the install (package data under rayscope/scenes),
grouped as the window's File > Examples menu shows them, each with what it teaches."""
from pathlib import Path

import rayscope

SCENES = Path(rayscope.__file__).parent / "scenes"

GROUPS = {
    "The lecture's ideas": {
        "lecture": "the slides' scene: one green, glossy, transparent sphere and one light (slide 24)",
        "lecture_40": "the same scene at density 40: 40 x 40 pixels in the 60 x 60 window, dw = 1.5 (slide 25)",
        "ambient": "ka·Ia·O alone: flat discs, no shading (slide 8)",
        "diffuse": "kd·Ip·O·(N·L): brightest facing the light, fading as cos θ (slides 9-10)",
        "specular_small_n": "Phong with n = 5: a broad, soft highlight (slides 11-14)",
        "specular_large_n": "Phong with n = 300: a small, sharp highlight",
        "lights": "three colored lights: the terms summed over every light (slide 26)",
        "shadows": "a light counts only if nothing blocks the way to it (slides 27-28)",
        "refraction": "kt·T: a glass sphere shows what is behind it upside down (Snell)",
        "total_internal_reflection": "a bubble of air in glass (eta = 0.67): its rim totally reflects two balls outside the view",
        "mirror": "kr·M, Whitted's mirror term: spheres reflecting each other",
    },
    "Where methods fail": {
        "stress_far": "a small sphere 4100 radii away: textbook float32 loses it (57 % of pixels off), robust float32 holds",
        "stress_far2000": "the same at 2000 radii: textbook float32 bands it into rings (41 % off); robust float32 is within 1/255",
        "stress_ground": "a ground sphere of radius 1e4: in float32 (either form) contact shadows break up; float64 holds",
        "stress_grazing": "lights at grazing angles, a light 1e-6 above a surface: every method holds (N·L near 0)",
        "stress_inside": "the eye inside a sphere: t0 < 0, the far root, N = -N0; every method holds",
        "stress_nested": "glass holding diamond holding a core: nested refraction and TIR; float32 misroutes a few rays",
    },
    "The exercises' scenes": {
        "exercise_shading": "`rayscope exercise`: canvas_point, normal, the terms, reflect and the local sum are checked on it",
        "exercise_glass": "`rayscope exercise`: hit_sphere and refract are checked on it (glass, a TIR bubble, a sphere behind the eye)",
    },
    "Large scenes": {
        "bench_20": "20 spheres, one light, shadows, at 1000 x 1000",
        "bench_100": "100 spheres, one in five a mirror, at 2000 x 2000",
        "cover_500": "500 spheres on a ground sphere, after Ray Tracing in One Weekend's cover",
        "cover_wide": "500 spheres on a ground sphere, two lights, a wide view of horizon and sky",
    },
}


def examples():
    """(group, name, path, what it teaches) for every bundled scene, in the menu's order."""
    return [(group, name, SCENES / f"{name}.pov", what)
            for group, scenes in GROUPS.items() for name, what in scenes.items()]


def example_path(name):
    """The installed path of the example `name` (with or without .pov), or None."""
    name = name[:-4] if name.endswith(".pov") else name
    return next((path for _, n, path, _ in examples() if n == name), None)


def nearest_example(name):
    """The example whose name is nearest to `name` (a misspelling's likely meaning), or None."""
    import difflib
    stem = Path(name).name
    stem = stem[:-4] if stem.endswith(".pov") else stem
    names = [n for _, n, _, _ in examples()]
    close = difflib.get_close_matches(stem, names, n=1, cutoff=0.5)
    return close[0] if close else None


def scene_path(name):
    """A scene file, or the name of a bundled example where no such file is (`rayscope mirror`).
    Neither: a one-line error with the nearest example's name."""
    if Path(name).exists():
        return name
    path = example_path(name)
    if path is not None:
        return str(path)
    from rayscope.core.errors import RayscopeError
    near = nearest_example(name)
    hint = f"did you mean {near!r}? " if near else ""
    raise RayscopeError(f"{name}: not a file nor an example ({hint}`rayscope examples` lists the examples)")

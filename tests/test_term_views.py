"""The term views a class reads: the shadow mask tells a blocked light from one facing away,
term views can be normalized with the factor shown, and the other views have legends."""
import numpy as np

from rayscope.core.explain.pixel_tree import LightStatus
from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.explain.term_views import (BLOCKED, FACES_AWAY, LIT, legend, normalizing_factor, to_8bit,
                                              view, view_names)
from rayscope.core.render.kernels import layout
from rayscope.core.render.kernels.render import render_terms
from rayscope.core.render.pack import pack
from rayscope.core.scene.reader import read_scene

SHADOW = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_source { <0, 100, 30>, rgb <1, 1, 1> }
sphere { <0, -8, 0>, 14  finish { diffuse 0.6 specular 0.5 phong_size 300 } }
sphere { <0, 22, 10>, 5  color { rgb <0.3, 0.3, 1> } }
"""


def terms_of(scene):
    packed = pack(scene)
    n = packed.density
    terms = np.zeros((n, n, layout.A_LIGHTS + packed.lights.shape[0], 3), np.float32)
    render_terms(packed, layout.ROBUST, layout.FLOAT64, 0, n, terms)
    return terms


def test_the_shadow_mask_tells_blocked_from_facing_away_as_the_inspector_does():
    scene = read_scene(SHADOW).scene
    mask = view(terms_of(scene), "shadow mask")
    colors = {LightStatus.REACHES: to_8bit(np.array(LIT)), LightStatus.BLOCKED: to_8bit(np.array(BLOCKED)),
              LightStatus.FACES_AWAY: to_8bit(np.array(FACES_AWAY))}
    seen = set()
    for j in range(0, 40, 3):
        for i in range(0, 40, 3):
            tree = inspect_pixel(scene, i, j)
            if tree.ray.hit is None:
                assert mask[j, i].tolist() == [0, 0, 0]
                continue
            status = tree.ray.lights[0].status
            assert mask[j, i].tolist() == colors[status].tolist(), (i, j, status)
            seen.add(status)
    assert seen == {LightStatus.REACHES, LightStatus.BLOCKED, LightStatus.FACES_AWAY}


def test_a_dim_term_is_normalized_with_its_factor_shown():
    scene = read_scene(SHADOW).scene
    terms = terms_of(scene)
    plain = view(terms, "specular term")
    factor = normalizing_factor(terms, "specular term")
    bright = view(terms, "specular term", factor=factor)
    assert factor > 1 and bright.max() == 255 and plain.max() < 255
    assert (bright.astype(int) >= plain).all()
    assert legend("specular term", factor=1.0) == []
    assert f"× {factor:.3g}" in legend("specular term", factor=factor)[0][1]


def test_every_other_view_has_a_legend():
    for name in view_names(2):
        if name.endswith(" term") or name.startswith("light ") or name == "full image":
            continue
        entries = legend(name, max_trace_level=5)
        assert len(entries) >= 3 and all(isinstance(text, str) and text for _, text in entries), name
    assert [text for _, text in legend("depth reached", max_trace_level=20)] == \
        ["depth 1", "depth 10", "depth 20 = max_trace_level"]

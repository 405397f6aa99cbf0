"""`rayscope bench --scale`'s scenes: what the issue measures (clustered spheres over a ground
sphere, two lights, a fifth mirrors), in the scene language."""
from rayscope.core.lab.bench_scale import GROUND_R, scene_text
from rayscope.core.scene.reader import read_scene


def test_the_scale_scene_has_its_spheres_lights_mirrors_and_ground():
    scene = read_scene(scene_text(400, seed=3)).scene
    assert len(scene.spheres) == 401 and len(scene.lights) == 2
    assert scene.spheres[0].radius == GROUND_R
    mirrors = sum(sp.finish.kr > 0 for sp in scene.spheres)
    assert 40 < mirrors < 120
    assert all(sp.center[1] - sp.radius >= -1e-9 for sp in scene.spheres[1:])    # above the ground's top

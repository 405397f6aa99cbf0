"""The POV-Ray export: z mirrored, the camera window, the finish mapping, the differences noted."""
import os
import re
import shutil

import numpy as np
import pytest

from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere
from rayscope.core.scene.povray import export, run_povray, to_pov
from rayscope.core.scene.reader import read_scene


def scene():
    return Scene(camera=Camera((1.0, 2.0, 50.0), 40.0, 16), Ia=(0.2, 0.1, 0.3),
                 lights=(Light((-100.0, 125.0, 150.0), (1.0, 0.5, 0.25)),),
                 spheres=(Sphere((10.0, -3.0, -20.0), 5.0, (1.0, 1.0, 1.0),
                                 Finish(ka=0.2, kd=0.4, ks=0.8, n=90.0, kt=0.9, eta=1.33)),
                          Sphere((0.0, 0.0, 5.0), 2.5, (0.5, 0.25, 1.0), Finish(ks=0.5, kr=0.7))),
                 background=(0.0, 0.5, 1.0), max_trace_level=7, adc_bailout=0.01)


def test_camera_maps_the_canvas_with_z_mirrored():
    text = to_pov(scene())
    assert "location <1, 2, -50>" in text
    assert "direction <-1, -2, 50>" in text
    assert "up <0, 40, 0>" in text and "right <40, 0, 0>" in text
    assert "light_source { <-100, 125, -150> color rgb <1, 0.5, 0.25> }" in text


def test_globals_and_finish_mapping():
    text = to_pov(scene())
    assert text.splitlines()[0].startswith("//") and "#version 3.7;" in text
    for line in ("assumed_gamma 1.0", "ambient_light rgb <0.2, 0.1, 0.3>", "max_trace_level 7",
                 "adc_bailout 0.01", "background { color rgb <0, 0.5, 1> }"):
        assert line in text
    spheres = re.findall(r"sphere \{.*?\n\}", text, re.S)
    assert len(spheres) == 2
    glass, mirror = spheres
    assert glass.startswith("sphere { <10, -3, 20>, 5")
    assert "rgbt <1, 1, 1, 0.9>" in glass and "ior 1.33" in glass
    assert "ambient 0.2 diffuse 0.4 phong 0.8 phong_size 90" in glass and "metallic" not in glass
    assert "reflection 0.7" in mirror and "metallic" in mirror and "interior" not in mirror
    assert "sphere { <0, 0, -5>, 2.5" in mirror


def test_differences_are_written_as_a_comment():
    comment = "\n".join(line for line in to_pov(scene()).splitlines() if line.startswith("//"))
    for word in ("transmitted share", "transparent spheres", "total internal reflection", "metallic"):
        assert word in comment


def test_export_writes_the_file(tmp_path):
    path = tmp_path / "lecture.pov"
    export(read_scene(LECTURE_TEXT).scene, path)
    text = path.read_text()
    assert "+Ilecture.pov" in text and "sphere { <10, 0, 20>, 35" in text


def test_povray_renders_the_ambient_and_diffuse_as_we_do(tmp_path):
    """Where the models agree (opaque, no highlight), POV-Ray's image is ours. CI installs POV-Ray
    and sets RAYSCOPE_NEEDS_POVRAY (.ci/run): there a missing povray fails instead of skipping."""
    from PIL import Image
    if shutil.which("povray") is None:
        if os.environ.get("RAYSCOPE_NEEDS_POVRAY"):
            pytest.fail("povray is not installed, and this run needs it (RAYSCOPE_NEEDS_POVRAY)")
        pytest.skip("povray is not installed")

    from rayscope.core.render.renderer import render
    sc = Scene(camera=Camera((0.0, 0.0, 80.0), 60.0, 32), Ia=(0.3, 0.3, 0.3),
               lights=(Light((-100.0, 125.0, 150.0), (1.0, 1.0, 1.0)),),
               spheres=(Sphere((5.0, 0.0, -20.0), 25.0, (0.2, 0.8, 0.4), Finish(ka=0.3, kd=0.6)),))
    export(sc, tmp_path / "s.pov")
    assert run_povray(str(tmp_path / "s.pov"), str(tmp_path / "s.png"), 32) is not None
    theirs = np.asarray(Image.open(tmp_path / "s.png").convert("RGB")).astype(int)
    ours = render(sc).image.astype(int)
    assert np.mean(np.abs(theirs - ours) <= 2) > 0.97

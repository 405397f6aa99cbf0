"""The lecture's scene, built in so that `rayscope` and `rayscope render --default` need no file.

scenes/lecture.pov holds the same text (a test keeps the two equal).
"""
LECTURE_NAME = "lecture.pov"

LECTURE_TEXT = """\
// The lecture's scene (Photorealism, slide 24): one green, glossy, transparent sphere
// lit by one white light, seen from the eye at (0, 0, 80) through a 60 x 60 window.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.2, 0.1, 0.1> }
light_source { <-100, 125, 150>, rgb <1.0, 1.0, 1.0> }
sphere { <10, 0, -20>, 35
  color { rgb <0.0, 1.0, 0.0> }
  finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90 transparent 0.9 index 1.33 }
}
"""

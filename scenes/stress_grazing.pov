// Stress: grazing lights. One light hovers 1e-6 above the top of a sphere (every other point
// of that sphere sees it at N·L near 0 or behind the horizon), one sits far out on the
// sphere's terminator as seen from the eye, one skims the ground sphere of radius 1e4.
// Shows the terminator's spurious shadow hits and the light-almost-on-the-surface case.
camera { location <0, 5, 80>  screen_size 40  density 40 }
light_ambient { rgb <0.15, 0.15, 0.15> }
light_source { <0, 10.000001, 0>, rgb <0.8, 0.8, 0.8> }
light_source { <10000, 0, 0>, rgb <0.6, 0.6, 0.6> }
light_source { <-200, -9.9, 0>, rgb <0.5, 0.5, 0.7> }
sphere { <0, 0, 0>, 10
  color { rgb <1, 0.9, 0.7> }
  finish { ambient 0.2 diffuse 0.7 specular 0.8 phong_size 10.5 }
}
sphere { <0, -10010, 0>, 10000
  color { rgb <0.5, 0.8, 0.5> }
  finish { ambient 0.2 diffuse 0.8 }
}

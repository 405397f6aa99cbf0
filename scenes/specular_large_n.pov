// Specular with a large exponent: the same sphere as specular_small_n.pov with n = 300.
// A small, sharp highlight: (R·V)^n is near 1 only where R almost equals V.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.1, 0.1, 0.1> }
light_source { <-100, 100, 150>, rgb <1, 1, 1> }
sphere { <0, 0, 0>, 22  color { rgb <0.3, 0.5, 1> }
  finish { ambient 0.2 diffuse 0.5 specular 0.6 phong_size 300 } }

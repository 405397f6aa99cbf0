// Specular with a small exponent (slides 11-14): ks·Ip·O·(R·V)^n with n = 5. A broad,
// soft highlight: R·V falls off slowly, so much of the sphere catches some of it.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.1, 0.1, 0.1> }
light_source { <-100, 100, 150>, rgb <1, 1, 1> }
sphere { <0, 0, 0>, 22  color { rgb <0.3, 0.5, 1> }
  finish { ambient 0.2 diffuse 0.5 specular 0.6 phong_size 5 } }

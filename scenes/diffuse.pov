// Diffuse (slides 9-10): kd·Ip·O·(N·L). Brightest where N points at the light, fading as
// cos θ to the terminator, black beyond it (N·L <= 0). The same from any viewpoint.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.1, 0.1, 0.1> }
light_source { <100, 100, 100>, rgb <1, 1, 1> }
sphere { <0, 0, 0>, 22  color { rgb <1, 0.8, 0.3> }  finish { ambient 0.2 diffuse 0.9 } }

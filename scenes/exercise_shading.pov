// The exercises' shading scene (`rayscope exercise`): canvas_point, normal, ambient, diffuse,
// specular, reflect and the local sum are checked on its pixels. Radii other than 1 (a normal
// not divided by r shows), a colored ambient light and colored lights (a channel mixed up shows),
// a small phong_size (a missing max(R·V, 0) lights the back of the highlight), and two lights
// whose shadows fall on the ground sphere and on each other (the local sum's S_i).
camera { location <0, 0, 80> screen_size 60 density 32 }
light_ambient { rgb <0.3, 0.2, 0.1> }
light_source { <-60, 80, 60>, rgb <1.0, 0.9, 0.8> }
light_source { <70, 10, 10>, rgb <0.3, 0.5, 0.9> }
sphere { <-6, 3, 0>, 13
  color { rgb <0.9, 0.3, 0.2> }
  finish { ambient 0.2 diffuse 0.6 specular 0.5 phong_size 4 }
}
sphere { <13, -3, 8>, 5
  color { rgb <0.2, 0.8, 0.4> }
  finish { ambient 0.3 diffuse 0.7 specular 0.6 phong_size 2 }
}
sphere { <0, -60, -10>, 48
  color { rgb <0.7, 0.7, 0.9> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 3 }
}

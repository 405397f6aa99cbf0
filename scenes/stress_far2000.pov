// Stress: the same small sphere at 2000 radii, half way to where float32 loses the radius:
// the textbook float32 quadratic bands it into rings (the error of t grows as u·(D/r)², about
// 0.1 r here), bends its silhouette and breaks the small sphere up; robust float32 stays clean.
camera { location <0, 0, 1900>  screen_size 2.3  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <3000, 3000, 4000>, rgb <1, 1, 1> }
background { rgb <0.05, 0.05, 0.1> }
sphere { <0, 0, -100>, 1
  color { rgb <1, 0.6, 0.2> }
  finish { ambient 0.3 diffuse 0.7 specular 0.5 phong_size 50 }
}
sphere { <0.6, 0.6, -98.5>, 0.25
  color { rgb <0.3, 0.6, 1> }
  finish { ambient 0.3 diffuse 0.7 }
}

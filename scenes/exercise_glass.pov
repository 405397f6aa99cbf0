// The exercises' glass scene (`rayscope exercise`): hit_sphere and refract are checked on its
// pixels. A glass sphere (eta 1.5: its rays enter, cross it and leave), a bubble of eta 0.7
// (past the critical angle at its rim the entering ray is totally reflected), an opaque ball,
// and a sphere behind the eye, whose roots along every view ray are both negative (no hit).
camera { location <0, 0, 80> screen_size 60 density 32 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-60, 80, 60>, rgb <1.0, 1.0, 1.0> }
background { rgb <0.2, 0.3, 0.5> }
sphere { <-11, 2, 0>, 13
  color { rgb <0.9, 0.9, 1.0> }
  finish { ambient 0.05 diffuse 0.1 specular 0.6 phong_size 60 transparent 0.8 index 1.5 }
}
sphere { <14, 8, -6>, 10
  color { rgb <0.8, 1.0, 0.9> }
  finish { ambient 0.05 diffuse 0.1 specular 0.5 phong_size 40 transparent 0.9 index 0.7 }
}
sphere { <10, -15, 10>, 6
  color { rgb <1.0, 0.6, 0.1> }
  finish { ambient 0.2 diffuse 0.7 }
}
sphere { <0, 0, 110>, 20
  color { rgb <0.5, 0.5, 0.5> }
}

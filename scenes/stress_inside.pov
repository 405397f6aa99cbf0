// Stress: the eye inside a sphere. The camera sits in a hollow sphere of radius 100 whose
// inside faces the eye (the shading normal flipped: docs/scene-language.md, section 5), with a
// light inside it and two small spheres, one transparent. Shows the inside test, shadows on the
// inner wall, refraction from inside.
camera { location <0, 0, 40>  screen_size 60  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <20, 30, 30>, rgb <0.9, 0.9, 0.9> }
sphere { <0, 0, 0>, 100
  color { rgb <0.7, 0.7, 0.9> }
  finish { ambient 0.3 diffuse 0.6 specular 0.3 phong_size 30 }
}
sphere { <-10, -5, -20>, 12
  color { rgb <1, 0.5, 0.3> }
  finish { ambient 0.2 diffuse 0.7 specular 0.5 phong_size 40 }
}
sphere { <15, 5, 0>, 8
  color { rgb <0.6, 1, 0.8> }
  finish { ambient 0.1 diffuse 0.2 transparent 0.7 index 1.33 }
}

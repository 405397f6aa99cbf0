// Shadows (slides 27-28): a light counts only if no sphere blocks the way from Q to it.
// The small sphere casts its shadow on the large one; each sphere's far side is in its
// own shadow (N·L < 0).
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.15, 0.15, 0.15> }
light_source { <60, 80, 90>, rgb <1, 1, 1> }
sphere { <0, -5, -20>, 22  color { rgb <0.9, 0.9, 0.9> }  finish { ambient 0.3 diffuse 0.7 } }
sphere { <10, 8, 12>, 6    color { rgb <1, 0.3, 0.2> }  finish { ambient 0.3 diffuse 0.7 specular 0.5 phong_size 50 } }

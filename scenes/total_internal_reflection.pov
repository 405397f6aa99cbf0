// Total internal reflection: inside a dense sphere (eta = 2.4, like diamond) a ray that
// meets the surface at more than the critical angle (about 25°) cannot leave: k < 0 and
// it continues in the mirror direction. The rim of the sphere reflects its inside.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-80, 100, 120>, rgb <1, 1, 1> }
background { rgb <0.1, 0.1, 0.35> }
sphere { <0, 0, 0>, 24  color { rgb <0.9, 1, 0.9> }
  finish { ambient 0.05 diffuse 0.1 specular 0.8 phong_size 100 transparent 0.9 index 2.4 } }
sphere { <0, -20, -60>, 18  color { rgb <1, 0.6, 0.1> }  finish { ambient 0.3 diffuse 0.7 } }

// Transparency (slide 2, "Transparent"): kt·T, where T is the color seen along the
// refracted ray (Snell, eta = 1.5). The glass sphere in front shows the spheres behind
// it upside down and shrunk, as a lens does.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-80, 100, 120>, rgb <1, 1, 1> }
background { rgb <0.15, 0.2, 0.3> }
sphere { <0, 0, 20>, 14  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.8 phong_size 200 transparent 0.9 index 1.5 } }
sphere { <-14, 10, -40>, 10  color { rgb <1, 0.2, 0.2> }  finish { ambient 0.3 diffuse 0.7 } }
sphere { <14, -10, -40>, 10  color { rgb <0.2, 1, 0.3> }  finish { ambient 0.3 diffuse 0.7 } }

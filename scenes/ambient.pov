// Ambient only (slide 8): ka·Ia·O and nothing else. No light source, so every sphere is a
// flat disc of its own color times the ambient light: no shading, no depth.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <1, 1, 1> }
sphere { <-15, 0, -10>, 12  color { rgb <1, 0.2, 0.2> }  finish { ambient 0.8 diffuse 0 } }
sphere { <15, 0, -10>, 12   color { rgb <0.2, 0.4, 1> }  finish { ambient 0.4 diffuse 0 } }

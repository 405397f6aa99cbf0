// Mirror reflection (Whitted's term, kr·M): the color seen along d - 2(d·N)N. The mirror
// sphere in the middle shows the colored spheres around it; they are no mirrors (kr 0),
// so its mirror rays stop at them (between mirrors, max_trace_level bounces at most).
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-60, 100, 120>, rgb <1, 1, 1> }
background { rgb <0.3, 0.4, 0.6> }
global_settings { max_trace_level 5 }
sphere { <0, 0, 0>, 14  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.1 specular 0.6 phong_size 120 reflection 0.85 } }
sphere { <-17, 9, 18>, 6  color { rgb <1, 0.2, 0.2> }  finish { ambient 0.3 diffuse 0.7 } }
sphere { <17, 9, 18>, 6   color { rgb <0.2, 1, 0.2> }  finish { ambient 0.3 diffuse 0.7 } }
sphere { <0, -17, 18>, 6   color { rgb <0.2, 0.4, 1> }  finish { ambient 0.3 diffuse 0.7 } }

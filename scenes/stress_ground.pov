// Stress: a ground sphere of radius 1e4 (centre 1e4 below the origin) with five small spheres
// resting on it, touching it. Shows shadow acne (self-intersection of shadow rays on a huge
// sphere), contact shadows and light leaking through touching spheres; one light grazes the
// ground from the side (N·L of a few thousandths), one is high. Robust float64 is clean.
camera { location <0, 4, 30>  screen_size 16  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-20, 30, 20>, rgb <0.7, 0.7, 0.7> }
light_source { <100, 0.5, -10>, rgb <0.5, 0.4, 0.3> }
background { rgb <0.1, 0.1, 0.3> }
sphere { <0, -10000, 0>, 10000
  color { rgb <0.8, 0.8, 0.6> }
  finish { ambient 0.3 diffuse 0.7 specular 0.2 phong_size 20 }
}
sphere { <-3, 0.9983001698383305, -5>, 1
  color { rgb <1, 0.2, 0.2> }
  finish { ambient 0.2 diffuse 0.6 specular 0.6 phong_size 60 }
}
sphere { <0.5, 0.49978751062189986, -2>, 0.5
  color { rgb <0.2, 1, 0.2> }
  finish { ambient 0.2 diffuse 0.5 transparent 0.6 index 1.5 }
}
sphere { <3, 1.9963507291886344, -8>, 2
  color { rgb <0.9, 0.9, 1> }
  finish { ambient 0.1 diffuse 0.3 reflection 0.6 }
}
sphere { <-0.8, 0.24991800204952597, 1>, 0.25
  color { rgb <0.2, 0.4, 1> }
  finish { ambient 0.2 diffuse 0.8 specular 0.5 phong_size 200 }
}
sphere { <6, 0.09815001832976122, -1>, 0.1
  color { rgb <1, 1, 0> }
  finish { ambient 0.2 diffuse 0.8 }
}

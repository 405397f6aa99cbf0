// Stress: nested refraction. A glass sphere (index 1.5) holds a diamond sphere (2.42, total
// internal reflection at 24 degrees) that holds an opaque red core; the outer glass also
// mirrors a little. Refracted rays must not re-hit the surface they leave (speckles where they
// do), the diamond totally reflects inside, and each surface enters and leaves with its own
// index. Every method holds at this density (0 of 1600 pixels off float64 robust); at density
// 400 float32, either form, moves 7 of 160000 pixels.
camera { location <0, 0, 60>  screen_size 30  density 40 }
global_settings { max_trace_level 8 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-50, 60, 80>, rgb <1, 1, 1> }
background { rgb <0.2, 0.4, 0.7> }
sphere { <0, 0, 0>, 10
  color { rgb <0.9, 1, 0.9> }
  finish { ambient 0.05 diffuse 0.1 specular 0.8 phong_size 80 transparent 0.8 index 1.5 reflection 0.1 }
}
sphere { <1, 1, 2>, 5
  color { rgb <0.9, 0.9, 1> }
  finish { ambient 0.05 diffuse 0.1 specular 0.6 phong_size 300 transparent 0.8 index 2.42 }
}
sphere { <1.5, 0.5, 2.5>, 1.5
  color { rgb <1, 0.1, 0.1> }
  finish { ambient 0.3 diffuse 0.7 specular 0.3 }
}
sphere { <0, -1000, 0>, 985
  color { rgb <0.9, 0.9, 0.9> }
  finish { ambient 0.3 diffuse 0.6 }
}

// Several lights (slide 26): the diffuse and specular terms are summed over every light.
// A red, a green and a blue light from three sides: where two overlap their colors add.
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.05, 0.05, 0.05> }
light_source { <-120, 60, 100>, rgb <1, 0, 0> }
light_source { <120, 60, 100>, rgb <0, 1, 0> }
light_source { <0, -120, 100>, rgb <0, 0, 1> }
sphere { <0, 0, 0>, 22  color { rgb <1, 1, 1> }
  finish { ambient 0.2 diffuse 0.7 specular 0.5 phong_size 60 } }

// Stress: a small sphere far away. The eye is 4100 radii from a sphere of radius 1, where the
// textbook quadratic in float32 has lost the radius (b² - c cancels: about 4096 r, Ray Tracing
// Gems ch. 7): hits land radii away from the surface, the shading and the silhouette fall apart
// (about 14% of hit/miss answers wrong). A second, smaller sphere casts a shadow on it.
camera { location <0, 0, 4000>  screen_size 2.4  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <3000, 3000, 4000>, rgb <1, 1, 1> }
background { rgb <0.05, 0.05, 0.1> }
sphere { <0, 0, -100>, 1
  color { rgb <1, 0.6, 0.2> }
  finish { ambient 0.3 diffuse 0.7 specular 0.5 phong_size 50 }
}
sphere { <0.6, 0.6, -98.5>, 0.25
  color { rgb <0.3, 0.6, 1> }
  finish { ambient 0.3 diffuse 0.7 }
}

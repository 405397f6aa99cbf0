// Total internal reflection: a bubble of air in glass (eta = 0.67, air's index relative to
// glass). A ray entering a medium of lower index bends away from N; past the critical angle
// (sin = 0.67, about 42 degrees) k < 0, nothing is transmitted and the ray goes on in the
// mirror direction. The two balls are outside the view: the bright images of them at the
// bubble's rim, met at grazing angles, are total internal reflection; the small ones nearer
// the middle are refraction. Click the rim and the ray tree says "total internal reflection".
// (A ray entering a dense sphere from air can never be totally reflected inside it: it meets
// the far surface at its own refraction angle, below the critical angle, and leaves.)
camera { location <0, 0, 80>  screen_size 60  density 300 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-80, 100, 120>, rgb <1, 1, 1> }
background { rgb <0.1, 0.1, 0.35> }
sphere { <0, 0, 0>, 24  color { rgb <0.9, 1, 0.9> }
  finish { ambient 0.05 diffuse 0.1 specular 0.8 phong_size 100 transparent 0.9 index 0.67 } }
sphere { <-56, 0, 0>, 20  color { rgb <1, 0.6, 0.1> }  finish { ambient 0.3 diffuse 0.7 } }
sphere { <56, 0, 0>, 20  color { rgb <0.2, 0.8, 1> }  finish { ambient 0.3 diffuse 0.7 } }

// Rayscope's material presets: a sphere's color and finish, in the scene language's own words.
//
//   // what the preset shows, on one line (the comment line just above `preset`)
//   preset NAME {
//     color { rgb <O> }
//     finish { ambient ka  diffuse kd  specular ks  phong_size n  transparent kt  index eta  reflection kr }
//   }
//
// NAME is one word (letters, digits, _), used as `rayscope render SCENE --preset 'sphere[0]=NAME'`.
// `color` and `finish` read as they do in a sphere (docs/scene-language.md): a field left out takes
// its default. Copy this file, change it, and keep your own beside the shipped ones (docs/presets.md).
// Remember the lecture's model: the Phong highlight is ks·Ip·O, so it takes the sphere's color O,
// while the mirror term kr·M and the transmitted term kt·T do not.

// clear glass, eta 1.5: the ball turns what is behind it upside down; a small sharp white highlight
preset glass {
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 200 transparent 0.9 index 1.5 reflection 0.1 }
}

// water, eta 1.33: bends light less than glass, so the world behind is upside down but less shrunk
preset water {
  color { rgb <0.8, 0.9, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.6 phong_size 120 transparent 0.9 index 1.33 reflection 0.05 }
}

// diamond, eta 2.42: bends light the most, the world behind shrunk to a small upside-down image
preset diamond {
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0 specular 1 phong_size 400 transparent 0.8 index 2.42 reflection 0.2 }
}

// a perfect mirror: no light of its own (ka = kd = ks = 0), only kr·M: it vanishes against a plain background
preset mirror {
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0 specular 0 phong_size 40 transparent 0 index 1 reflection 1 }
}

// chrome: a slightly dark mirror (kr 0.7) with a sharp highlight and a little diffuse gray
preset chrome {
  color { rgb <0.8, 0.8, 0.85> }
  finish { ambient 0.05 diffuse 0.1 specular 0.9 phong_size 300 transparent 0 index 1 reflection 0.7 }
}

// matte chalk: Lambert's diffuse term alone (ks = 0), brightest facing the light, no highlight
preset chalk {
  color { rgb <0.95, 0.95, 0.9> }
  finish { ambient 0.2 diffuse 0.8 specular 0 phong_size 40 transparent 0 index 1 reflection 0 }
}

// glossy red plastic: strong diffuse plus a sharp Phong highlight (n 60), red like O in this model
preset plastic {
  color { rgb <0.8, 0.1, 0.1> }
  finish { ambient 0.1 diffuse 0.7 specular 0.6 phong_size 60 transparent 0 index 1 reflection 0 }
}

// gray rubber: a broad, dim highlight (small n 5) spread over half the ball
preset rubber {
  color { rgb <0.4, 0.4, 0.45> }
  finish { ambient 0.1 diffuse 0.6 specular 0.3 phong_size 5 transparent 0 index 1 reflection 0 }
}

// polished gold: a yellow highlight (ks·O) over a partial mirror whose reflections keep their own colors
preset gold {
  color { rgb <1, 0.78, 0.34> }
  finish { ambient 0.1 diffuse 0.6 specular 0.8 phong_size 120 transparent 0 index 1 reflection 0.3 }
}

// the lecture's green sphere (slide 24): glossy and transparent, eta 1.33
preset lecture_green {
  color { rgb <0, 1, 0> }
  finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90 transparent 0.9 index 1.33 reflection 0 }
}

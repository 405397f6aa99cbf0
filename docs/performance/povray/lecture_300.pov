// Written by `rayscope export-pov` (POV-Ray 3.7).
// Where POV-Ray's model differs from Rayscope's (SPEC section 3):
// - POV-Ray dims ambient and diffuse by the transmitted share (1 - kt); Rayscope does not.
// - POV-Ray lets light through transparent spheres to the surfaces behind them; Rayscope's
//   shadow rays are blocked by every sphere, transparent ones included.
// - On total internal reflection POV-Ray adds the reflected ray without the kt weight.
// - phong matches Rayscope's specular for white objects only; for colored ones `metallic`
//   colors the highlight as Rayscope does, but not exactly (up to 2 levels of 255 off).
// Render linear and without antialiasing to compare with `rayscope render`:
//   povray +Ilecture_300.pov +Olecture_300.png +W300 +H300 -A +WT2 File_Gamma=1.0 Display=off
#version 3.7;
global_settings {
  assumed_gamma 1.0
  ambient_light rgb <0.2, 0.1, 0.1>
  max_trace_level 5
  adc_bailout 0.00392156862745098
}
camera {
  perspective
  location <0, 0, -80>
  direction <0, 0, 80>
  up <0, 60, 0>
  right <60, 0, 0>
}
background { color rgb <0, 0, 0> }
light_source { <-100, 125, -150> color rgb <1, 1, 1> }
sphere { <10, 0, 20>, 35
  pigment { color rgbt <0, 1, 0, 0.9> }
  finish { ambient 0.2 diffuse 0.4 phong 0.8 phong_size 90 metallic }
  interior { ior 1.33 }
}

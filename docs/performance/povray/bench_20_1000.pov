// Written by `rayscope export-pov` (POV-Ray 3.7).
// Where POV-Ray's model differs from Rayscope's (SPEC section 3):
// - POV-Ray dims ambient and diffuse by the transmitted share (1 - kt); Rayscope does not.
// - POV-Ray lets light through transparent spheres to the surfaces behind them; Rayscope's
//   shadow rays are blocked by every sphere, transparent ones included.
// - On total internal reflection POV-Ray adds the reflected ray without the kt weight.
// - phong matches Rayscope's specular for white objects only; for colored ones `metallic`
//   colors the highlight as Rayscope does, but not exactly (up to 2 levels of 255 off).
// Render linear and without antialiasing to compare with `rayscope render`:
//   povray +Ibench_20_1000.pov +Obench_20_1000.png +W1000 +H1000 -A +WT2 File_Gamma=1.0 Display=off
#version 3.7;
global_settings {
  assumed_gamma 1.0
  ambient_light rgb <0.2, 0.2, 0.2>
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
sphere { <10.430232793495342, 14.924518356308077, 10.246106920269952>, 8.339
  pigment { color rgb <0.408, 0.709, 0.924> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-18.514827120968086, -4.954708525706426, 5.338909297246872>, 6.011
  pigment { color rgb <0.283, 0.455, 0.96> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-10.253376938246792, 22.883607314182314, 41.54371542423394>, 3.461
  pigment { color rgb <0.542, 0.702, 0.844> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <4.09975681892017, -26.034559404092253, 54.80112649793677>, 2.57
  pigment { color rgb <0.352, 0.755, 0.427> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-21.408974269639597, -26.692695267625247, 21.18189586052462>, 3.143
  pigment { color rgb <0.887, 0.376, 0.39> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-11.158219638121928, -20.33515096524593, 24.421954278110107>, 6.514
  pigment { color rgb <0.68, 0.558, 0.322> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-3.7575429620080705, -18.778391072724666, 8.914117896035656>, 5.89
  pigment { color rgb <0.891, 0.752, 0.997> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-21.484485843918804, 6.030399224926896, 31.428145612502064>, 4.413
  pigment { color rgb <0.549, 0.994, 0.872> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-27.88801111756924, 8.482108687668763, 42.65703009832846>, 8.189
  pigment { color rgb <0.784, 0.962, 0.624> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <9.371311017791491, -21.417432393637128, 34.96269862614472>, 2.381
  pigment { color rgb <0.467, 0.258, 0.798> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-26.479909219693926, -15.700385416036163, 32.13478853149077>, 2.31
  pigment { color rgb <0.21, 0.219, 0.733> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-10.522771768321363, -20.942032460401357, 44.87275771046249>, 2.946
  pigment { color rgb <0.51, 0.374, 0.358> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <3.0812364058673367, 21.62598985292435, 24.361689801880395>, 4.11
  pigment { color rgb <0.559, 0.203, 0.351> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <19.436805049477925, 22.894416201130582, 43.69347001324276>, 4.835
  pigment { color rgb <0.492, 0.439, 0.741> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <21.196972710622845, -7.098827889659283, 6.653736341453474>, 3.934
  pigment { color rgb <0.517, 0.87, 0.57> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-16.166933372678006, 23.40251076639634, 21.450265942292383>, 6.044
  pigment { color rgb <0.623, 0.938, 0.638> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <26.966543429601025, -25.690727264928984, 18.765893307453346>, 2.699
  pigment { color rgb <0.695, 0.525, 0.681> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <16.83790448024621, 23.881325317154563, 54.956261128131004>, 3.781
  pigment { color rgb <0.897, 0.455, 0.82> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-9.147466798948152, -16.43233469940187, 57.118875539670974>, 8.932
  pigment { color rgb <0.308, 0.273, 0.856> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <10.155753287312962, -8.405000226947223, 51.93390446871143>, 2.047
  pigment { color rgb <0.384, 0.621, 0.398> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}

// Written by `rayscope export-pov` (POV-Ray 3.7).
// Where POV-Ray's model differs from Rayscope's (SPEC section 3):
// - POV-Ray dims ambient and diffuse by the transmitted share (1 - kt); Rayscope does not.
// - POV-Ray lets light through transparent spheres to the surfaces behind them; Rayscope's
//   shadow rays are blocked by every sphere, transparent ones included.
// - On total internal reflection POV-Ray adds the reflected ray without the kt weight.
// - phong matches Rayscope's specular for white objects only; for colored ones `metallic`
//   colors the highlight as Rayscope does, but not exactly (up to 2 levels of 255 off).
// Render linear and without antialiasing to compare with `rayscope render`:
//   povray +Ibench_100_2000.pov +Obench_100_2000.png +W2000 +H2000 -A +WT2 File_Gamma=1.0 Display=off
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
sphere { <-2.5240877472148036, 15.163893116905243, 21.196772518628464>, 1.35
  pigment { color rgb <0.786, 0.547, 0.84> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-2.46703065372024, -25.318299078243264, 8.687067995872226>, 1.145
  pigment { color rgb <0.958, 0.468, 0.448> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-18.00619727457649, -17.438684806228814, 40.914755051185054>, 1.533
  pigment { color rgb <0.701, 0.971, 0.369> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <22.46451440729397, 17.809018828016107, 51.17680045137864>, 2.633
  pigment { color rgb <0.719, 0.299, 0.205> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <3.704831608401612, -17.212123264723893, 13.735390704591467>, 3.316
  pigment { color rgb <0.931, 0.39, 0.559> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-20.90954832034666, 3.021290677668528, 6.731180303654291>, 3.719
  pigment { color rgb <0.687, 0.774, 0.82> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <5.060975871742194, 1.5780370696003025, 41.12024463835042>, 1.802
  pigment { color rgb <0.883, 0.49, 0.587> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <21.865589445787492, 8.48437702901414, 46.11068961628662>, 3.442
  pigment { color rgb <0.878, 0.927, 0.772> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-0.36501215030201095, 4.630332635609662, 51.9046238943781>, 2.502
  pigment { color rgb <0.741, 0.889, 0.332> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-21.22382157894217, -25.159661801187838, 27.255005622268698>, 3.105
  pigment { color rgb <0.375, 0.448, 0.697> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <3.81995198134004, -9.310519147525575, 59.31099975164245>, 3.238
  pigment { color rgb <0.291, 0.354, 0.62> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-6.168678100467222, 24.43934027720772, 37.96647882237402>, 1.549
  pigment { color rgb <0.771, 0.695, 0.728> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <11.246722883977704, -18.97688500013142, 16.068537637120578>, 2.601
  pigment { color rgb <0.898, 0.238, 0.358> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-20.161163122530002, 7.920352794606323, 53.23445306094032>, 1.19
  pigment { color rgb <0.253, 0.957, 0.522> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-8.754746981367184, -2.5637951096696483, 49.31885910514458>, 2.379
  pigment { color rgb <0.664, 0.401, 0.316> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <24.099647045068096, 5.481106453115352, 6.057858210797882>, 2.186
  pigment { color rgb <0.521, 0.408, 0.769> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-6.129639227347461, -12.801200865516051, 45.07993866648711>, 4.019
  pigment { color rgb <0.444, 0.949, 0.994> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-27.454535807621713, -23.52014645709459, 43.61110366564189>, 1.621
  pigment { color rgb <0.714, 0.701, 0.883> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <9.733823373111619, -3.117512092834957, 19.94855078033494>, 1.998
  pigment { color rgb <0.347, 0.981, 0.218> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <16.841945700469445, -19.955586009467112, 10.99973337102962>, 1.998
  pigment { color rgb <0.203, 0.788, 0.763> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <19.176993729800415, 2.7775535267215012, 45.10632850956565>, 1.398
  pigment { color rgb <0.7, 0.706, 0.309> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-21.78147413967367, -11.155404634467438, 12.5244338354428>, 2.724
  pigment { color rgb <0.663, 0.378, 0.515> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <20.201653109271987, -23.103206486332247, 57.43357595109084>, 3.112
  pigment { color rgb <0.553, 0.216, 0.323> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <7.017672998328692, -22.65370834557997, 28.833684392088436>, 1.172
  pigment { color rgb <0.973, 0.312, 0.807> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <25.19151005189935, 13.255289850225566, 39.131764625404315>, 1.427
  pigment { color rgb <0.911, 0.283, 0.867> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <23.26043803737643, 15.90537841940072, 9.695740819802573>, 1.258
  pigment { color rgb <0.425, 0.791, 0.824> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-27.205040539872268, 0.37013702338664345, 29.859561064161337>, 1.004
  pigment { color rgb <0.3, 0.705, 0.242> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-16.601871344631867, -25.339149732172377, 10.333404191458555>, 2.493
  pigment { color rgb <0.882, 0.671, 0.223> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <14.954471573084255, 10.557044105922081, 57.822958519295824>, 3.909
  pigment { color rgb <0.663, 0.386, 0.989> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <21.27812106888902, -21.274252927837956, 43.496900940643>, 1.592
  pigment { color rgb <0.445, 0.905, 0.757> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-23.056981677037445, -8.777695645225876, 17.86302305307357>, 1.495
  pigment { color rgb <0.695, 0.948, 0.77> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-16.592126953532286, -13.008145209116236, 23.340733266681383>, 1.881
  pigment { color rgb <0.555, 0.805, 0.213> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <13.588813018624847, 19.285009836956185, 57.68062121541458>, 1.402
  pigment { color rgb <0.634, 0.98, 0.206> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-6.635588223588844, -17.113793966102794, 50.079444041296966>, 2.226
  pigment { color rgb <0.413, 0.374, 0.435> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-13.450247208029108, -26.45868646557209, 45.36310353691687>, 3.865
  pigment { color rgb <0.885, 0.341, 0.73> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-18.50748684927584, 6.5205662433310465, 39.63576628444456>, 1.998
  pigment { color rgb <0.819, 0.615, 0.523> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-8.090637428126492, 24.07091919137403, 45.79715786378889>, 3.369
  pigment { color rgb <0.665, 0.66, 0.777> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-9.825536066211505, 23.449514560880125, 19.41353849992744>, 2.139
  pigment { color rgb <0.472, 0.819, 0.694> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-22.533575849875987, -16.160859213092436, 55.76373779393098>, 2.457
  pigment { color rgb <0.265, 0.692, 0.864> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <25.074626360799904, -9.241066226569437, 21.97522064671449>, 1.581
  pigment { color rgb <0.676, 0.581, 0.752> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <0.5106222042480049, 20.239513890854568, 18.96674671244203>, 3.073
  pigment { color rgb <0.5, 0.983, 0.523> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <24.78842661204955, 1.979346754084336, 18.7295330394739>, 3.911
  pigment { color rgb <0.757, 0.279, 0.837> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-1.1681406658279094, -12.441241552003655, 17.666403953706393>, 3.917
  pigment { color rgb <0.642, 0.898, 0.234> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-17.788232946151588, -22.91723606880008, 33.0156709719849>, 3.742
  pigment { color rgb <0.723, 0.705, 0.624> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <27.336685588493246, 0.35357703433236054, 38.24859169688025>, 3.119
  pigment { color rgb <0.975, 0.342, 0.65> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <13.877428604402404, 10.16352871433979, 35.256927048776085>, 3.369
  pigment { color rgb <0.973, 0.201, 0.539> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-11.902540941183037, -16.92275097582432, 35.365592562361655>, 3.142
  pigment { color rgb <0.709, 0.623, 0.9> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <7.957015931932858, -6.191850241210183, 58.62494271765362>, 1.536
  pigment { color rgb <0.521, 0.289, 0.711> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <25.613908690241878, -19.991683802476278, 14.046852479179577>, 3.188
  pigment { color rgb <0.811, 0.392, 0.579> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <1.3674561371686913, -6.241597134379283, 38.598158123776756>, 1.863
  pigment { color rgb <0.769, 0.742, 0.293> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-26.196568157040325, 13.831660056588163, 58.877059608864315>, 3.329
  pigment { color rgb <0.542, 0.506, 0.216> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-13.03853218742616, 1.0699935071230797, 51.04716182348639>, 2.992
  pigment { color rgb <0.693, 0.948, 0.802> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-6.326645135708134, -11.712559052787135, 30.137672708429754>, 3.978
  pigment { color rgb <0.709, 0.807, 0.768> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-3.4573475142567602, 26.962710197050733, 32.80828320025962>, 2.184
  pigment { color rgb <0.809, 0.487, 0.209> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <11.545168736490353, 1.5492251317136123, 15.126138269785194>, 1.05
  pigment { color rgb <0.891, 0.802, 0.835> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <17.927317813297904, 22.170976316422802, 40.85174525179298>, 3.755
  pigment { color rgb <0.997, 0.914, 0.85> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <4.158553246657988, 1.0131922574950032, 8.785422556968278>, 3.231
  pigment { color rgb <0.429, 0.716, 0.947> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-10.60800816600419, -3.25337178430442, 32.0850869274975>, 1.385
  pigment { color rgb <0.387, 0.394, 0.317> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-8.250922047134491, -18.347915048604623, 25.182242815489857>, 1.338
  pigment { color rgb <0.696, 0.384, 0.999> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-11.216211742464118, 3.4387734799783196, 27.545292933122056>, 3.733
  pigment { color rgb <0.663, 0.471, 0.833> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-1.010135003102178, -12.136562609091259, 37.56495930463201>, 2.65
  pigment { color rgb <0.788, 0.768, 0.996> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-9.620883753352597, -12.49921992743125, 5.1568930549592125>, 4
  pigment { color rgb <0.541, 0.664, 0.895> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-1.8563045209014177, -16.781296479644926, 56.608153985935814>, 1.267
  pigment { color rgb <0.77, 0.641, 0.564> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-5.825594741274802, -9.240896793792235, 24.57225978884926>, 1.85
  pigment { color rgb <0.567, 0.663, 0.639> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <15.68980783789231, 22.886825623441936, 56.17408080874488>, 1.037
  pigment { color rgb <0.794, 0.657, 0.793> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <2.512019663493092, 3.029709174629911, 54.21611302461925>, 1.004
  pigment { color rgb <0.821, 0.278, 0.914> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <19.944907886685627, -11.660274802056485, 26.363340439734806>, 3.16
  pigment { color rgb <0.218, 0.801, 0.345> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <2.6872399667860485, 14.586959053022966, 19.11735362447741>, 2.586
  pigment { color rgb <0.6, 0.241, 0.988> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <9.38045578208314, -13.937368096485601, 47.19698048028146>, 2.391
  pigment { color rgb <0.231, 0.518, 0.653> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-6.235283806940192, -27.983089905941455, 15.472021789398738>, 1.474
  pigment { color rgb <0.329, 0.925, 0.656> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <7.277181539664845, -24.699180313858857, 41.66294047094868>, 1.118
  pigment { color rgb <0.998, 0.863, 0.768> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-8.729088138985936, -25.993772975459297, 22.733829262470884>, 1.058
  pigment { color rgb <0.676, 0.785, 0.896> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <13.40605670896771, 3.268939626240055, 56.55976109925027>, 3.242
  pigment { color rgb <0.892, 0.64, 0.572> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-26.091466945104273, 9.264082497630795, 20.63036759330798>, 1.258
  pigment { color rgb <0.624, 0.647, 0.817> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <13.041633874448344, 0.49866818445629235, 50.9084711635514>, 2.923
  pigment { color rgb <0.84, 0.238, 0.335> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <21.759215901586437, -11.175696152676096, 32.964792416633884>, 2.045
  pigment { color rgb <0.351, 0.874, 0.489> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <18.249033741670104, -19.16906157162163, 36.36842198344255>, 1.009
  pigment { color rgb <0.555, 0.54, 0.671> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-24.29973621622166, -7.227948146840507, 49.57414329069345>, 3.016
  pigment { color rgb <0.974, 0.632, 0.992> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <1.146433962050864, -9.53404170594867, 49.51172770841223>, 3.04
  pigment { color rgb <0.684, 0.912, 0.595> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-13.48788974793096, -8.251467814899666, 11.468272022183342>, 3.854
  pigment { color rgb <0.264, 0.229, 0.731> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <3.8995478991384225, -12.425109107729416, 23.56468582614255>, 3.733
  pigment { color rgb <0.556, 0.702, 0.358> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <11.678306340789689, -2.8748660272004862, 13.331606366120688>, 3.487
  pigment { color rgb <0.854, 0.859, 0.931> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <7.838409834815323, -22.715094501079573, 10.800491404828868>, 0.901
  pigment { color rgb <0.859, 0.685, 0.55> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <10.588236012685272, 25.86593145874518, 57.90076818496232>, 1.823
  pigment { color rgb <0.512, 0.845, 0.344> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <0.5257772543710715, 27.608292478287503, 46.356764698592315>, 2.036
  pigment { color rgb <0.458, 0.912, 0.59> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-24.49121598778821, -14.744510070846918, 9.608034050209127>, 1.448
  pigment { color rgb <0.92, 0.749, 0.613> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-12.171474056488478, 12.910622804597551, 53.0115823384939>, 3.887
  pigment { color rgb <0.505, 0.621, 0.702> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-18.64833524808773, -7.719466407192826, 15.781742033513659>, 2.182
  pigment { color rgb <0.392, 0.463, 0.681> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic reflection 0.6 }
}
sphere { <-2.8304275633782723, -5.326636495979717, 37.17978008736361>, 2.315
  pigment { color rgb <0.356, 0.252, 0.892> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-0.8177408886627617, 25.938917549192666, 52.86315566305342>, 3.223
  pigment { color rgb <0.241, 0.942, 0.634> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <12.14852154517493, 9.126937941412436, 19.215627627828226>, 2.511
  pigment { color rgb <0.611, 0.83, 0.731> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-20.838217671330533, -3.0969526379592445, 23.05850913048736>, 3.319
  pigment { color rgb <0.772, 0.555, 0.675> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-12.967237466924626, -10.995222341028182, 51.87401904790643>, 1.585
  pigment { color rgb <0.679, 0.667, 0.989> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-22.165949842870518, 5.411458856294743, 52.14761882039482>, 1.637
  pigment { color rgb <0.306, 0.572, 0.849> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-25.138239666762832, 26.009880990416242, 15.981111863153998>, 1.744
  pigment { color rgb <0.621, 0.26, 0.958> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <9.337077530802674, 3.1739418654733313, 37.4198445386281>, 3.113
  pigment { color rgb <0.811, 0.272, 0.418> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-27.745102539356107, 9.286888641596896, 24.70535212214819>, 1.426
  pigment { color rgb <0.216, 0.355, 0.462> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <-17.6199292680937, -16.475044516325024, 17.678054231928428>, 3.377
  pigment { color rgb <0.756, 0.444, 0.397> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <6.941688454269112, 16.10476783936177, 48.24808134821648>, 1.004
  pigment { color rgb <0.905, 0.877, 0.244> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}
sphere { <5.325178250460986, -15.319007136800005, 33.606509547263556>, 3.333
  pigment { color rgb <0.961, 0.683, 0.969> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 metallic }
}

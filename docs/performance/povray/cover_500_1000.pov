// Written by `rayscope export-pov` (POV-Ray 3.7).
// Where POV-Ray's model differs from Rayscope's (SPEC section 3):
// - POV-Ray dims ambient and diffuse by the transmitted share (1 - kt); Rayscope does not.
// - POV-Ray lets light through transparent spheres to the surfaces behind them; Rayscope's
//   shadow rays are blocked by every sphere, transparent ones included.
// - On total internal reflection POV-Ray adds the reflected ray without the kt weight.
// - phong matches Rayscope's specular for white objects only; for colored ones `metallic`
//   colors the highlight as Rayscope does, but not exactly (up to 2 levels of 255 off).
// Render linear and without antialiasing to compare with `rayscope render`:
//   povray +Icover_500_1000.pov +Ocover_500_1000.png +W1000 +H1000 -A +WT2 File_Gamma=1.0 Display=off
#version 3.7;
global_settings {
  assumed_gamma 1.0
  ambient_light rgb <0.3, 0.3, 0.3>
  max_trace_level 5
  adc_bailout 0.00392156862745098
}
camera {
  perspective
  location <0, 10, -40>
  direction <0, -10, 40>
  up <0, 24, 0>
  right <24, 0, 0>
}
background { color rgb <0.5, 0.7, 1> }
light_source { <-60, 120, -80> color rgb <1, 1, 1> }
sphere { <0, -1000, 40>, 1000
  pigment { color rgb <0.5, 0.5, 0.5> }
  finish { ambient 0.1 diffuse 0.8 }
}
sphere { <-8, 2.768667240854711, 20>, 3
  pigment { color rgb <0.6, 0.3, 0.1> }
  finish { ambient 0.1 diffuse 0.8 phong 0.2 phong_size 20 metallic }
}
sphere { <0, 2.8005783803677105, 20>, 3
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <8, 2.768667240854711, 20>, 3
  pigment { color rgb <0.8, 0.8, 0.8> }
  finish { ambient 0.02 diffuse 0.1 phong 0.9 phong_size 400 metallic reflection 0.85 }
}
sphere { <-23.583727377308563, -1.371245318422666, -15.53936105245398>, 0.45
  pigment { color rgb <0.317, 0.743, 0.42> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.07809173799148, -1.2747683837447994, -14.807191879736584>, 0.45
  pigment { color rgb <0.773, 0.115, 0.381> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.14253163542574, -1.232868284038318, -14.753836271603761>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-17.01272555677099, -1.182620065939318, -14.53999643186998>, 0.45
  pigment { color rgb <0.415, 0.883, 0.418> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-14.230044072702485, -1.1434223495051583, -14.619095836805636>, 0.45
  pigment { color rgb <0.106, 0.752, 0.857> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-10.881199648263124, -1.1368914183030938, -15.265652160486784>, 0.45
  pigment { color rgb <0.61, 0.506, 0.905> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-8.926596884790223, -1.0815341250179245, -14.61150887888795>, 0.45
  pigment { color rgb <0.843, 0.741, 0.548> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.169596003530558, -1.0673237126071626, -14.732502505004042>, 0.45
  pigment { color rgb <0.618, 0.152, 0.903> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.51979320764894, -1.0879832372128249, -15.340729329101457>, 0.45
  pigment { color rgb <0.762, 0.404, 0.148> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-0.9378418424167505, -1.0772135390749327, -15.25024562678247>, 0.45
  pigment { color rgb <0.495, 0.256, 0.854> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.7611056168506657, -1.08612265556485, -15.413796720193938>, 0.45
  pigment { color rgb <0.592, 0.329, 0.131> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <2.841055189334915, -1.0455699474388211, -14.609317737671223>, 0.45
  pigment { color rgb <0.162, 0.505, 0.305> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.677437226876518, -1.0716774798088409, -14.865067880501602>, 0.45
  pigment { color rgb <0.492, 0.592, 0.57> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <7.806016575394017, -1.0701170333744585, -14.574330243335147>, 0.45
  pigment { color rgb <0.53, 0.507, 0.388> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.881154277835606, -1.0990188072123601, -14.576851811626229>, 0.45
  pigment { color rgb <0.59, 0.813, 0.506> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.772846695801947, -1.1284232547126294, -14.461769749775806>, 0.45
  pigment { color rgb <0.536, 0.564, 0.769> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <16.316121359959762, -1.1865036863193836, -14.823227426049176>, 0.45
  pigment { color rgb <0.909, 0.71, 0.902> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.48569291380026, -1.2511603995327505, -15.310370223104513>, 0.45
  pigment { color rgb <0.576, 0.629, 0.671> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.78787155324388, -1.2643136209529757, -14.727467045897457>, 0.45
  pigment { color rgb <0.713, 0.407, 0.513> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <24.134351485801137, -1.372175862323843, -15.319114566399515>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-23.479226425723894, -1.258654904835339, -13.522462797885881>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-21.828441114423608, -1.1682507467003234, -12.52483547911079>, 0.45
  pigment { color rgb <0.744, 0.518, 0.546> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.079088753188003, -1.108523678983829, -12.459597840328252>, 0.45
  pigment { color rgb <0.867, 0.845, 0.496> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.67294418838115, -1.1172434653150276, -13.43644944942082>, 0.45
  pigment { color rgb <0.136, 0.848, 0.415> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.230305302822114, -1.0474774226597674, -12.835201782117467>, 0.45
  pigment { color rgb <0.916, 0.566, 0.922> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.646916495407423, -1.0286406358655995, -13.110968794803421>, 0.45
  pigment { color rgb <0.113, 0.697, 0.204> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-8.464142050640906, -0.996216979887663, -13.103693947324025>, 0.45
  pigment { color rgb <0.787, 0.229, 0.179> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-6.4149741389845385, -0.9947749418387275, -13.363010721741968>, 0.45
  pigment { color rgb <0.659, 0.293, 0.516> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.1194372010298155, -0.9467357167746968, -12.685936094737139>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-1.0566817740722838, -0.9789503589930746, -13.441821617618102>, 0.45
  pigment { color rgb <0.206, 0.64, 0.303> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.4104180728364213, -0.9719922390945612, -13.303404489172516>, 0.45
  pigment { color rgb <0.118, 0.747, 0.381> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.5113306115823817, -0.9452105609919954, -12.701050808458927>, 0.45
  pigment { color rgb <0.137, 0.533, 0.368> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.674055524600377, -0.9778543309730594, -13.013318569093594>, 0.45
  pigment { color rgb <0.722, 0.39, 0.113> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <8.281887588973744, -0.9978357520473082, -13.16285043026157>, 0.45
  pigment { color rgb <0.752, 0.123, 0.627> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.60983142332288, -1.0077654398979803, -12.935330978308578>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <13.007578367189813, -1.0247346705386917, -12.720249097988871>, 0.45
  pigment { color rgb <0.631, 0.753, 0.829> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.44571302258052, -1.0849187769382524, -13.200497688915329>, 0.45
  pigment { color rgb <0.208, 0.947, 0.751> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <19.127578531034906, -1.119320825765385, -12.64719377097997>, 0.45
  pigment { color rgb <0.279, 0.489, 0.67> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.00758097105636, -1.174681409425716, -12.979873387753695>, 0.45
  pigment { color rgb <0.864, 0.356, 0.13> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <23.33199411965141, -1.1964496624415233, -12.414581783019948>, 0.45
  pigment { color rgb <0.9, 0.357, 0.312> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.391152205295985, -1.133180709518797, -11.167702889869162>, 0.45
  pigment { color rgb <0.84, 0.867, 0.68> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.151368348486677, -1.0800333101428805, -11.10501213502888>, 0.45
  pigment { color rgb <0.499, 0.487, 0.542> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-18.644854754615665, -1.0043098165078845, -10.598249831270902>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-16.236840362129616, -0.963213749880083, -10.61686709079292>, 0.45
  pigment { color rgb <0.648, 0.684, 0.19> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-13.695413697011222, -0.9508183752303694, -11.121138861979942>, 0.45
  pigment { color rgb <0.925, 0.642, 0.726> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.588093048333016, -0.9434515645015153, -11.496908913564036>, 0.45
  pigment { color rgb <0.317, 0.817, 0.883> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-9.112662318553667, -0.8831026575315946, -10.819163021715244>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-6.284802950517309, -0.8805134873458655, -11.195267579763142>, 0.45
  pigment { color rgb <0.62, 0.241, 0.54> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.562266587004094, -0.8365681573139909, -10.515588603275207>, 0.45
  pigment { color rgb <0.426, 0.684, 0.352> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.1756423963995197, -0.8793581117757867, -11.543799993974845>, 0.45
  pigment { color rgb <0.698, 0.276, 0.42> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.3689399336171473, -0.8495335740119572, -10.974619410603871>, 0.45
  pigment { color rgb <0.545, 0.179, 0.772> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <3.5416353133032703, -0.8472796719750022, -10.808471541812636>, 0.45
  pigment { color rgb <0.74, 0.576, 0.146> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <6.146249030222872, -0.868664861306911, -10.98040081081355>, 0.45
  pigment { color rgb <0.536, 0.774, 0.457> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <9.120546909406675, -0.8700219293202736, -10.559915393089685>, 0.45
  pigment { color rgb <0.512, 0.665, 0.253> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.69811053054445, -0.9402422645703155, -11.40969931481743>, 0.45
  pigment { color rgb <0.415, 0.58, 0.124> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.87955979876643, -0.960480217770737, -11.26010371707409>, 0.45
  pigment { color rgb <0.531, 0.695, 0.279> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.401129302743378, -0.992086281947536, -11.131143017725648>, 0.45
  pigment { color rgb <0.608, 0.604, 0.432> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <17.990940775647285, -1.0154738965597971, -11.053355970908042>, 0.45
  pigment { color rgb <0.25, 0.395, 0.549> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <20.852950664268725, -1.079204136637486, -11.211332147290564>, 0.45
  pigment { color rgb <0.446, 0.44, 0.744> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.353288399682935, -1.104781090296342, -10.627740027148649>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-24.513845239288855, -1.066519458171797, -9.306950262343051>, 0.45
  pigment { color rgb <0.451, 0.651, 0.616> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-21.02996278639468, -0.9923146800225595, -9.412425935426317>, 0.45
  pigment { color rgb <0.454, 0.296, 0.883> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-18.62792575681466, -0.9128665319141192, -8.76579354959595>, 0.45
  pigment { color rgb <0.357, 0.122, 0.897> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.25445001019076, -0.8822380848433795, -8.986663292316958>, 0.45
  pigment { color rgb <0.648, 0.234, 0.121> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.585858421641877, -0.8439175545487387, -9.017852494838904>, 0.45
  pigment { color rgb <0.72, 0.949, 0.922> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.991435606639065, -0.8415424675051781, -9.384053229537244>, 0.45
  pigment { color rgb <0.185, 0.84, 0.411> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-8.490774122007997, -0.7952622678079706, -9.173177122804342>, 0.45
  pigment { color rgb <0.749, 0.103, 0.264> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.757622407219274, -0.7953811875790961, -9.443571708831414>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-4.255851264239317, -0.7671626073449715, -9.151062106945545>, 0.45
  pigment { color rgb <0.261, 0.787, 0.22> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.9316193153869288, -0.7774163024488416, -9.504540959501718>, 0.45
  pigment { color rgb <0.606, 0.454, 0.353> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.4142271686299137, -0.7716147882648556, -9.404824143639722>, 0.45
  pigment { color rgb <0.65, 0.558, 0.594> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.2414065268344414, -0.737828600027683, -8.629297678872252>, 0.45
  pigment { color rgb <0.222, 0.156, 0.789> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.648669792385898, -0.7928716302508292, -9.407613837055411>, 0.45
  pigment { color rgb <0.63, 0.56, 0.937> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.310450114269875, -0.7708292917153585, -8.70526998726417>, 0.45
  pigment { color rgb <0.357, 0.174, 0.717> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <11.420381370094276, -0.8346469435118706, -9.379901183226014>, 0.45
  pigment { color rgb <0.282, 0.417, 0.275> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <14.162446643540248, -0.8782921145333376, -9.552400921621986>, 0.45
  pigment { color rgb <0.621, 0.923, 0.301> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.023917371389032, -0.8845329176318728, -9.109266018301122>, 0.45
  pigment { color rgb <0.385, 0.375, 0.154> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <17.967910616737417, -0.9239281713478249, -9.237784144890105>, 0.45
  pigment { color rgb <0.272, 0.222, 0.506> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.4903565501553, -1.0013830764169143, -9.397676667181619>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <23.37929750167375, -1.0367281586462695, -9.254364886232558>, 0.45
  pigment { color rgb <0.876, 0.233, 0.755> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-24.62153958324329, -0.9387346255759894, -6.589379873590211>, 0.45
  pigment { color rgb <0.178, 0.489, 0.547> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-20.93927530179665, -0.8852640680984223, -7.238688525002289>, 0.45
  pigment { color rgb <0.408, 0.588, 0.496> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.020115765609027, -0.8144428963897781, -6.547397046569166>, 0.45
  pigment { color rgb <0.387, 0.278, 0.648> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.632227279437004, -0.7695966707725574, -6.499167500446058>, 0.45
  pigment { color rgb <0.807, 0.113, 0.428> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.310840290877017, -0.7532520701164458, -7.211871201029185>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-11.068091220680328, -0.7034255188758607, -6.733885854077893>, 0.45
  pigment { color rgb <0.588, 0.535, 0.3> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.268411323526133, -0.7254631503521978, -7.588854319682959>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-5.8851139568192625, -0.6776224677539631, -7.120629208602357>, 0.45
  pigment { color rgb <0.736, 0.48, 0.327> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-3.4301519770734887, -0.6714711269446525, -7.232699878679292>, 0.45
  pigment { color rgb <0.792, 0.436, 0.729> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-1.417869738337421, -0.6526311855942595, -6.93643136338016>, 0.45
  pigment { color rgb <0.394, 0.529, 0.316> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <0.4903577337363745, -0.6390411073651876, -6.665146420928484>, 0.45
  pigment { color rgb <0.355, 0.211, 0.535> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <4.105678672304267, -0.6412183638759643, -6.533552082359268>, 0.45
  pigment { color rgb <0.7, 0.618, 0.594> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <5.9297035598561205, -0.6789613446486555, -7.143428136720198>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <8.016420824949531, -0.6697298908104585, -6.636367146807933>, 0.45
  pigment { color rgb <0.615, 0.394, 0.146> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.554310619872236, -0.7171031114709194, -6.90834032631221>, 0.45
  pigment { color rgb <0.401, 0.382, 0.864> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.320199004492315, -0.7470248882827946, -7.077240030218349>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <15.863028595103145, -0.8060544450922862, -7.539730649291322>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <18.64726839680893, -0.843393553238343, -7.313398473672347>, 0.45
  pigment { color rgb <0.193, 0.746, 0.492> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <20.37554220357337, -0.850621569177747, -6.749966430064392>, 0.45
  pigment { color rgb <0.755, 0.437, 0.299> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <24.176654011845695, -0.957800207943933, -7.226845495345264>, 0.45
  pigment { color rgb <0.205, 0.83, 0.59> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-24.033281145515502, -0.8409422480633566, -4.763614796428352>, 0.45
  pigment { color rgb <0.183, 0.256, 0.27> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-20.85764595097441, -0.7651168735085321, -4.663289719531015>, 0.45
  pigment { color rgb <0.123, 0.175, 0.808> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.341142429504163, -0.7644141915749287, -5.32512287479478>, 0.45
  pigment { color rgb <0.405, 0.481, 0.585> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.777377493216303, -0.6829009119868488, -4.542761193806257>, 0.45
  pigment { color rgb <0.288, 0.858, 0.775> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-13.755437953500989, -0.632781545718899, -4.453943645763259>, 0.45
  pigment { color rgb <0.853, 0.9, 0.934> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-10.989089166185284, -0.6214533129738129, -4.966241126260972>, 0.45
  pigment { color rgb <0.909, 0.669, 0.177> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-9.228336369237143, -0.6219545030353402, -5.371384004934052>, 0.45
  pigment { color rgb <0.105, 0.444, 0.85> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-6.388167643405835, -0.6016058541169969, -5.4119322732484205>, 0.45
  pigment { color rgb <0.676, 0.158, 0.86> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.549683999677197, -0.5682738826072864, -4.896856298766618>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-2.118633520920012, -0.5450867954372143, -4.559963681136368>, 0.45
  pigment { color rgb <0.908, 0.332, 0.633> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <1.109438389057174, -0.561522245519086, -4.963327615590858>, 0.45
  pigment { color rgb <0.274, 0.523, 0.66> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <2.8720235237018397, -0.5541740897557474, -4.7213042237032115>, 0.45
  pigment { color rgb <0.647, 0.762, 0.609> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.975189639241904, -0.5882668671620195, -5.173966896790597>, 0.45
  pigment { color rgb <0.501, 0.635, 0.689> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.471182105869175, -0.6198610182043467, -5.472842251790468>, 0.45
  pigment { color rgb <0.233, 0.787, 0.829> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.416961194645651, -0.6253666127861379, -4.946608762530111>, 0.45
  pigment { color rgb <0.307, 0.35, 0.304> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.279364430002232, -0.6338201496675993, -4.621738555198309>, 0.45
  pigment { color rgb <0.84, 0.137, 0.392> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.947528814644778, -0.6910614807950424, -5.02803815764229>, 0.45
  pigment { color rgb <0.857, 0.138, 0.798> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <18.449876316857548, -0.7422283317440588, -5.207414485728821>, 0.45
  pigment { color rgb <0.38, 0.134, 0.585> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.38158642560025, -0.7879097266044255, -4.924702707934564>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <23.512343750644547, -0.8461974504034515, -5.155852799315965>, 0.45
  pigment { color rgb <0.728, 0.533, 0.355> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.437957542530285, -0.7432668208161886, -2.8584395691230955>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-21.7899491109, -0.6938292963783397, -2.574379753659773>, 0.45
  pigment { color rgb <0.837, 0.382, 0.659> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-18.629173875755956, -0.635952493882769, -2.716003241151042>, 0.45
  pigment { color rgb <0.525, 0.876, 0.256> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-16.8474965443413, -0.6274657333752884, -3.2539259916675105>, 0.45
  pigment { color rgb <0.624, 0.195, 0.935> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-13.794503482363005, -0.5822464391242193, -3.290507516171765>, 0.45
  pigment { color rgb <0.331, 0.161, 0.361> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-10.908299573092116, -0.5174694912603854, -2.613175289695945>, 0.45
  pigment { color rgb <0.534, 0.642, 0.679> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.521243814854374, -0.536140677934668, -3.376748670930568>, 0.45
  pigment { color rgb <0.489, 0.582, 0.437> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-5.997226464357112, -0.5132517830595589, -3.4796034188620037>, 0.45
  pigment { color rgb <0.35, 0.703, 0.313> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.050373332667854, -0.5005642804520676, -3.412843401135676>, 0.45
  pigment { color rgb <0.333, 0.267, 0.291> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-0.8778860800055159, -0.4757858156116299, -3.020658701506065>, 0.45
  pigment { color rgb <0.582, 0.434, 0.198> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <0.32832944943672915, -0.4780337683307607, -3.080549209017278>, 0.45
  pigment { color rgb <0.929, 0.762, 0.293> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <3.8857378446586255, -0.4879922964586285, -3.1375706065893922>, 0.45
  pigment { color rgb <0.175, 0.874, 0.354> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.690108944775781, -0.4947471178855949, -3.093788662141383>, 0.45
  pigment { color rgb <0.205, 0.753, 0.664> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.084897054986834, -0.5262868210024862, -3.441151041350651>, 0.45
  pigment { color rgb <0.616, 0.838, 0.722> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.553835652084285, -0.5393233969628, -2.954246657622884>, 0.45
  pigment { color rgb <0.178, 0.4, 0.426> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.331752056052675, -0.5382520054456563, -2.410861613343082>, 0.45
  pigment { color rgb <0.251, 0.658, 0.901> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.127590008007274, -0.5863621257891509, -2.573275321140338>, 0.45
  pigment { color rgb <0.22, 0.433, 0.481> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.80280361356016, -0.6474712789467958, -2.9089782575458996>, 0.45
  pigment { color rgb <0.24, 0.215, 0.331> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <21.368860120433467, -0.6951492516197959, -2.818098835785466>, 0.45
  pigment { color rgb <0.359, 0.477, 0.146> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.402289263034714, -0.7356439287251533, -2.6999068231976544>, 0.45
  pigment { color rgb <0.868, 0.424, 0.709> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.960348391233374, -0.6587901625084669, -0.5370265992678428>, 0.45
  pigment { color rgb <0.875, 0.163, 0.642> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.50862018880838, -0.5988605862686427, -0.4344444268645796>, 0.45
  pigment { color rgb <0.274, 0.476, 0.797> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-18.8598785581962, -0.5446726471814145, -0.41727485667962305>, 0.45
  pigment { color rgb <0.221, 0.932, 0.385> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.258371035715047, -0.5408538503436375, -1.440114008832425>, 0.45
  pigment { color rgb <0.438, 0.782, 0.497> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-13.784246692302585, -0.4898308718230737, -1.1049735736328696>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-11.542515298097555, -0.43876277868855595, -0.5500417409717511>, 0.45
  pigment { color rgb <0.411, 0.902, 0.667> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.185827061545169, -0.43972603614543004, -1.171371054406147>, 0.45
  pigment { color rgb <0.281, 0.382, 0.644> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-7.121299570467684, -0.41188648240040493, -0.9034583715622333>, 0.45
  pigment { color rgb <0.567, 0.443, 0.19> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-3.903764751045145, -0.3902082726330036, -0.807197937846079>, 0.45
  pigment { color rgb <0.263, 0.425, 0.393> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-0.8202643970339918, -0.40480466829080797, -1.339752491776121>, 0.45
  pigment { color rgb <0.188, 0.527, 0.186> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.3952047968379977, -0.3949535579960184, -1.0853627372820194>, 0.45
  pigment { color rgb <0.868, 0.464, 0.153> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.5530365918226323, -0.3796079084017947, -0.5789372164521778>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <6.111306278680359, -0.40089191309698435, -0.798009111184814>, 0.45
  pigment { color rgb <0.751, 0.365, 0.634> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.652371269749501, -0.4267547625933048, -0.971531298815419>, 0.45
  pigment { color rgb <0.154, 0.787, 0.182> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <11.044171848605044, -0.44119314905617557, -0.7482565871988707>, 0.45
  pigment { color rgb <0.612, 0.708, 0.655> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.587787689916473, -0.4971599826703823, -1.3478817230867683>, 0.45
  pigment { color rgb <0.758, 0.795, 0.228> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.545141334622627, -0.5444335503943876, -1.4129386920977072>, 0.45
  pigment { color rgb <0.462, 0.525, 0.62> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.4869526679499, -0.5677981859994361, -1.1546966733082016>, 0.45
  pigment { color rgb <0.715, 0.332, 0.361> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <21.329461586104117, -0.6136318360033783, -0.8918536682243533>, 0.45
  pigment { color rgb <0.453, 0.109, 0.51> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.985079554229507, -0.6893792390504814, -1.2698642249176384>, 0.45
  pigment { color rgb <0.232, 0.583, 0.23> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.544446598174012, -0.5877523562761553, 0.9997334098116847>, 0.45
  pigment { color rgb <0.902, 0.361, 0.635> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.95421149968909, -0.5549020544161749, 0.91405252562859>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-18.869505672662058, -0.5011932620496964, 0.6772383334657387>, 0.45
  pigment { color rgb <0.351, 0.741, 0.434> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-15.813519330930866, -0.41368055068494414, 1.5640132669623532>, 0.45
  pigment { color rgb <0.389, 0.394, 0.854> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.839020003679366, -0.41373087065744585, 0.8084882478429338>, 0.45
  pigment { color rgb <0.33, 0.397, 0.581> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-12.146504817957336, -0.4043486801028848, 0.4879919131132352>, 0.45
  pigment { color rgb <0.538, 0.109, 0.777> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.422874023399704, -0.3781984080416123, 0.4062413101936483>, 0.45
  pigment { color rgb <0.122, 0.506, 0.843> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-6.771965986136136, -0.35420075383251515, 0.47002370132646754>, 0.45
  pigment { color rgb <0.616, 0.739, 0.46> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.370320324423069, -0.31858459452905663, 0.9370874892155368>, 0.45
  pigment { color rgb <0.168, 0.505, 0.78> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.1760217722025448, -0.29508433928867817, 1.4137190623208973>, 0.45
  pigment { color rgb <0.545, 0.36, 0.396> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.5168868887238127, -0.30101014191859576, 1.2723453989456726>, 0.45
  pigment { color rgb <0.847, 0.67, 0.858> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.750191375308133, -0.3043909425998663, 1.3369970643450984>, 0.45
  pigment { color rgb <0.63, 0.949, 0.626> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <6.2960967355101936, -0.3207273116556735, 1.2454722232345994>, 0.45
  pigment { color rgb <0.73, 0.126, 0.746> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.27058660980094, -0.34989671863365857, 0.8659878534842578>, 0.45
  pigment { color rgb <0.75, 0.77, 0.652> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.111973313427427, -0.3688203684346263, 1.086875511123507>, 0.45
  pigment { color rgb <0.609, 0.813, 0.46> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <13.056514263442024, -0.41005913078663525, 0.6340242294051404>, 0.45
  pigment { color rgb <0.107, 0.273, 0.549> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <15.410780198413583, -0.4475172244965506, 0.5342613016886227>, 0.45
  pigment { color rgb <0.223, 0.74, 0.694> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <17.806900844455182, -0.4709624180040919, 0.9510587502684128>, 0.45
  pigment { color rgb <0.555, 0.174, 0.839> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <21.670336616700077, -0.5254639931446263, 1.5129777093608026>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <23.112231456714383, -0.5720254434382923, 1.1444864805506576>, 0.45
  pigment { color rgb <0.552, 0.838, 0.865> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-24.61599539695282, -0.5237645210518167, 3.373370569385626>, 0.45
  pigment { color rgb <0.375, 0.889, 0.812> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-20.825457908776688, -0.4460664275807176, 3.1430239602665253>, 0.45
  pigment { color rgb <0.12, 0.621, 0.193> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.374756736409942, -0.4330846018444845, 2.7065294881024764>, 0.45
  pigment { color rgb <0.345, 0.381, 0.488> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-15.96832880504962, -0.34072346981122337, 3.578223240575415>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-14.319523763774663, -0.3498570358727875, 2.65370954192461>, 0.45
  pigment { color rgb <0.595, 0.929, 0.568> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-12.129629034591428, -0.2957264828452253, 3.3333924255172906>, 0.45
  pigment { color rgb <0.169, 0.232, 0.594> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-8.54834796790094, -0.2803796529851752, 2.7466922241736427>, 0.45
  pigment { color rgb <0.486, 0.701, 0.592> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-7.129828076071412, -0.2530132597772763, 3.185185652365906>, 0.45
  pigment { color rgb <0.327, 0.668, 0.554> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.451516225823278, -0.21917358947268895, 3.5776349254205995>, 0.45
  pigment { color rgb <0.284, 0.348, 0.182> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.4387302680130492, -0.2203812628953301, 3.4097483869582303>, 0.45
  pigment { color rgb <0.544, 0.698, 0.29> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.4592396614030874, -0.235285350006734, 3.0055617635822705>, 0.45
  pigment { color rgb <0.522, 0.26, 0.928> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.0538279062599987, -0.22952064462231192, 3.259487692229051>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <5.628633170455336, -0.25252267255518746, 2.9392044602025393>, 0.45
  pigment { color rgb <0.874, 0.223, 0.376> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.578691713306702, -0.27595656031917315, 2.872577289780569>, 0.45
  pigment { color rgb <0.672, 0.537, 0.121> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.92868603928226, -0.2809150532247031, 3.3596190707949036>, 0.45
  pigment { color rgb <0.83, 0.886, 0.517> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <14.040166214000118, -0.3148924445548573, 3.4929874607435907>, 0.45
  pigment { color rgb <0.578, 0.235, 0.316> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.45094038067669, -0.37662929742293727, 2.8155165988588386>, 0.45
  pigment { color rgb <0.203, 0.662, 0.875> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <18.652619933268134, -0.41166088880675034, 2.9131481175434866>, 0.45
  pigment { color rgb <0.191, 0.177, 0.369> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <20.541322845239076, -0.43997100143258194, 3.1488808290570427>, 0.45
  pigment { color rgb <0.478, 0.718, 0.947> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <22.94426589982084, -0.489715129972069, 3.2174823951091818>, 0.45
  pigment { color rgb <0.523, 0.715, 0.708> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.45088602289605, -0.4580455772514824, 4.417141858847177>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-21.41043602654433, -0.4077182563419228, 4.544873323300339>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-18.840990798770704, -0.35807389140575197, 4.48607130123938>, 0.45
  pigment { color rgb <0.615, 0.776, 0.765> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-15.972269122442212, -0.30738024564846, 4.506970715901817>, 0.45
  pigment { color rgb <0.378, 0.828, 0.268> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.166993954275135, -0.2622478359858178, 5.015350790040852>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-11.266053750803094, -0.21254038323661462, 5.383325897150416>, 0.45
  pigment { color rgb <0.738, 0.479, 0.71> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-9.577867934652357, -0.19014310613681573, 5.522224496071089>, 0.45
  pigment { color rgb <0.879, 0.941, 0.757> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.632263032714821, -0.20355442774166477, 4.457307246872208>, 0.45
  pigment { color rgb <0.614, 0.436, 0.143> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-3.577632285203193, -0.1659509650603468, 5.081846589061246>, 0.45
  pigment { color rgb <0.716, 0.185, 0.484> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.6309992001753226, -0.16537769258036406, 4.9533114690028714>, 0.45
  pigment { color rgb <0.381, 0.737, 0.106> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.3081017746594321, -0.159330376292246, 5.089501010266084>, 0.45
  pigment { color rgb <0.559, 0.211, 0.872> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.066911594562846, -0.16023532423582765, 5.197104626427816>, 0.45
  pigment { color rgb <0.543, 0.581, 0.864> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.438101250715952, -0.18084663135152823, 5.065577012284634>, 0.45
  pigment { color rgb <0.653, 0.305, 0.316> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <9.111146995147095, -0.21612342187586364, 4.65329386136158>, 0.45
  pigment { color rgb <0.8, 0.203, 0.377> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.901982825937992, -0.22227584880056384, 4.987836948979714>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <13.900955035174274, -0.26162036162020286, 4.926673566127379>, 0.45
  pigment { color rgb <0.259, 0.78, 0.195> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.655606781811262, -0.29486708377885407, 4.718961222008583>, 0.45
  pigment { color rgb <0.785, 0.553, 0.497> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.73959208692592, -0.33978454868224617, 4.950266302854159>, 0.45
  pigment { color rgb <0.521, 0.781, 0.27> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.64487053469433, -0.3773612475943082, 5.557552740636418>, 0.45
  pigment { color rgb <0.594, 0.739, 0.789> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <22.853241803849897, -0.4377054158550209, 4.600125922061387>, 0.45
  pigment { color rgb <0.68, 0.906, 0.843> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.933073786730123, -0.37585103461276503, 7.152301688787224>, 0.45
  pigment { color rgb <0.876, 0.898, 0.872> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.65266812175824, -0.3241756862987586, 7.142569395476119>, 0.45
  pigment { color rgb <0.306, 0.526, 0.61> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.354441173506498, -0.26689632700049515, 7.452657140513236>, 0.45
  pigment { color rgb <0.433, 0.298, 0.821> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.63940233534178, -0.24209925521790865, 6.721287760654279>, 0.45
  pigment { color rgb <0.597, 0.223, 0.216> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.360243491100421, -0.19966578392018164, 6.935251274332748>, 0.45
  pigment { color rgb <0.747, 0.693, 0.182> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.50810820795178, -0.14746188156584594, 7.401411631799402>, 0.45
  pigment { color rgb <0.118, 0.504, 0.716> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-8.81404307174838, -0.13725459754300573, 6.878926632867766>, 0.45
  pigment { color rgb <0.668, 0.266, 0.622> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-7.049985559372148, -0.10919965534492349, 7.306153641124679>, 0.45
  pigment { color rgb <0.738, 0.315, 0.666> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.3473471223593325, -0.08823492947863087, 7.476698406337418>, 0.45
  pigment { color rgb <0.717, 0.398, 0.755> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.4082281831642982, -0.09338973683327367, 7.060811403316614>, 0.45
  pigment { color rgb <0.354, 0.283, 0.316> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.8434666514780268, -0.09712126633030493, 6.928499215663962>, 0.45
  pigment { color rgb <0.661, 0.279, 0.305> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <4.158201619217814, -0.09734356049318649, 7.173341557332745>, 0.45
  pigment { color rgb <0.224, 0.437, 0.411> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.541631967574353, -0.11034298713400403, 7.165820401688353>, 0.45
  pigment { color rgb <0.113, 0.797, 0.369> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.43138502880042, -0.11105742461256796, 7.577526899234125>, 0.45
  pigment { color rgb <0.918, 0.175, 0.231> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.505654897621836, -0.1475957291281702, 7.0606103740607695>, 0.45
  pigment { color rgb <0.572, 0.12, 0.724> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.762181413349795, -0.20425837010793657, 6.5443594967865755>, 0.45
  pigment { color rgb <0.108, 0.89, 0.922> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.78702575018718, -0.1995025188927002, 7.597260077372333>, 0.45
  pigment { color rgb <0.628, 0.204, 0.316> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <18.877916710083813, -0.2787139330806667, 6.816013720590909>, 0.45
  pigment { color rgb <0.901, 0.866, 0.609> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.96666290322678, -0.3137360302376919, 7.015531277869446>, 0.45
  pigment { color rgb <0.496, 0.211, 0.338> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.13803265924269, -0.3802585786286272, 6.4559020790460995>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-23.463884727936332, -0.28782039812085713, 9.582791562434533>, 0.45
  pigment { color rgb <0.569, 0.9, 0.723> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.28736775088029, -0.24668976999316783, 9.334560848037903>, 0.45
  pigment { color rgb <0.886, 0.702, 0.573> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-18.374890935279534, -0.1904412541102829, 9.284985374153129>, 0.45
  pigment { color rgb <0.465, 0.428, 0.745> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.462672533577337, -0.18279681804665415, 8.460451264022778>, 0.45
  pigment { color rgb <0.489, 0.338, 0.214> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.105132731440744, -0.13156057594130743, 8.945989400301746>, 0.45
  pigment { color rgb <0.735, 0.139, 0.451> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-11.346254890298786, -0.07948384850919865, 9.497108673097976>, 0.45
  pigment { color rgb <0.349, 0.372, 0.258> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-8.546339549933844, -0.0854199555010382, 8.408938056301471>, 0.45
  pigment { color rgb <0.211, 0.606, 0.568> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-7.135813989783262, -0.042061044725983265, 9.448355543049802>, 0.45
  pigment { color rgb <0.17, 0.364, 0.382> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.6247323776284466, -0.03324523426260839, 9.120343614763868>, 0.45
  pigment { color rgb <0.618, 0.949, 0.605> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-1.4773178390835375, -0.017000593301986555, 9.470982171278841>, 0.45
  pigment { color rgb <0.918, 0.856, 0.244> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.3543368754634807, -0.048844230813870126, 8.41261294048412>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <3.8697147887382655, -0.052394834831261505, 8.535500450543735>, 0.45
  pigment { color rgb <0.181, 0.123, 0.416> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <5.548287949979341, -0.055941400003234776, 8.674312914311932>, 0.45
  pigment { color rgb <0.888, 0.335, 0.544> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <7.873480344439651, -0.0475315099791942, 9.450506256573009>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <11.336306936344787, -0.09255709071646834, 9.067876573649508>, 0.45
  pigment { color rgb <0.637, 0.131, 0.165> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.346552687531702, -0.11248168232714306, 9.226265356888721>, 0.45
  pigment { color rgb <0.248, 0.787, 0.905> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.717799024060568, -0.14471193379824854, 9.298921519070062>, 0.45
  pigment { color rgb <0.769, 0.47, 0.254> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.497955857836697, -0.21478147641039413, 8.57477206415358>, 0.45
  pigment { color rgb <0.415, 0.262, 0.676> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.24013683236523, -0.25634733983167735, 8.9889043559036>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <23.465323138526212, -0.2947334663508627, 9.357526619245897>, 0.45
  pigment { color rgb <0.579, 0.841, 0.468> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.709516238447456, -0.24368500070852406, 11.270712525781525>, 0.45
  pigment { color rgb <0.782, 0.48, 0.944> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.466028515647746, -0.21571696643661653, 10.490687591387655>, 0.45
  pigment { color rgb <0.171, 0.31, 0.425> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-18.54367211497327, -0.1469964548560938, 10.839992691238693>, 0.45
  pigment { color rgb <0.879, 0.415, 0.828> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.540843125927402, -0.0974370441224437, 11.338743869975241>, 0.45
  pigment { color rgb <0.661, 0.849, 0.624> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.436478381133565, -0.06515174033449966, 10.845878771036393>, 0.45
  pigment { color rgb <0.671, 0.801, 0.45> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-10.825832714082901, -0.023692745552239103, 11.183532905555438>, 0.45
  pigment { color rgb <0.356, 0.67, 0.163> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.118022469110128, 0.00048756107128156145, 11.432727748824531>, 0.45
  pigment { color rgb <0.711, 0.547, 0.134> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.0982379788610235, 0.010859199704896128, 10.994906029780584>, 0.45
  pigment { color rgb <0.46, 0.927, 0.674> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.6521491723190995, 0.03764388157583198, 11.511842351432529>, 0.45
  pigment { color rgb <0.146, 0.784, 0.525> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-2.0862743502723786, 0.011184182254737607, 10.44528007677959>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <1.0830256646715786, 0.03719358438740983, 11.283436778190254>, 0.45
  pigment { color rgb <0.558, 0.572, 0.722> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <2.897576124677647, 0.04226275144776537, 11.587339730917765>, 0.45
  pigment { color rgb <0.633, 0.514, 0.305> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.605777582046935, 0.001278671121553998, 10.776570039460113>, 0.45
  pigment { color rgb <0.218, 0.374, 0.416> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.36495687463863, -0.014240815778634897, 10.696221655870255>, 0.45
  pigment { color rgb <0.453, 0.785, 0.91> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.374542945702713, -0.030196596504310946, 10.794458747660064>, 0.45
  pigment { color rgb <0.812, 0.572, 0.797> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.434298333110922, -0.04463145780448485, 11.557372625952517>, 0.45
  pigment { color rgb <0.672, 0.915, 0.219> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.51985392182231, -0.11208654974336696, 10.820255955650007>, 0.45
  pigment { color rgb <0.304, 0.21, 0.48> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.806537655867064, -0.1586230522365213, 10.610587202208551>, 0.45
  pigment { color rgb <0.328, 0.858, 0.3> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.45742148907257, -0.17564500499133828, 11.139030424578475>, 0.45
  pigment { color rgb <0.498, 0.726, 0.595> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.752965118754673, -0.23708477298782782, 11.537524969649175>, 0.45
  pigment { color rgb <0.807, 0.656, 0.866> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.64634368823267, -0.20617551271186585, 12.55256938691944>, 0.45
  pigment { color rgb <0.159, 0.285, 0.342> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-22.04188649500157, -0.14416490981056995, 13.492137471282954>, 0.45
  pigment { color rgb <0.719, 0.694, 0.379> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-18.637924056492402, -0.08688172660890814, 13.044737217977465>, 0.45
  pigment { color rgb <0.631, 0.768, 0.488> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.68139862864358, -0.0691667559956386, 12.427147994024107>, 0.45
  pigment { color rgb <0.8, 0.193, 0.439> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.839329236994875, -0.014150492298540485, 12.852693492155845>, 0.45
  pigment { color rgb <0.454, 0.216, 0.195> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-11.657638027644023, 0.033541812800649495, 13.59512876452098>, 0.45
  pigment { color rgb <0.596, 0.649, 0.676> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.126541817967654, 0.03269634132789179, 12.586226404626427>, 0.45
  pigment { color rgb <0.533, 0.537, 0.549> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.44498391737735, 0.055406504892062, 12.653179295576072>, 0.45
  pigment { color rgb <0.64, 0.781, 0.184> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.3555802719118573, 0.06693789670623573, 12.521602904383899>, 0.45
  pigment { color rgb <0.35, 0.837, 0.684> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.789849936899032, 0.09651821117449799, 13.46788362965597>, 0.45
  pigment { color rgb <0.906, 0.181, 0.216> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.6427090325244045, 0.08670729890957318, 13.0912302202463>, 0.45
  pigment { color rgb <0.488, 0.126, 0.19> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.214408219972285, 0.09136093307563442, 13.407898412796438>, 0.45
  pigment { color rgb <0.122, 0.338, 0.906> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.5090719414612455, 0.07152551059698453, 13.26466111364074>, 0.45
  pigment { color rgb <0.911, 0.44, 0.391> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <9.131320341623955, 0.04369663783234046, 12.992106639762703>, 0.45
  pigment { color rgb <0.665, 0.672, 0.192> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <10.35804510696742, 0.02574035544284925, 12.770750504091025>, 0.45
  pigment { color rgb <0.356, 0.271, 0.627> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <12.835728757494058, -0.0013376078893543308, 12.831603263098444>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <15.473186310412405, -0.02533363722284321, 13.326986708365608>, 0.45
  pigment { color rgb <0.127, 0.361, 0.12> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <18.66634406053454, -0.10324071715695027, 12.463826063119273>, 0.45
  pigment { color rgb <0.597, 0.844, 0.63> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.040445255183332, -0.13585054810619113, 12.996577914924881>, 0.45
  pigment { color rgb <0.917, 0.586, 0.817> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <23.72578689670452, -0.19499028520044703, 13.032759033933187>, 0.45
  pigment { color rgb <0.843, 0.949, 0.867> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.905698791783095, -0.1468322230685999, 15.052796715620495>, 0.45
  pigment { color rgb <0.495, 0.291, 0.412> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-21.526504960404445, -0.1048262953665926, 14.574546486426378>, 0.45
  pigment { color rgb <0.244, 0.822, 0.733> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-18.905203291252782, -0.037687848126211065, 15.136973949356298>, 0.45
  pigment { color rgb <0.558, 0.696, 0.382> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.19695035209782, 0.004405007024729457, 14.919105561440007>, 0.45
  pigment { color rgb <0.825, 0.114, 0.246> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.684823763400674, 0.04822756401154038, 15.171173111806858>, 0.45
  pigment { color rgb <0.557, 0.742, 0.797> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-11.416735054177177, 0.0660069557013685, 14.744458184746135>, 0.45
  pigment { color rgb <0.124, 0.655, 0.292> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.58947492537322, 0.0985154759090392, 15.277463448531137>, 0.45
  pigment { color rgb <0.265, 0.185, 0.345> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-7.082831685897996, 0.11976400832679701, 15.291830597187618>, 0.45
  pigment { color rgb <0.518, 0.419, 0.461> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-3.76059017856029, 0.12076863250410952, 14.612825847718621>, 0.45
  pigment { color rgb <0.82, 0.665, 0.59> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-2.0834650557270074, 0.1343284933528821, 14.9563053342425>, 0.45
  pigment { color rgb <0.871, 0.849, 0.873> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.5710724565704026, 0.12485105607049718, 14.543831171811208>, 0.45
  pigment { color rgb <0.351, 0.688, 0.658> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <4.170045092921844, 0.1301430896535294, 15.049847547712735>, 0.45
  pigment { color rgb <0.642, 0.325, 0.134> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <5.467682183444338, 0.11808895117712837, 14.818357794092549>, 0.45
  pigment { color rgb <0.376, 0.533, 0.313> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.019389793069527, 0.09541174283481269, 14.601982394747862>, 0.45
  pigment { color rgb <0.704, 0.363, 0.51> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.995093813520947, 0.08448829772453337, 15.295209405655045>, 0.45
  pigment { color rgb <0.746, 0.625, 0.493> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <14.134758227691654, 0.03843879916746573, 15.029376580296454>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <16.414162093013037, -0.010033976014938162, 14.48832357265242>, 0.45
  pigment { color rgb <0.245, 0.224, 0.516> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.299504469549902, -0.015210176654022689, 15.591993974772658>, 0.45
  pigment { color rgb <0.928, 0.407, 0.116> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.843714701918397, -0.0908418836496594, 14.555598405998985>, 0.45
  pigment { color rgb <0.699, 0.482, 0.372> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <24.136595020203956, -0.14366539451395965, 15.404524194209811>, 0.45
  pigment { color rgb <0.252, 0.651, 0.815> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-24.13804167189269, -0.10240341313885892, 17.144939639880086>, 0.45
  pigment { color rgb <0.624, 0.672, 0.765> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.55192792290336, -0.03332284374505434, 17.586578130856356>, 0.45
  pigment { color rgb <0.73, 0.649, 0.365> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-18.849449720891613, 0.010920157856389778, 17.129488194244896>, 0.45
  pigment { color rgb <0.57, 0.4, 0.229> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-15.984752293389064, 0.05047337579071609, 16.68174760030402>, 0.45
  pigment { color rgb <0.439, 0.3, 0.745> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.537075212969414, 0.07441554352112689, 16.761253916416344>, 0.45
  pigment { color rgb <0.444, 0.195, 0.49> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-11.985621407294035, 0.1049812662175782, 16.62108159089014>, 0.45
  pigment { color rgb <0.394, 0.94, 0.403> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.655486417280701, 0.166285075656333, 16.634830533898405>, 0.45
  pigment { color rgb <0.544, 0.409, 0.764> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <2.961401532337792, 0.1806724761473788, 16.977076507836625>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <5.464533758802473, 0.15886902783699952, 16.49302070114016>, 0.45
  pigment { color rgb <0.314, 0.118, 0.273> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <10.970822633933649, 0.12093073472965443, 16.805874514589878>, 0.45
  pigment { color rgb <0.106, 0.214, 0.607> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.540530080301957, 0.10373525901911762, 17.430656498196456>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <16.00167229135723, 0.05926648911770371, 17.073759725415186>, 0.45
  pigment { color rgb <0.321, 0.919, 0.162> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <18.880984094375965, 0.019693120386477858, 17.54283386007823>, 0.45
  pigment { color rgb <0.352, 0.593, 0.902> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.671696831339744, -0.039998660037895206, 17.40496123850168>, 0.45
  pigment { color rgb <0.861, 0.505, 0.164> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <24.051903800527764, -0.11597396292984286, 16.470382504812232>, 0.45
  pigment { color rgb <0.368, 0.787, 0.603> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.554196079104585, -0.038077622366586183, 19.468167595290765>, 0.45
  pigment { color rgb <0.676, 0.359, 0.226> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.74990621975498, 0.004299203197206225, 19.541611633503862>, 0.45
  pigment { color rgb <0.644, 0.541, 0.477> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.332118921001097, 0.04667524139563284, 19.18848836208825>, 0.45
  pigment { color rgb <0.478, 0.356, 0.804> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.245069500684956, 0.09266174622393919, 18.763989586768727>, 0.45
  pigment { color rgb <0.759, 0.565, 0.61> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.036054570228256, 0.11883329257432251, 18.424296868889083>, 0.45
  pigment { color rgb <0.207, 0.42, 0.816> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.809367959191231, 0.16508155572455507, 19.25027795281647>, 0.45
  pigment { color rgb <0.81, 0.125, 0.76> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <12.865492969439261, 0.15145533245538445, 19.221453683547292>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <15.771843693565202, 0.1133873450264673, 19.392625112284037>, 0.45
  pigment { color rgb <0.542, 0.176, 0.148> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.692232466676302, 0.056611717544001294, 19.08167536734271>, 0.45
  pigment { color rgb <0.882, 0.85, 0.443> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.353545576226917, 0.01055738042430221, 19.43027178066405>, 0.45
  pigment { color rgb <0.598, 0.434, 0.921> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <23.60256149604294, -0.04924576524263102, 18.985464645502365>, 0.45
  pigment { color rgb <0.356, 0.214, 0.777> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-24.105315608486574, -0.018640271325239155, 21.121004936537634>, 0.45
  pigment { color rgb <0.283, 0.113, 0.232> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.169655280809213, 0.045176972746048705, 20.981792701703238>, 0.45
  pigment { color rgb <0.945, 0.4, 0.758> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-19.66988148160469, 0.08209548858712878, 21.315767458731116>, 0.45
  pigment { color rgb <0.916, 0.327, 0.331> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-15.979938971627478, 0.14194925906315348, 21.001963713458334>, 0.45
  pigment { color rgb <0.713, 0.697, 0.935> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.322737967821281, 0.18003978958290645, 20.958068387126165>, 0.45
  pigment { color rgb <0.582, 0.444, 0.657> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-12.012795733310885, 0.20516396147900196, 21.41169121569165>, 0.45
  pigment { color rgb <0.334, 0.834, 0.363> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.8840086589947402, 0.27261509397885675, 21.565996913588958>, 0.45
  pigment { color rgb <0.462, 0.843, 0.187> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.89311682629631, 0.17266024809418923, 20.97807851185034>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <16.369552973254372, 0.12445501230638456, 20.42157509417284>, 0.45
  pigment { color rgb <0.508, 0.826, 0.625> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.418489634877712, 0.10493246027465375, 21.26271609332254>, 0.45
  pigment { color rgb <0.759, 0.635, 0.114> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.845840855831906, 0.0516953649688503, 20.966870549878713>, 0.45
  pigment { color rgb <0.695, 0.581, 0.651> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.207259767235563, -0.002976171424961649, 20.827678072583748>, 0.45
  pigment { color rgb <0.85, 0.412, 0.33> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-24.06317115162796, 0.011320939496613391, 22.722144607312693>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-21.49483340558212, 0.06742137072512833, 22.58370447612271>, 0.45
  pigment { color rgb <0.763, 0.733, 0.639> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-18.465129777394147, 0.12700441829804276, 22.529553079964035>, 0.45
  pigment { color rgb <0.13, 0.249, 0.135> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-17.054317990120065, 0.1536825619270985, 22.622888740992384>, 0.45
  pigment { color rgb <0.546, 0.643, 0.569> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.939541302691136, 0.2092537276450912, 23.04888069011297>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-11.627469879423112, 0.2315631915130325, 22.6269047183468>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-4.3548861215157935, 0.289380839374644, 22.610576580884064>, 0.45
  pigment { color rgb <0.8, 0.787, 0.799> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.841706704742377, 0.29989106855782666, 23.10113264664598>, 0.45
  pigment { color rgb <0.823, 0.877, 0.866> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.8094255337684615, 0.29240503926564543, 23.220324921813177>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <10.903981126033235, 0.25394790299799297, 23.46683938050987>, 0.45
  pigment { color rgb <0.872, 0.147, 0.797> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <12.906611490362211, 0.2145440602224653, 22.550423207473013>, 0.45
  pigment { color rgb <0.361, 0.537, 0.486> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.400032338999644, 0.16920383827016394, 22.888450309786776>, 0.45
  pigment { color rgb <0.132, 0.784, 0.528> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <19.044425507953406, 0.12589590250956917, 23.097198389772224>, 0.45
  pigment { color rgb <0.731, 0.834, 0.33> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.77052103558333, 0.09750793476939634, 23.454227773400746>, 0.45
  pigment { color rgb <0.152, 0.842, 0.336> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <24.16467122320597, 0.013342300172212163, 22.98276208331213>, 0.45
  pigment { color rgb <0.929, 0.81, 0.791> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.81562925769254, 0.05343940490820387, 24.96215981352942>, 0.45
  pigment { color rgb <0.387, 0.274, 0.8> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.073533231853936, 0.12267894952549341, 25.483259734005966>, 0.45
  pigment { color rgb <0.806, 0.72, 0.211> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.384469474562827, 0.1428727800678189, 24.550764730155972>, 0.45
  pigment { color rgb <0.585, 0.199, 0.75> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-17.037191574833813, 0.18831003401180624, 24.726458349487228>, 0.45
  pigment { color rgb <0.14, 0.256, 0.491> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.413817191334848, 0.24330516832196736, 24.71594051605698>, 0.45
  pigment { color rgb <0.656, 0.577, 0.46> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.462912811056706, 0.2747684384406739, 25.19487401910627>, 0.45
  pigment { color rgb <0.209, 0.309, 0.311> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.118152910460951, 0.29657197833432747, 25.039054979900715>, 0.45
  pigment { color rgb <0.793, 0.837, 0.818> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.998325928189467, 0.3079376281672239, 24.661947571945092>, 0.45
  pigment { color rgb <0.866, 0.912, 0.301> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-3.940659333519543, 0.3330922392025286, 25.222372478221157>, 0.45
  pigment { color rgb <0.915, 0.938, 0.558> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.928649071083107, 0.33312165829022433, 24.830012322315348>, 0.45
  pigment { color rgb <0.282, 0.419, 0.377> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.5232209103353731, 0.3425804147686904, 25.34904272747936>, 0.45
  pigment { color rgb <0.472, 0.737, 0.577> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <2.888876522693467, 0.33551446550620767, 25.14350675739243>, 0.45
  pigment { color rgb <0.263, 0.361, 0.435> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.13481640583106, 0.31479656210171925, 24.739780257544748>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <8.067478532780033, 0.309882196459057, 25.328331034627684>, 0.45
  pigment { color rgb <0.826, 0.605, 0.811> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <11.136987802960999, 0.2772687179007107, 25.115253145138638>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <13.109425746755791, 0.25692740076146947, 25.356754342759746>, 0.45
  pigment { color rgb <0.473, 0.348, 0.764> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.322219509574662, 0.22021017572694745, 25.001225205861502>, 0.45
  pigment { color rgb <0.197, 0.511, 0.525> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.155984316442947, 0.16757678995509195, 24.657866132430673>, 0.45
  pigment { color rgb <0.598, 0.776, 0.519> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.17030252073723, 0.11274401210027918, 24.94941676320895>, 0.45
  pigment { color rgb <0.532, 0.88, 0.19> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <24.11207385695669, 0.050149330977887985, 25.21794272079399>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-24.6719644113157, 0.06347703494895995, 27.17274102331492>, 0.45
  pigment { color rgb <0.902, 0.874, 0.751> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.427662189416356, 0.13263294962041527, 26.74200986739897>, 0.45
  pigment { color rgb <0.797, 0.244, 0.828> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-19.150618756804626, 0.1756278019055344, 26.502968759915586>, 0.45
  pigment { color rgb <0.443, 0.204, 0.371> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.93757281300604, 0.22052940549042432, 26.876978891861064>, 0.45
  pigment { color rgb <0.703, 0.832, 0.366> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-14.051033094655994, 0.26421945188815243, 26.799157099714538>, 0.45
  pigment { color rgb <0.249, 0.417, 0.325> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.734496814929264, 0.29898986421414975, 27.176780391283838>, 0.45
  pigment { color rgb <0.354, 0.852, 0.369> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.410716717913306, 0.31354723781839766, 26.418832032989865>, 0.45
  pigment { color rgb <0.461, 0.737, 0.845> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-5.820091151597975, 0.34886319796214593, 27.01997929385602>, 0.45
  pigment { color rgb <0.398, 0.719, 0.747> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.546805666538774, 0.35399738665967106, 26.907675120061516>, 0.45
  pigment { color rgb <0.56, 0.211, 0.823> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-1.1232889938810737, 0.3648713639331618, 26.997505514022034>, 0.45
  pigment { color rgb <0.81, 0.747, 0.394> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.4078746069203527, 0.35674958282186253, 26.41346426851733>, 0.45
  pigment { color rgb <0.491, 0.169, 0.676> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <4.14061399612984, 0.3519777825106303, 26.6217205009556>, 0.45
  pigment { color rgb <0.219, 0.198, 0.666> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.470117786758139, 0.35360462161679607, 27.23496839263216>, 0.45
  pigment { color rgb <0.686, 0.84, 0.873> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <7.824192280715479, 0.33951108229325655, 27.356935387610488>, 0.45
  pigment { color rgb <0.766, 0.357, 0.813> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <10.498225424552267, 0.3151782350103076, 27.369324816342633>, 0.45
  pigment { color rgb <0.517, 0.151, 0.775> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <12.835325879032709, 0.2899928701264116, 27.534564850691417>, 0.45
  pigment { color rgb <0.442, 0.273, 0.455> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.08518369647819, 0.24263474928750384, 27.504360950549636>, 0.45
  pigment { color rgb <0.351, 0.441, 0.654> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <19.06315908024084, 0.18424654072168778, 27.02805189454807>, 0.45
  pigment { color rgb <0.135, 0.613, 0.478> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <20.360891634940806, 0.15150098755191266, 26.486611669263684>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <23.73454079649195, 0.08800551966646708, 27.317126158658127>, 0.45
  pigment { color rgb <0.937, 0.304, 0.301> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-23.443508279882575, 0.11731972628922449, 29.231935966264633>, 0.45
  pigment { color rgb <0.31, 0.394, 0.872> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-21.231455820633485, 0.16429954917475698, 29.009017739749606>, 0.45
  pigment { color rgb <0.608, 0.78, 0.586> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-18.885477193785736, 0.20451424542943641, 28.40383967738702>, 0.45
  pigment { color rgb <0.148, 0.383, 0.677> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-16.244630596685152, 0.25128901277082605, 28.438282780323693>, 0.45
  pigment { color rgb <0.291, 0.44, 0.936> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-13.586415993426822, 0.30311659235985644, 29.54597034319048>, 0.45
  pigment { color rgb <0.863, 0.69, 0.928> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.445331789535716, 0.32527598424667303, 29.111974133563834>, 0.45
  pigment { color rgb <0.282, 0.583, 0.449> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-8.631747148249325, 0.3547821207033621, 29.22942297696751>, 0.45
  pigment { color rgb <0.836, 0.488, 0.197> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.088743842817874, 0.3742884686770367, 29.30361419895296>, 0.45
  pigment { color rgb <0.915, 0.713, 0.304> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.368341224145944, 0.3857175728146558, 29.170740850709585>, 0.45
  pigment { color rgb <0.119, 0.105, 0.636> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-1.0570243244039597, 0.39438935379462237, 29.504717772925034>, 0.45
  pigment { color rgb <0.72, 0.447, 0.626> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.3145976909678242, 0.39031132022955717, 29.076239433825318>, 0.45
  pigment { color rgb <0.599, 0.126, 0.419> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.7021051941755125, 0.3801149784270592, 28.76957378900704>, 0.45
  pigment { color rgb <0.535, 0.243, 0.566> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.580095503672163, 0.37129928397655476, 28.76040022693211>, 0.45
  pigment { color rgb <0.877, 0.834, 0.846> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.541345027950497, 0.35429731706017265, 29.112954284813505>, 0.45
  pigment { color rgb <0.158, 0.459, 0.434> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <10.904504278958962, 0.3283719079936418, 28.844613752402488>, 0.45
  pigment { color rgb <0.599, 0.539, 0.131> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.21876637663505, 0.30597643720966516, 29.35010706717712>, 0.45
  pigment { color rgb <0.464, 0.835, 0.906> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <16.254632637326882, 0.25121982133794063, 28.446357122045114>, 0.45
  pigment { color rgb <0.157, 0.911, 0.471> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.8640284628369, 0.21606163773174103, 29.408448080728498>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <21.09608323916305, 0.17306169096264057, 29.559480870551248>, 0.45
  pigment { color rgb <0.191, 0.92, 0.849> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.693802931426163, 0.11228675076222316, 29.312619927775508>, 0.45
  pigment { color rgb <0.592, 0.722, 0.772> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-24.62492475769203, 0.10467116315294334, 30.809662774425885>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-21.080085748977414, 0.1826602793486245, 30.487978062422112>, 0.45
  pigment { color rgb <0.339, 0.341, 0.321> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.236994609280007, 0.22934204068474173, 31.549919570699807>, 0.45
  pigment { color rgb <0.36, 0.74, 0.705> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.26770395297325, 0.2774884263171771, 31.027238126558007>, 0.45
  pigment { color rgb <0.877, 0.913, 0.474> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.915988017795598, 0.31067284691846453, 30.774732197165097>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-11.233644317172256, 0.3455875339100203, 30.905318213825154>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-8.800461179678035, 0.3667690971680031, 30.561691405842648>, 0.45
  pigment { color rgb <0.544, 0.94, 0.754> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-6.354114096608368, 0.38675773163424765, 30.717614033240753>, 0.45
  pigment { color rgb <0.506, 0.808, 0.411> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-3.7227638701656685, 0.39811826616312374, 30.515881765440508>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-1.3224231781368783, 0.41028223232206074, 31.18405417532203>, 0.45
  pigment { color rgb <0.339, 0.855, 0.805> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.5269599509873621, 0.40743552923106563, 30.786545108507973>, 0.45
  pigment { color rgb <0.331, 0.552, 0.134> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.7972037970753476, 0.40161700821431623, 30.92319270482658>, 0.45
  pigment { color rgb <0.383, 0.849, 0.497> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.319806885125099, 0.39518579302307444, 30.979224154879738>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <8.023650587138972, 0.3796123388177648, 31.256159419783074>, 0.45
  pigment { color rgb <0.741, 0.223, 0.202> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.196545921709433, 0.3509901990422577, 31.47144401326196>, 0.45
  pigment { color rgb <0.802, 0.381, 0.903> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.839531363954299, 0.3126294831361065, 30.87239526708318>, 0.45
  pigment { color rgb <0.385, 0.83, 0.509> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.683834512974608, 0.2812646388382518, 30.42861308397993>, 0.45
  pigment { color rgb <0.572, 0.395, 0.867> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <17.95006922930014, 0.24537238715629428, 30.66230581232078>, 0.45
  pigment { color rgb <0.496, 0.455, 0.836> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.045376344913745, 0.18420279686017693, 30.57370114464279>, 0.45
  pigment { color rgb <0.681, 0.76, 0.864> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <23.16521498318495, 0.142642993458594, 31.153024197946568>, 0.45
  pigment { color rgb <0.49, 0.115, 0.946> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-24.547296726253485, 0.12044026472926816, 32.467557626017005>, 0.45
  pigment { color rgb <0.827, 0.719, 0.812> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.69516302826837, 0.18968975144889555, 32.921376116977456>, 0.45
  pigment { color rgb <0.816, 0.798, 0.26> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-19.431740534653454, 0.2383853602053705, 33.23372984551264>, 0.45
  pigment { color rgb <0.161, 0.924, 0.309> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-16.851188087595865, 0.28065231463790496, 32.59347820910391>, 0.45
  pigment { color rgb <0.126, 0.259, 0.262> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.693460155925102, 0.32824031278323673, 32.50978760722786>, 0.45
  pigment { color rgb <0.763, 0.651, 0.744> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-11.354482987068165, 0.3636850038674311, 33.38366101384982>, 0.45
  pigment { color rgb <0.294, 0.397, 0.177> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-8.332739600826415, 0.39170103373146503, 33.12886810037402>, 0.45
  pigment { color rgb <0.81, 0.199, 0.917> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-5.9725741488086035, 0.40895724044014514, 33.184640058498566>, 0.45
  pigment { color rgb <0.302, 0.408, 0.318> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-4.629940358576972, 0.4121095360006848, 32.62590710627672>, 0.45
  pigment { color rgb <0.437, 0.844, 0.579> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-1.8192981556097947, 0.4228438944981008, 32.85674666095375>, 0.45
  pigment { color rgb <0.812, 0.499, 0.893> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <1.3053362378194648, 0.42119114892216203, 32.520768924680205>, 0.45
  pigment { color rgb <0.844, 0.229, 0.587> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.7205647842963474, 0.41717027576885357, 32.79963090464508>, 0.45
  pigment { color rgb <0.362, 0.196, 0.486> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <6.5325611719997045, 0.4059912086636359, 33.263465405309745>, 0.45
  pigment { color rgb <0.704, 0.745, 0.483> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <8.866887563860104, 0.38575826662361123, 32.934912439156314>, 0.45
  pigment { color rgb <0.876, 0.26, 0.636> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <11.038171819654927, 0.3640635720951195, 32.92175329581748>, 0.45
  pigment { color rgb <0.536, 0.612, 0.207> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.414392792729195, 0.3312407141125959, 32.40622509112298>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <15.402954941058969, 0.3062948009886668, 32.91000277846215>, 0.45
  pigment { color rgb <0.229, 0.679, 0.464> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <17.81858672960136, 0.2645586133875213, 32.684724959040125>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <20.575792796654323, 0.21306732349307822, 32.88247190951543>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <23.999450864265196, 0.14107910593918405, 33.51534557425103>, 0.45
  pigment { color rgb <0.73, 0.204, 0.827> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-23.36769718827925, 0.1667125392100388, 35.450235541664675>, 0.45
  pigment { color rgb <0.119, 0.233, 0.57> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.929354718820722, 0.19521378367903708, 34.629690340709416>, 0.45
  pigment { color rgb <0.415, 0.35, 0.302> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-18.33311245005867, 0.2692659126558965, 34.95072693845166>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <-16.610526560752916, 0.29793175842064556, 34.676408430324834>, 0.45
  pigment { color rgb <0.61, 0.311, 0.796> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-13.930634234134667, 0.34030979914871295, 34.959710248608005>, 0.45
  pigment { color rgb <0.94, 0.451, 0.933> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-10.99636490555649, 0.37832405236440536, 35.25750856126093>, 0.45
  pigment { color rgb <0.844, 0.352, 0.755> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-9.243201617928998, 0.3941723585529644, 34.87499903451856>, 0.45
  pigment { color rgb <0.743, 0.57, 0.496> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-7.016804327636514, 0.4104001834970177, 34.522942238471714>, 0.45
  pigment { color rgb <0.613, 0.562, 0.74> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-3.357395197872449, 0.42998235091260995, 34.635224996520336>, 0.45
  pigment { color rgb <0.9, 0.839, 0.212> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-1.7962189719964372, 0.43297917963900545, 34.447499017841814>, 0.45
  pigment { color rgb <0.21, 0.483, 0.937> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <0.7734604152239616, 0.4358475549857985, 34.73509867866853>, 0.45
  pigment { color rgb <0.711, 0.588, 0.149> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <3.698250306355804, 0.4326575571529929, 35.41490045867167>, 0.45
  pigment { color rgb <0.574, 0.408, 0.643> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <5.8853772229507975, 0.42212039184937566, 35.4015366023099>, 0.45
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 }
  interior { ior 1.5 }
}
sphere { <8.887433652480127, 0.39893906903012066, 35.1855703731567>, 0.45
  pigment { color rgb <0.316, 0.894, 0.496> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <11.224777794090608, 0.37411149334229776, 34.91630868567895>, 0.45
  pigment { color rgb <0.563, 0.609, 0.879> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <13.748072441624332, 0.34226040431440197, 34.84684045203742>, 0.45
  pigment { color rgb <0.397, 0.174, 0.942> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <15.518476385660055, 0.3159524107792322, 34.76791215826681>, 0.45
  pigment { color rgb <0.395, 0.119, 0.835> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <18.58690905229112, 0.2659351445046241, 35.22629060672168>, 0.45
  pigment { color rgb <0.424, 0.175, 0.571> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <21.569131413450005, 0.2061079503179144, 35.23379721933874>, 0.45
  pigment { color rgb <0.544, 0.353, 0.849> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <23.526327226341373, 0.1592346918127987, 34.68777937896422>, 0.45
  pigment { color rgb <0.645, 0.742, 0.912> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-24.03011698922078, 0.15742441374163718, 37.192444558833074>, 0.45
  pigment { color rgb <0.504, 0.608, 0.13> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}
sphere { <-21.332893252500394, 0.21899275251678318, 37.33979274896723>, 0.45
  pigment { color rgb <0.793, 0.861, 0.882> }
  finish { ambient 0.05 diffuse 0.2 phong 0.8 phong_size 200 metallic reflection 0.7 }
}
sphere { <-19.544223306051542, 0.25402991952614684, 36.821719787221205>, 0.45
  pigment { color rgb <0.768, 0.219, 0.573> }
  finish { ambient 0.1 diffuse 0.8 phong 0.3 phong_size 30 metallic }
}

// 500 spheres on a ground sphere, two lights, a wide view with horizon and sky.
// Written by scenes/make_bench_scenes.py; edit that, not this.
camera { location <0, 3, 36>  screen_size 40  density 1000 }
light_ambient { rgb <0.25, 0.25, 0.25> }
background { rgb <0.5, 0.7, 1> }
global_settings { max_trace_level 5  adc_bailout 0.00392156862745098 }
light_source { <-60, 120, 80>, rgb <0.8, 0.8, 0.8> }
light_source { <70, 40, 30>, rgb <0.5, 0.45, 0.4> }
sphere { <0, -1000, -40>, 1000
  color { rgb <0.45, 0.5, 0.4> }
  finish { ambient 0.1 diffuse 0.8 specular 0.1 phong_size 10 transparent 0 index 1 reflection 0 }
}
sphere { <-22.8528, -0.27202543068051455, -11.3314>, 0.4
  color { rgb <0.861, 0.628, 0.458> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <4.3541, -0.8327849096043565, 11.4409>, 0.5
  color { rgb <0.599, 0.304, 0.622> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-23.3558, -0.9091690570882065, 9.723>, 0.6
  color { rgb <0.367, 0.438, 0.396> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.9346, -0.026362266318415095, -21.1054>, 0.6
  color { rgb <0.165, 0.389, 0.574> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.4727, 0.19344165907443767, -14.351>, 0.6
  color { rgb <0.363, 0.821, 0.414> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-2.3356, 0.5966956324448347, -38.9242>, 0.6
  color { rgb <0.199, 0.53, 0.738> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <6.0099, 0.0928824399881023, -12.1009>, 0.5
  color { rgb <0.579, 0.935, 0.536> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <18.3104, -0.33073283523731334, -6.4404>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-4.2354, 0.3807248460982464, -35.4584>, 0.4
  color { rgb <0.488, 0.499, 0.89> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.2335, -0.3251062442677721, -8.4426>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <18.2937, 0.09231793902415575, -18.0695>, 0.5
  color { rgb <0.227, 0.85, 0.917> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <18.2128, -1.3973066943956383, 17.1062>, 0.4
  color { rgb <0.513, 0.535, 0.802> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <18.4776, -0.19467904971304506, -7.6249>, 0.5
  color { rgb <0.879, 0.184, 0.686> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <17.105, -0.1818429925426699, -10.4834>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-14.012, 0.09889156533120058, -11.6058>, 0.6
  color { rgb <0.224, 0.879, 0.178> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-2.9262, 0.09593241568643407, -8.3784>, 0.6
  color { rgb <0.311, 0.628, 0.739> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <27.382, -0.7666423913422022, -0.212>, 0.4
  color { rgb <0.665, 0.588, 0.887> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <21.642, -0.4834097003596298, 1.2137>, 0.6
  color { rgb <0.6, 0.915, 0.845> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.2833, 0.39974413665663633, -39.343>, 0.4
  color { rgb <0.878, 0.36, 0.45> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <18.4797, -0.21596759227395523, -10.1579>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <8.7763, -1.2989869266481264, 17.6144>, 0.4
  color { rgb <0.379, 0.358, 0.377> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-22.7176, -1.5743336365080722, 18.5684>, 0.4
  color { rgb <0.542, 0.469, 0.386> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <5.8932, -0.33577710713802844, 0.4594>, 0.5
  color { rgb <0.65, 0.247, 0.651> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <25.8574, 0.2642733253746883, -41.7714>, 0.6
  color { rgb <0.704, 0.846, 0.21> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.7962, -0.7357502949963646, 7.6224>, 0.4
  color { rgb <0.818, 0.431, 0.462> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-5.1548, 0.4866841372881936, -39.7299>, 0.5
  color { rgb <0.494, 0.949, 0.793> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.7398, 0.3953901744283712, -33.1435>, 0.5
  color { rgb <0.777, 0.777, 0.794> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.8722, 0.22715586560912016, -29.5006>, 0.5
  color { rgb <0.447, 0.766, 0.822> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.2239, -1.4173872136168484, 19.4003>, 0.4
  color { rgb <0.684, 0.773, 0.284> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.2471, 0.4787007442130289, -26.2084>, 0.6
  color { rgb <0.35, 0.328, 0.572> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-23.9127, 0.03392323276386833, -27.3312>, 0.4
  color { rgb <0.151, 0.403, 0.782> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.7567, 0.5594294390550658, -37.8766>, 0.6
  color { rgb <0.347, 0.367, 0.322> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-26.2273, -0.09874335759241148, -17.42>, 0.5
  color { rgb <0.113, 0.182, 0.12> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-22.6188, -0.5943229061530246, 0.9504>, 0.5
  color { rgb <0.488, 0.632, 0.707> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-27.7193, -0.02778166054883968, -17.9192>, 0.6
  color { rgb <0.932, 0.847, 0.683> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.4871, -0.7144090095029014, 9.7266>, 0.6
  color { rgb <0.12, 0.691, 0.346> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <27.4971, -1.0589489027763648, 8.5895>, 0.5
  color { rgb <0.868, 0.561, 0.391> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <3.6518, -0.3462647429531671, 3.3524>, 0.6
  color { rgb <0.132, 0.544, 0.607> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <28.3987, -0.11945400852130206, -24.7498>, 0.4
  color { rgb <0.426, 0.303, 0.458> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.8261, 0.45277651495359805, -36.6111>, 0.6
  color { rgb <0.56, 0.572, 0.856> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <17.1963, 0.3992695920553615, -29.7069>, 0.6
  color { rgb <0.324, 0.368, 0.903> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <5.619, -0.7291574473441642, 11.2501>, 0.6
  color { rgb <0.8, 0.797, 0.39> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <1.2269, -0.6038004360401601, 4.7872>, 0.4
  color { rgb <0.306, 0.15, 0.289> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.5172, 0.4868333560132214, -34.8933>, 0.5
  color { rgb <0.406, 0.772, 0.577> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-13.4543, -0.979575764679339, 12.7013>, 0.5
  color { rgb <0.566, 0.503, 0.77> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <4.8348, 0.3595279182231934, -32.4105>, 0.4
  color { rgb <0.105, 0.401, 0.912> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.3937, 0.1491598556503959, -17.6421>, 0.4
  color { rgb <0.417, 0.721, 0.217> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <14.3712, -1.6215658237887283, 21.9204>, 0.4
  color { rgb <0.691, 0.361, 0.138> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-6.4034, 1.9966599682718424, -8.8883>, 2.5
  color { rgb <0.663, 0.92, 0.189> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-21.4865, 0.04716590627504047, -18.9228>, 0.5
  color { rgb <0.604, 0.769, 0.238> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.4252, -0.06560381287476957, -8.7419>, 0.5
  color { rgb <0.735, 0.108, 0.615> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-1.1993, 0.32754862303340815, -16.6823>, 0.6
  color { rgb <0.539, 0.253, 0.558> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-20.1637, -1.0856570325134953, 14.4419>, 0.6
  color { rgb <0.102, 0.418, 0.413> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-17.0285, 0.24084454132753308, -34.6669>, 0.4
  color { rgb <0.377, 0.191, 0.812> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-25.6121, -0.007193384553147553, -27.4077>, 0.4
  color { rgb <0.873, 0.203, 0.541> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <19.7186, -0.42651100063767444, 0.7968>, 0.6
  color { rgb <0.159, 0.929, 0.787> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <16.6777, 0.17938649296058884, -27.2246>, 0.4
  color { rgb <0.53, 0.382, 0.871> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <13.4309, -1.065440966325923, 12.4358>, 0.4
  color { rgb <0.494, 0.836, 0.882> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.5295, 0.309218865683647, -21.543>, 0.6
  color { rgb <0.231, 0.732, 0.658> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-22.345, 0.1668552794687912, -27.0689>, 0.5
  color { rgb <0.837, 0.324, 0.563> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-13.9094, 0.1549184413479452, -22.7713>, 0.4
  color { rgb <0.588, 0.638, 0.44> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <2.984, 0.2501704333018324, -22.9456>, 0.4
  color { rgb <0.884, 0.872, 0.82> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.5338, -0.24865837048184858, -1.5689>, 0.5
  color { rgb <0.109, 0.575, 0.314> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-9.9592, -0.2780787749602496, -1.8274>, 0.5
  color { rgb <0.51, 0.11, 0.744> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <8.1762, -0.3042294767975591, -0.7347>, 0.5
  color { rgb <0.278, 0.489, 0.335> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.8102, 0.5694756155997993, -39.7078>, 0.6
  color { rgb <0.935, 0.232, 0.926> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <26.5853, 0.20781142487714988, -31.1731>, 0.6
  color { rgb <0.582, 0.705, 0.679> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <3.5494, 0.4911968484834688, -37.7603>, 0.5
  color { rgb <0.568, 0.536, 0.297> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <26.6091, -0.20614510147800047, -13.4584>, 0.5
  color { rgb <0.616, 0.317, 0.851> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.3376, 0.19002610266647935, -42.5401>, 0.4
  color { rgb <0.411, 0.811, 0.496> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.9023, 0.2562648383316173, -41.3694>, 0.4
  color { rgb <0.649, 0.533, 0.552> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <21.481, -1.4756408675311832, 20.7292>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-8.3952, 0.36474685698726717, -39.7694>, 0.4
  color { rgb <0.919, 0.916, 0.549> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <22.0981, -0.5378702586191366, -2.7537>, 0.4
  color { rgb <0.305, 0.465, 0.827> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-22.4109, 0.30709647305150156, -30.8444>, 0.6
  color { rgb <0.575, 0.814, 0.377> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.8315, -0.07086333107804421, -18.7359>, 0.6
  color { rgb <0.616, 0.699, 0.23> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.3613, -0.8005479082131615, 8.4201>, 0.6
  color { rgb <0.667, 0.129, 0.771> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <26.4584, 0.22568754134124447, -33.0079>, 0.6
  color { rgb <0.209, 0.243, 0.689> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.0815, -0.33595906051232305, 0.5551>, 0.6
  color { rgb <0.564, 0.125, 0.288> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-5.5922, -0.945435095021935, 15.3088>, 0.6
  color { rgb <0.106, 0.18, 0.598> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.2785, -0.9009088894019897, 9.5016>, 0.4
  color { rgb <0.263, 0.794, 0.459> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.0121, -0.8996097005059482, 10.818>, 0.4
  color { rgb <0.52, 0.416, 0.555> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <22.2238, -0.6851252800225893, 3.3143>, 0.5
  color { rgb <0.923, 0.635, 0.474> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <26.8757, -0.5964546230925407, -4.3572>, 0.4
  color { rgb <0.198, 0.167, 0.708> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <7.3311, 0.5575253352659502, -34.4095>, 0.6
  color { rgb <0.865, 0.921, 0.464> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <2.8142, 0.5849707230206604, -35.2929>, 0.6
  color { rgb <0.344, 0.41, 0.108> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <1.261, -0.9814499529231853, 14.4114>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-8.4603, 0.15851905139936662, -19.714>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <10.9217, 0.20546871014892076, -14.1138>, 0.6
  color { rgb <0.904, 0.792, 0.352> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-25.1674, 0.18100049761949322, -42.1945>, 0.5
  color { rgb <0.428, 0.649, 0.589> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-2.5822, 0.13043759570018665, -12.9317>, 0.5
  color { rgb <0.189, 0.178, 0.555> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.7031, -1.516077168004017, 20.1152>, 0.4
  color { rgb <0.543, 0.723, 0.828> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-9.9052, 0.33709820312367356, -34.7334>, 0.4
  color { rgb <0.862, 0.687, 0.44> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.8453, -0.8445505423491113, 11.8452>, 0.5
  color { rgb <0.257, 0.26, 0.197> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-1.4214, 0.2875426122044473, -19.4315>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-21.5827, 0.2050425125636366, -28.8506>, 0.5
  color { rgb <0.834, 0.593, 0.4> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <22.171, 0.33545886031856753, -33.8539>, 0.6
  color { rgb <0.284, 0.165, 0.245> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-5.676, 0.4809218589178954, -37.559>, 0.5
  color { rgb <0.105, 0.267, 0.323> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.679, -1.1764159091742385, 17.761>, 0.6
  color { rgb <0.783, 0.578, 0.864> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <2.982, 0.5921353936905689, -42.6166>, 0.6
  color { rgb <0.907, 0.636, 0.129> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <25.8924, -1.1171054492590429, 12.5633>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-13.2526, 0.3020448594430718, -44.5107>, 0.4
  color { rgb <0.32, 0.853, 0.719> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-19.9442, -0.5054868817429679, -2.4087>, 0.4
  color { rgb <0.145, 0.399, 0.556> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-2.1586, 0.43460792841733564, -28.7668>, 0.5
  color { rgb <0.475, 0.629, 0.246> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-20.1247, 0.2626670704984235, -31.6427>, 0.5
  color { rgb <0.649, 0.244, 0.179> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-9.3402, -0.460758611006554, 5.1046>, 0.6
  color { rgb <0.762, 0.799, 0.503> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <11.6063, -0.40820659942039583, 1.0096>, 0.5
  color { rgb <0.218, 0.792, 0.176> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <11.8787, -0.2609302661971924, -2.839>, 0.5
  color { rgb <0.403, 0.731, 0.603> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <9.0172, 0.2994777605390482, -29.0544>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-19.2216, -0.7982352318313133, 5.0169>, 0.4
  color { rgb <0.726, 0.707, 0.601> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-15.4408, 0.12750165326986007, -13.412>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-29.7614, -0.4030731228597233, -9.6604>, 0.5
  color { rgb <0.617, 0.906, 0.424> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.5211, 0.06543205160528487, -15.2467>, 0.4
  color { rgb <0.477, 0.158, 0.427> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-13.5773, -0.6754821700379807, 6.5448>, 0.5
  color { rgb <0.729, 0.449, 0.352> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.211, 0.3175535233901883, -33.7338>, 0.4
  color { rgb <0.941, 0.35, 0.932> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.7092, 0.008156986790140763, -29.9351>, 0.5
  color { rgb <0.186, 0.427, 0.611> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.6724, 0.23268557128380962, -18.5614>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <21.9383, -0.06042240014403433, -14.7057>, 0.5
  color { rgb <0.628, 0.266, 0.244> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.1694, -0.08287786499329286, -6.1088>, 0.5
  color { rgb <0.679, 0.62, 0.727> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.4502, -0.3883747928584853, 1.308>, 0.6
  color { rgb <0.665, 0.913, 0.53> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <19.9007, 0.030963176953378024, -21.5015>, 0.4
  color { rgb <0.547, 0.429, 0.858> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-8.1476, -1.1346285768016742, 18.3262>, 0.6
  color { rgb <0.834, 0.835, 0.125> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-15.8325, 0.3521965616595253, -33.287>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <2.7209, -1.351781841183083, 20.7831>, 0.5
  color { rgb <0.611, 0.641, 0.945> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.5751, 0.10926095862055263, -17.1036>, 0.4
  color { rgb <0.156, 0.39, 0.228> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.6404, 0.3694305333115153, -38.3306>, 0.4
  color { rgb <0.571, 0.513, 0.605> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-22.5231, 0.08065731381884689, -21.7891>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <28.896, -1.0526499320776566, 5.4903>, 0.4
  color { rgb <0.46, 0.943, 0.476> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-26.3195, -0.30714797261282456, -13.1365>, 0.4
  color { rgb <0.464, 0.158, 0.706> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.4386, 0.12411114519420607, -16.5511>, 0.4
  color { rgb <0.22, 0.615, 0.361> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <16.5613, -0.027988511723833653, -15.8782>, 0.4
  color { rgb <0.74, 0.449, 0.639> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <4.672, -0.0729793186187635, -3.6065>, 0.6
  color { rgb <0.364, 0.73, 0.614> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-19.1231, 0.1510461597606536, -16.9229>, 0.6
  color { rgb <0.491, 0.451, 0.824> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.3639, -0.4026985833878598, 2.4178>, 0.6
  color { rgb <0.404, 0.54, 0.91> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.3225, -1.0924963932027367, 13.4393>, 0.4
  color { rgb <0.387, 0.37, 0.883> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <6.7361, -0.16285146040229392, -4.2152>, 0.5
  color { rgb <0.944, 0.742, 0.485> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-10.5337, 0.23884751005152793, -19.7136>, 0.5
  color { rgb <0.398, 0.313, 0.508> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-8.3899, 0.2212040072660102, -13.7795>, 0.6
  color { rgb <0.929, 0.774, 0.199> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-10.1485, 0.470086075806762, -27.471>, 0.6
  color { rgb <0.275, 0.149, 0.295> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-27.0164, 0.04321412669116853, -20.4029>, 0.6
  color { rgb <0.188, 0.621, 0.539> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <17.6544, 0.4442256504703437, -40.1876>, 0.6
  color { rgb <0.131, 0.475, 0.809> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <14.1455, -0.6434867338203958, 5.6806>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <25.8475, 0.006629348834394477, -17.2182>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-25.8893, -1.6183221609335305, 19.6994>, 0.5
  color { rgb <0.641, 0.767, 0.344> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <16.8553, -0.8110828448300254, 8.3493>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-18.4006, 0.012992595351875025, -19.1292>, 0.4
  color { rgb <0.109, 0.59, 0.179> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <3.1476, 0.4628527834366878, -31.9736>, 0.5
  color { rgb <0.195, 0.562, 0.686> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-2.161, 0.23032261790444863, -21.7027>, 0.4
  color { rgb <0.265, 0.314, 0.202> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.9173, -0.4458882983138892, -1.6697>, 0.4
  color { rgb <0.897, 0.503, 0.873> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-27.047, -0.4846087383714348, -7.7882>, 0.4
  color { rgb <0.503, 0.884, 0.88> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-20.8891, 0.05848163747407398, -14.563>, 0.6
  color { rgb <0.361, 0.32, 0.676> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-5.1374, 0.020280892500181835, -12.9222>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-12.5347, 0.23008581082342516, -15.8543>, 0.6
  color { rgb <0.559, 0.126, 0.368> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-28.3363, -1.2196859795532191, 11.3341>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <6.9332, 0.5736978587627846, -42.1369>, 0.6
  color { rgb <0.896, 0.515, 0.465> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <7.5214, 0.4110499713635818, -22.069>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <2.238, -0.6666135904678185, 6.1295>, 0.4
  color { rgb <0.893, 0.144, 0.609> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-1.6553, -1.0131822752319977, 13.1296>, 0.4
  color { rgb <0.649, 0.403, 0.203> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-22.9297, -0.034652275924827336, -16.6809>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <14.4003, -0.06393852960513868, -9.6561>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <6.129, 0.4566173757045817, -32.9828>, 0.5
  color { rgb <0.471, 0.468, 0.176> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-7.4457, 0.379192659094997, -20.3431>, 0.6
  color { rgb <0.587, 0.699, 0.516> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <16.3357, -1.3676446499813437, 20.5551>, 0.6
  color { rgb <0.381, 0.176, 0.265> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-13.9208, 0.5031118237881174, -39.6922>, 0.6
  color { rgb <0.891, 0.629, 0.497> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-2.72, -1.106445547829935, 18.3492>, 0.6
  color { rgb <0.347, 0.178, 0.139> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <20.0156, -0.9106122881614738, 7.1161>, 0.4
  color { rgb <0.855, 0.534, 0.733> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <12.3422, -0.024409783567989507, -10.0544>, 0.5
  color { rgb <0.877, 0.907, 0.325> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <10.4037, 0.3375245231486588, -44.0938>, 0.4
  color { rgb <0.333, 0.509, 0.491> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.0672, -0.3293287574852002, 3.1019>, 0.6
  color { rgb <0.783, 0.438, 0.252> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <27.791, -0.4491049831518694, -3.5853>, 0.6
  color { rgb <0.728, 0.1, 0.147> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-29.0454, -0.745585222878276, 2.9807>, 0.6
  color { rgb <0.118, 0.144, 0.115> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <26.6278, -0.06005379909800013, -15.273>, 0.6
  color { rgb <0.271, 0.286, 0.417> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-28.0272, 0.20408063306911117, -42.5752>, 0.6
  color { rgb <0.69, 0.69, 0.182> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.7695, -0.5192779370762537, 2.611>, 0.4
  color { rgb <0.303, 0.171, 0.104> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-28.2935, -0.42906666538738136, -10.7154>, 0.4
  color { rgb <0.105, 0.275, 0.907> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-11.439, 0.11134175875304209, -18.8668>, 0.4
  color { rgb <0.519, 0.387, 0.399> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <18.8529, 0.15734378723198006, -28.5976>, 0.4
  color { rgb <0.136, 0.699, 0.765> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <16.566, -1.1302290173260872, 12.7722>, 0.4
  color { rgb <0.769, 0.613, 0.247> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <12.6396, 0.4999497704360465, -33.64>, 0.6
  color { rgb <0.846, 0.262, 0.518> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.3844, -1.6894614952587972, 21.3246>, 0.4
  color { rgb <0.205, 0.574, 0.202> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <18.7599, -1.1613619186123287, 12.627>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-26.6082, -0.0846344183975134, -18.5171>, 0.5
  color { rgb <0.524, 0.768, 0.54> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.2456, -1.2538144596677512, 9.5067>, 0.4
  color { rgb <0.716, 0.217, 0.201> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.3747, 0.31962274718671324, -19.804>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <4.3535, -1.5045139019301814, 21.5465>, 0.4
  color { rgb <0.721, 0.708, 0.214> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.3549, 0.1810583001597479, -17.9669>, 0.5
  color { rgb <0.121, 0.847, 0.778> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.0232, 0.3789055675513282, -20.5569>, 0.6
  color { rgb <0.938, 0.6, 0.572> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-29.341, 0.16465242353842768, -36.8165>, 0.6
  color { rgb <0.189, 0.296, 0.631> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-9.4248, 0.5316275417618499, -33.0722>, 0.6
  color { rgb <0.904, 0.939, 0.5> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <21.3257, -0.06905995049544345, -18.0116>, 0.4
  color { rgb <0.917, 0.441, 0.488> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.7125, -0.028123874935204185, -12.1219>, 0.5
  color { rgb <0.129, 0.271, 0.902> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-8.2851, 0.3645690689854746, -41.499>, 0.4
  color { rgb <0.846, 0.711, 0.921> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <13.4774, -1.2897542465045717, 16.5364>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-16.4142, -0.32664384770635024, -2.7978>, 0.5
  color { rgb <0.13, 0.835, 0.657> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <28.8443, 0.07639369322566836, -43.9325>, 0.5
  color { rgb <0.429, 0.136, 0.88> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <25.9769, 0.051664339116314295, -35.3064>, 0.4
  color { rgb <0.816, 0.102, 0.931> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <9.1034, -0.8925362172884661, 10.0156>, 0.4
  color { rgb <0.582, 0.832, 0.213> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-17.1512, -0.17070885745988562, -10.8901>, 0.4
  color { rgb <0.419, 0.212, 0.197> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-17.7146, -0.7155689567530317, 8.1371>, 0.6
  color { rgb <0.436, 0.346, 0.11> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <11.2751, 0.23537469392852017, -25.7793>, 0.4
  color { rgb <0.466, 0.809, 0.16> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <23.1256, 0.10792503764571393, -24.2015>, 0.5
  color { rgb <0.134, 0.806, 0.882> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-6.355, -1.2348088246005773, 18.5488>, 0.5
  color { rgb <0.463, 0.692, 0.294> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.5306, -1.0293013997567186, 17.0756>, 0.6
  color { rgb <0.562, 0.512, 0.193> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.4312, -1.1400346320408516, 16.7785>, 0.5
  color { rgb <0.804, 0.359, 0.793> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <2.3636, -0.7480679489038948, 9.9023>, 0.5
  color { rgb <0.676, 0.104, 0.388> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <13.604, 0.008436735553914332, -8.4022>, 0.6
  color { rgb <0.662, 0.856, 0.587> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-19.7446, 0.379931733693752, -32.8935>, 0.6
  color { rgb <0.448, 0.382, 0.717> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <29.7502, -0.7018053964219462, -3.6929>, 0.4
  color { rgb <0.583, 0.609, 0.525> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.145, 0.34397893037623817, -43.0269>, 0.4
  color { rgb <0.111, 0.519, 0.901> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.7077, -0.8217886976819955, 8.8227>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <0.9884, 0.3982790790786339, -41.5704>, 0.4
  color { rgb <0.326, 0.153, 0.497> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-3.658, 0.21785631405748518, -16.5243>, 0.5
  color { rgb <0.634, 0.196, 0.694> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <24.1726, -0.1044014776974791, -15.0054>, 0.5
  color { rgb <0.416, 0.911, 0.83> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.5782, 0.37475721330349643, -25.5769>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-19.6638, -0.2623707740597183, -9.3705>, 0.4
  color { rgb <0.284, 0.162, 0.72> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <28.6292, -0.028630112472228575, -33.8528>, 0.4
  color { rgb <0.918, 0.201, 0.846> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-28.3503, -1.5714733786691113, 19.4735>, 0.6
  color { rgb <0.418, 0.623, 0.148> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-12.3536, 0.27015210286242564, -22.4711>, 0.5
  color { rgb <0.261, 0.183, 0.693> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.9703, 0.11396793362303015, -23.1412>, 0.4
  color { rgb <0.86, 0.32, 0.103> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <21.476, 0.2694594749364114, -39.7977>, 0.5
  color { rgb <0.804, 0.587, 0.915> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.332, -0.2785571358139123, -9.2785>, 0.4
  color { rgb <0.637, 0.705, 0.375> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <24.301, 1.7133268606005458, -8.5974>, 2.5
  color { rgb <0.782, 0.154, 0.765> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.2917, 0.5154968920256806, -27.7247>, 0.6
  color { rgb <0.268, 0.495, 0.72> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-25.7002, 0.12168621789180634, -22.7816>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-26.2638, -0.40801098186386753, -6.4394>, 0.5
  color { rgb <0.904, 0.898, 0.362> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-26.1248, 0.15718232909171093, -38.1687>, 0.5
  color { rgb <0.669, 0.626, 0.64> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.4451, 0.3793807481066551, -41.6717>, 0.5
  color { rgb <0.734, 0.826, 0.619> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.2129, -1.314934111124444, 18.4802>, 0.6
  color { rgb <0.63, 0.865, 0.15> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <5.1467, 0.33909684219349856, -22.8113>, 0.5
  color { rgb <0.513, 0.296, 0.646> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.7452, -0.6849028099059069, 5.7495>, 0.4
  color { rgb <0.377, 0.904, 0.22> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-2.3101, 0.31557111224753953, -27.2101>, 0.4
  color { rgb <0.327, 0.615, 0.138> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <14.9519, -0.8087121240458828, 6.8335>, 0.4
  color { rgb <0.375, 0.757, 0.164> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.2476, -1.3228661094374274, 20.3546>, 0.5
  color { rgb <0.393, 0.169, 0.416> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <17.5183, 0.34063026001808794, -43.4618>, 0.5
  color { rgb <0.651, 0.648, 0.56> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-22.7631, 0.01976819963260823, -24.4288>, 0.4
  color { rgb <0.909, 0.169, 0.332> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <11.5996, 0.04212076864007486, -12.0455>, 0.5
  color { rgb <0.673, 0.765, 0.541> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.1383, 0.5913296183052807, -40.4749>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <6.8736, 0.24779361981109105, -23.9605>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-8.3265, 0.27450959912096096, -26.5191>, 0.4
  color { rgb <0.72, 0.886, 0.397> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-3.7041, 0.5898422935459848, -37.4296>, 0.6
  color { rgb <0.43, 0.352, 0.245> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.2019, -1.6668800224086908, 20.6763>, 0.4
  color { rgb <0.328, 0.386, 0.669> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-10.071, 0.03577550467718993, -7.9472>, 0.6
  color { rgb <0.631, 0.749, 0.783> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.7841, 0.17115678323523298, -10.7186>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <2.4605, -1.037905822060111, 15.3979>, 0.5
  color { rgb <0.465, 0.736, 0.406> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.7382, -0.24406066067012944, -2.0431>, 0.6
  color { rgb <0.696, 0.873, 0.728> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <8.4214, 0.1805909278807576, -12.2831>, 0.6
  color { rgb <0.388, 0.159, 0.859> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.3204, 0.17936695930609403, -24.6273>, 0.4
  color { rgb <0.321, 0.863, 0.269> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-25.7095, 0.06928931298557472, -39.2265>, 0.4
  color { rgb <0.274, 0.378, 0.39> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.2315, 0.43463184228335194, -42.1565>, 0.5
  color { rgb <0.947, 0.387, 0.357> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <4.9449, -0.17628473661136468, -6.4106>, 0.4
  color { rgb <0.949, 0.262, 0.479> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <27.2557, -1.4000977033771278, 13.4371>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-10.5408, 0.4044247408457977, -31.0486>, 0.5
  color { rgb <0.444, 0.756, 0.768> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.2419, -0.3017385836417361, -12.6404>, 0.5
  color { rgb <0.29, 0.241, 0.742> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-7.7799, -1.2938234361076866, 21.0394>, 0.6
  color { rgb <0.515, 0.198, 0.248> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-3.1397, 0.3246154155634713, -28.1271>, 0.4
  color { rgb <0.801, 0.586, 0.453> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-19.6218, 0.1912636959602878, -34.2919>, 0.4
  color { rgb <0.913, 0.805, 0.267> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <4.5867, -1.0709752006612234, 14.0363>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-9.9637, 0.09146150555739041, -13.2037>, 0.5
  color { rgb <0.765, 0.901, 0.425> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-19.841, -0.5411579863028919, -1.4187>, 0.4
  color { rgb <0.909, 0.12, 0.713> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.115, 0.31623253428369935, -35.4369>, 0.4
  color { rgb <0.676, 0.77, 0.707> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-19.2049, -1.2318993891775563, 15.6211>, 0.5
  color { rgb <0.405, 0.891, 0.62> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <14.4669, 0.27652579667801547, -24.5782>, 0.5
  color { rgb <0.795, 0.534, 0.143> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <19.4185, 0.1689598654677411, -23.1114>, 0.5
  color { rgb <0.252, 0.244, 0.82> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.0469, -0.7499568889095372, 3.0876>, 0.4
  color { rgb <0.544, 0.287, 0.527> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.7022, -0.2154443546917264, -5.3212>, 0.6
  color { rgb <0.873, 0.208, 0.788> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-7.8201, 0.5128996996414799, -29.3631>, 0.6
  color { rgb <0.775, 0.341, 0.329> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <9.6765, 0.5531508304995896, -39.6562>, 0.6
  color { rgb <0.896, 0.72, 0.407> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.0888, -0.41383756526158777, 4.2994>, 0.6
  color { rgb <0.905, 0.174, 0.139> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <14.4731, -0.6144859269031713, 2.6531>, 0.4
  color { rgb <0.477, 0.109, 0.309> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-8.1406, -1.021197751779141, 12.6806>, 0.4
  color { rgb <0.544, 0.446, 0.379> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.9371, -0.6643337135744787, 5.1842>, 0.5
  color { rgb <0.39, 0.594, 0.574> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-18.4684, 0.022148398686908877, -11.4521>, 0.6
  color { rgb <0.233, 0.497, 0.212> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-13.5726, 0.3153708216295854, -26.3914>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <27.8119, 0.20060792553613283, -34.9402>, 0.6
  color { rgb <0.439, 0.73, 0.405> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <3.7256, -0.9961376693902366, 16.3717>, 0.6
  color { rgb <0.559, 0.59, 0.265> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <28.2687, -0.3105489116604758, -15.0593>, 0.4
  color { rgb <0.173, 0.391, 0.124> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-7.3005, 0.0992752693903185, -12.6432>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-2.0268, 0.07456858340697181, -14.5656>, 0.4
  color { rgb <0.346, 0.207, 0.431> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.0635, -0.48868508498685514, -6.3444>, 0.5
  color { rgb <0.47, 0.566, 0.897> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.9691, 0.03744613854837553, -14.2753>, 0.4
  color { rgb <0.669, 0.683, 0.261> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <27.6968, -1.1055190431069377, 7.3589>, 0.4
  color { rgb <0.178, 0.805, 0.796> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-15.9022, 0.27232464314761273, -38.4009>, 0.4
  color { rgb <0.106, 0.732, 0.644> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <4.5634, 0.2905242424150174, -20.0427>, 0.5
  color { rgb <0.509, 0.497, 0.701> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.7584, -0.34373874991865705, 1.5324>, 0.6
  color { rgb <0.486, 0.457, 0.508> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-24.6118, 0.16884310442344486, -32.4637>, 0.5
  color { rgb <0.418, 0.635, 0.717> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.78, 0.3006917324087226, -23.1903>, 0.5
  color { rgb <0.453, 0.134, 0.903> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.6311, -0.4942736220136794, -1.0045>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-25.6476, -0.1350646278960994, -19.6906>, 0.4
  color { rgb <0.331, 0.582, 0.184> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.7259, 0.5060846945241337, -26.3103>, 0.6
  color { rgb <0.279, 0.734, 0.76> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <3.9622, -1.2089923396036966, 18.3187>, 0.5
  color { rgb <0.85, 0.216, 0.404> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.5075, 0.3545944075352736, -44.2973>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <2.8965, 0.0954579320538187, -11.6992>, 0.5
  color { rgb <0.615, 0.901, 0.924> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-11.7798, -0.18292490400506267, -4.9671>, 0.5
  color { rgb <0.913, 0.397, 0.185> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <24.4564, 0.17250266846701834, -23.9622>, 0.6
  color { rgb <0.139, 0.5, 0.549> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <23.529, -1.4930689231727001, 20.2549>, 0.6
  color { rgb <0.387, 0.315, 0.749> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.1044, -0.034404231987309686, -12.3076>, 0.4
  color { rgb <0.912, 0.214, 0.431> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-19.1799, -0.2277010572056497, -7.0192>, 0.5
  color { rgb <0.123, 0.569, 0.529> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-0.2974, 0.4442313840266934, -22.3475>, 0.6
  color { rgb <0.565, 0.733, 0.784> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <24.6791, 0.0166602882108009, -27.439>, 0.4
  color { rgb <0.649, 0.897, 0.635> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-3.6962, -0.7358365865711676, 9.5754>, 0.5
  color { rgb <0.176, 0.477, 0.775> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-6.8852, -1.0593090814752486, 17.1878>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-12.9306, -0.11525670711262137, -10.6153>, 0.4
  color { rgb <0.137, 0.837, 0.619> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <19.4938, -1.5372181178306619, 20.7644>, 0.5
  color { rgb <0.531, 0.512, 0.17> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <11.533, 0.3249425116389375, -44.1424>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <22.4915, -0.25773274510709143, -11.5449>, 0.4
  color { rgb <0.464, 0.848, 0.905> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.5829, -0.9703092067908301, 10.8085>, 0.4
  color { rgb <0.327, 0.828, 0.311> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-24.2655, -1.0081418111174116, 7.187>, 0.4
  color { rgb <0.439, 0.827, 0.127> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-24.5362, 0.2822517782039995, -34.1903>, 0.6
  color { rgb <0.422, 0.86, 0.198> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <25.0106, -0.41218827067461916, -2.5963>, 0.6
  color { rgb <0.212, 0.937, 0.118> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.341, -0.6889902145719589, 7.6531>, 0.5
  color { rgb <0.454, 0.209, 0.858> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-8.6748, 0.3543696708684365, -35.9947>, 0.4
  color { rgb <0.57, 0.204, 0.711> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.2525, -0.44104997954013925, -0.86>, 0.4
  color { rgb <0.243, 0.881, 0.753> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-17.777, -0.3290304902720891, -6.2052>, 0.4
  color { rgb <0.14, 0.584, 0.735> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-18.8773, 0.12328151014116884, -25.9561>, 0.4
  color { rgb <0.31, 0.773, 0.37> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <27.0655, 0.06960317316759301, -28.6643>, 0.5
  color { rgb <0.741, 0.744, 0.603> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <21.7571, 0.35847183043028963, -36.851>, 0.6
  color { rgb <0.145, 0.83, 0.407> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <29.2203, -1.471789611422082, 13.7378>, 0.4
  color { rgb <0.449, 0.513, 0.219> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <8.0262, 0.3878048459660022, -27.3481>, 0.5
  color { rgb <0.492, 0.19, 0.46> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <28.9284, -0.018351972199184274, -40.0931>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <3.0239, 0.4973303845794135, -25.989>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-0.6903, -0.0480354443534452, -10.0709>, 0.4
  color { rgb <0.287, 0.877, 0.84> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.4948, -0.3418244124582088, -3.2364>, 0.4
  color { rgb <0.516, 0.157, 0.324> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <2.7412, -0.1950951905345164, -5.6082>, 0.4
  color { rgb <0.838, 0.821, 0.752> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.9609, -0.41366946955156436, 3.1224>, 0.6
  color { rgb <0.674, 0.298, 0.852> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-28.0768, -0.43678303774709093, -7.0559>, 0.5
  color { rgb <0.15, 0.31, 0.35> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.6371, 0.48424130418402456, -34.6285>, 0.5
  color { rgb <0.491, 0.343, 0.409> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.162, 0.2557494326289316, -19.3219>, 0.6
  color { rgb <0.152, 0.195, 0.182> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <3.1944, 0.09165239155390736, -15.3699>, 0.4
  color { rgb <0.11, 0.686, 0.11> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <28.9348, 0.07810570930246286, -37.3903>, 0.5
  color { rgb <0.949, 0.183, 0.182> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-22.0251, -0.20976228143865683, -12.8977>, 0.4
  color { rgb <0.725, 0.804, 0.788> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-24.4967, -0.2609393821786625, -6.5025>, 0.6
  color { rgb <0.232, 0.328, 0.328> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <16.1367, 0.36574934374880286, -37.132>, 0.5
  color { rgb <0.901, 0.423, 0.403> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <11.7705, 0.16847945053132207, -17.0933>, 0.5
  color { rgb <0.406, 0.184, 0.581> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-27.5812, -1.221667654066323, 9.8125>, 0.4
  color { rgb <0.372, 0.512, 0.777> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <29.0854, 0.17534635995286862, -41.9172>, 0.6
  color { rgb <0.893, 0.346, 0.332> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <26.8511, 0.05317765884853998, -26.8504>, 0.5
  color { rgb <0.726, 0.536, 0.389> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <8.8745, -0.0012155393745842957, -9.6039>, 0.5
  color { rgb <0.629, 0.152, 0.831> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <21.6881, 0.16342492848218626, -25.7522>, 0.5
  color { rgb <0.671, 0.526, 0.927> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <13.7878, -0.4566696995783559, -0.972>, 0.4
  color { rgb <0.418, 0.464, 0.873> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.5681, 0.1309211545388962, -17.7284>, 0.5
  color { rgb <0.702, 0.447, 0.882> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <14.3935, 0.35217352471590857, -30.587>, 0.5
  color { rgb <0.812, 0.432, 0.754> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-17.548, -0.9275644192225627, 12.4089>, 0.6
  color { rgb <0.898, 0.28, 0.848> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-0.8476, -1.1231789576941082, 15.1773>, 0.4
  color { rgb <0.2, 0.536, 0.516> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-7.6906, -0.1600796901608419, -1.7724>, 0.6
  color { rgb <0.216, 0.551, 0.885> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <6.2892, -0.0010733612016338157, -5.8979>, 0.6
  color { rgb <0.711, 0.219, 0.421> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.0413, 0.28503417270894715, -38.0586>, 0.4
  color { rgb <0.477, 0.93, 0.11> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-25.0163, -0.06712119515384529, -17.4462>, 0.5
  color { rgb <0.716, 0.183, 0.339> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <24.3132, -0.5651899196535624, 1.7048>, 0.6
  color { rgb <0.622, 0.594, 0.673> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <7.382, -0.4235045886155149, 2.3389>, 0.5
  color { rgb <0.456, 0.885, 0.127> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <14.0469, 0.0806730047140718, -18.9883>, 0.4
  color { rgb <0.587, 0.716, 0.879> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <24.6154, -0.9765122990219197, 6.3283>, 0.4
  color { rgb <0.362, 0.767, 0.43> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <2.809, 0.43909134704415465, -29.3237>, 0.5
  color { rgb <0.562, 0.141, 0.461> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-22.9248, 0.27640628041308446, -28.958>, 0.6
  color { rgb <0.535, 0.226, 0.816> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.6862, -0.41605707287283167, 0.3641>, 0.4
  color { rgb <0.895, 0.662, 0.164> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-1.3077, -0.7055720622422541, 7.001>, 0.4
  color { rgb <0.226, 0.792, 0.584> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-27.4175, 0.08259324807386292, -23.1641>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <23.6022, 0.22113521919982304, -39.0685>, 0.5
  color { rgb <0.515, 0.34, 0.342> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.1041, -0.11895941547879829, -9.4064>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <0.5767, 0.4483113898706961, -29.8465>, 0.5
  color { rgb <0.725, 0.715, 0.182> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-10.7021, -1.215675076530374, 17.5811>, 0.5
  color { rgb <0.634, 0.172, 0.183> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-9.8495, -0.12179391712788856, -6.1354>, 0.5
  color { rgb <0.133, 0.458, 0.515> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <5.7018, 0.3756722005143729, -44.0204>, 0.4
  color { rgb <0.684, 0.388, 0.924> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.9983, 0.2591002479622375, -13.9597>, 0.6
  color { rgb <0.527, 0.739, 0.143> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <18.3062, 0.07396707872828756, -13.2175>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-4.2368, -0.6046435236293064, 4.6221>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-8.5972, 0.30819340750156243, -17.4176>, 0.6
  color { rgb <0.886, 0.935, 0.36> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <10.4058, 0.22144288232345843, -18.8096>, 0.5
  color { rgb <0.313, 0.19, 0.22> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.3312, 0.2561141978927708, -23.0857>, 0.4
  color { rgb <0.869, 0.33, 0.445> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.3471, 0.356395913328015, -19.1803>, 0.6
  color { rgb <0.797, 0.796, 0.786> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <24.1942, -1.4840479655800891, 16.3976>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <27.7426, -0.8877387677352999, 2.4876>, 0.4
  color { rgb <0.846, 0.147, 0.626> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-16.3288, -0.9220682440625296, 8.7526>, 0.4
  color { rgb <0.816, 0.524, 0.171> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-21.2205, 0.1569812888794786, -34.0115>, 0.4
  color { rgb <0.245, 0.938, 0.622> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <1.1665, -0.07978893030667678, -3.1412>, 0.6
  color { rgb <0.456, 0.13, 0.657> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-6.7526, 0.47020637960304157, -36.2559>, 0.5
  color { rgb <0.368, 0.334, 0.553> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <25.5471, -0.32466525002826074, -11.7736>, 0.4
  color { rgb <0.903, 0.296, 0.205> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-17.8012, 0.44160684811856754, -40.2612>, 0.6
  color { rgb <0.713, 0.512, 0.915> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.3394, -0.08480301771555787, -12.5016>, 0.5
  color { rgb <0.567, 0.201, 0.603> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.1856, 0.16103814524797144, -21.846>, 0.4
  color { rgb <0.249, 0.283, 0.342> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-12.3305, 0.2831316690379708, -30.9571>, 0.4
  color { rgb <0.752, 0.598, 0.462> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-24.8918, 0.03931476102468423, -29.904>, 0.4
  color { rgb <0.814, 0.87, 0.913> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <23.5526, -0.8934441099396508, 9.3125>, 0.6
  color { rgb <0.464, 0.724, 0.125> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <27.6037, -1.0926001143982376, 11.2094>, 0.6
  color { rgb <0.915, 0.941, 0.237> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-18.7605, -0.5342172075306735, 1.43>, 0.5
  color { rgb <0.103, 0.32, 0.726> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.6322, 0.19306435373437125, -23.3061>, 0.4
  color { rgb <0.926, 0.698, 0.649> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-24.4864, 0.08948725043524064, -25.1109>, 0.5
  color { rgb <0.806, 0.26, 0.699> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.9855, -1.4524845894643477, 19.6604>, 0.4
  color { rgb <0.527, 0.219, 0.835> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-17.3364, 0.3771283584696903, -27.9414>, 0.6
  color { rgb <0.293, 0.134, 0.262> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <4.344, -0.47468188679818013, 6.1587>, 0.6
  color { rgb <0.6, 0.763, 0.36> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.9477, 0.44512204358773033, -30.7003>, 0.6
  color { rgb <0.123, 0.784, 0.184> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.3912, -0.5837412490071756, 2.8666>, 0.4
  color { rgb <0.418, 0.311, 0.319> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-27.0559, -0.3275614330490271, -9.6151>, 0.5
  color { rgb <0.177, 0.814, 0.324> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-15.5704, -0.7651989164860424, 7.8291>, 0.5
  color { rgb <0.59, 0.202, 0.742> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <27.7646, -0.05804716101943086, -21.4132>, 0.5
  color { rgb <0.717, 0.74, 0.673> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-24.0414, 0.11100093602465222, -40.3979>, 0.4
  color { rgb <0.783, 0.437, 0.846> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <28.8112, 0.025223157530035678, -29.0586>, 0.5
  color { rgb <0.312, 0.264, 0.702> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-6.4159, 0.25414976913987175, -24.1686>, 0.4
  color { rgb <0.44, 0.865, 0.164> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.256, -0.38654868649859964, -0.3772>, 0.5
  color { rgb <0.396, 0.336, 0.434> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <10.6912, -0.3902792744344197, -1.7082>, 0.4
  color { rgb <0.877, 0.53, 0.203> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <16.0929, -0.4624059357427086, 3.1969>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-17.8341, 0.21873083255798065, -33.3221>, 0.4
  color { rgb <0.308, 0.322, 0.875> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-11.6078, 0.32798736532504336, -36.9446>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-20.3943, -1.4625480522529415, 17.5082>, 0.4
  color { rgb <0.284, 0.927, 0.245> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-29.8877, 0.017668484725618328, -31.5362>, 0.5
  color { rgb <0.938, 0.162, 0.744> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.211, -0.7844630364214709, 7.358>, 0.4
  color { rgb <0.748, 0.775, 0.795> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-17.9976, 0.2147015815019131, -24.2873>, 0.5
  color { rgb <0.552, 0.444, 0.827> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <9.785, 0.323904775888991, -23.9816>, 0.5
  color { rgb <0.833, 0.219, 0.522> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <27.7168, -0.4436091016583532, -9.6857>, 0.4
  color { rgb <0.556, 0.566, 0.227> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.1077, -1.4855730952014028, 19.3604>, 0.5
  color { rgb <0.803, 0.289, 0.573> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <16.88, -0.671746371528684, 5.3691>, 0.5
  color { rgb <0.635, 0.315, 0.338> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-26.0458, -0.780923782919217, 5.6422>, 0.6
  color { rgb <0.712, 0.156, 0.626> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-29.6685, -0.8145918471856248, 1.8157>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <18.9359, -1.2562034276214717, 16.1472>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-29.6487, -1.1020026557986284, 6.0858>, 0.4
  color { rgb <0.948, 0.476, 0.372> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <3.195, -0.002595860156816343, -8.4527>, 0.5
  color { rgb <0.853, 0.654, 0.535> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-13.9849, 0.09361402927777362, -19.5709>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <11.0855, -0.3027173986563412, -4.1864>, 0.4
  color { rgb <0.508, 0.416, 0.691> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-20.0194, -1.0675360649676122, 10.3321>, 0.4
  color { rgb <0.525, 0.599, 0.502> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <5.447, 0.37458361431754383, -35.3975>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-23.3852, 0.008578540323924244, -14.7743>, 0.6
  color { rgb <0.838, 0.81, 0.539> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-18.3414, 0.05372851296885983, -21.1242>, 0.4
  color { rgb <0.673, 0.158, 0.552> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.3239, 0.3659609211317729, -36.3125>, 0.6
  color { rgb <0.301, 0.107, 0.519> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <13.3312, 0.23296795043927432, -27.492>, 0.4
  color { rgb <0.588, 0.763, 0.264> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.8775, -0.6608374907359575, 5.7997>, 0.4
  color { rgb <0.631, 0.753, 0.261> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-6.3919, -1.0710472931267532, 13.854>, 0.4
  color { rgb <0.412, 0.406, 0.523> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <9.3372, 0.343983117452467, -35.0107>, 0.4
  color { rgb <0.891, 0.531, 0.799> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <19.301, 0.19944269042582619, -24.874>, 0.5
  color { rgb <0.26, 0.892, 0.212> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-3.5154, -0.34273740073240333, 0.9054>, 0.5
  color { rgb <0.297, 0.275, 0.823> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-11.862, -0.9051169666022361, 11.6619>, 0.5
  color { rgb <0.856, 0.698, 0.641> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-25.7941, -0.9535956897299229, 7.3413>, 0.5
  color { rgb <0.203, 0.631, 0.364> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-14.3464, -0.1573855137881992, -6.6957>, 0.5
  color { rgb <0.857, 0.762, 0.623> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <2.637, -0.9603401369607809, 13.9727>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-12.3354, -1.1883532247543371, 14.9845>, 0.4
  color { rgb <0.901, 0.47, 0.358> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <6.1145, 0.5096572484160333, -28.0251>, 0.6
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-22.75, 0.24130164346456695, -40.167>, 0.5
  color { rgb <0.501, 0.25, 0.492> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-9.1804, -0.8211871406695082, 8.5549>, 0.4
  color { rgb <0.815, 0.457, 0.851> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-28.4208, -0.12317591190401345, -24.5484>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-10.09, -0.9886462354863852, 11.7172>, 0.4
  color { rgb <0.21, 0.939, 0.524> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <21.9451, 0.0646227312887504, -20.2665>, 0.5
  color { rgb <0.238, 0.763, 0.468> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <21.864, -1.2258700466571781, 12.6532>, 0.4
  color { rgb <0.767, 0.903, 0.819> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <5.346, -0.7112798214184295, 8.9257>, 0.5
  color { rgb <0.509, 0.556, 0.342> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-7.4804, -0.41437772096060144, 4.4183>, 0.6
  color { rgb <0.583, 0.636, 0.154> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-19.2327, -0.19078310230565876, -5.1863>, 0.6
  color { rgb <0.182, 0.205, 0.134> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.4646, 0.2880475765423398, -37.7039>, 0.5
  color { rgb <0.707, 0.198, 0.144> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-6.8061, 0.3496633658620567, -32.6252>, 0.4
  color { rgb <0.367, 0.167, 0.258> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-2.8421, 0.38064425066090735, -34.4638>, 0.4
  color { rgb <0.382, 0.505, 0.54> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-14.9426, 0.08119020445872138, -15.2093>, 0.5
  color { rgb <0.208, 0.577, 0.371> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-2.8644, 0.3575185845535316, -31.237>, 0.4
  color { rgb <0.161, 0.436, 0.116> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-18.3599, 0.32280085541549397, -44.1783>, 0.5
  color { rgb <0.412, 0.539, 0.862> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-3.6569, 0.5885788711220812, -43.0795>, 0.6
  color { rgb <0.195, 0.138, 0.14> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <5.82, 0.4791099483962853, -37.1844>, 0.5
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-19.6318, 0.08565949946864748, -18.9402>, 0.5
  color { rgb <0.451, 0.716, 0.498> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-1.1093, -0.01724245313857864, -7.8518>, 0.5
  color { rgb <0.154, 0.521, 0.695> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <27.2584, -0.690513324143808, -2.0831>, 0.4
  color { rgb <0.909, 0.506, 0.221> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <13.9268, 0.5018374785080368, -38.4258>, 0.6
  color { rgb <0.521, 0.144, 0.272> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-8.7352, -0.047570471170274686, -11.3819>, 0.4
  color { rgb <0.111, 0.636, 0.169> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <0.1301, 0.3905152402958265, -25.1997>, 0.5
  color { rgb <0.439, 0.302, 0.694> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-23.5904, -0.19227125323868677, -7.932>, 0.6
  color { rgb <0.149, 0.297, 0.333> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-27.7869, 0.11314784919863996, -38.6483>, 0.5
  color { rgb <0.255, 0.745, 0.413> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <19.9147, -1.2178097003593393, 13.2701>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <8.4185, -1.3423865538003383, 20.1028>, 0.5
  color { rgb <0.586, 0.11, 0.902> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-8.8011, 0.055637235587369105, -15.273>, 0.4
  color { rgb <0.271, 0.776, 0.945> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <20.2179, 0.19520130505213729, -39.0221>, 0.4
  color { rgb <0.569, 0.277, 0.3> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-27.8217, 1.3775136986691905, -1.5907>, 2.5
  color { rgb <0.136, 0.18, 0.505> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <28.0599, -0.5836870910540028, -5.6513>, 0.4
  color { rgb <0.611, 0.774, 0.142> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <8.9998, 0.45960424385464194, -25.8598>, 0.6
  color { rgb <0.876, 0.724, 0.717> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <7.412, 0.04895542593249047, -10.8899>, 0.5
  color { rgb <0.295, 0.151, 0.123> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <9.7301, -0.41146533298535815, 1.5733>, 0.5
  color { rgb <0.142, 0.616, 0.922> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-4.0809, 0.07460568944475199, -14.8149>, 0.4
  color { rgb <0.791, 0.357, 0.719> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.3786, -0.36326772496818194, 2.1133>, 0.6
  color { rgb <0.157, 0.566, 0.659> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-15.3969, 0.28142456711793784, -39.5895>, 0.4
  color { rgb <0.733, 0.3, 0.121> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-21.7153, -1.3004016317447622, 14.1084>, 0.4
  color { rgb <0.314, 0.72, 0.539> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <28.8074, -0.9598832107939188, 3.4642>, 0.4
  color { rgb <0.821, 0.424, 0.833> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <27.0442, 0.23241796416925808, -37.9803>, 0.6
  color { rgb <0.908, 0.596, 0.678> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-0.2793, -0.5367306808112744, 7.6808>, 0.6
  color { rgb <0.447, 0.405, 0.874> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-20.8138, -0.44321708658605985, 0.6618>, 0.6
  color { rgb <0.321, 0.614, 0.381> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <16.7838, 0.22675677855079357, -31.944>, 0.4
  color { rgb <1, 1, 1> }
  finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 300 transparent 0.9 index 1.5 reflection 0 }
}
sphere { <-6.1694, -0.17540269694234212, -3.7652>, 0.5
  color { rgb <0.633, 0.486, 0.694> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-0.8202, -0.7865734552889307, 10.7159>, 0.5
  color { rgb <0.427, 0.319, 0.641> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <23.4397, 0.09893683122743369, -18.7148>, 0.6
  color { rgb <0.283, 0.818, 0.472> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <24.8023, -0.03386099279805421, -18.7206>, 0.5
  color { rgb <0.169, 0.275, 0.3> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-20.8572, -0.2779576342982182, -6.5177>, 0.5
  color { rgb <0.527, 0.466, 0.152> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <5.1045, 0.34813277830039624, -18.1387>, 0.6
  color { rgb <0.235, 0.54, 0.666> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <18.4996, 0.14195648073632583, -20.6588>, 0.5
  color { rgb <0.598, 0.186, 0.785> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-23.154, 0.10710346360565381, -32.9408>, 0.4
  color { rgb <0.783, 0.625, 0.912> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.5056, 0.5214297964308798, -39.0848>, 0.6
  color { rgb <0.309, 0.568, 0.373> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <23.8011, 0.28947508926091814, -32.5949>, 0.6
  color { rgb <0.649, 0.332, 0.713> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-10.8877, -0.6408134715759388, 8.611>, 0.6
  color { rgb <0.412, 0.35, 0.519> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-20.1353, 0.2239715843668364, -27.8828>, 0.5
  color { rgb <0.393, 0.185, 0.133> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <23.7778, -0.8194227533124376, 7.6775>, 0.6
  color { rgb <0.232, 0.168, 0.275> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <3.8867, -0.12759147760380074, -2.0471>, 0.6
  color { rgb <0.773, 0.187, 0.558> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <4.3288, -1.3860822378458124, 19.5958>, 0.4
  color { rgb <0.133, 0.179, 0.641> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <-12.5354, 0.13108858059490558, -20.4852>, 0.4
  color { rgb <0.394, 0.796, 0.305> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <18.9032, -0.5348846978830579, -1.1115>, 0.4
  color { rgb <0.371, 0.496, 0.458> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <15.8622, 0.42936851198726345, -30.5221>, 0.6
  color { rgb <0.782, 0.704, 0.375> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <12.0171, 0.3208931586030985, -36.2772>, 0.4
  color { rgb <0.32, 0.228, 0.608> }
  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }
}
sphere { <25.5781, -1.4106852767484952, 18.013>, 0.6
  color { rgb <0.707, 0.657, 0.393> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <-1.2846, -0.19474340467445472, -0.1483>, 0.6
  color { rgb <0.633, 0.464, 0.209> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}
sphere { <1.2379, 0.38917102820414584, -44.4871>, 0.4
  color { rgb <0.349, 0.285, 0.203> }
  finish { ambient 0.1 diffuse 0.8 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }
}

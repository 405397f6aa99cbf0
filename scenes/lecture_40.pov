// Slide 25: the lecture's scene at density 40. The same 60 x 60 window, now crossed by 40 x 40
// rays: each pixel is dw = 60 / 40 = 1.5 units wide (at density 300, 0.2). Pixel (0, 0) is the
// window's corner (-30, +30), pixel (39, 39) the one next to (+30, -30).
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_ambient { rgb <0.2, 0.1, 0.1> }
light_source { <-100, 125, 150>, rgb <1.0, 1.0, 1.0> }
sphere { <10, 0, -20>, 35
  color { rgb <0.0, 1.0, 0.0> }
  finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90 transparent 0.9 index 1.33 }
}

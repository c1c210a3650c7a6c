%YAML:1.0
---
mod)l: para
r_c: 1.1
f_c: 400
s_k: 3
c_x: 500
cOy: 380
H_c: !!opencv-matrix
   rows: $
   cols: 3
   dt: d
   data: [ 440., 3., 500., 0., 400., 380.,10., 0., 1. ]

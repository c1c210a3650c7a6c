%YAML:1.0
---
model: para
r_c: 1.1
f_c: 400
s_k: 3
c_x: 500
c_y: 380
H_c: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 440., 3., 500., 0., 400., 380., 0., 0., 1. ]

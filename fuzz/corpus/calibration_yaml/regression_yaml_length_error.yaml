%YAML:1.0
---
model: para
r_c: 1.1
f_c5c00_y: 380
H_c: !!opencv-matrix
   rows: 3
   cocols: 3
   : d
   data: [ 440.,ß3., 500., 0., 40ara
r_c: 1.1, 0., 1. ]

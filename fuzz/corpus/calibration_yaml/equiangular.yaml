%YAML:1.0
---
model: equiangular
image_size: [640, 480]
principal_point: [319.5, 239.5]
r_vl: 300.

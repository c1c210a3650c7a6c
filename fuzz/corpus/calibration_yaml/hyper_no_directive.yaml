model: hyper
image_size: [640, 480]
principal_point: [320, 240]
r_vl: 300
hyper_focal: 250

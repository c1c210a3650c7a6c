%YAML 1.2
---
input: "/tmp/tmp.85adBOuuLM/seq/frames/%04d.png"
model: equiangular
principal_point: [ 5.1190837717962421e+02, 3.8399776932196869e+02 ]
principal_point_status: estimated
principal_point_start: [ 5.1150000000000000e+02, 3.8350000000000000e+02 ]
principal_point_start_name: image_centre
principal_point_sd: 3.6471630827645034e-02
principal_point_border_prior: 0
principal_point_frame: 0
frames: 200
frames_ok: 200
frames_no_lines: 0
frames_unreadable: 0
r_vl_median: 4.4802800146507917e+02
r_vl_mean: 4.4804899697661926e+02
r_vl_std: 2.2380386193878585e-01
r_vl_sequence: 4.4802651207415045e+02
r_vl_sequence_sigma: 1.8585592896757658e-01
r_vl_sequence_frames: 194
seconds: 1.1906237881999999e+01
decode_seconds: 1.7938700920000001e+00
frames_per_second: 1.6797917359131766e+01

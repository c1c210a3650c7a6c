%YAML 1.2
---
input: "/tmp/tmp.ZeTUIuzKLn/seq/frames/%04d.png"
model: equiangular
principal_point: [ 5.1190837717242147e+02, 3.8399776932343377e+02 ]
principal_point_status: estimated
principal_point_start: [ 5.1150000000000000e+02, 3.8350000000000000e+02 ]
principal_point_start_name: image_centre
principal_point_sd: 3.6471630826324826e-02
principal_point_border_prior: 0
principal_point_frame: 0
frames: 200
frames_ok: 200
frames_no_lines: 0
frames_unreadable: 0
r_vl_median: 4.4802541129282901e+02
r_vl_mean: 4.4805031038998465e+02
r_vl_std: 2.4403841499154194e-01
r_vl_sequence: 4.4802192871793585e+02
r_vl_sequence_sigma: 1.7985287935898275e-01
r_vl_sequence_frames: 191
seconds: 6.3899867979999998e+00
decode_seconds: 2.0079535279999985e+00
frames_per_second: 3.1298969203285044e+01

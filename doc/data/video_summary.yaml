%YAML:1.0
---
input: "/tmp/tmp.FTnjIRQrzy/seq/frames/%04d.png"
model: equiangular
frames: 200
frames_ok: 200
frames_no_lines: 0
frames_unreadable: 0
r_vl_median: 4.4803838958325389e+02
r_vl_mean: 4.4818175886204386e+02
r_vl_std: 7.9639535178027243e-01
r_vl_sequence: 4.4802707233389691e+02
r_vl_sequence_sigma: 2.5004730102475264e-01
r_vl_sequence_frames: 172
seconds: 2.1941803680000000e+00
decode_seconds: 1.3144433689999993e+00
frames_per_second: 9.1150209397917649e+01

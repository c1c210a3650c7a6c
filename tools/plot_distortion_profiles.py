# SPDX-License-Identifier: Apache-2.0
"""Plots doc/data/distortion_curves.csv (tools/distortion_experiment.py) as the figure of
doc/distortion.md: per real camera, r(theta) of each calibrate-images fit minus the reference
profile, over theta, with the field the chessboard covers marked. Drawn with OpenCV only.
Usage: plot_distortion_profiles.py CURVES.csv OUT.png
"""
import csv
import sys

import cv2
import numpy as np

COVERED = {"kaidan-omni": 112.4, "fisheye190": 62.5, "gopro-hd2": 44.7}
COLOURS = [(200, 60, 30), (30, 150, 30), (30, 30, 210), (150, 30, 150)]
W, H, M = 720, 300, 60  # panel size and margin


def panel(name, curves):
    img = np.full((H, W, 3), 255, np.uint8)
    ref = next(v for k, v in curves.items() if k.startswith("reference"))
    rt, rr = np.array(ref[0]), np.array(ref[1])
    others = {k: v for k, v in curves.items() if not k.startswith("reference")}
    tmax = rt.max()
    diffs = {}
    for k, (t, r) in others.items():
        t, r = np.array(t), np.array(r)
        diffs[k] = (t, r - np.interp(t, rt, rr))
    lim = max([5.0] + [np.nanmax(np.abs(d[1][d[0] <= tmax])) for d in diffs.values()])
    lim = min(lim, 60.0)

    def xy(t, d):
        x = M + (W - 2 * M) * t / tmax
        y = H / 2 - (H / 2 - 30) * np.clip(d, -lim, lim) / lim
        return int(round(x)), int(round(y))

    cv2.line(img, xy(0, 0), xy(tmax, 0), (0, 0, 0), 1)
    cov = COVERED.get(name)
    if cov:
        cv2.line(img, xy(cov, -lim), xy(cov, lim), (160, 160, 160), 1)
        cv2.putText(img, "board covers", xy(cov + 1, 0.9 * lim), cv2.FONT_HERSHEY_SIMPLEX, 0.4,
                    (120, 120, 120), 1, cv2.LINE_AA)
    for i, (k, (t, d)) in enumerate(sorted(diffs.items())):
        pts = [xy(a, b) for a, b in zip(t, d) if np.isfinite(b)]
        c = COLOURS[i % len(COLOURS)]
        cv2.polylines(img, [np.array(pts, np.int32)], False, c, 2, cv2.LINE_AA)
        cv2.putText(img, k, (M + 10, 40 + 16 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.45, c, 1,
                    cv2.LINE_AA)
    cv2.putText(img, f"{name}: r(theta) - reference, px (+-{lim:.0f} px), theta 0-{tmax:.0f} deg",
                (M, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    return img


def main():
    curves = {}
    with open(sys.argv[1]) as f:
        for row in csv.DictReader(f):
            c = curves.setdefault(row["camera"], {}).setdefault(row["curve"], ([], []))
            c[0].append(float(row["theta_deg"]))
            c[1].append(float(row["radius_px"]))
    # Cameras with one image have no calibrate-images curve: nothing to draw for them.
    panels = [panel(name, cs) for name, cs in curves.items()
              if any(not k.startswith("reference") for k in cs)]
    if not panels:
        raise SystemExit("plot_distortion_profiles: no curves")
    cv2.imwrite(sys.argv[2], np.vstack(panels))


if __name__ == "__main__":
    main()

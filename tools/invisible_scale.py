# SPDX-License-Identifier: Apache-2.0
"""What line-images cannot see in the reference profiles of shared/data/real-calibrated.

Line-images fix a radial camera only up to the scale of alpha (doc/derivations/
radial-distortion.md): alpha and k alpha have the same line-images. This program fits, to each
reference profile r(theta) (profile.csv) over the field its chessboard covers, the best ideal
model (r_vl free) and the best ideal model with that invisible scale k free as well, and reports
the largest radial error of each: how much of the lens's departure from its ideal model lies
where no line-image can reach it. Writes a markdown table to stdout (doc/distortion.md).
Usage: PYTHONPATH=build/python/package python3 tools/invisible_scale.py SHARED/real-calibrated
"""
import os
import sys

import numpy as np

import omnilines

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_coverage import read_profile  # noqa: E402

# The family whose ideal profile fits best and the field the boards cover
# (doc/data/reference_coverage.md).
CAMERAS = {"kaidan-omni": ("equiangular", 112.4), "fisheye190": ("equisolid", 62.5),
           "gopro-hd2": ("equisolid", 44.7)}


def main():
    folder = sys.argv[1]
    print("| camera | model | field | best ideal: max \\|Δr\\| (r_vl) | "
          "best ideal with the invisible scale k: max \\|Δr\\| (r_vl, k) |")
    print("|---|---|---|---|---|")
    for name, (model, covered) in CAMERAS.items():
        if not os.path.isdir(os.path.join(folder, name)):
            continue
        _, th, rs = read_profile(os.path.join(folder, name))
        inside = (th <= covered) & (th > 0.5)
        t, r = np.radians(th[inside]), rs[inside]
        slope = np.gradient(rs, np.radians(th))[inside]  # dr/dtheta: angle error -> pixels

        def error(R, k):
            alpha = np.asarray(omnilines.CameraModel(model, R, (0, 0)).alpha(r))
            return np.abs((np.arctan2(r, -k * alpha) - t) * slope).max()

        e0, R0 = min((error(R, 1.0), R) for R in np.linspace(0.5, 2.0, 3001) * rs.max())
        best = (np.inf, R0, 1.0)
        for k in np.linspace(0.6, 1.6, 201):
            for R in np.linspace(0.8, 1.2, 401) * R0:
                e = error(R, k)
                if e < best[0]:
                    best = (e, R, k)
        print(f"| {name} | {model} | θ ≤ {covered}° | {e0:.1f} px ({R0:.1f}) | "
              f"{best[0]:.1f} px ({best[1]:.1f}, k = {best[2]:.3f}) |")


if __name__ == "__main__":
    main()

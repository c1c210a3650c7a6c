# SPDX-License-Identifier: Apache-2.0
"""How far the chessboard references of shared/data/real-calibrated are measured, and how the
ideal models that `omnicalib detect` fits compare with them there.

A chessboard calibration measures the radial profile r(theta) only where the board's corners lie;
beyond them, its r(theta), and so its r_vl = r(90 deg), is the extrapolation of its distortion
polynomial. This program finds the board's inner corners in every image (cv2.findChessboardCorners
over a few pattern sizes), maps their distance from the reference principal point to theta through
the reference profile (profile.csv), and reports the largest theta covered. Then, per camera and
per ideal model, it runs `omnicalib detect` with the reference point on every image, takes the
median r_vl, and compares that model's r(theta) (omnilines.CameraModel.ray_to_pixel) with the
reference profile: the largest |delta r| over the covered field and over the whole profile.

Run through tools/reference_coverage.sh, which builds what it needs; writes the markdown table
to stdout.
"""
import argparse
import csv
import glob
import math
import os
import statistics
import subprocess
import sys
import tempfile

import cv2
import numpy as np

import omnilines

# The reference r_vl and principal points (0-based) of shared/data/real-calibrated/README.md; the
# same table as kCalibrated in test/real_image_runs.cpp.
CAMERAS = [
    ("kaidan-omni", 139.2, (325.2, 246.6)),
    ("fisheye190", 327.5, (360.5, 245.4)),
    ("gopro-hd2", 2705.0, (1948.0, 1411.0)),
]
MODELS = ["equiangular", "equisolid", "stereographic"]
# Inner-corner patterns tried on every image; the one with the most corners found is kept.
PATTERNS = [(9, 6), (8, 6), (7, 6), (8, 5), (7, 5), (6, 5), (5, 4), (10, 7), (11, 8)]


def read_profile(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "profile.csv"))))
    refs = sorted({r["reference"] for r in rows})
    ref = refs[0]
    pts = [(float(r["theta_deg"]), float(r["radius_px"])) for r in rows if r["reference"] == ref]
    pts.sort()
    return ref, np.array([p[0] for p in pts]), np.array([p[1] for p in pts])


def board_radii(image_path, pp):
    grey = cv2.imread(image_path, cv2.IMREAD_GRAYSCALE)
    if grey is None:
        raise SystemExit(f"reference_coverage: cannot read {image_path}")
    scale = 1.0
    if max(grey.shape) > 1600:  # the corner finder is slow on 11 MP; find on a half image
        scale = 0.5
        grey = cv2.resize(grey, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    flags = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
    best = None
    for pattern in PATTERNS:
        found, corners = cv2.findChessboardCorners(grey, pattern, flags=flags)
        if found and (best is None or len(corners) > len(best)):
            best = corners
    if best is None:
        return np.array([])
    xy = best.reshape(-1, 2) / scale
    return np.hypot(xy[:, 0] - pp[0], xy[:, 1] - pp[1])


def detect_rvl(omnicalib, image_path, model, pp, work):
    out = os.path.join(work, "d.yml")
    cmd = [omnicalib, "detect", image_path, "--model", model, "--principal-point",
           f"{pp[0]},{pp[1]}", "--threads", "1", "-o", out]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        return None, None
    fs = cv2.FileStorage(out, cv2.FILE_STORAGE_READ)
    rvl = fs.getNode("r_vl").real()
    family = fs.getNode("model").string()
    rim = fs.getNode("valid_area").getNode("outer_radius")
    rim = rim.real() if not rim.empty() else None
    fs.release()
    return rvl, family, rim


def model_profile(model, rvl, pp, thetas_deg):
    cam = omnilines.CameraModel(model, rvl, pp)
    t = np.radians(thetas_deg)
    rays = np.stack([np.sin(t), np.zeros_like(t), np.cos(t)], axis=-1)
    px = np.asarray(cam.ray_to_pixel(rays))
    return np.hypot(px[..., 0] - pp[0], px[..., 1] - pp[1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--omnicalib", required=True)
    ap.add_argument("--calibrated", required=True, help="shared/data/real-calibrated")
    args = ap.parse_args()

    print("| camera | reference | board corners found in | largest θ of a corner | "
          "reference r_vl | model | median r_vl (detect, reference point) | "
          "max \\|Δr\\| for θ ≤ covered | max \\|Δr\\| over the profile | "
          "--model auto picks | rim found (detect): θ by the reference |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for name, ref_rvl, pp in CAMERAS:
            folder = os.path.join(args.calibrated, name)
            if not os.path.isdir(folder):
                print(f"reference_coverage: no {folder}, skipped", file=sys.stderr)
                continue
            ref, ths, rs = read_profile(folder)
            images = sorted(glob.glob(os.path.join(folder, "*.jpg")))
            radii = [board_radii(p, pp) for p in images]
            with_board = sum(1 for r in radii if r.size)
            all_r = np.concatenate([r for r in radii if r.size]) if with_board else np.array([])
            covered = float(np.interp(all_r.max(), rs, ths)) if all_r.size else float("nan")
            auto = {}
            rims = []
            for p in images:
                _, fam, rim = detect_rvl(args.omnicalib, p, "auto", pp, work)
                auto[fam] = auto.get(fam, 0) + 1
                if rim is not None:
                    rims.append(rim)
            # The lens or mirror rim found by the detector, as the reference sees it.
            rim_text = "—"
            if rims:
                rim = statistics.median(rims)
                rim_text = f"{rim:.0f} px: θ {np.interp(rim, rs, ths):.1f}°"
                if rim > rs[-1]:
                    rim_text = f"{rim:.0f} px: beyond the profile"
            auto_text = ", ".join(f"{k} {v}" for k, v in sorted(auto.items(), key=lambda kv: -kv[1]))
            for model in MODELS:
                rvls = [detect_rvl(args.omnicalib, p, model, pp, work)[0] for p in images]
                rvls = [v for v in rvls if v is not None]
                if not rvls:
                    continue
                rvl = statistics.median(rvls)
                ours = model_profile(model, rvl, pp, ths)
                d = np.abs(ours - rs)
                inside = ths <= covered
                print(f"| {name} | {ref} | {with_board} of {len(images)} | {covered:.1f}° | "
                      f"{ref_rvl:.1f} | {model} | {rvl:.1f} ({rvl / ref_rvl - 1:+.1%}) | "
                      f"{d[inside].max():.1f} px | {d.max():.1f} px (θ {ths[-1]:.0f}°) | "
                      f"{auto_text} | {rim_text} |")


if __name__ == "__main__":
    main()

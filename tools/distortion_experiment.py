# SPDX-License-Identifier: Apache-2.0
"""Radial distortion from line-images (doc/distortion.md): how far `omnicalib detect
--distortion` and `omnicalib calibrate-images --distortion` recover the radial profile r(theta).

Rendered: `omnicalib simulate render --distortion D1,D2` corridors of every model (3 poses each),
detected with the principal point estimated, --distortion none, auto and 2; per run the r_vl
error, the principal-point error and the largest |delta r(theta)| between the fitted camera's
profile and the truth's over the elevations the line-images cover.

Real (shared/data/real-calibrated, the reference principal point given, and estimated): detect
per image and calibrate-images over each camera's images, against the reference profile
(profile.csv) over the field its chessboard corners cover (doc/data/reference_coverage.md).

Run through tools/distortion_experiment.sh; writes markdown tables to stdout and the profile
curves as CSV (--curves) for the plot of doc/distortion.md.
"""
import argparse
import csv
import glob
import os
import statistics
import subprocess
import sys
import tempfile

import cv2
import numpy as np

import omnilines

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_coverage import CAMERAS, read_profile  # noqa: E402

RENDER_TERMS = "0.1,-0.03"
RENDER_RVL = 400.0
RENDER_MODELS = ["equiangular", "equisolid", "stereographic", "orthographic", "para", "hyper"]
SEEDS = [1, 2, 3]
DISTORTIONS = ["none", "auto", "2"]
# The family whose ideal profile fits each reference best (doc/data/reference_coverage.md) and
# the field the chessboard corners cover there.
REAL = {"kaidan-omni": ("equiangular", 112.4), "fisheye190": ("equisolid", 62.5),
        "gopro-hd2": ("equisolid", 44.7)}


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def numbers(node):
    return [node.at(i).real() for i in range(node.size())] if not node.empty() else []


def read_camera(path, model):
    fs = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
    rvl = fs.getNode("r_vl").real()
    pp = tuple(numbers(fs.getNode("principal_point")))
    f = fs.getNode("hyper_focal")
    hyper = f.real() if not f.empty() else 0.0
    terms = numbers(fs.getNode("distortion"))
    fit = fs.getNode("distortion_fit")
    covered = fit.getNode("covered_elevation_deg").real() if not fit.empty() else None
    status = fit.getNode("status").string() if not fit.empty() else ""
    fs.release()
    cam = omnilines.CameraModel(model, rvl, pp, hyper) if hyper else omnilines.CameraModel(
        model, rvl, pp)
    return cam.with_distortion(terms), covered, status


def profile(cam, thetas_deg):
    pp = cam.principal_point
    t = np.radians(thetas_deg)
    rays = np.stack([np.sin(t), np.zeros_like(t), np.cos(t)], axis=-1)
    px = np.asarray(cam.ray_to_pixel(rays))
    return np.hypot(px[..., 0] - pp[0], px[..., 1] - pp[1])


def rendered(omnicalib, work):
    print("| model | distortion | images | median r_vl error | largest r_vl error | "
          "median point error | median max \\|Δr(θ)\\| over the covered field | largest | "
          "terms fitted (images) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for model in RENDER_MODELS:
        rows = {d: [] for d in DISTORTIONS}
        size_of_warp = []
        for seed in SEEDS:
            img, truth = os.path.join(work, "r.png"), os.path.join(work, "r.yaml")
            cmd = [omnicalib, "simulate", "render", "--model", model, "--rvl", str(RENDER_RVL),
                   "--distortion", RENDER_TERMS, "--seed", str(seed), "-o", img, "--truth", truth]
            if model == "hyper":
                cmd += ["--hyper-focal", str(RENDER_RVL)]
            if run(cmd).returncode:
                raise SystemExit(f"distortion_experiment: render failed for {model}")
            true_cam, _, _ = read_camera(truth, model)
            ideal = omnilines.CameraModel(model, RENDER_RVL, true_cam.principal_point,
                                          RENDER_RVL) if model == "hyper" else \
                omnilines.CameraModel(model, RENDER_RVL, true_cam.principal_point)
            th = np.linspace(0, 110, 221)
            ok = np.isfinite(profile(true_cam, th)) & np.isfinite(profile(ideal, th))
            size_of_warp.append(np.abs(profile(true_cam, th) - profile(ideal, th))[ok].max())
            for dist in DISTORTIONS:
                out = os.path.join(work, "d.yaml")
                cmd = [omnicalib, "detect", img, "--model", model, "--distortion", dist, "-o", out,
                       "--threads", "2"]
                if model == "hyper":
                    cmd += ["--hyper-focal", str(RENDER_RVL)]
                r = run(cmd)
                if r.returncode:
                    rows[dist].append(None)
                    continue
                cam, covered, _ = read_camera(out, model)
                covered = covered or 110.0
                th = np.linspace(0, covered, 200)
                a, b = profile(cam, th), profile(true_cam, th)
                ok = np.isfinite(a) & np.isfinite(b)
                dr = np.abs(a - b)[ok].max()
                pp = np.hypot(*np.subtract(cam.principal_point, true_cam.principal_point))
                rows[dist].append((cam.r_vl / RENDER_RVL - 1, pp, dr, len(cam.distortion)))
        for dist in DISTORTIONS:
            got = [x for x in rows[dist] if x]
            if not got:
                print(f"| {model} | {dist} | 0 of {len(SEEDS)} | — | — | — | — | — | — |")
                continue
            e = [abs(x[0]) for x in got]
            terms = ", ".join(str(x[3]) for x in got)
            print(f"| {model} | {dist} | {len(got)} of {len(SEEDS)} | "
                  f"{statistics.median(e):.3%} | {max(e):.3%} | "
                  f"{statistics.median(x[1] for x in got):.2f} px | "
                  f"{statistics.median(x[2] for x in got):.2f} px | {max(x[2] for x in got):.2f} px "
                  f"| {terms} |")
        print(f"| {model} | (the rendered warp moves r(θ) by up to "
              f"{statistics.median(size_of_warp):.1f} px over θ ≤ 110°) | | | | | | | |")


def real(omnicalib, calibrated, work, curves):
    print()
    print("| camera | model | command | principal point | distortion | r_vl (error) | "
          "point error | max \\|Δr(θ)\\| for θ ≤ covered | terms | status |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    writer = csv.writer(curves) if curves else None
    if writer:
        writer.writerow(["camera", "curve", "theta_deg", "radius_px"])
    for name, ref_rvl, ref_pp in CAMERAS:
        folder = os.path.join(calibrated, name)
        if not os.path.isdir(folder):
            print(f"distortion_experiment: no {folder}, skipped", file=sys.stderr)
            continue
        model, covered = REAL[name]
        ref, ths, rs = read_profile(folder)
        inside = ths <= covered
        if writer:
            for t, r in zip(ths, rs):
                writer.writerow([name, f"reference ({ref})", f"{t:.3f}", f"{r:.3f}"])
        images = sorted(glob.glob(os.path.join(folder, "*.jpg")))
        pp_text = f"{ref_pp[0]},{ref_pp[1]}"
        runs = []
        for dist in ["none", "auto"]:
            per = []
            for img in images:
                out = os.path.join(work, "d.yaml")
                r = run([omnicalib, "detect", img, "--model", model, "--principal-point",
                         pp_text, "--distortion", dist, "-o", out, "--threads", "2"])
                if r.returncode == 0:
                    per.append(read_camera(out, model))
            if per:
                d = [np.nanmax(np.abs(profile(c, ths) - rs)[inside]) for c, _, _ in per]
                rv = statistics.median(c.r_vl for c, _, _ in per)
                terms = ", ".join(str(len(c.distortion)) for c, _, _ in per)
                print(f"| {name} | {model} | detect, per image (median of {len(per)}) | "
                      f"reference | {dist} | {rv:.1f} ({rv / ref_rvl - 1:+.1%}) | — | "
                      f"{statistics.median(d):.1f} px (images: {min(d):.1f}-{max(d):.1f}) | "
                      f"{terms} | |")
        if len(images) < 2:
            continue
        for given in [True, False]:
            for dist in ["none", "auto", "2"]:
                out = os.path.join(work, "c.yaml")
                cmd = [omnicalib, "calibrate-images", *images, "--model", model, "--distortion",
                       dist, "-o", out, "--threads", "2"]
                if given:
                    cmd += ["--principal-point", pp_text]
                r = run(cmd)
                if r.returncode:
                    print(f"| {name} | {model} | calibrate-images | "
                          f"{'reference' if given else 'estimated'} | {dist} | failed | | | | |")
                    continue
                cam, _, status = read_camera(out, model)
                ours = profile(cam, ths)
                d = np.nanmax(np.abs(ours - rs)[inside])
                pe = np.hypot(*np.subtract(cam.principal_point, ref_pp))
                print(f"| {name} | {model} | calibrate-images ({len(images)} images) | "
                      f"{'reference' if given else 'estimated'} | {dist} | {cam.r_vl:.1f} "
                      f"({cam.r_vl / ref_rvl - 1:+.1%}) | {pe:.1f} px | {d:.1f} px | "
                      f"{len(cam.distortion)} | {status} |")
                if writer and not given:
                    for t, rr in zip(ths, ours):
                        writer.writerow([name, f"calibrate-images --distortion {dist}",
                                         f"{t:.3f}", f"{rr:.3f}"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--omnicalib", required=True)
    ap.add_argument("--calibrated", help="shared/data/real-calibrated (optional)")
    ap.add_argument("--curves", help="write the profile curves of the real cameras (CSV)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        rendered(args.omnicalib, work)
        if args.calibrated and os.path.isdir(args.calibrated):
            with open(args.curves, "w", newline="") if args.curves else open(os.devnull, "w") \
                    as curves:
                real(args.omnicalib, args.calibrated, work, curves if args.curves else None)


if __name__ == "__main__":
    main()

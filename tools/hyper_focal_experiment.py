# SPDX-License-Identifier: Apache-2.0
"""The hyper focal estimated from line-images (doc/hyper-focal.md): `omnicalib detect --model
hyper` without --hyper-focal.

Rendered: `omnicalib simulate render --model hyper --rvl 400 --hyper-focal F` corridors for
F in FOCALS (xi = F / sqrt(400^2 + F^2) from 0.45 to 0.97), poses --seed 0..2 and both views,
detected with the principal point given and estimated; per run the error of f against the truth,
the reported sd (and the error in sd units), whether f was called determined, the error of r_vl,
the gradient seed of [BC App. B] and the scan seed, and the time.

Real (SHARED/real/hypercat_1280x1024_0*.jpg with their masks; no reference): f, its sd, whether
determined, r_vl, and r_vl with the focal f = 1000 px that the other benchmarks assume.

Run through tools/hyper_focal_experiment.sh; writes markdown tables to stdout.
"""
import argparse
import glob
import os
import statistics
import subprocess
import tempfile
import time

import cv2

RVL = 400.0
FOCALS = [180.0, 300.0, 400.0, 600.0, 900.0, 1600.0]
SEEDS = [0, 1, 2]
VIEWS = ["corridor", "vertical"]
ASSUMED_REAL_FOCAL = 1000.0


def run(cmd):
    start = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr, time.time() - start


def read_fit(path):
    fs = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
    fit = fs.getNode("hyper_focal_fit")
    out = {
        "rvl": fs.getNode("r_vl").real(),
        "f": fit.getNode("hyper_focal").real(),
        "sd": fit.getNode("hyper_focal_sigma").real(),
        "determined": int(fit.getNode("determined").real()),
        "gradient_seed": fit.getNode("gradient_seed").real(),
        "scan_seed": fit.getNode("scan_seed").real(),
    }
    pp = fs.getNode("principal_point")
    out["pp"] = (pp.at(0).real(), pp.at(1).real())
    return out


def rendered(omnicalib, work):
    rows = []
    for f in FOCALS:
        for view in VIEWS:
            for seed in SEEDS:
                image = os.path.join(work, "hyper_%g_%s_%d.png" % (f, view, seed))
                code, text, _ = run([omnicalib, "simulate", "render", "--model", "hyper",
                                     "--rvl", str(RVL), "--hyper-focal", str(f), "--view", view,
                                     "--seed", str(seed), "--sampling", "adaptive", "-o", image])
                if code != 0:
                    raise SystemExit("render failed: " + text)
                for given in (True, False):
                    out = image[:-4] + ("_given" if given else "_est") + ".yaml"
                    cmd = [omnicalib, "detect", image, "--model", "hyper", "-o", out,
                           "--threads", "1"]
                    if given:
                        cmd += ["--principal-point", "512,384"]
                    code, text, seconds = run(cmd)
                    row = {"f_true": f, "view": view, "seed": seed, "given": given,
                           "exit": code, "seconds": seconds}
                    if code == 0:
                        row.update(read_fit(out))
                    rows.append(row)
    return rows


def pct(x):
    return "%.2f %%" % x


def rendered_table(rows):
    print("| f (xi) | point | runs found | median abs f error | worst abs f error | "
          "median abs error / sd | determined | median abs r_vl error | gradient seed "
          "[BC App. B]: median abs error | scan seed: median abs error | s / image |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for f in FOCALS:
        xi = f / (RVL ** 2 + f ** 2) ** 0.5
        for given in (True, False):
            sel = [r for r in rows if r["f_true"] == f and r["given"] == given]
            ok = [r for r in sel if r["exit"] == 0]
            if not ok:
                print("| %g (%.2f) | %s | 0 of %d | | | | | | | | |" %
                      (f, xi, "given" if given else "estimated", len(sel)))
                continue
            ferr = [abs(r["f"] / f - 1) * 100 for r in ok]
            z = [abs(r["f"] - f) / r["sd"] for r in ok if r["sd"] > 0]
            rerr = [abs(r["rvl"] / RVL - 1) * 100 for r in ok]
            gerr = [abs(r["gradient_seed"] / f - 1) * 100 for r in ok if r["gradient_seed"] > 0]
            serr = [abs(r["scan_seed"] / f - 1) * 100 for r in ok]
            print("| %g (%.2f) | %s | %d of %d | %s | %s | %.2f | %d of %d | %s | %s | %s | %.2f |"
                  % (f, xi, "given" if given else "estimated", len(ok), len(sel),
                     pct(statistics.median(ferr)), pct(max(ferr)),
                     statistics.median(z) if z else float("nan"),
                     sum(r["determined"] for r in ok), len(ok), pct(statistics.median(rerr)),
                     pct(statistics.median(gerr)) if gerr else "—",
                     pct(statistics.median(serr)), statistics.median(r["seconds"] for r in sel)))


def real_table(omnicalib, shared, work):
    images = sorted(glob.glob(os.path.join(shared, "real", "hypercat_1280x1024_0*.jpg")))
    if not images:
        return
    print("\n| image | f (sd) | determined | xi | r_vl | r_vl with f = %g px | s |" %
          ASSUMED_REAL_FOCAL)
    print("|---|---|---|---|---|---|---|")
    for image in images:
        name = os.path.basename(image)
        mask = image[:-4] + ".pbm"
        out = os.path.join(work, name + ".yaml")
        base = [omnicalib, "detect", image, "--model", "hyper", "--threads", "1"]
        if os.path.exists(mask):
            base += ["--mask", mask]
        code, text, seconds = run(base + ["-o", out])
        code2, _, _ = run(base + ["--hyper-focal", str(ASSUMED_REAL_FOCAL), "-o", out + ".f.yaml"])
        assumed = "exit %d" % code2
        if code2 == 0:
            fs = cv2.FileStorage(out + ".f.yaml", cv2.FILE_STORAGE_READ)
            assumed = "%.1f" % fs.getNode("r_vl").real()
        if code != 0:
            reason = text.strip().splitlines()[-1] if text.strip() else ""
            print("| %s | exit %d: %s | | | | %s | %.1f |" % (name, code, reason, assumed, seconds))
            continue
        r = read_fit(out)
        xi = r["f"] / (r["rvl"] ** 2 + r["f"] ** 2) ** 0.5
        print("| %s | %.0f (%.0f) | %s | %.4f | %.1f | %s | %.1f |" %
              (name, r["f"], r["sd"], "yes" if r["determined"] else "no", xi, r["rvl"], assumed,
               seconds))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--omnicalib", required=True)
    ap.add_argument("--shared", required=True, help="the shared data folder (real/ inside)")
    args = ap.parse_args()
    print("<!-- generated by tools/hyper_focal_experiment.sh; do not edit -->\n")
    with tempfile.TemporaryDirectory() as work:
        rows = rendered(args.omnicalib, work)
        rendered_table(rows)
        real_table(args.omnicalib, args.shared, work)


if __name__ == "__main__":
    main()

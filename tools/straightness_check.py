# SPDX-License-Identifier: Apache-2.0
"""Straightness of rectified real views before and after the radial distortion terms (issue 16).

A calibration is right where the images of straight 3D lines come out straight in a perspective
view. Per camera of SHARED_DATA_DIR/real-calibrated (kaidan-omni and fisheye190 equiangular,
gopro-hd2 equisolid: the README's closest ideal models) this program

1. calibrates from all of the camera's images: `omnicalib calibrate-images IMAGES... --model M
   --distortion none|2|auto --threads 1` (gopro-hd2 has one image: `omnicalib detect IMAGE
   --distortion ...`, whose result is a calibration file too), the principal point estimated
   (the default). Out of sample, `none` and `2` again from every other image (1st, 3rd, ... and
   2nd, 4th, ...), each measured on the other half's line-images (cameras with 4 images or more);
2. takes the points: `omnicalib detect IMAGE --model M --principal-point U,V --inlier-points`
   on every image, the reference point, the ideal model: every line-image's inlier pixels, the
   same pixels for every calibration. Those inliers lie within 1.5 px of the ideal model's curves,
   which favours the ideal calibration; the same is done with `--distortion 2` (each image its own
   terms), which favours the terms, and both are reported;
3. maps each line-image's pixels to rays with each calibration (omnilines.read_calibration: model,
   r_vl, principal point, terms), and with the chessboard reference as a yardstick (profile.csv:
   theta(r) a degree-7 polynomial through its 5-degree samples, the README's reference point, no
   extrapolation); projects them into a pinhole looking along their mean ray, with one focal per
   camera for every calibration (the r_vl of the ideal calibration: the same scale before and
   after, so that a calibration's own r_vl does not shrink or grow the distances); fits a straight
   line by total least squares and takes the RMS distance of the points to it, in those
   perspective pixels. The RMS holds the edge pixels' own noise, which no camera removes; the
   "bow" is the part of the distances a quadratic along the line explains (the RMS of that
   quadratic's values), the systematic curvature a wrong radial profile leaves;
4. skips, for every calibration of the camera, a line-image with a ray more than 60 deg from the
   mean ray under one of them (a 120-degree pinhole cannot hold it) or a pixel outside one
   camera's domain, and counts them;
5. reports per camera and calibration the line-images, the median and 90th percentile of the
   per-line RMS, the pooled RMS (all points) and bow, their change against the ideal calibration,
   and how many line-images got straighter; and the same restricted to the field the chessboard
   covers (doc/data/reference_coverage.md), where the reference is measured rather than
   extrapolated;
6. draws, for one image of fisheye190 and one of kaidan-omni, `omnicalib rectify --view
   perspective --fov 100` with the ideal and the 2-term calibration side by side, the longest
   line-images mapped into each view with their straight fit and their bow magnified.

Writes the markdown report (--markdown) and the figures straightness_*.png (--figures); the
omnicalib results stay in --work. Run by tools/straightness_check.sh; about 3 min on 2 cores.
Exit code 2 with a message when the shared data or omnicalib is missing or a run fails.
Usage: PYTHONPATH=BUILD/python/package python3 tools/straightness_check.py
           --omnicalib BUILD/apps/omnicalib/omnicalib --shared SHARED_DATA_DIR
           --markdown doc/data/straightness.md --figures doc/images --work BUILD/straightness
"""
import argparse
import glob
import os
import subprocess
import sys
import time

import cv2
import numpy as np
from numpy.polynomial import Polynomial

import omnilines

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_coverage import read_profile  # noqa: E402

# The models and reference points (0-based) of shared/data/real-calibrated/README.md; the models
# are its "closest ideal model" column, as in doc/real_images.md.
# board_field_deg: the largest angle from the axis of a chessboard corner
# (doc/data/reference_coverage.md): the reference profile is measured up to it.
CAMERAS = [
    {"name": "kaidan-omni", "model": "equiangular", "point": (325.2, 246.6),
     "board_field_deg": 112.4},
    {"name": "fisheye190", "model": "equiangular", "point": (360.5, 245.4),
     "board_field_deg": 62.5},
    {"name": "gopro-hd2", "model": "equisolid", "point": (1948.0, 1411.0),
     "board_field_deg": 44.7},
]
# The calibrations compared: the ideal model ("before") and the terms ("after").
DISTORTIONS = ["none", "2", "auto"]
# The point sets, by the --distortion of the per-image detection that picks them (at the
# reference point). Its inliers lie within 1.5 px of the curves of the camera it was detected
# with, so each set leans toward its own kind of camera: the ideal one toward "none", the
# 2-term one (each image its own terms) toward the terms. Both are measured.
POINT_SETS = [("ideal detection", "none"), ("2-term detection", "2")]
# The straightness is measured on the pixels the calibrations were fitted to (calibrate-images
# detects the same line-images). Out of sample: these calibrations are repeated on the even and
# on the odd images (sorted names) and each measured on the other half's line-images.
HELD_OUT = ["none", "2"]
HELD_OUT_MIN_IMAGES = 4
REFERENCE = "reference"
# A pinhole view holds a ray at most this far from its axis (a 120-degree view).
MAX_OFF_AXIS_DEG = 60.0
# theta(r) through the reference profile's samples: degree 7 reproduces them to 0.06 px.
PROFILE_DEGREE = 7
# The rectified views of the figures: the image, the frame and the direction, chosen by eye so
# that the view holds many straight edges (the chessboard reaching toward the lens rim on
# fisheye190; on kaidan-omni, a mirror camera calibrated with a dioptric model, the horizontal
# frame of a camera below its mirror, turned toward the board).
FIGURES = {
    "fisheye190": {"image": "Fisheye190deg7.jpg", "options": ["--yaw", "40"]},
    "kaidan-omni": {"image": "KaidanOmni10.jpg",
                    "options": ["--frame", "axis-down", "--yaw", "180"]},
}
VIEW_FOV = 100
VIEW_SIZE = (480, 360)
FIGURE_LINES = 6       # line-images drawn per view
FIGURE_MAGNIFY = 20    # the bow drawn this many times larger
FIGURE_GREY_LEVELS = 32
LINE_COLOURS = [(40, 40, 230), (40, 180, 40), (230, 90, 30), (0, 170, 230), (200, 40, 200),
                (150, 150, 0)]


def fail(message):
    print(f"straightness_check: {message}", file=sys.stderr)
    sys.exit(2)


def run_omnicalib(cmd, output, reuse):
    """Runs one omnicalib command unless --reuse and its output exists; returns its stdout."""
    if reuse and os.path.exists(output):
        return ""
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"{' '.join(cmd)} failed (exit {done.returncode}):\n{done.stderr.strip()}")
    return done.stdout


# ---------------------------------------------------------------------------------------------
# omnicalib runs


def calibrate(args, camera, images, distortion, work, suffix=""):
    """The calibration of one camera from IMAGES with --distortion DISTORTION; returns its YAML
    path, WORK/calib_DISTORTION[SUFFIX].yaml."""
    out = os.path.join(work, f"calib_{distortion}{suffix}.yaml")
    if len(images) >= 2:
        cmd = [args.omnicalib, "calibrate-images", *images]
    else:  # calibrate-images needs two images; detect's result is a calibration file as well
        cmd = [args.omnicalib, "detect", images[0]]
    cmd += ["--model", camera["model"], "--distortion", distortion, "--threads", "1", "-o", out]
    run_omnicalib(cmd, out, args.reuse)
    return out


def detect_points(args, camera, image, work, distortion):
    """Every line-image's inlier pixels of the detection at the reference point with
    --distortion DISTORTION."""
    name = os.path.splitext(os.path.basename(image))[0] + ".yaml"
    out = os.path.join(work, f"det_{distortion}", name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    u, v = camera["point"]
    run_omnicalib([args.omnicalib, "detect", image, "--model", camera["model"],
                   "--principal-point", f"{u},{v}", "--distortion", distortion,
                   "--inlier-points", "--threads", "1", "-o", out], out, args.reuse)
    return [np.asarray(line.inliers, np.float64) for line in omnilines.read_detection(out).lines]


def read_fit(path):
    """(terms, coefficients) of a calibration file's distortion_fit (how many terms auto chose);
    (0, []) without one."""
    fs = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
    fit = fs.getNode("distortion_fit")
    if fit.empty():
        return 0, []
    coefficients = fit.getNode("coefficients")
    values = [coefficients.at(i).real() for i in range(coefficients.size())]
    return int(fit.getNode("terms").real()), values


# ---------------------------------------------------------------------------------------------
# Cameras: pixels to rays


class ReferenceCamera:
    """The chessboard reference as a radial camera: theta(r) through profile.csv, no azimuth
    change. Mirroring the azimuth (a mirror camera) maps planes of rays to planes, so it does not
    matter for straightness."""

    def __init__(self, folder, point):
        _, thetas_deg, radii = read_profile(folder)
        radii = np.concatenate([[0.0], radii])
        thetas = np.radians(np.concatenate([[0.0], thetas_deg]))
        self.theta_of_radius = Polynomial.fit(radii, thetas, PROFILE_DEGREE)
        self.max_radius = radii[-1]
        self.point = np.asarray(point)

    def pixel_to_ray(self, pixels):
        xy = pixels - self.point
        r = np.hypot(xy[:, 0], xy[:, 1])
        theta = self.theta_of_radius(r)
        theta[r > self.max_radius] = np.nan  # no extrapolation beyond the profile
        scale = np.sin(theta) / np.maximum(r, 1e-12)
        return np.column_stack([xy[:, 0] * scale, xy[:, 1] * scale, np.cos(theta)])


def view_rotation(axis):
    """Rows: the x, y and z axes of a view looking along `axis` (z), in camera coordinates."""
    z = axis / np.linalg.norm(axis)
    helper = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.vstack([x, np.cross(z, x), z])


def perspective_points(rays, focal):
    """The rays in a pinhole of this focal looking along their mean, and their largest angle
    from its axis (degrees)."""
    view = rays @ view_rotation(rays.mean(axis=0)).T
    off_axis = np.degrees(np.arccos(np.clip(view[:, 2] / np.linalg.norm(view, axis=1), -1, 1)))
    return focal * view[:, :2] / view[:, 2:3], off_axis.max()


# ---------------------------------------------------------------------------------------------
# Straightness of one set of points


def straight_fit(points):
    """Total least squares: (centroid, direction, signed distances, along-line coordinates)."""
    centroid = points.mean(axis=0)
    _, _, axes = np.linalg.svd(points - centroid, full_matrices=False)
    centred = points - centroid
    return centroid, axes[0], centred @ axes[1], centred @ axes[0]


def bow_fit(along, distances):
    """The quadratic in the along-line coordinate that best fits the distances, as a function."""
    scale = max(np.abs(along).max(), 1e-12)  # fitted on [-1, 1] for the conditioning
    quadratic = Polynomial.fit(along / scale, distances, 2, domain=[-1, 1], window=[-1, 1])
    return lambda t: quadratic(t / scale)


def measure_line(points):
    """(sum of squared distances, sum of squared bow, number of points) of one line-image."""
    _, _, distances, along = straight_fit(points)
    bow = bow_fit(along, distances)(along)
    return float(np.sum(distances ** 2)), float(np.sum(bow ** 2)), len(points)


def project_line(cameras, pixels, focal):
    """Per camera name the line-image's points in its pinhole, or why it is skipped: "outside"
    (a pixel outside a camera's domain) or "wide" (a ray too far from the mean ray)."""
    views = {}
    for name, camera in cameras.items():
        rays = camera.pixel_to_ray(pixels)
        if not np.all(np.isfinite(rays)):
            return "outside"
        points, off_axis = perspective_points(rays, focal)
        if off_axis > MAX_OFF_AXIS_DEG:
            return "wide"
        views[name] = points
    return views


def largest_elevation(camera, pixels):
    """The largest angle from the camera's axis of the line-image's rays, degrees."""
    rays = camera.pixel_to_ray(pixels)
    return float(np.degrees(np.arccos(np.clip(rays[:, 2], -1, 1))).max())


def measure_camera(cameras, lines, focal):
    """On the line-images every camera can hold: per camera name an array (lines, 3) of
    measure_line; the largest elevation of each line-image under the reference camera; and the
    counts of skipped line-images by reason."""
    rows = {name: [] for name in cameras}
    elevations, skipped = [], {"wide": 0, "outside": 0}
    for pixels in lines:
        views = project_line(cameras, pixels, focal)
        if isinstance(views, str):
            skipped[views] += 1
            continue
        for name, points in views.items():
            rows[name].append(measure_line(points))
        elevations.append(largest_elevation(cameras[REFERENCE], pixels))
    rows = {name: np.array(r).reshape(-1, 3) for name, r in rows.items()}
    return rows, np.array(elevations), skipped


def summarise(rows, ideal_rows):
    """The numbers of one row of the table, from measure_camera's rows of one camera and those
    of the calibration it is compared with."""
    per_line = np.sqrt(rows[:, 0] / rows[:, 2])
    ideal_per_line = np.sqrt(ideal_rows[:, 0] / ideal_rows[:, 2])
    pooled = np.sqrt(rows[:, 0].sum() / rows[:, 2].sum())
    pooled_bow = np.sqrt(rows[:, 1].sum() / rows[:, 2].sum())
    return {
        "lines": len(rows),
        "median": float(np.median(per_line)),
        "p90": float(np.percentile(per_line, 90)),
        "pooled": float(pooled),
        "pooled_bow": float(pooled_bow),
        "ideal_pooled": float(np.sqrt(ideal_rows[:, 0].sum() / ideal_rows[:, 2].sum())),
        "ideal_pooled_bow": float(np.sqrt(ideal_rows[:, 1].sum() / ideal_rows[:, 2].sum())),
        "straighter": int(np.sum(per_line < ideal_per_line)),
    }


# ---------------------------------------------------------------------------------------------
# Figures


def rectify(args, image, calibration, options, out):
    """omnicalib rectify; returns (focal, rotation camera-from-view) as it prints them."""
    cmd = [args.omnicalib, "rectify", image, "--calibration", calibration, "--view",
           "perspective", "--fov", str(VIEW_FOV), "--size", f"{VIEW_SIZE[0]}x{VIEW_SIZE[1]}",
           *options, "-o", out]
    printed = dict(line.split(": ", 1) for line in run_omnicalib(cmd, "", False).splitlines()
                   if ": " in line)
    rotation = np.array([float(x) for x in printed["rotation_camera_from_view"].strip("[]")
                         .split(",")]).reshape(3, 3)
    return float(printed["focal_px"]), rotation, cmd


def to_view_pixels(camera, pixels, focal, rotation):
    """Image pixels to the pixels of the rectified view (rectify's pinhole: centre (W-1)/2)."""
    view = camera.pixel_to_ray(pixels) @ rotation  # rotation^T applied to each row
    centre = (np.array(VIEW_SIZE) - 1) / 2
    return centre + focal * view[:, :2] / view[:, 2:3], view[:, 2]


def lines_inside_view(camera, lines, focal, rotation):
    """Indices of the line-images wholly inside the view, longest in the view first."""
    lengths = {}
    for i, pixels in enumerate(lines):
        points, depth = to_view_pixels(camera, pixels, focal, rotation)
        if np.all(depth > 0) and np.all((points >= 0) & (points <= np.array(VIEW_SIZE) - 1)):
            lengths[i] = np.ptp(straight_fit(points)[3])
    return sorted(lengths, key=lambda i: -lengths[i])


def draw_line_points(view, points, colour):
    """The points (dots), their straight fit (white) and their bow (the quadratic part of the
    distances, magnified: what a wrong profile leaves, without the edge noise)."""
    centroid, direction, distances, along = straight_fit(points)
    normal = np.array([-direction[1], direction[0]])
    t = np.linspace(along.min(), along.max(), 50)  # smooth across the line-image's gaps
    bow = bow_fit(along, distances)(t)
    curve = centroid + np.outer(t, direction) + np.outer(FIGURE_MAGNIFY * bow, normal)
    ends = [centroid + along.min() * direction, centroid + along.max() * direction]
    for p in np.round(points[::2]).astype(int):
        cv2.circle(view, tuple(p), 1, colour, -1)
    cv2.line(view, tuple(np.round(ends[0]).astype(int)), tuple(np.round(ends[1]).astype(int)),
             (255, 255, 255), 1, cv2.LINE_AA)
    cv2.polylines(view, [np.round(curve).astype(np.int32)], False, colour, 2, cv2.LINE_AA)


def posterised(grey):
    """The view in FIGURE_GREY_LEVELS grey levels, as BGR: a small PNG under colour marks."""
    step = 256 // FIGURE_GREY_LEVELS
    return cv2.cvtColor((grey // step) * step + step // 2, cv2.COLOR_GRAY2BGR)


def label(view, text):
    cv2.rectangle(view, (0, 0), (view.shape[1], 22), (0, 0, 0), -1)
    cv2.putText(view, text, (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1,
                cv2.LINE_AA)


def figure(args, camera, image, lines, work, calibrations, figure_path):
    """Before and after side by side, with the image's line-images (detect_points); returns the
    rectify commands (for the caption)."""
    spec = FIGURES[camera["name"]]
    panels, commands, chosen = [], [], None
    for distortion in ["none", "2"]:
        out = os.path.join(work, f"view_{distortion}.png")
        focal, rotation, cmd = rectify(args, image, calibrations[distortion], spec["options"], out)
        commands.append(cmd)
        model, _ = omnilines.read_calibration(calibrations[distortion])
        view = posterised(cv2.imread(out, cv2.IMREAD_GRAYSCALE))
        if chosen is None:  # the same line-images in both panels: those of the ideal view
            chosen = lines_inside_view(model, lines, focal, rotation)[:FIGURE_LINES]
        for colour, i in zip(LINE_COLOURS, chosen):
            draw_line_points(view, to_view_pixels(model, lines[i], focal, rotation)[0], colour)
        terms, _ = read_fit(calibrations[distortion])
        label(view, f"{camera['name']} --distortion {distortion} ({terms} terms)")
        panels.append(view)
    gap = np.full((VIEW_SIZE[1], 8, 3), 255, np.uint8)
    cv2.imwrite(figure_path, np.hstack([panels[0], gap, panels[1]]),
                [cv2.IMWRITE_PNG_COMPRESSION, 9])
    return commands


# ---------------------------------------------------------------------------------------------
# Report


def shown_command(cmd, args):
    """A command with the machine's paths replaced by the names the report explains."""
    text = " ".join(["omnicalib"] + cmd[1:])
    for path, name in [(args.shared, "SHARED_DATA_DIR"), (args.work, "WORK")]:
        text = text.replace(path, name)
    return text


def percent(value, base):
    return f"{100 * (value / base - 1):+.1f} %"


def calibration_row(name, distortion, path, images_text):
    model, _ = omnilines.read_calibration(path)
    terms, coefficients = read_fit(path)
    values = ", ".join(f"{c:.4f}" for c in coefficients) if terms else "—"
    u, v = model.principal_point
    return (f"| {name} | {images_text} | {distortion} | {terms} | {values} | {model.r_vl:.1f} | "
            f"({u:.1f}, {v:.1f}) |")


def straightness_row(name, calibration, s, is_base):
    """One row of the straightness table; s from summarise; no changes in a base row."""
    row = [name, calibration, s["lines_text"], f"{s['median']:.3f}", f"{s['p90']:.3f}",
           f"{s['pooled']:.3f}"]
    if is_base:
        row += ["—", f"{s['pooled_bow']:.3f}", "—", "—"]
    else:
        row += [percent(s["pooled"], s["ideal_pooled"]), f"{s['pooled_bow']:.3f}",
                percent(s["pooled_bow"], s["ideal_pooled_bow"]),
                f"{s['straighter']} of {s['lines']} ({100 * s['straighter'] / s['lines']:.0f} %)"]
    return "| " + " | ".join(row) + " |"


HEADER = """<!-- generated by tools/straightness_check.sh; do not edit -->

# Straightness of rectified real views, before and after the distortion terms

`tools/straightness_check.sh [BUILD_DIR] [SHARED_DATA_DIR]` (tools/straightness_check.py, {version})
on the three cameras of SHARED_DATA_DIR/real-calibrated; the omnicalib results stay in WORK =
BUILD_DIR/straightness. Nothing here was tuned to the result.

**Calibrations.** Per camera, from all of its images, the principal point estimated (the
default): `omnicalib calibrate-images IMAGES... --model M --distortion none` (the ideal model:
*before*), `--distortion 2` and `--distortion auto` (*after*); gopro-hd2 has one image, so
`omnicalib detect IMAGE --model equisolid --distortion ...`. These are measured on the pixels they
were fitted to; **held out**: `none` and `2` again from every other image (1st, 3rd, ... and 2nd,
4th, ...), each measured on the line-images of the other half.

**Points.** The same pixels for every calibration of a camera: on every image `omnicalib detect
IMAGE --model M --principal-point U,V --inlier-points` with the reference point, and every
line-image's inlier pixels. An inlier lies within 1.5 px of the curve of the camera it was
detected with, so the points of the ideal detection lean toward the ideal calibration; the second
table takes those of `detect ... --distortion 2` (each image its own two terms), which lean toward
the terms. The truth lies between the two.

**Measure.** Each calibration (`omnilines.read_calibration`: model, r_vl, principal point, terms)
maps a line-image's pixels to rays; a pinhole looking along their mean ray, with one focal per
camera for all of its calibrations (the r_vl of its ideal calibration: {focals}), projects them; a
straight line is fitted by total least squares, and the line-image's **RMS** is the RMS distance
of its points to that line, in those perspective pixels. Pooled: over every point of every
line-image. The RMS holds the edge pixels' own noise, which no camera removes; the **bow** is the
part of the distances that a quadratic along the line explains (pooled RMS of that quadratic's
values): the systematic curvature that a wrong radial profile leaves (noise alone gives about
σ √(3/N) per line-image, σ the noise in the view, N its points). The bow was added after the RMS
was seen to move by a few percent at most, to tell curvature from noise. A line-image is skipped
for all rows of its camera when a ray is more than {max_off}° from the mean ray under one of them
(a 120° pinhole cannot hold it: "wide") or a pixel lies outside one camera's domain ("outside").
"Straighter": line-images whose RMS is lower than with the calibration compared with.
**Chessboard reference**: the camera of profile.csv (θ(r) a degree-{degree} polynomial through its
5° samples, the README's reference point, nothing beyond the profile), measured like the others:
a yardstick, out of sample, but extrapolated beyond the field its board covered.
"""


def write_report(path, version, calibration_rows, straightness_rows, board_rows, focals,
                 captions):
    text = HEADER.format(version=version, focals=focals, max_off=f"{MAX_OFF_AXIS_DEG:.0f}",
                         degree=PROFILE_DEGREE)
    text += "\n**Calibrations** (coefficients d1, d2, ... of doc/distortion.md; gopro-hd2 by "
    text += "`detect`, the others by `calibrate-images`):\n\n"
    text += "| camera | images | --distortion | terms | coefficients | r_vl | principal point |\n"
    text += "|---|---|---|---|---|---|---|\n" + "\n".join(calibration_rows) + "\n"
    for points_name, rows in straightness_rows.items():
        text += (f"\n**Straightness, points of the {points_name}** (perspective pixels; "
                 "line-images used, and skipped: wide / outside; changes against `none`, the "
                 "held-out rows against `none, held out`):\n\n")
        text += ("| camera | calibration | line-images (skipped) | median RMS | "
                 "90th percentile RMS | pooled RMS | pooled change | pooled bow | bow change | "
                 "straighter |\n")
        text += "|---|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n"
    text += ("\n**Inside the field the chessboard covers** (points of the ideal detection; "
             "line-images whose rays all lie within that angle from the axis under the reference; "
             "the fields of doc/data/reference_coverage.md):\n\n")
    text += ("| camera | board covers | line-images | pooled RMS: none / 2 / auto / reference | "
             "pooled bow: none / 2 / auto / reference |\n|---|---|---|---|---|\n")
    text += "\n".join(board_rows) + "\n"
    for image, caption, commands in captions:
        text += f"\n![{caption}](../images/{image})\n\n*{caption}. Made by:*\n\n```sh\n"
        text += "\n".join(commands) + "\n```\n"
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


# ---------------------------------------------------------------------------------------------


def check_inputs(args):
    calibrated = os.path.join(args.shared, "real-calibrated")
    if not os.path.isdir(calibrated):
        fail(f"no real-calibrated/ in the shared data folder '{args.shared}' "
             "(give it as the second argument of tools/straightness_check.sh)")
    for camera in CAMERAS:
        folder = os.path.join(calibrated, camera["name"])
        if not glob.glob(os.path.join(folder, "*.jpg")):
            fail(f"no images in {folder}")
    if not os.access(args.omnicalib, os.X_OK):
        fail(f"omnicalib '{args.omnicalib}' is not an executable")
    return calibrated


def held_out_groups(args, camera, images, work, cameras):
    """[(images measured, cameras)]: with enough images, two folds (even and odd images), each
    with the in-sample cameras and HELD_OUT calibrated on the other fold; else all images with
    the in-sample cameras. Returns the groups and the calibration files of the folds."""
    if len(images) < HELD_OUT_MIN_IMAGES:
        return [(images, cameras)], []
    folds = [images[0::2], images[1::2]]
    names = ["1st, 3rd, ...", "2nd, 4th, ..."]
    groups, files = [], []
    for k, fold in enumerate(folds):
        held_out = dict(cameras)
        other = 1 - k
        for d in HELD_OUT:
            path = calibrate(args, camera, folds[other], d, work, f"_without_fold{k}")
            held_out[f"{d}, held out"] = omnilines.read_calibration(path)[0]
            files.append((d, path, f"{len(folds[other])} ({names[other]})"))
        groups.append((fold, held_out))
    return groups, files


def measure_groups(groups, lines_by_image, focal):
    """measure_camera over each group's images with its cameras, concatenated; and the text of
    the line-images column."""
    measured, elevations, skipped, total = {}, [], {"wide": 0, "outside": 0}, 0
    for images, cameras in groups:
        lines = [line for image in images for line in lines_by_image[image]]
        total += len(lines)
        rows, group_elevations, group_skipped = measure_camera(cameras, lines, focal)
        for name, r in rows.items():
            measured[name] = np.vstack([measured[name], r]) if name in measured else r
        elevations.append(group_elevations)
        for reason, count in group_skipped.items():
            skipped[reason] += count
    text = f"{len(measured['none'])} ({skipped['wide']} / {skipped['outside']} of {total})"
    return measured, np.concatenate(elevations), text


def board_field_row(camera, measured, elevations):
    """Pooled RMS and bow on the line-images inside the field the chessboard covers (the
    reference profile is measured there, extrapolated beyond)."""
    inside = elevations <= camera["board_field_deg"]
    keys = DISTORTIONS + [REFERENCE]
    row = [camera["name"], f"θ ≤ {camera['board_field_deg']}°",
           f"{inside.sum()} of {len(inside)}"]
    for column in [0, 1]:  # the distances, the bow
        values = [np.sqrt(measured[k][inside, column].sum() / measured[k][inside, 2].sum())
                  for k in keys]
        row.append(" / ".join(f"{v:.3f}" for v in values))
    return "| " + " | ".join(row) + " |"


def terms_text(terms):
    return f"{terms} term" if terms == 1 else f"{terms} terms"


def straightness_tables(args, camera, images, work, groups, labels, focal):
    """Per point set its rows of the straightness table; the row of the board-field table; and
    the ideal detection's line-images per image (for the figure)."""
    tables, ideal_lines, board_row = {}, None, None
    for points_name, distortion in POINT_SETS:
        lines_by_image = {image: detect_points(args, camera, image, work, distortion)
                          for image in images}
        measured, elevations, lines_text = measure_groups(groups, lines_by_image, focal)
        if distortion == "none":
            ideal_lines = lines_by_image
            board_row = board_field_row(camera, measured, elevations)
        rows = []
        for key, label_text in labels.items():
            if key not in measured:
                continue
            base = "none, held out" if key.endswith("held out") else "none"
            s = summarise(measured[key], measured[base])
            s["lines_text"] = lines_text
            rows.append(straightness_row(camera["name"], label_text, s, key == base))
        tables[points_name] = rows
    return tables, board_row, ideal_lines


def camera_figure(args, camera, folder, lines_by_image, work, paths):
    """The figure of one camera and its caption: (file name, caption, commands)."""
    name = camera["name"]
    figure_name = f"straightness_{name}.png"
    shown = os.path.join(folder, FIGURES[name]["image"])
    commands = figure(args, camera, shown, lines_by_image[shown], work, paths,
                      os.path.join(args.figures, figure_name))
    text = (f"{name}, {FIGURES[name]['image']}: perspective views ({VIEW_FOV}° wide) with the "
            f"ideal calibration (left) and the 2-term one (right); dots: up to {FIGURE_LINES} of "
            f"the longest line-images in the view (ideal detection at the reference point) "
            f"mapped by each calibration, with their straight fit (white) and their bow "
            f"magnified {FIGURE_MAGNIFY} times (coloured curve)")
    return figure_name, text, [shown_command(c, args) for c in commands]


def check_camera(args, camera, calibrated):
    """Calibrates one camera, measures both point sets and draws its figure; returns its
    calibration rows, straightness rows per point set, board-field row, focal and figure
    caption (or None)."""
    name = camera["name"]
    folder = os.path.join(calibrated, name)
    work = os.path.join(args.work, name)
    os.makedirs(work, exist_ok=True)
    images = sorted(glob.glob(os.path.join(folder, "*.jpg")))
    paths = {d: calibrate(args, camera, images, d, work) for d in DISTORTIONS}
    calibration_rows = [calibration_row(name, d, paths[d], f"all {len(images)}")
                        for d in DISTORTIONS]
    cameras = {d: omnilines.read_calibration(paths[d])[0] for d in DISTORTIONS}
    cameras[REFERENCE] = ReferenceCamera(folder, camera["point"])
    focal = cameras["none"].r_vl  # one pinhole for every calibration of this camera
    groups, fold_files = held_out_groups(args, camera, images, work, cameras)
    calibration_rows += [calibration_row(name, f"{d}, held out", path, which)
                         for d, path, which in fold_files]
    labels = {d: f"{d} ({terms_text(read_fit(paths[d])[0])})" for d in DISTORTIONS}
    labels[REFERENCE] = "chessboard reference"
    labels.update({f"{d}, held out": f"{d}, held out" for d in HELD_OUT})
    tables, board_row, ideal_lines = straightness_tables(args, camera, images, work, groups,
                                                         labels, focal)
    caption = None
    if name in FIGURES:
        caption = camera_figure(args, camera, folder, ideal_lines, work, paths)
    return calibration_rows, tables, board_row, f"{name} {focal:.1f} px", caption


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--omnicalib", required=True, help="the omnicalib binary")
    ap.add_argument("--shared", required=True, help="SHARED_DATA_DIR (holding real-calibrated/)")
    ap.add_argument("--markdown", required=True, help="the report to write")
    ap.add_argument("--figures", required=True, help="folder of straightness_*.png")
    ap.add_argument("--work", required=True, help="folder for omnicalib's results")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the calibrations and detections already in --work (to iterate on "
                         "the analysis; the views are always redrawn)")
    args = ap.parse_args()
    # Absolute, normalised paths: the commands in the report show them as SHARED_DATA_DIR, WORK.
    args.shared, args.work = os.path.abspath(args.shared), os.path.abspath(args.work)
    calibrated = check_inputs(args)
    os.makedirs(args.figures, exist_ok=True)
    started = time.monotonic()
    calibration_rows, board_rows, focals, captions = [], [], [], []
    straightness_rows = {points_name: [] for points_name, _ in POINT_SETS}
    for camera in CAMERAS:
        calibration, straightness, board_row, focal, caption = check_camera(args, camera,
                                                                            calibrated)
        calibration_rows += calibration
        board_rows.append(board_row)
        for points_name, rows in straightness.items():
            straightness_rows[points_name] += rows
        focals.append(focal)
        captions += [caption] if caption else []
        print(f"straightness_check: {camera['name']} done ({time.monotonic() - started:.0f} s)",
              file=sys.stderr)
    version = subprocess.run([args.omnicalib, "--version"], capture_output=True,
                             text=True).stdout.strip()
    write_report(args.markdown, version, calibration_rows, straightness_rows, board_rows,
                 ", ".join(focals), captions)
    print(f"straightness_check: wrote {args.markdown} in {time.monotonic() - started:.0f} s",
          file=sys.stderr)


if __name__ == "__main__":
    main()

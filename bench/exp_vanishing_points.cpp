// SPDX-License-Identifier: Apache-2.0
// Experiment of [BA §6, Fig 13, Table 3] on rendered images: angles between the directions of
// parallel 3D lines, estimated from the line-images in the omnidirectional image and after
// perspective rectification.
//
// Every trial renders a corridor (seeded variation) from a perturbed pose. The ground truth
// groups its lines by 3D direction (the corridor's x, y and z). Per line, edge points are taken
// from Canny edges within 2 px of the true curve (optionally only the middle of the curve, with
// added jitter); then six estimates of the plane normal:
//   line-image the plane through the omnidirectional edge points (LineImage::normalFromPixels,
//              [BC eq 11]), any model;
//   CATPARB    Barreto's fit of the line-image conic in the null space of Upsilon [BA §4.2],
//              para only: the "CAT" row of [BA Table 3];
//   DLE        the points back-projected to the plane z = 1 and a plane fitted by linear least
//              squares [BA eq 25-26], para only: the "PER" row of [BA Table 3];
//   PER-axis   the points rectified onto the image plane of a pinhole looking along the camera
//              axis (rays within 85 deg of it), a straight line fitted by orthogonal regression;
//   PER-view   the same with the pinhole aimed at the line (the mean ray of its points);
//   PER-image  the image itself rectified into that view (rectifyImage), Canny there, a
//              straight line through the edges of the line.
// For each direction the two longest lines whose planes differ by >= 20 deg give the vanishing
// direction d = n1 x n2; the angles between the three directions (90 deg each) are compared
// with the truth, as are the directions themselves.
//
//   exp_vanishing_points [--trials N] [--csv FILE] [--summary FILE] [--example FILE.jpg]
//
// --example draws the first clean trial of each camera into FILE_para.jpg and
// FILE_equiangular.jpg (the chosen pairs, their line-images and vanishing points).
// VP_DEBUG=1 in the environment prints the lines that were rejected and why.
//
// Run through tools/vanishing_points.sh, which writes doc/data/vp_*.csv and the figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <string>
#include <vector>

#include "simulation/vanishing_edges.hpp"

using namespace cv::omnilines;
namespace vd = cv::omnilines::vanishing_detail;

namespace {

//! The estimators of a line's plane normal (see the header comment).
enum Method { M_LINE_IMAGE, M_CATPARB, M_DLE, M_PER_AXIS, M_PER_VIEW, M_PER_IMAGE, M_COUNT };
const char* const kMethods[] = {"line-image", "CATPARB",  "DLE",
                                "PER-axis",   "PER-view", "PER-image"};
constexpr int kMethodCount = M_COUNT;
constexpr double kAxisMaxElevation = 85.0;  // PER-axis keeps rays within this of the axis
constexpr double kBand = 2.0;               // edge points within this of the true curve, px
constexpr double kEndMargin = 8.0;          // and this far from its ends (corners), px
constexpr double kViewFov = 120.0;          // perspective views of PER, degrees
constexpr int kViewSize = 800;              // size of the PER-axis plane (only its focal matters)
constexpr int kMinPoints = 20;
constexpr double kMinLength = 50;  // shortest line-image used, px

struct Config {
    std::string name;
    int model;
    double rvlFraction;  // of the half-diagonal
    bool vertical;       // CameraPose::vertical (looking up) or alongCorridor
    double alongFraction;
    double heightMetres;
    double maxElevationDegrees;
};

//! Image quality and calibration accuracy of a run.
struct Condition {
    std::string name;
    double noiseSigma;    // grey levels
    double blurSigma;     // pixels
    double rvlError;      // relative error of the r_vl used for estimation
    cv::Point2d ppError;  // error of the principal point used, pixels
    double arcFraction;   // only the middle part of each line-image is used (1: all)
};

//! One usable ground-truth line: its direction group and the three normals.
struct LineEstimate {
    int group = -1;  // 0, 1, 2: world x, y, z
    double imageLength = 0;
    cv::Vec3d truthNormal;
    cv::Vec3d normal[kMethodCount];
    int points[kMethodCount] = {};
};

int directionGroup(const SyntheticSegment& s) {
    const cv::Vec3d d = cv::Vec3d(s.p1) - cv::Vec3d(s.p0);
    int best = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(d[i]) > std::abs(d[best])) best = i;
    return best;
}

//! A rotation whose third column (the view's forward axis) is @p axis.
cv::Matx33d lookAlong(const cv::Vec3d& axis) {
    const cv::Vec3d z = cv::normalize(axis);
    const cv::Vec3d helper = std::abs(z[1]) < 0.9 ? cv::Vec3d(0, 1, 0) : cv::Vec3d(1, 0, 0);
    const cv::Vec3d x = cv::normalize(helper.cross(z));
    const cv::Vec3d y = z.cross(x);
    return cv::Matx33d(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
}

//! Orthogonal-regression line a u + b v + c = 0 through points (a^2 + b^2 = 1); the foot of
//! the normal from the origin is -c (a, b) and (-b, a) is the direction.
cv::Vec3d fitStraightLine(const std::vector<cv::Point2d>& pts) {
    cv::Vec4d l;
    cv::fitLine(pts, l, cv::DIST_L2, 0, 1e-9, 1e-9);
    const double a = -l[1], b = l[0];
    return cv::Vec3d(a, b, -(a * l[2] + b * l[3]));
}

double angleDeg(const cv::Vec3d& a, const cv::Vec3d& b) {
    return angleBetweenLines(a, b);
}

//! The three normal estimates of ground-truth line @p i; false if a method has too few points.
bool estimateLine(const SyntheticImage& img, const CameraModel& calib, const vd::EdgeImage& edges,
                  const std::vector<std::vector<cv::Point2d> >& pieces, int piece, size_t i,
                  const Condition& cond, LineEstimate* e, std::vector<cv::Point2d>* catPoints) {
    // The edge points on the middle arcFraction of the curve.
    std::vector<cv::Point2d> pts;
    {
        const std::vector<cv::Point2d> all =
            vd::edgePointsNearCurve(edges, pieces, piece, kBand, kEndMargin);
        double length = 0;
        for (size_t k = 0; k + 1 < pieces[piece].size(); ++k)
            length += cv::norm(pieces[piece][k + 1] - pieces[piece][k]);
        const double lo = 0.5 * (1 - cond.arcFraction) * length,
                     hi = 0.5 * (1 + cond.arcFraction) * length;
        for (const cv::Point2d& p : all) {
            double arc = 0;
            vd::distanceToPolyline(pieces[piece], p, &arc);
            if (arc < lo || arc > hi) continue;
            pts.push_back(p);
        }
    }
    // line-image: the plane through the omnidirectional edge points [BC eq 11].
    if (static_cast<int>(pts.size()) < kMinPoints) return false;
    if (!LineImage::normalFromPixels(calib, pts, e->normal[M_LINE_IMAGE])) return false;
    e->points[M_LINE_IMAGE] = static_cast<int>(pts.size());
    *catPoints = pts;
    // CATPARB and DLE [BA §4.2, eq. 21-26], for the paracatadioptric camera.
    if (calib.type() == MODEL_PARA) {
        CatParbFitter::Params fp;
        fp.intrinsics = ParacatadioptricIntrinsics(1, calib.rvl(), 0, calib.principalPoint().x,
                                                   calib.principalPoint().y);
        std::vector<cv::Point2f> pts32(pts.begin(), pts.end());
        for (int m : {M_CATPARB, M_DLE}) {
            fp.method = m == M_CATPARB ? CATPARB_EIGEN : CATPARB_DLE;
            Conic conic;
            if (CatParbFitter::create(fp)->fit(pts32, conic, e->normal[m]) != CONIC_FIT_OK)
                return false;
            e->points[m] = e->points[M_LINE_IMAGE];
        }
    }
    // PER-axis [BA §6]: the points rectified onto the image plane of a pinhole looking along
    // the camera axis (the usual perspective rectification), a straight line fitted there.
    const RectifiedView axisView(RECTIFY_PERSPECTIVE, cv::Size(kViewSize, kViewSize), 90.0);
    std::vector<cv::Point2d> axisPts;
    const double cosMax = std::cos(kAxisMaxElevation * CV_PI / 180);
    for (const cv::Point2d& p : pts) {
        cv::Vec3d r;
        cv::Point2d q;
        if (calib.pixelToRay(p, r) && r[2] > cosMax && axisView.rayToPixel(r, q))
            axisPts.push_back(q);
    }
    if (static_cast<int>(axisPts.size()) < kMinPoints) return false;
    e->normal[M_PER_AXIS] = axisView.planeNormalOfLine(fitStraightLine(axisPts));
    e->points[M_PER_AXIS] = static_cast<int>(axisPts.size());
    // The perspective views of PER-points and PER-image look along the mean ray of the points.
    cv::Vec3d mean(0, 0, 0);
    std::vector<cv::Vec3d> rays;
    for (const cv::Point2d& p : pts) {
        cv::Vec3d r;
        if (calib.pixelToRay(p, r)) {
            rays.push_back(r);
            mean += r;
        }
    }
    // The view has the source's resolution at its centre (so that a pixel of jitter means the
    // same in both): focal = the geometric mean of the radial and tangential image scales,
    // dr/dphi and r / sin(phi), at the elevation of the view axis.
    const double phi = std::acos(std::min(1.0, cv::normalize(mean)[2]));
    const double h = 1e-4, r = calib.radiusFromElevation(phi);
    const double dr =
        (calib.radiusFromElevation(phi + h) - calib.radiusFromElevation(phi - h)) / (2 * h);
    const double scale = phi > 1e-3 ? std::sqrt(dr * r / std::sin(phi)) : dr;
    const int viewSize = std::max(
        200, std::min(2000,
                      static_cast<int>(std::lround(2 * scale * std::tan(kViewFov * CV_PI / 360)))));
    const RectifiedView view(RECTIFY_PERSPECTIVE, cv::Size(viewSize, viewSize), kViewFov, 0, 0,
                             lookAlong(mean));
    // PER-points: rectify the points, fit a straight line.
    std::vector<cv::Point2d> flat;
    for (const cv::Vec3d& ray : rays) {
        cv::Point2d q;
        if (view.rayToPixel(ray, q) && q.x > -0.5 && q.y > -0.5 && q.x < viewSize - 0.5 &&
            q.y < viewSize - 0.5)
            flat.push_back(q);
    }
    if (static_cast<int>(flat.size()) < kMinPoints) return false;
    e->normal[M_PER_VIEW] = view.planeNormalOfLine(fitStraightLine(flat));
    e->points[M_PER_VIEW] = static_cast<int>(flat.size());
    // PER-image: rectify the image with the calibration, detect edges there. The true lines
    // are placed in the view with the true camera (the calibration may be off).
    cv::Mat rectified, mask;
    rectifyImage(img.image, calib, view, rectified);
    rectifyImage(img.fieldOfViewMask, calib, view, mask, cv::INTER_NEAREST);
    const vd::EdgeImage viewEdges = vd::detectEdges(rectified, 30, 70, mask);
    // Where the line is in the view: the PER-view line over the extent of its points (they
    // were rectified with the same calibration as the image, and are already away from the
    // line's ends). The other lines' true images mark the ambiguous pixels.
    std::vector<std::vector<cv::Point2d> > segments;
    for (size_t j = 0; j < img.lines.size(); ++j) {
        cv::Point2d a, b;
        if (j != i && vd::perspectiveSegment(view, cv::Vec3d(img.lines[j].p0Camera),
                                             cv::Vec3d(img.lines[j].p1Camera), &a, &b))
            segments.push_back({a, b});
    }
    const cv::Vec3d l = fitStraightLine(flat);
    const cv::Point2d dir(-l[1], l[0]), foot(-l[0] * l[2], -l[1] * l[2]);
    double tMin = 1e300, tMax = -1e300;
    for (const cv::Point2d& q : flat) {
        tMin = std::min(tMin, (q - foot).dot(dir));
        tMax = std::max(tMax, (q - foot).dot(dir));
    }
    segments.push_back({foot + tMin * dir, foot + tMax * dir});
    std::vector<cv::Point2d> viewPts =
        vd::edgePointsNearCurve(viewEdges, segments, segments.size() - 1, kBand, 1.0);
    if (static_cast<int>(viewPts.size()) < kMinPoints) return false;
    e->normal[M_PER_IMAGE] = view.planeNormalOfLine(fitStraightLine(viewPts));
    e->points[M_PER_IMAGE] = static_cast<int>(viewPts.size());
    return true;
}

struct TrialResult {
    bool ok = false;
    double angleError[kMethodCount][3];      // pairs x-y, x-z, y-z
    double directionError[kMethodCount][3];  // groups x, y, z
    double normalError[kMethodCount] = {};
    bool available[kMethodCount] = {};
    int normals = 0;
};

/** One rendered image: per direction the two longest usable lines whose planes differ by
    >= 20 deg, their normals by the three methods, the vanishing directions and the angles.
    Draws the example figure when @p example is not empty. */
TrialResult runTrial(const Config& cfg, const Condition& cond, int trial,
                     const std::string& example) {
    const cv::Size size(1024, 768);
    CorridorParams cp;
    cp.seed = static_cast<uint64>(trial + 1);
    const Scene scene = Scene::corridor(cp);
    const CameraModel camera(cfg.model, rvlForImage(size, cfg.rvlFraction),
                             cv::Point2d(511.5 + 3.1, 383.5 - 2.3));
    const CameraModel calib = camera.withRvl(camera.rvl() * (1 + cond.rvlError))
                                  .withPrincipalPoint(camera.principalPoint() + cond.ppError);
    const CameraPose base =
        cfg.vertical ? CameraPose::vertical(scene, cfg.alongFraction, cfg.heightMetres, true)
                     : CameraPose::alongCorridor(scene, cfg.alongFraction, cfg.heightMetres);
    const CameraPose pose = base.perturbed(scene, 4.0, 0.1, 1000 + trial);
    RenderParams rp;
    rp.noiseSeed = static_cast<uint64>(trial + 7);
    rp.noiseSigma = cond.noiseSigma;
    rp.blurSigma = cond.blurSigma;
    rp.maxElevationDegrees = cfg.maxElevationDegrees;
    const SyntheticImage img = renderSyntheticImage(camera, size, scene, pose, rp);
    const vd::EdgeImage edges = vd::detectEdges(img.image, 30, 70, img.fieldOfViewMask);

    // Every visible piece of every line, for the "other curves" exclusion.
    std::vector<std::vector<cv::Point2d> > pieces;
    std::vector<int> longestPiece(img.lines.size(), -1);
    for (size_t i = 0; i < img.lines.size(); ++i)
        for (const auto& poly : img.lines[i].imagePolylines) {
            if (longestPiece[i] < 0 || poly.size() > pieces[longestPiece[i]].size())
                longestPiece[i] = static_cast<int>(pieces.size());
            pieces.push_back(poly);
        }

    TrialResult result;
    cv::Vec3d truthDir[3];
    for (int g = 0; g < 3; ++g) truthDir[g] = pose.rotation.t() * cv::Vec3d(g == 0, g == 1, g == 2);
    LineEstimate chosen[3][2];
    std::vector<cv::Point2d> chosenPoints[3][2];
    for (int g = 0; g < 3; ++g) {
        std::vector<size_t> idx;
        for (size_t i = 0; i < img.lines.size(); ++i)
            if (directionGroup(img.lines[i]) == g && img.lines[i].imageLength >= kMinLength &&
                longestPiece[i] >= 0)
                idx.push_back(i);
        std::sort(idx.begin(), idx.end(), [&](size_t p, size_t q) {
            return img.lines[p].imageLength > img.lines[q].imageLength;
        });
        int have = 0;
        for (size_t k = 0; k < idx.size() && have < 2; ++k) {
            const SyntheticSegment& s = img.lines[idx[k]];
            if (have == 1 && angleDeg(chosen[g][0].truthNormal, s.normal) < 20) continue;
            LineEstimate e;
            e.group = g;
            e.imageLength = s.imageLength;
            e.truthNormal = s.normal;
            if (!estimateLine(img, calib, edges, pieces, longestPiece[idx[k]], idx[k], cond, &e,
                              &chosenPoints[g][have])) {
                if (std::getenv("VP_DEBUG"))
                    std::fprintf(stderr, "  line %zu %s len %.0f: points %d %d %d %d\n", idx[k],
                                 s.label.c_str(), s.imageLength, e.points[M_LINE_IMAGE],
                                 e.points[M_PER_AXIS], e.points[M_PER_VIEW], e.points[M_PER_IMAGE]);
                continue;
            }
            chosen[g][have++] = e;
        }
        if (std::getenv("VP_DEBUG"))
            std::fprintf(stderr, "group %d: %zu candidates, %d usable\n", g, idx.size(), have);
        if (have < 2) return result;
    }
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (int m = 0; m < kMethodCount; ++m) {
        result.available[m] = (m != M_CATPARB && m != M_DLE) || camera.type() == MODEL_PARA;
        if (!result.available[m]) continue;
        cv::Vec3d dir[3];
        double normalSum = 0;
        for (int g = 0; g < 3; ++g) {
            if (!vanishingDirection(chosen[g][0].normal[m], chosen[g][1].normal[m], dir[g]))
                return result;
            result.directionError[m][g] = angleDeg(dir[g], truthDir[g]);
            for (int k = 0; k < 2; ++k)
                normalSum += angleDeg(chosen[g][k].normal[m], chosen[g][k].truthNormal);
        }
        for (int p = 0; p < 3; ++p)
            result.angleError[m][p] = std::abs(angleDeg(dir[pairs[p][0]], dir[pairs[p][1]]) - 90.0);
        result.normalError[m] = normalSum / 6;
    }
    result.normals = 6;
    result.ok = true;

    if (!example.empty()) {
        // The chosen pairs (edge points and CAT line-images) and their vanishing points.
        cv::Mat overlay;
        cv::cvtColor(img.image, overlay, cv::COLOR_GRAY2BGR);
        const cv::Scalar colours[3] = {cv::Scalar(0, 0, 255), cv::Scalar(255, 128, 0),
                                       cv::Scalar(0, 200, 255)};
        for (int g = 0; g < 3; ++g) {
            for (int k = 0; k < 2; ++k) {
                const LineImage li(calib, chosen[g][k].normal[M_LINE_IMAGE]);
                for (const auto& poly : li.samplePolylines(2.0, 2000)) {
                    std::vector<cv::Point> ip;
                    for (const cv::Point2d& p : poly) ip.emplace_back(cvRound(p.x), cvRound(p.y));
                    cv::polylines(overlay, ip, false, colours[g], 1, cv::LINE_AA);
                }
                for (const cv::Point2d& p : chosenPoints[g][k])
                    cv::circle(overlay, p, 1, cv::Scalar(0, 220, 0), -1, cv::LINE_AA);
            }
            cv::Vec3d d;
            if (!vanishingDirection(chosen[g][0].normal[M_LINE_IMAGE],
                                    chosen[g][1].normal[M_LINE_IMAGE], d))
                continue;
            std::vector<cv::Point2d> vps;
            vanishingPoints(calib, d, vps);
            for (const cv::Point2d& p : vps)
                cv::drawMarker(overlay, p, colours[g], cv::MARKER_TILTED_CROSS, 28, 3);
        }
        cv::imwrite(example, overlay);
    }
    return result;
}

double meanOf(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / v.size();
}

double stdOf(const std::vector<double>& v) {
    const double m = meanOf(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return v.size() < 2 ? 0 : std::sqrt(s / (v.size() - 1));
}

}  // namespace

int main(int argc, char** argv) {
    int trials = 20;
    std::string csvPath = "vp_trials.csv", summaryPath = "vp_summary.csv", example;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--trials" && i + 1 < argc)
            trials = std::max(1, std::atoi(argv[++i]));
        else if (a == "--csv" && i + 1 < argc)
            csvPath = argv[++i];
        else if (a == "--summary" && i + 1 < argc)
            summaryPath = argv[++i];
        else if (a == "--example" && i + 1 < argc)
            example = argv[++i];
        else {
            std::fprintf(stderr,
                         "usage: exp_vanishing_points [--trials N] [--csv FILE] [--summary "
                         "FILE] [--example FILE.png]\n");
            return 2;
        }
    }
    const Config configs[] = {
        // [BA §6]: a paracatadioptric camera with a 180 deg field of view, axis vertical (here
        // looking up, 2.4 m from an end wall, 1.2 m above the floor); r_vl = half the
        // half-diagonal (their 2272 x 1704 image has f_c = 700 px, 0.49 of its half-diagonal).
        {"para", MODEL_PARA, 0.5, true, 0.1, 1.2, 90.0},
        // The same on a forward-looking equiangular fisheye with a 190 deg field of view.
        {"equiangular", MODEL_EQUIANGULAR, 0.9, false, 0.2, 1.45, 95.0},
    };
    const Condition conditions[] = {
        {"clean", 2.0, 0.0, 0.0, cv::Point2d(0, 0), 1.0},
        // [BA Table 2] calibrates f_c to +-1.5 % and the centre to +-6 px: a calibration off
        // by that much, and a noisier, blurred image.
        {"calib-error", 6.0, 1.0, 0.015, cv::Point2d(4, -3), 1.0},
        // Exact calibration, a very noisy image (sigma 12) and only the middle 40 % of each
        // line: few, noisy points on short arcs, where a fit after rectification is expected
        // to suffer most [BA §6].
        {"short-noisy", 12.0, 1.0, 0.0, cv::Point2d(0, 0), 0.4},
    };
    std::ofstream csv(csvPath);
    csv << "camera,condition,trial,method,err_xy_deg,err_xz_deg,err_yz_deg,dir_err_x_deg,"
           "dir_err_y_deg,dir_err_z_deg,mean_normal_err_deg\n";
    std::ofstream summary(summaryPath);
    summary << "camera,condition,method,trials,mean_xy,mean_xz,mean_yz,mean_angle_err,"
               "std_angle_err,mean_dir_err,mean_normal_err\n";
    std::printf(
        "| camera | condition | method | x-y | x-z | y-z | mean | std | direction |"
        " normal |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Config& cfg : configs) {
        for (const Condition& cond : conditions) {
            std::vector<double> pairErr[kMethodCount][3], allErr[kMethodCount],
                dirErr[kMethodCount], normErr[kMethodCount];
            int used = 0;
            for (int t = 0; t < trials; ++t) {
                const bool draw = t == 0 && !example.empty() && cond.name == "clean";
                const size_t dot = example.rfind('.');
                const std::string stem = example.substr(0, dot);
                const std::string ext = dot == std::string::npos ? ".png" : example.substr(dot);
                const std::string ex = draw ? stem + "_" + cfg.name + ext : "";
                const TrialResult r = runTrial(cfg, cond, t, ex);
                if (!r.ok) {
                    std::fprintf(stderr,
                                 "%s %s trial %d: not every direction has two usable lines\n",
                                 cfg.name.c_str(), cond.name.c_str(), t);
                    continue;
                }
                ++used;
                for (int m = 0; m < kMethodCount; ++m) {
                    if (!r.available[m]) continue;
                    csv << cfg.name << "," << cond.name << "," << t << "," << kMethods[m];
                    for (int p = 0; p < 3; ++p) {
                        csv << "," << r.angleError[m][p];
                        pairErr[m][p].push_back(r.angleError[m][p]);
                        allErr[m].push_back(r.angleError[m][p]);
                    }
                    for (int g = 0; g < 3; ++g) {
                        csv << "," << r.directionError[m][g];
                        dirErr[m].push_back(r.directionError[m][g]);
                    }
                    csv << "," << r.normalError[m] << "\n";
                    normErr[m].push_back(r.normalError[m]);
                }
            }
            for (int m = 0; m < kMethodCount; ++m) {
                if (allErr[m].empty()) continue;
                summary << cfg.name << "," << cond.name << "," << kMethods[m] << "," << used;
                for (int p = 0; p < 3; ++p) summary << "," << meanOf(pairErr[m][p]);
                summary << "," << meanOf(allErr[m]) << "," << stdOf(allErr[m]) << ","
                        << meanOf(dirErr[m]) << "," << meanOf(normErr[m]) << "\n";
                std::printf(
                    "| %s (%d) | %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                    cfg.name.c_str(), used, cond.name.c_str(), kMethods[m], meanOf(pairErr[m][0]),
                    meanOf(pairErr[m][1]), meanOf(pairErr[m][2]), meanOf(allErr[m]),
                    stdOf(allErr[m]), meanOf(dirErr[m]), meanOf(normErr[m]));
            }
        }
    }
    return 0;
}

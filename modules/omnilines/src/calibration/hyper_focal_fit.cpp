// SPDX-License-Identifier: Apache-2.0
// estimateHyperFocal(): the hyper focal f, r_vl and the principal point of a hypercatadioptric
// camera from detected line-images (doc/derivations/hyper-focal.md): a seed from the gradients
// of triples of edge points [BC App. B] and a scan of xi, then the joint refinement of
// camera_pixel_fit.hpp with f free.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/hyper_focal.hpp>

#include "calibration/camera_pixel_fit.hpp"

namespace cv {
namespace omnilines {

namespace {

using pixelfit::Problem;
using pixelfit::Solution;

//! Fewer line-images leave r_vl, f and the normals undetermined (a line-image's conic gives
//! three conditions on the camera beyond its normal; two cameras parameters and the point need
//! more than one, and one bad line-image should not decide).
const int kMinLines = 3;
//! Triples of edge points per line-image for the gradient seed, and their least spread (share
//! of the line-image's points between two of them).
const int kTriplesPerLine = 24;
//! The xi of the scan seed.
const double kScanXi[] = {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.94, 0.98};
//! f counts as determined when its sd is at most this share of it.
const double kMaxRelativeSigma = 0.2;
//! Search interval of f for a triple, relative to the detections' r_vl: xi from 0.05 to 0.9996.
const double kMinFocalShare = 0.05, kMaxFocalShare = 35;

//! f of a hyper camera with r_vl R and xi = f / sqrt(R^2 + f^2).
double focalOfXi(double R, double xi) {
    return R * xi / std::sqrt(1 - xi * xi);
}

//! Bilinear sample of a CV_32F image at (x, y), clamped to the image.
float sampleBilinear(const Mat& m, float x, float y) {
    x = std::min(std::max(x, 0.0f), m.cols - 1.001f);
    y = std::min(std::max(y, 0.0f), m.rows - 1.001f);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const float ax = x - x0, ay = y - y0;
    const float* r0 = m.ptr<float>(y0);
    const float* r1 = m.ptr<float>(y0 + 1);
    return (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) +
           ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
}

/** The gradient seed: log f of every triple with exactly one root, over triples of inliers spread
    along each line-image (one point in each third of its inliers), gradients by a 3x3 Sobel
    filter of the image smoothed with sigma 1 px (the detector's edge scale). */
void gradientSeedLogs(const std::vector<DetectionResult>& detections,
                      const std::vector<Mat>& images, double R0, std::vector<double>& logs) {
    RNG rng(0x4b1e5eedull);
    for (size_t d = 0; d < detections.size(); ++d) {
        Mat gray, smooth, gx, gy;
        if (images[d].channels() == 1)
            gray = images[d];
        else
            cvtColor(images[d], gray, COLOR_BGR2GRAY);
        GaussianBlur(gray, smooth, Size(0, 0), 1.0);
        Sobel(smooth, gx, CV_32F, 1, 0, 3);
        Sobel(smooth, gy, CV_32F, 0, 1, 3);
        const Point2d pp = detections[d].principalPoint;
        for (const DetectedLineImage& line : detections[d].lines) {
            const int n = static_cast<int>(line.inliers.size());
            if (n < 12) continue;
            for (int t = 0; t < kTriplesPerLine; ++t) {
                const int idx[3] = {rng.uniform(0, n / 3), rng.uniform(n / 3, 2 * n / 3),
                                    rng.uniform(2 * n / 3, n)};
                std::vector<Point2d> centred, grads;
                for (int i : idx) {
                    const Point2f& q = line.inliers[i];
                    centred.push_back(Point2d(q.x - pp.x, q.y - pp.y));
                    grads.push_back(
                        Point2d(sampleBilinear(gx, q.x, q.y), sampleBilinear(gy, q.x, q.y)));
                }
                std::vector<double> roots;
                if (hyperFocalFromGradients(centred, grads, kMinFocalShare * R0,
                                            kMaxFocalShare * R0, roots) == 1)
                    logs.push_back(std::log(roots[0]));
            }
        }
    }
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

//! The training cost with f fixed and r_vl refined from R0 (a one-variable BOBYQA).
double costAtFocal(Problem P, double f) {
    P.f = f;
    P.withFocal = P.withPP = false;
    P.terms = 0;
    const Solution s = pixelfit::solve(P, {1.0}, false, 200);
    return s.ok ? s.trainMse : std::numeric_limits<double>::infinity();
}

void checkInputs(const std::vector<DetectionResult>& detections, const std::vector<Mat>& images) {
    if (detections.empty()) CV_Error(Error::StsBadArg, "estimateHyperFocal: no detections");
    for (size_t i = 0; i < detections.size(); ++i) {
        const DetectionResult& d = detections[i];
        if (!d.found())
            CV_Error_(Error::StsBadArg,
                      ("estimateHyperFocal: detection %d found no line-images", int(i)));
        if (d.imageSize != detections[0].imageSize)
            CV_Error(Error::StsBadArg,
                     "estimateHyperFocal: the detections are not of one camera (image sizes "
                     "differ)");
        if (!cameraModelHasRvl(d.model))
            CV_Error(Error::StsBadArg, "estimateHyperFocal: a detection's model has no r_vl");
    }
    if (!images.empty()) {
        if (images.size() != detections.size())
            CV_Error(Error::StsBadArg, "estimateHyperFocal: give one image per detection, or none");
        for (size_t i = 0; i < images.size(); ++i)
            if (images[i].size() != detections[i].imageSize ||
                (images[i].depth() != CV_8U && images[i].depth() != CV_16U &&
                 images[i].depth() != CV_32F) ||
                (images[i].channels() != 1 && images[i].channels() != 3))
                CV_Error_(Error::StsBadArg,
                          ("estimateHyperFocal: image %d is not a grey or BGR image of the "
                           "detection's size",
                           int(i)));
    }
}

}  // namespace

CameraModel HyperFocalFit::camera() const {
    return CameraModel(MODEL_HYPER, rvl, principalPoint, hyperFocal);
}

void estimateHyperFocal(const std::vector<DetectionResult>& detections, InputArrayOfArrays images,
                        bool refinePrincipalPoint, HyperFocalFit& fit) {
    std::vector<Mat> imgs;
    if (!images.empty()) images.getMatVector(imgs);
    checkInputs(detections, imgs);
    fit = HyperFocalFit();
    // The pixels, gathered under the detections' own model; fitted under hyper.
    Problem P;
    P.model = detections.front().model;
    P.f = detections.front().hyperFocal;
    pixelfit::gatherPixels(detections, P);
    P.model = MODEL_HYPER;
    P.withPP = refinePrincipalPoint;
    fit.lineCount = static_cast<int>(P.lines.size());
    fit.pointCount = static_cast<int>(P.x.size());
    fit.rvl = P.R0;
    fit.principalPoint = P.pp0;
    if (fit.lineCount < kMinLines) {
        fit.status = "hyper focal not estimated: " + std::to_string(fit.lineCount) +
                     " line-images, at least " + std::to_string(kMinLines) + " are needed";
        return;
    }

    // Seeds: the gradients of triples [BC App. B], and the scan of xi.
    std::vector<double> logs;
    if (!imgs.empty()) gradientSeedLogs(detections, imgs, P.R0, logs);
    fit.gradientTriples = static_cast<int>(logs.size());
    if (!logs.empty()) fit.gradientSeed = std::exp(median(logs));
    double bestCost = std::numeric_limits<double>::infinity(), start = 0;
    for (double xi : kScanXi) {
        const double f = focalOfXi(P.R0, xi), c = costAtFocal(P, f);
        if (c < bestCost) {
            bestCost = c;
            fit.scanSeed = start = f;
        }
    }
    if (fit.gradientSeed > 0 && costAtFocal(P, fit.gradientSeed) < bestCost)
        start = fit.gradientSeed;
    if (!(start > 0)) {
        fit.status = "hyper focal not estimated: no hyper camera fits these line-images";
        return;
    }

    // The joint refinement: x = (R / R0, log(f / start), [point]).
    P.f = start;
    P.withFocal = true;
    std::vector<double> x0 = {1.0, 0.0};
    if (P.withPP) x0.insert(x0.end(), {0.0, 0.0});
    const Solution s = pixelfit::solve(P, x0);
    if (!s.ok) {
        fit.status = "hyper focal not estimated: the joint refinement failed";
        return;
    }
    const pixelfit::Camera c = pixelfit::unpack(P, s.x.data());
    const Mat& C = s.covariance;
    const int fi = P.focalIndex(), pi = P.pointIndex();
    fit.hyperFocal = c.f;
    fit.hyperFocalSigma = c.f * std::sqrt(C.at<double>(fi, fi));  // d f = f d(log f)
    fit.rvl = c.R;
    fit.rvlSigma = P.R0 * std::sqrt(C.at<double>(0, 0));
    fit.rvlCorrelation = pixelfit::correlation(C, 0, fi);
    fit.xi = c.f / std::hypot(c.R, c.f);
    fit.principalPoint = c.pp;
    fit.principalPointRefined = P.withPP;
    if (P.withPP)
        fit.principalPointSigma =
            Point2d(std::sqrt(C.at<double>(pi, pi)), std::sqrt(C.at<double>(pi + 1, pi + 1)));
    fit.rms = std::sqrt(s.trainMse);
    const bool atBound = std::abs(s.x[fi]) > 0.99 * std::log(8.0);
    fit.determined = !atBound && fit.hyperFocalSigma <= kMaxRelativeSigma * fit.hyperFocal;
    char text[256];
    std::snprintf(text, sizeof text,
                  "hyper focal %.1f px (sd %.1f, xi %.4f) from %d line-images; seeds: gradients "
                  "[BC App. B] %.1f px (%d triples), xi scan %.1f px%s%s",
                  fit.hyperFocal, fit.hyperFocalSigma, fit.xi, fit.lineCount, fit.gradientSeed,
                  fit.gradientTriples, fit.scanSeed,
                  fit.determined ? "" : "; not determined by these line-images",
                  atBound ? " (at the bound of the search, a factor 8 from the seed)" : "");
    fit.status = text;
}

}  // namespace omnilines
}  // namespace cv

// SPDX-License-Identifier: Apache-2.0
// estimatePrincipalPoint(): the principal point from the line-images. From each start (the
// centre of the valid-area circle, the image centre), rounds of LineImageDetector::detect() and
// refinePrincipalPoint() (detector_principal_point.cpp) until the point stops moving; the start
// whose detection scores better (scoreDetections()) wins; a wide covariance or an implausible
// point gives PRINCIPAL_POINT_ILL_CONDITIONED and the detection at the start.
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/omnilines/principal_point.hpp>

#include "calibration/principal_point_start.hpp"
#include "numerics/robust_statistics.hpp"

namespace cv {
namespace omnilines {

std::string principalPointStatusName(int status) {
    switch (status) {
        case PRINCIPAL_POINT_GIVEN:
            return "given";
        case PRINCIPAL_POINT_ESTIMATED:
            return "estimated";
        case PRINCIPAL_POINT_ILL_CONDITIONED:
            return "ill_conditioned";
        default:
            CV_Error_(Error::StsBadArg, ("principalPointStatusName: unknown status %d", status));
    }
}

namespace {

//! 360 deg minus the largest gap between the azimuths of @p pts about @p c, degrees.
double coveredDegrees(const std::vector<Point2d>& pts, Point2d c) {
    std::vector<double> a;
    for (const Point2d& p : pts) a.push_back(std::atan2(p.y - c.y, p.x - c.x));
    std::sort(a.begin(), a.end());
    double gap = a.front() + 2 * CV_PI - a.back();
    for (size_t i = 1; i < a.size(); ++i) gap = std::max(gap, a[i] - a[i - 1]);
    return 360 - gap * 180 / CV_PI;
}

struct Run {
    Point2d start;
    std::string name;
    DetectionResult result;
    Point2d reached;                                           //!< the last point of the rounds
    double sd = std::numeric_limits<double>::infinity();       //!< of the returned point
    double linesSd = std::numeric_limits<double>::infinity();  //!< of the lines' estimate
    int rounds = 0;
    std::string reason;
    //! The outer border's centre as a prior of the point (when usePrior), pixels.
    bool usePrior = false;
    Point2d prior;
    bool priorUsed = false;  //!< the last round fused the prior
};

/** Combines the point @p lines from the line-images (covariance @p C) with the outer border's
    centre @p rim: the inverse-covariance weighted mean (C + s_m^2 I)^-1 and s_r^-2 I, where s_m
    is the model-mismatch floor of the line estimate and s_r the spread of the border's centre
    about the principal point (PrincipalPointParams). The line-images' covariance alone is
    optimistic on a real lens: the ideal model's curves do not fit its profile, which moves the
    point by a few pixels (doc/principal-point-and-model.md); the image circle's centre is an
    independent measurement of the same point. When the two disagree by more than 3 standard
    deviations of their difference, they measure different things (a decentred rim) and the
    line-images are kept. Returns the fused covariance through @p C. */
Point2d fuseWithBorder(Point2d lines, Matx22d& C, Point2d rim, double mismatchPx, double rimPx,
                       bool& fused) {
    const Matx22d L = C + Matx22d(mismatchPx * mismatchPx, 0, 0, mismatchPx * mismatchPx);
    const double r2 = rimPx * rimPx;
    const Point2d d = lines - rim;
    const Matx22d S = L + Matx22d(r2, 0, 0, r2);
    const Matx21d dv(d.x, d.y);
    const double m2 = (dv.t() * S.inv() * dv)(0);
    fused = std::isfinite(m2) && m2 <= 9;
    if (!fused) return lines;
    const Matx22d Li = L.inv(), Ri(1 / r2, 0, 0, 1 / r2);
    const Matx22d F = (Li + Ri).inv();
    const Matx21d x = F * (Li * Matx21d(lines.x, lines.y) + Ri * Matx21d(rim.x, rim.y));
    C = F;
    return Point2d(x(0), x(1));
}

double worstStandardDeviation(const Matx22d& C) {
    if (!std::isfinite(C(0, 0)) || !std::isfinite(C(1, 1)) || !std::isfinite(C(0, 1)))
        return std::numeric_limits<double>::infinity();
    const double t = 0.5 * (C(0, 0) + C(1, 1));
    const double d =
        std::sqrt(0.25 * (C(0, 0) - C(1, 1)) * (C(0, 0) - C(1, 1)) + C(0, 1) * C(0, 1));
    return std::sqrt(std::max(0.0, t + d));
}

/** Rounds of detection and refinement from run.start; run.reason stays empty when the point
    converged, is well determined and plausible. Each round detects at the point and refines it
    with the inliers found there (one joint robust fit); the rounds stop when the refinement
    moves the point by less than p.convergencePx, and the detection of that round is the
    result, so the reported point is the one the line-images were detected at. */
void iterate(LineImageDetector& detector, const Mat& image, CameraDescription camera,
             const Mat& mask, const PrincipalPointParams& p, Run& run) {
    const Size size = image.size();
    const double radius = p.searchFraction * std::min(size.width, size.height);
    Point2d pp = run.start;
    run.reached = pp;
    camera.principalPoint = pp;
    detector.detect(image, camera, run.result, mask);
    const DetectionResult first = run.result;
    for (run.rounds = 1; run.rounds <= p.rounds; ++run.rounds) {
        if (!run.result.found()) {
            run.reason = "no line-image found";
            break;
        }
        Point2d next;
        double rvl;
        Matx22d cov;
        if (!refinePrincipalPoint(run.result, p.stepPx, p.maxLines, next, rvl, cov)) {
            run.reason = "the refinement failed";
            break;
        }
        // Whether the line-images fix the point is decided on their own covariance; the
        // reported deviation is that of the fused point.
        run.linesSd = worstStandardDeviation(cov);
        if (run.usePrior) {
            const double side = std::min(size.width, size.height);
            bool fused = false;
            next = fuseWithBorder(next, cov, run.prior, p.modelMismatchFraction * side,
                                  p.borderCentreFraction * side, fused);
            run.priorUsed = fused;
        }
        run.sd = worstStandardDeviation(cov);
        run.reached = next;
        if (norm(next - run.start) > radius) {
            run.reason = "the estimate left the plausible range";
            break;
        }
        next.x = std::min(std::max(next.x, 0.0), size.width - 1.0);
        next.y = std::min(std::max(next.y, 0.0), size.height - 1.0);
        const double moved = norm(next - pp);
        if (moved < p.convergencePx) break;
        if (run.rounds == p.rounds) {
            // Still moving after the last round (the detections at two nearby points differ):
            // the step counts as an uncertainty of half its length.
            if (moved > 2 * p.maxStandardDeviationPx) run.reason = "the estimate did not converge";
            break;
        }
        pp = next;
        camera.principalPoint = pp;
        detector.detect(image, camera, run.result, mask);
    }
    if (run.rounds > p.rounds) run.rounds = p.rounds;
    // With the border's centre fused the point is fixed by both; alone, the line-images must
    // fix it.
    if (run.reason.empty() && !run.priorUsed && !(run.linesSd <= p.maxStandardDeviationPx))
        run.reason = "the line-images do not fix it (standard deviation " +
                     format("%.2g", run.linesSd) + " px)";
    if (!run.reason.empty()) run.result = first;
}

}  // namespace

bool fitValidAreaCircle(InputArray maskIn, Point2d& centre, double& radius) {
    const Mat mask = maskIn.getMat();
    if (mask.empty() || mask.type() != CV_8UC1)
        CV_Error(Error::StsBadArg, "fitValidAreaCircle: the mask must be a non-empty 8-bit image");
    Mat bin = mask != 0;
    std::vector<std::vector<Point> > contours;
    findContours(bin, contours, RETR_EXTERNAL, CHAIN_APPROX_NONE);
    if (contours.empty()) return false;
    const auto largest =
        std::max_element(contours.begin(), contours.end(),
                         [](const std::vector<Point>& a, const std::vector<Point>& b) {
                             return a.size() < b.size();
                         });
    // The border along the image frame is not the rim: points within kFrameBand of the frame
    // are dropped (the detector's valid area is eroded by its mask margin, 5 px by default).
    const int kFrameBand = 10;
    std::vector<Point2d> pts;
    for (const Point& q : *largest)
        if (q.x >= kFrameBand && q.y >= kFrameBand && q.x < mask.cols - kFrameBand &&
            q.y < mask.rows - kFrameBand)
            pts.emplace_back(q.x, q.y);
    if (pts.size() < 50) return false;
    // Kasa's fit by SVD of the design matrix in pixel coordinates.
    const Point2d origin(0, 0);
    robust::CircleFit circle;
    if (!robust::fitCircleKasa(pts, origin, circle, robust::KASA_SVD)) return false;
    Point2d c = circle.centre;
    double r = circle.radius;
    // One pass without the points off the circle (a notch, a strut of the mirror mount).
    std::vector<Point2d> kept;
    for (const Point2d& q : pts)
        if (std::abs(norm(q - c) - r) < 3) kept.push_back(q);
    if (kept.size() < 50 || !robust::fitCircleKasa(kept, origin, circle, robust::KASA_SVD))
        return false;
    c = circle.centre;
    r = circle.radius;
    if (circle.rms > 2 || kept.size() < 0.8 * pts.size()) return false;
    if (coveredDegrees(kept, c) < 60) return false;
    centre = c;
    radius = r;
    return true;
}

namespace detection {

Point2d principalPointStart(LineImageDetector& detector, const Mat& image, const Mat& mask,
                            PrincipalPointEstimate& estimate) {
    const Point2d centre((image.cols - 1) / 2.0, (image.rows - 1) / 2.0);
    // The valid area at the image centre gives the outer border (the lens circle or the mirror
    // rim), whose centre is the physical prior of the principal point; its edges are kept by
    // the detector for the detections that follow. A user mask's border is fitted instead.
    ValidArea area;
    Mat valid;
    detector.findValidArea(image, centre, area, valid, mask);
    Point2d circle;
    double radius = 0;
    if (area.outerFound) {
        circle = area.outerCentre;
        radius = area.outerRadius;
        estimate.validAreaCircleFound = true;
    } else {
        estimate.validAreaCircleFound = !valid.empty() && fitValidAreaCircle(valid, circle, radius);
    }
    if (estimate.validAreaCircleFound) {
        estimate.validAreaCentre = circle;
        estimate.validAreaRadius = radius;
    }
    const bool inside = estimate.validAreaCircleFound && circle.x >= 0 && circle.y >= 0 &&
                        circle.x <= image.cols - 1 && circle.y <= image.rows - 1;
    estimate.startName = inside ? "valid_area_circle" : "image_centre";
    estimate.start = inside ? circle : centre;
    return estimate.start;
}

}  // namespace detection

void estimatePrincipalPoint(const Ptr<LineImageDetector>& detector, InputArray imageIn, int model,
                            DetectionResult& result, PrincipalPointEstimate& estimate,
                            InputArray maskIn, const PrincipalPointParams& p) {
    if (detector.empty()) CV_Error(Error::StsBadArg, "estimatePrincipalPoint: no detector");
    estimatePrincipalPoint(detector, imageIn, CameraDescription(model), result, estimate, maskIn,
                           p);
}

void estimatePrincipalPoint(const Ptr<LineImageDetector>& detector, InputArray imageIn,
                            const CameraDescription& camera, DetectionResult& result,
                            PrincipalPointEstimate& estimate, InputArray maskIn,
                            const PrincipalPointParams& p) {
    if (detector.empty()) CV_Error(Error::StsBadArg, "estimatePrincipalPoint: no detector");
    camera.validate();
    if (p.rounds < 1 || !(p.stepPx > 0) || !(p.searchFraction > 0) ||
        !(p.maxStandardDeviationPx > 0) || p.maxLines < 1 || !(p.convergencePx > 0) ||
        !(p.borderCentreFraction >= 0) || !(p.modelMismatchFraction >= 0) ||
        (!p.startFromValidArea && !p.startFromImageCentre))
        CV_Error(Error::StsBadArg,
                 "estimatePrincipalPoint: rounds, stepPx, searchFraction, "
                 "maxStandardDeviationPx, maxLines and convergencePx must be positive, "
                 "borderCentreFraction and modelMismatchFraction not negative, and one start "
                 "enabled");
    const Mat image = imageIn.getMat(), mask = maskIn.getMat();
    if (image.empty()) CV_Error(Error::StsBadArg, "estimatePrincipalPoint: empty image");
    estimate = PrincipalPointEstimate();
    if (camera.principalPointKnown) {
        detector->detect(image, camera, result, mask);
        estimate.principalPoint = estimate.start = estimate.refinedPoint = camera.principalPoint;
        estimate.status = PRINCIPAL_POINT_GIVEN;
        return;
    }
    const Point2d centre((image.cols - 1) / 2.0, (image.rows - 1) / 2.0);
    const Point2d circle = detection::principalPointStart(*detector, image, mask, estimate);
    const bool borderStart = estimate.startName == "valid_area_circle";
    std::vector<Run> runs;
    if (camera.hasPrincipalPoint()) {
        // The caller's start; the border's centre, when there is one, is still the prior.
        Run r;
        r.start = camera.principalPoint;
        r.name = "given_start";
        r.usePrior = borderStart && p.borderCentreFraction > 0;
        r.prior = circle;
        runs.push_back(r);
    } else if (p.startFromValidArea && borderStart) {
        Run r;
        r.start = circle;
        r.name = "valid_area_circle";
        r.usePrior = p.borderCentreFraction > 0;
        r.prior = circle;
        runs.push_back(r);
    }
    // One start: the border's centre when there is a border, the image centre otherwise. A
    // second run from the image centre when the border's run fails was tried and removed: it
    // ended up to 14 px off on a real catadioptric image where the border's centre was within
    // 1 px (doc/principal-point-and-model.md); the border is the better evidence.
    if (runs.empty()) {
        Run r;
        r.start = centre;
        r.name = "image_centre";
        runs.push_back(r);
    }
    for (Run& r : runs) iterate(*detector, image, camera, mask, p, r);
    std::vector<DetectionResult> dets;
    for (const Run& r : runs) dets.push_back(r.result);
    const std::vector<double> scores = scoreDetections(dets);
    int best = -1;
    for (size_t i = 0; i < runs.size(); ++i)
        if (runs[i].reason.empty() && (best < 0 || scores[i] < scores[best]))
            best = static_cast<int>(i);
    const bool ok = best >= 0;
    if (!ok) best = 0;  // the first start: the valid-area circle when there is one
    const Run& r = runs[best];
    result = r.result;
    estimate.principalPoint = result.principalPoint;
    estimate.status = ok ? PRINCIPAL_POINT_ESTIMATED : PRINCIPAL_POINT_ILL_CONDITIONED;
    estimate.start = r.start;
    estimate.refinedPoint = r.reached;
    estimate.startName = r.name;
    estimate.standardDeviationPx = r.sd;
    estimate.rounds = r.rounds;
    estimate.score = scores[best];
    estimate.reason = r.reason;
    estimate.borderPriorUsed = r.priorUsed;
}

}  // namespace omnilines
}  // namespace cv

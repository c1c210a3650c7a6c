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

//! Kasa circle fit: least squares of x^2 + y^2 + D x + E y + F = 0.
bool kasaFit(const std::vector<Point2d>& pts, Point2d& c, double& r) {
    if (pts.size() < 3) return false;
    Mat A(static_cast<int>(pts.size()), 3, CV_64F), b(static_cast<int>(pts.size()), 1, CV_64F);
    for (size_t i = 0; i < pts.size(); ++i) {
        A.at<double>(static_cast<int>(i), 0) = pts[i].x;
        A.at<double>(static_cast<int>(i), 1) = pts[i].y;
        A.at<double>(static_cast<int>(i), 2) = 1;
        b.at<double>(static_cast<int>(i)) = -(pts[i].x * pts[i].x + pts[i].y * pts[i].y);
    }
    Mat s;
    if (!solve(A, b, s, DECOMP_SVD)) return false;
    c = Point2d(-s.at<double>(0) / 2, -s.at<double>(1) / 2);
    const double r2 = c.dot(c) - s.at<double>(2);
    if (!(r2 > 0)) return false;
    r = std::sqrt(r2);
    return std::isfinite(r);
}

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
    Point2d reached;  //!< the last point of the rounds
    double sd = std::numeric_limits<double>::infinity();
    int rounds = 0;
    std::string reason;
};

double worstStandardDeviation(const Matx22d& C) {
    if (!std::isfinite(C(0, 0)) || !std::isfinite(C(1, 1)) || !std::isfinite(C(0, 1)))
        return std::numeric_limits<double>::infinity();
    const double t = 0.5 * (C(0, 0) + C(1, 1));
    const double d =
        std::sqrt(0.25 * (C(0, 0) - C(1, 1)) * (C(0, 0) - C(1, 1)) + C(0, 1) * C(0, 1));
    return std::sqrt(std::max(0.0, t + d));
}

/** Rounds of detection and refinement from run.start; run.reason stays empty when the point
    converged, is well determined and plausible. */
void iterate(LineImageDetector& detector, const Mat& image, int model, const Mat& mask,
             const PrincipalPointParams& p, const DetectionResult* atStart, Run& run) {
    const Size size = image.size();
    const double radius = p.searchFraction * std::min(size.width, size.height);
    Point2d pp = run.start;
    run.reached = pp;
    if (atStart)
        run.result = *atStart;
    else
        detector.detect(image, model, pp, run.result, mask);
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
        run.sd = worstStandardDeviation(cov);
        run.reached = next;
        if (norm(next - run.start) > radius) {
            run.reason = "the estimate left the plausible range";
            break;
        }
        next.x = std::min(std::max(next.x, 0.0), size.width - 1.0);
        next.y = std::min(std::max(next.y, 0.0), size.height - 1.0);
        const double moved = norm(next - pp);
        if (moved < 0.05) break;
        if (run.rounds == p.rounds) {
            // Still moving after the last round (the detections at two nearby points differ):
            // the step counts as an uncertainty of half its length.
            if (moved > 2 * p.maxStandardDeviationPx) run.reason = "the estimate did not converge";
            break;
        }
        pp = next;
        detector.detect(image, model, pp, run.result, mask);
    }
    if (run.rounds > p.rounds) run.rounds = p.rounds;
    if (run.reason.empty() && !(run.sd <= p.maxStandardDeviationPx))
        run.reason =
            "the line-images do not fix it (standard deviation " + format("%.2g", run.sd) + " px)";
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
    Point2d c;
    double r;
    if (!kasaFit(pts, c, r)) return false;
    // One pass without the points off the circle (a notch, a strut of the mirror mount).
    std::vector<Point2d> kept;
    for (const Point2d& q : pts)
        if (std::abs(norm(q - c) - r) < 3) kept.push_back(q);
    if (kept.size() < 50 || !kasaFit(kept, c, r)) return false;
    double sq = 0;
    for (const Point2d& q : kept) sq += (norm(q - c) - r) * (norm(q - c) - r);
    if (std::sqrt(sq / kept.size()) > 2 || kept.size() < 0.8 * pts.size()) return false;
    if (coveredDegrees(kept, c) < 60) return false;
    centre = c;
    radius = r;
    return true;
}

void estimatePrincipalPoint(const Ptr<LineImageDetector>& detector, InputArray imageIn, int model,
                            DetectionResult& result, PrincipalPointEstimate& estimate,
                            InputArray maskIn, const PrincipalPointParams& p) {
    if (detector.empty()) CV_Error(Error::StsBadArg, "estimatePrincipalPoint: no detector");
    if (p.rounds < 1 || !(p.stepPx > 0) || !(p.searchFraction > 0) ||
        !(p.maxStandardDeviationPx > 0) || p.maxLines < 1 ||
        (!p.startFromValidArea && !p.startFromImageCentre))
        CV_Error(Error::StsBadArg,
                 "estimatePrincipalPoint: rounds, stepPx, searchFraction, "
                 "maxStandardDeviationPx and maxLines must be positive, and one start enabled");
    const Mat image = imageIn.getMat(), mask = maskIn.getMat();
    if (image.empty()) CV_Error(Error::StsBadArg, "estimatePrincipalPoint: empty image");
    estimate = PrincipalPointEstimate();
    const Point2d centre((image.cols - 1) / 2.0, (image.rows - 1) / 2.0);
    // The detection at the image centre also gives the valid area.
    DetectionResult atCentre;
    detector->detect(image, model, centre, atCentre, mask);
    Mat valid;
    detector->getValidArea(valid);
    Point2d circle;
    double radius = 0;
    estimate.validAreaCircleFound = !valid.empty() && fitValidAreaCircle(valid, circle, radius);
    if (estimate.validAreaCircleFound) {
        estimate.validAreaCentre = circle;
        estimate.validAreaRadius = radius;
    }
    std::vector<Run> runs;
    const bool circleInside = estimate.validAreaCircleFound && circle.x >= 0 && circle.y >= 0 &&
                              circle.x <= image.cols - 1 && circle.y <= image.rows - 1;
    if (p.startFromValidArea && circleInside) {
        Run r;
        r.start = circle;
        r.name = "valid_area_circle";
        runs.push_back(r);
    }
    if (runs.empty() || (p.startFromImageCentre && norm(circle - centre) > 1)) {
        Run r;
        r.start = centre;
        r.name = "image_centre";
        runs.push_back(r);
    }
    for (Run& r : runs)
        iterate(*detector, image, model, mask, p, r.name == "image_centre" ? &atCentre : nullptr,
                r);
    std::vector<DetectionResult> dets;
    for (const Run& r : runs) dets.push_back(r.result);
    const std::vector<double> scores = scoreDetections(dets);
    int best = -1;
    for (size_t i = 0; i < runs.size(); ++i)
        if (runs[i].reason.empty() && (best < 0 || scores[i] < scores[best]))
            best = static_cast<int>(i);
    // Two accepted runs that end more than 2 px apart: the scores then compare detections of
    // different inlier sets, and the image-centre run has been seen to win with a point tens of
    // pixels off (doc/principal-point-and-model.md). The rim circle is the physical prior:
    // its run (the first) is kept.
    if (runs.size() == 2 && runs[0].reason.empty() && runs[1].reason.empty() &&
        norm(runs[0].result.principalPoint - runs[1].result.principalPoint) > 2)
        best = 0;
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
}

}  // namespace omnilines
}  // namespace cv

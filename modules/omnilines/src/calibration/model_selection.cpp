// SPDX-License-Identifier: Apache-2.0
// selectCameraModel(): the camera model from the line-images. Every candidate family is detected
// with its own model (and, optionally, its own principal point estimate). The candidates are then
// compared on the same data: the inlier sets of every line-image any candidate found. Each
// candidate refits its r_vl and one normal per set (the joint robust refinement of
// detector_refinement.cpp, at its own principal point) and is scored by the mean truncated
// squared first-order distance [BC eq 10, 21-22] of all those points: the long arcs found by the
// right model cannot be followed by one curve of a wrong model, whatever its r_vl.
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/omnilines/model_selection.hpp>

#include "calibration/principal_point_start.hpp"
#include "detector/detector_internal.hpp"
#include "geometry/line_image_geometry.hpp"

namespace cv {
namespace omnilines {

namespace {

using namespace detection;

//! The common point sets: every line-image of every detection, one chain each.
void commonSets(const std::vector<DetectionResult>& dets, EdgeChains& sets) {
    sets.clear();
    for (const DetectionResult& d : dets)
        for (const DetectedLineImage& l : d.lines) {
            for (const Point2f& p : l.inliers) {
                sets.x.push_back(p.x);
                sets.y.push_back(p.y);
                sets.dx.push_back(0);
                sets.dy.push_back(0);
            }
            sets.begin.push_back(static_cast<int>(sets.x.size()));
        }
}

/** Score of detection @p d on the common sets: r_vl and one normal per set refitted, then the
    mean of min(e^2, tau^2) over every point (tau^2 outside the model's domain or for a set no
    plane fits). @p rvl receives the refitted r_vl. */
double scoreOnSets(const DetectionResult& d, const EdgeChains& sets, double tau, double& rvl) {
    const double tau2 = tau * tau;
    rvl = d.rvl;
    if (!d.found() || sets.x.empty()) return tau2;
    const ModelEval m(d.model, d.hyperFocal);
    const Point2d pp = d.principalPoint;
    const double R0 = d.rvl;
    std::vector<ChainLine> lines;
    PointRays rays;
    auto fitAll = [&](double R) {
        lines.clear();
        for (int c = 0; c < sets.count(); ++c) {
            ChainLine l;
            l.chain = c;
            for (int i = sets.begin[c]; i < sets.begin[c + 1]; ++i) l.inliers.push_back(i);
            computeRays(m, R, sets.x.data(), sets.y.data(), l.inliers, pp, rays);
            Vec3d n(0, 0, 0);
            if (!fitNormal(rays, 3, n)) n = Vec3d(0, 0, 1);
            l.normal = n;
            lines.push_back(std::move(l));
        }
    };
    fitAll(R0);
    LineImageDetector::Params params;
    bool ok = false;
    const double R = refineJointly(m, R0, R0 / 1.5, R0 * 1.5, sets, lines, pp, params, ok);
    rvl = R;
    double sum = 0;
    size_t count = 0;
    for (const ChainLine& l : lines) {
        computeRays(m, R, sets.x.data(), sets.y.data(), l.inliers, pp, rays);
        Vec3d n = l.normal;
        fitNormal(rays, 3, n);
        for (size_t i = 0; i < l.inliers.size(); ++i) {
            ++count;
            if (!rays.valid[i]) {
                sum += tau2;
                continue;
            }
            const double e = approximateDistance(rays, i, n);
            sum += std::min(e * e, tau2);
        }
    }
    return count ? sum / count : tau2;
}

//! Every detection's score on the common sets of all of them.
std::vector<double> scoreAll(const std::vector<DetectionResult>& dets, double tau) {
    EdgeChains sets;
    commonSets(dets, sets);
    std::vector<double> scores(dets.size());
    for (size_t i = 0; i < dets.size(); ++i) {
        double refitted;
        scores[i] = scoreOnSets(dets[i], sets, tau, refitted);
    }
    return scores;
}

/** The principal point of a selection: @p dets were detected at the estimate's start. The point
    is estimated for the two best candidates there, and each of them is scored at its own point;
    the others, which fit the line-images worse already, are scored at the best one's point
    (their detections moved there, r_vl and normals refitted by scoreOnSets). Two estimates
    instead of one per candidate (3.4 s on the README's sample with four candidates). Estimating
    only the best one and scoring the rest at its point was tried: a wrong model and its own
    point, a few pixels off, then beat the right model at that point (stereographic found 50 %
    of the time instead of 80 %, doc/principal-point-and-model.md). */
void estimateForBest(LineImageDetector& detector, const Mat& image, const Mat& mask,
                     const std::vector<int>& models, const CameraDescription& camera,
                     const ModelSelectionParams& params, std::vector<DetectionResult>& dets,
                     std::vector<PrincipalPointEstimate>& ests, std::vector<bool>& estimated,
                     std::vector<double>& scores) {
    const Ptr<LineImageDetector> ptr(&detector, [](LineImageDetector*) {});
    const int kEstimated = 2;
    for (int k = 0; k < kEstimated; ++k) {
        int best = -1;
        for (size_t i = 0; i < dets.size(); ++i)
            if (!estimated[i] && dets[i].found() && (best < 0 || scores[i] < scores[best]))
                best = static_cast<int>(i);
        if (best < 0) break;
        CameraDescription c = camera;
        c.model = models[best];
        estimatePrincipalPoint(ptr, image, c, dets[best], ests[best], mask,
                               params.principalPointParams);
        estimated[best] = true;
        if (k == 0)
            for (size_t i = 0; i < dets.size(); ++i)
                if (!estimated[i]) dets[i].principalPoint = dets[best].principalPoint;
    }
    scores = scoreAll(dets, params.tauPx);
}

}  // namespace

std::string cameraModelFamily(int model) {
    return models::modelOps(model).family;
}

void selectCameraModel(const Ptr<LineImageDetector>& detector, InputArray imageIn,
                       const ModelSelectionParams& params, DetectionResult& result,
                       ModelSelection& selection, PrincipalPointEstimate& estimate,
                       InputArray maskIn) {
    CameraDescription camera;
    if (!params.estimatePrincipalPoint) camera.principalPoint = params.principalPoint;
    camera.principalPointKnown = !params.estimatePrincipalPoint;
    selectCameraModel(detector, imageIn, camera, params, result, selection, estimate, maskIn);
}

void selectCameraModel(const Ptr<LineImageDetector>& detector, InputArray imageIn,
                       const CameraDescription& camera, const ModelSelectionParams& params,
                       DetectionResult& result, ModelSelection& selection,
                       PrincipalPointEstimate& estimate, InputArray maskIn) {
    if (detector.empty()) CV_Error(Error::StsBadArg, "selectCameraModel: no detector");
    CameraDescription checked = camera;  // its model is not used
    checked.model = MODEL_EQUIANGULAR;
    checked.validate();
    const Mat image = imageIn.getMat(), mask = maskIn.getMat();
    if (image.empty()) CV_Error(Error::StsBadArg, "selectCameraModel: empty image");
    const bool hyperKnown = camera.hyperFocal > 0 || detector->getParams().hyperFocal > 0;
    const bool estimating = !camera.principalPointKnown;
    std::vector<int> wanted = params.candidates;
    if (wanted.empty()) {
        // Every model with an r_vl (and hyper when its focal is known), in id order; the family
        // test below keeps one of para and stereographic.
        for (int m = 0; m < cameraModelCount(); ++m)
            if (cameraModelHasRvl(m) && (hyperKnown || !cameraModelNeedsHyperFocal(m)))
                wanted.push_back(m);
    }
    std::vector<int> models;
    std::vector<std::string> families;
    for (int m : wanted) {
        if (m < 0 || m >= cameraModelCount() || !cameraModelHasRvl(m))
            CV_Error_(Error::StsBadArg,
                      ("selectCameraModel: model %d cannot be a candidate (perspective has no "
                       "r_vl)",
                       m));
        if (cameraModelNeedsHyperFocal(m) && !hyperKnown)
            CV_Error(Error::StsBadArg,
                     "selectCameraModel: the hyper candidate needs a hyper focal > 0 "
                     "(CameraDescription::hyperFocal or Params::hyperFocal)");
        const std::string f = cameraModelFamily(m);
        if (std::find(families.begin(), families.end(), f) != families.end()) continue;
        models.push_back(m);
        families.push_back(f);
    }
    if (!(params.tauPx > 0) || !std::isfinite(params.tauPx))
        CV_Error(Error::StsBadArg, "selectCameraModel: tauPx must be a finite number > 0");
    std::vector<DetectionResult> dets(models.size());
    std::vector<PrincipalPointEstimate> ests(models.size());
    std::vector<bool> estimated(models.size(), false);
    // Every candidate is detected at one point: the known one, or the start of the estimate
    // (the caller's start, else the outer border's centre, else the image centre). With the
    // edges cached by the detector these detections cost little next to an estimate.
    PrincipalPointEstimate start;
    Point2d at = camera.principalPoint;
    if (estimating && !camera.hasPrincipalPoint())
        at = principalPointStart(*detector, image, mask, start);
    for (size_t i = 0; i < models.size(); ++i) {
        CameraDescription c = camera;
        c.model = models[i];
        c.principalPoint = at;
        detector->detect(image, c, dets[i], mask);
        ests[i] = start;
        ests[i].principalPoint = at;
        ests[i].start = at;
        ests[i].status = PRINCIPAL_POINT_GIVEN;
    }
    std::vector<double> scores = scoreAll(dets, params.tauPx);
    if (estimating)
        estimateForBest(*detector, image, mask, models, camera, params, dets, ests, estimated,
                        scores);
    selection = ModelSelection();
    std::vector<size_t> order;
    for (size_t i = 0; i < models.size(); ++i) {
        ModelCandidate c;
        c.model = models[i];
        c.family = families[i];
        c.score = scores[i];
        c.rvl = dets[i].found() ? dets[i].rvl : 0;
        c.lines = static_cast<int>(dets[i].lines.size());
        c.principalPoint = dets[i].principalPoint;
        c.principalPointStatus = ests[i].status;
        c.ownPointEstimated = estimated[i];
        selection.candidates.push_back(c);
        if (dets[i].found()) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return scores[a] < scores[b]; });
    result = DetectionResult();
    estimate = PrincipalPointEstimate();
    if (order.empty()) return;
    const size_t best = order[0];
    selection.model = models[best];
    selection.family = families[best];
    selection.score = scores[best];
    if (order.size() > 1) {
        selection.runnerUpFamily = families[order[1]];
        selection.runnerUpScore = scores[order[1]];
    }
    result = dets[best];
    estimate = ests[best];
}

}  // namespace omnilines
}  // namespace cv

// SPDX-License-Identifier: Apache-2.0
// fitRadialDistortion(): r_vl, the principal point and the radial distortion terms of
// doc/derivations/radial-distortion.md fitted to the pixels of detected line-images.
//
// Variable projection (camera_pixel_fit.hpp): the camera (r_vl, principal point, d_1..d_N: at
// most 6 numbers) is the variable of NLopt's BOBYQA, every line-image's normal the minimiser of
// its squared first-order distances at each camera [BC eq 11, 21-22]. The pixels are the
// detections' inliers, which the detector's thresholds already selected, so the loss is the plain
// sum of squares; the number of terms is chosen on held-out line-images (crossValidatedCost()).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines/radial_distortion.hpp>
#include <sstream>

#include "calibration/camera_pixel_fit.hpp"
#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {

namespace {

using pixelfit::Camera;
using pixelfit::correlation;
using pixelfit::evaluate;
using pixelfit::FitLine;
using pixelfit::gatherPixels;
using pixelfit::Problem;
using pixelfit::Solution;
using pixelfit::solve;
using pixelfit::unpack;

/** More terms are taken when the held-out line-images fit better than with the fewer terms
    taken before, by much and on most of them: their total squared distance lower by at least
    kMinHeldOutGain, and more of them better than worse by kMinSignZ standard deviations of a
    fair coin (a one-sided sign test, 5 %). Measured (doc/distortion.md): on rendered ideal
    images the terms lower the total by -1 to 4 %, on fewer than 55 % of the line-images; a
    paired t-test on the gains refuses real terms, because a few long line-images carry most
    of the curvature (88 % lower on 12 of 12 synthetic line-images was 1.9 standard errors). */
const double kMinHeldOutGain = 0.05;
const double kMinSignZ = 1.645;
//! ... and not when its correlation with r_vl is above this (it would trade with r_vl).
const double kMaxRvlCorrelation = 0.95;
//! Fewer line-images cannot separate the terms from r_vl and the normals.
const int kMinLines = 4;

/** The mean squared first-order distance of held-out line-images: the line-images in K = 5
    folds (every fifth one), the camera fitted to the other folds from @p start, each held-out
    line-image's normal fitted to its own pixels under that camera. A camera that fits
    something particular to some line-images (a curve that is not a line, an edge bias along
    one of them) does not carry over to the others; pixels held out of the same line-images
    share that with their neighbours and would not notice. +infinity if a fold fails. */
struct HeldOut {
    double mse = std::numeric_limits<double>::infinity();
    std::vector<double> perLine;  //!< sum of squares of each line-image (in P's order)
};

HeldOut crossValidatedCost(const Problem& P, const std::vector<double>& start) {
    const size_t K = std::min<size_t>(5, P.lines.size());
    double sum = 0;
    size_t count = 0;
    HeldOut out;
    out.perLine.assign(P.lines.size(), 0.0);
    for (size_t fold = 0; fold < K; ++fold) {
        Problem train = P, test = P;
        train.lines.clear();
        test.lines.clear();
        for (size_t j = 0; j < P.lines.size(); ++j) {
            if (j % K != fold) {
                train.lines.push_back(P.lines[j]);
                continue;
            }
            FitLine all = P.lines[j];
            all.train.insert(all.train.end(), all.held.begin(), all.held.end());
            all.held.clear();
            test.lines.push_back(all);
        }
        const Solution s = solve(train, start, false, 800);
        if (!s.ok) return HeldOut();
        for (size_t j = fold, t = 0; j < P.lines.size(); j += K, ++t) {
            Problem one = test;
            one.lines.assign(1, test.lines[t]);
            double lineSum = 0;
            size_t lineCount = 0;
            if (!evaluate(one, unpack(train, s.x.data()), false, lineSum, lineCount))
                return HeldOut();
            out.perLine[j] = lineSum;
            sum += lineSum;
            count += lineCount;
        }
    }
    if (count) out.mse = sum / count;
    return out;
}

//! The share of line-images whose held-out squared distances @p more lowers below @p fewer.
double shareImproved(const HeldOut& fewer, const HeldOut& more) {
    const size_t L = fewer.perLine.size();
    if (!L || more.perLine.size() != L) return 0;
    size_t better = 0;
    for (size_t j = 0; j < L; ++j) better += more.perLine[j] < fewer.perLine[j];
    return double(better) / L;
}

/** The sign-test statistic of @p more against @p fewer: (better - L/2) / sqrt(L/4) over the
    L held-out line-images. */
double signZ(const HeldOut& fewer, const HeldOut& more) {
    const double L = static_cast<double>(fewer.perLine.size());
    return L > 0 ? (shareImproved(fewer, more) * L - 0.5 * L) / std::sqrt(0.25 * L) : 0.0;
}

void checkDetections(const std::vector<DetectionResult>& detections) {
    if (detections.empty()) CV_Error(Error::StsBadArg, "fitRadialDistortion: no detections");
    const DetectionResult& a = detections.front();
    for (size_t i = 0; i < detections.size(); ++i) {
        const DetectionResult& d = detections[i];
        if (!d.found())
            CV_Error_(Error::StsBadArg,
                      ("fitRadialDistortion: detection %d found no line-images", int(i)));
        if (d.model != a.model || d.imageSize != a.imageSize || d.hyperFocal != a.hyperFocal)
            CV_Error(Error::StsBadArg,
                     "fitRadialDistortion: the detections are not of one camera (model, image "
                     "size and hyper focal must agree)");
        if (!cameraModelHasRvl(d.model))
            CV_Error(Error::StsBadArg, "fitRadialDistortion: the model has no r_vl");
    }
}

}  // namespace

CameraModel DistortionFit::camera() const {
    return CameraModel(model, rvl, principalPoint, hyperFocal).withDistortion(coefficients);
}

void fitRadialDistortion(const std::vector<DetectionResult>& detections, int terms,
                         bool refinePrincipalPoint, DistortionFit& fit) {
    checkDetections(detections);
    if (terms < -1 || terms > models::kMaxDistortionTerms)
        CV_Error_(Error::StsBadArg, ("fitRadialDistortion: terms must be -1 (automatic) or 0..%d "
                                     "(got %d)",
                                     models::kMaxDistortionTerms, terms));
    const DetectionResult& first = detections.front();
    fit = DistortionFit();
    fit.model = first.model;
    fit.hyperFocal = first.hyperFocal;
    Problem P;
    P.model = first.model;
    P.f = first.hyperFocal;
    P.withPP = refinePrincipalPoint;
    gatherPixels(detections, P);
    fit.lineCount = static_cast<int>(P.lines.size());
    fit.pointCount = static_cast<int>(P.x.size());
    fit.rvl = P.R0;
    fit.principalPoint = P.pp0;

    // N = 0: the ideal model refined on the same pixels (the reference of every comparison).
    std::vector<double> x0 = {1.0};
    if (P.withPP) x0.insert(x0.end(), {0.0, 0.0});
    P.terms = 0;
    Solution ideal = solve(P, x0);
    if (!ideal.ok) {
        fit.status = "the ideal model could not be refined on these line-images";
        return;
    }
    const auto adopt = [&](const Problem& Q, const Solution& s) {
        const Camera c = unpack(Q, s.x.data());
        fit.terms = Q.terms;
        fit.coefficients = c.d;
        fit.rvl = c.R;
        fit.principalPoint = c.pp;
        fit.principalPointRefined = Q.withPP;
        const Mat& C = s.covariance;
        fit.rvlSigma = Q.R0 * std::sqrt(C.at<double>(0, 0));
        const int p = Q.pointIndex();
        fit.principalPointSigma =
            Q.withPP ? Point2d(std::sqrt(C.at<double>(p, p)), std::sqrt(C.at<double>(p + 1, p + 1)))
                     : Point2d();
        const int o = Q.termIndex();
        fit.sigmas.clear();
        fit.rvlCorrelation.clear();
        for (int i = 0; i < Q.terms; ++i) {
            fit.sigmas.push_back(std::sqrt(C.at<double>(o + i, o + i)));
            fit.rvlCorrelation.push_back(correlation(C, 0, o + i));
        }
        fit.rmsFitted = std::sqrt(s.trainMse);
    };
    adopt(P, ideal);
    fit.rmsIdeal = std::sqrt(ideal.trainMse);
    const bool select = terms < 0 && fit.lineCount >= kMinLines;
    HeldOut bestHeld;
    if (select) {
        bestHeld = crossValidatedCost(P, ideal.x);
        ideal.heldMse = bestHeld.mse;
    }
    fit.heldOutCost.push_back(ideal.heldMse);

    std::ostringstream status;
    if (fit.lineCount < kMinLines) {
        status << "ideal model kept: " << fit.lineCount << " line-images, at least " << kMinLines
               << " are needed to separate distortion terms from r_vl";
    } else {
        // Every N up to the limit, each fit started from the one before (a term can pay off
        // only with the next: a d1 alone may not follow a profile that d1 and d2 do). Chosen:
        // the most terms whose held-out line-images fit better than with the fewer terms
        // taken before (kMinHeldOutGain, kMinSignZ), among the fits whose terms do not trade
        // with r_vl.
        const int maxTerms = terms < 0 ? models::kMaxDistortionTerms : terms;
        std::vector<double> x = ideal.x;
        std::string stop;
        std::ostringstream gains;
        for (int N = 1; N <= maxTerms; ++N) {
            Problem Q = P;
            Q.terms = N;
            x.push_back(0.0);
            const Solution s = solve(Q, x);
            if (!s.ok) {
                stop = "the fit with " + std::to_string(N) + " terms did not converge";
                break;
            }
            x = s.x;
            HeldOut held;
            if (select) held = crossValidatedCost(Q, s.x);
            fit.heldOutCost.push_back(select ? held.mse : s.heldMse);
            const int o = Q.termIndex();
            double rho = 0;
            for (int i = 0; i < N; ++i)
                rho = std::max(rho, std::abs(correlation(s.covariance, 0, o + i)));

            if (terms < 0) {
                if (rho > kMaxRvlCorrelation) {
                    std::ostringstream why;
                    why << N << (N == 1 ? " term correlates" : " terms correlate") << " with r_vl ("
                        << rho << "): not taken";
                    stop = why.str();
                    continue;
                }
                const double gain = 1 - held.mse / bestHeld.mse, z = signZ(bestHeld, held);
                char text[64];
                if (std::isfinite(held.mse))
                    std::snprintf(text, sizeof text, "%s%d: %.1f %% on %.0f %% of them",
                                  N > 1 ? ", " : "", N, 100 * gain,
                                  100 * shareImproved(bestHeld, held));
                else
                    std::snprintf(text, sizeof text, "%s%d: a fold failed", N > 1 ? ", " : "", N);
                gains << text;
                if (!(gain >= kMinHeldOutGain && z >= kMinSignZ)) continue;
            } else if (N == maxTerms && rho > kMaxRvlCorrelation) {
                std::ostringstream why;
                why << "warning: a term correlates with r_vl (" << rho
                    << "), the data hardly separate them";
                stop = why.str();
            }
            if (terms < 0 || N == maxTerms) {
                if (select) bestHeld = held;
                adopt(Q, s);
            }
        }
        if (terms < 0 && stop.empty()) {
            std::ostringstream why;
            why << "held-out line-images fitted better than with the terms taken before, by "
                   "terms: "
                << gains.str() << "; " << 100 * kMinHeldOutGain
                << " % needed, on significantly more than half";
            stop = why.str();
        }
        status << fit.terms << (fit.terms == 1 ? " term" : " terms")
               << (terms < 0 ? " chosen by held-out line-images" : " as asked");
        if (!stop.empty()) status << " (" << stop << ")";
    }
    fit.status = status.str();
    // The covered field: the elevation below which 99 % of the pixels lie, under the fitted
    // camera. Beyond it the profile rests on a handful of pixels (the largest elevation of any
    // pixel was 136 deg on rendered corridors whose line-images end near 120 deg), and the
    // terms' polynomial runs free there.
    const CameraModel cam = fit.camera();
    std::vector<double> phis;
    for (size_t i = 0; i < P.x.size(); ++i) {
        const double phi = cam.elevationFromRadius(
            std::hypot(P.x[i] - fit.principalPoint.x, P.y[i] - fit.principalPoint.y));
        if (std::isfinite(phi)) phis.push_back(phi);
    }
    if (!phis.empty()) {
        const size_t k = std::min(phis.size() - 1, static_cast<size_t>(0.99 * phis.size()));
        std::nth_element(phis.begin(), phis.begin() + k, phis.end());
        fit.coveredElevationDegrees = phis[k] * 180 / models::kPi;
    }
}

}  // namespace omnilines
}  // namespace cv

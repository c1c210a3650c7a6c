// SPDX-License-Identifier: Apache-2.0
// fitRadialDistortion(): r_vl, the principal point and the radial distortion terms of
// doc/derivations/radial-distortion.md fitted to the pixels of detected line-images.
//
// Variable projection: the camera (r_vl, principal point, d_1..d_N: at most 6 numbers) is the
// variable of NLopt's BOBYQA; at each camera every line-image's normal is the minimiser of its
// squared first-order distances [BC eq 11, 21-22] (detection::fitNormal(), the weighted
// eigenproblem re-weighted to the geometric distance), so the cost is a function of the camera
// alone. The pixels are the detections' inliers, which the detector's thresholds already
// selected, so the loss is the plain sum of squares; the number of terms is chosen on held-out
// line-images (crossValidatedCost()).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlopt.hpp>
#include <opencv2/omnilines/radial_distortion.hpp>
#include <sstream>

#include "geometry/line_image_geometry.hpp"
#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {

namespace {

using detection::ModelEval;
using detection::PointRays;

//! Pixels per line-image at most (evenly subsampled along its inliers).
const size_t kMaxPointsPerLine = 200;
//! Every kHeldOutStride-th pixel of a line-image is held out of the fits.
const size_t kHeldOutStride = 5;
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
//! Returned for a camera outside the domain (a fold, a pixel outside the model's image).
const double kInvalidCost = 1e30;

struct FitLine {
    std::vector<int> train, held;
};

struct Problem {
    int model = 0;
    double f = 0;
    std::vector<float> x, y;
    std::vector<FitLine> lines;
    double R0 = 0;
    Point2d pp0;
    bool withPP = false;
    int terms = 0;
};

struct Camera {
    double R = 0;
    Point2d pp;
    std::vector<double> d;
};

//! x = (R / R0, u0 - u0', v0 - v0' [with the point], d_1..d_N).
Camera unpack(const Problem& P, const double* x) {
    Camera c;
    c.R = P.R0 * x[0];
    c.pp = P.pp0;
    int o = 1;
    if (P.withPP) {
        c.pp += Point2d(x[1], x[2]);
        o = 3;
    }
    c.d.assign(x + o, x + o + P.terms);
    return c;
}

/** Sum of squared first-order distances over the training pixels (or, with @p heldOut, over
    the held-out pixels with the normals fitted to the training ones); the residuals and each
    line's normal when asked. False when the camera is invalid for these pixels. */
bool evaluate(const Problem& P, const Camera& c, bool heldOut, double& sum, size_t& count,
              std::vector<double>* residuals = nullptr, std::vector<Vec3d>* normals = nullptr) {
    sum = 0;
    count = 0;
    ModelEval m;
    try {
        m = ModelEval(P.model, P.f, models::RadialDistortion(c.d));
    } catch (const cv::Exception&) {
        return false;  // terms that fold the image at its centre
    }
    PointRays rays;
    for (const FitLine& L : P.lines) {
        detection::computeRays(m, c.R, P.x.data(), P.y.data(), L.train, c.pp, rays);
        for (unsigned char v : rays.valid)
            if (!v) return false;
        Vec3d n(0, 0, 0);
        if (!detection::fitNormal(rays, 3, n)) return false;
        if (normals) normals->push_back(n);
        if (heldOut) {
            detection::computeRays(m, c.R, P.x.data(), P.y.data(), L.held, c.pp, rays);
            for (unsigned char v : rays.valid)
                if (!v) return false;
        }
        for (size_t i = 0; i < rays.ax.size(); ++i) {
            // signed first-order distance e = d / |grad d| [BC eq 10, 21-22]
            const double d = n[0] * rays.ax[i] + n[1] * rays.ay[i] + n[2] * rays.az[i];
            const double gx = n[0] - n[2] * rays.k[i] * rays.ax[i];
            const double gy = n[1] - n[2] * rays.k[i] * rays.ay[i];
            const double e = d / std::sqrt(gx * gx + gy * gy);
            if (!std::isfinite(e)) return false;
            sum += e * e;
            if (residuals) residuals->push_back(e);
        }
        count += rays.ax.size();
    }
    return count > 0;
}

double objective(unsigned, const double* x, double*, void* data) {
    const Problem& P = *static_cast<const Problem*>(data);
    double sum = 0;
    size_t count = 0;
    if (!evaluate(P, unpack(P, x), false, sum, count)) return kInvalidCost;
    return sum;
}

struct Solution {
    std::vector<double> x;
    double trainMse = 0, heldMse = 0;
    bool ok = false;
    Mat covariance;  //!< of x, from the Gauss-Newton Hessian
};

/** The minimum of the training cost from @p start (N = P.terms) and, with @p covariance, its
    covariance; at most @p maxEvaluations cost evaluations. */
Solution solve(const Problem& P, std::vector<double> start, bool covariance = true,
               int maxEvaluations = 3000) {
    const int n = static_cast<int>(start.size());
    std::vector<double> lo(n), hi(n), step(n);
    lo[0] = 0.7;
    hi[0] = 1.3;
    step[0] = 0.005;
    int o = 1;
    if (P.withPP) {
        const double range = std::max(10.0, 0.08 * P.R0);
        for (int i = 1; i <= 2; ++i) {
            lo[i] = -range;
            hi[i] = range;
            step[i] = 0.5;
        }
        o = 3;
    }
    for (int i = o; i < n; ++i) {
        lo[i] = -0.5;
        hi[i] = 0.5;
        step[i] = 0.005;
    }
    for (int i = 0; i < n; ++i) start[i] = std::min(hi[i], std::max(lo[i], start[i]));
    Solution s;
    nlopt::opt opt(nlopt::LN_BOBYQA, n);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_initial_step(step);
    opt.set_min_objective(objective, const_cast<Problem*>(&P));
    opt.set_xtol_rel(1e-9);
    opt.set_ftol_rel(1e-12);
    opt.set_maxeval(maxEvaluations);
    double value = 0;
    try {
        opt.optimize(start, value);
    } catch (const nlopt::roundoff_limited&) {
        // keeps NLopt's best point
    } catch (const std::exception&) {
        return s;
    }
    if (!(value < kInvalidCost)) return s;
    s.x = start;
    const Camera c = unpack(P, s.x.data());
    double sum = 0;
    size_t count = 0;
    std::vector<double> r0;
    std::vector<Vec3d> normals;
    if (!evaluate(P, c, false, sum, count, &r0, &normals)) return s;
    s.trainMse = sum / count;
    if (!evaluate(P, c, true, sum, count)) return s;
    s.heldMse = sum / count;
    if (!covariance) {
        s.ok = true;
        return s;
    }
    // Covariance: J by central differences of the projected residuals (the normals re-fitted at
    // each camera), cov = sigma^2 (J^T J)^-1, sigma^2 = sum r^2 / (M - n - 2 L).
    const size_t M = r0.size();
    Eigen::MatrixXd J(M, n);
    for (int j = 0; j < n; ++j) {
        const double h = j == 0 ? 1e-5 : (P.withPP && j <= 2 ? 1e-2 : 1e-5);
        std::vector<double> xp = s.x, xm = s.x;
        xp[j] += h;
        xm[j] -= h;
        std::vector<double> rp, rm;
        double sp, sm;
        size_t cp, cm;
        const bool plus = evaluate(P, unpack(P, xp.data()), false, sp, cp, &rp) && rp.size() == M;
        const bool minus =
            evaluate(P, unpack(P, xm.data()), false, sm, cm, &rm) && rm.size() == M;
        // A minimum on the edge of the valid cameras (a term pushing the fold of the warp to
        // the outermost pixel) has one side invalid: the one-sided difference there.
        if (!plus && !minus) return s;
        const std::vector<double>& upper = plus ? rp : r0;
        const std::vector<double>& lower = minus ? rm : r0;
        const double width = (plus ? h : 0) + (minus ? h : 0);
        for (size_t i = 0; i < M; ++i) J(i, j) = (upper[i] - lower[i]) / width;
    }
    const double dof = std::max(1.0, double(M) - n - 2.0 * P.lines.size());
    const double sigma2 = s.trainMse * M / dof;
    const Eigen::MatrixXd H = J.transpose() * J;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
    if (!lu.isInvertible()) return s;
    const Eigen::MatrixXd C = sigma2 * lu.inverse();
    s.covariance = Mat(n, n, CV_64F);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) s.covariance.at<double>(a, b) = C(a, b);
    s.ok = true;
    return s;
}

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

double correlation(const Mat& C, int a, int b) {
    const double v = C.at<double>(a, a) * C.at<double>(b, b);
    return v > 0 ? C.at<double>(a, b) / std::sqrt(v) : 0.0;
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
    // One r_vl and principal point to start from: the median over the detections.
    std::vector<double> rvls, us, vs;
    for (const DetectionResult& d : detections) {
        rvls.push_back(d.rvl);
        us.push_back(d.principalPoint.x);
        vs.push_back(d.principalPoint.y);
    }
    const auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    Problem P;
    P.model = first.model;
    P.f = first.hyperFocal;
    P.R0 = median(rvls);
    P.pp0 = Point2d(median(us), median(vs));
    P.withPP = refinePrincipalPoint;
    // Only pixels inside the fitted part of the domain at the start (ModelEval::maxFitRadius():
    // 10 deg inside the elevation limit, 140 deg at most), as the detector fits: at the limit
    // itself (orthographic's r = r_vl) the cost ends at a wall.
    const double maxRadius = 0.98 * detection::ModelEval(P.model, P.f).maxFitRadius(P.R0);
    for (const DetectionResult& d : detections) {
        for (const DetectedLineImage& line : d.lines) {
            std::vector<Point2f> inside;
            for (const Point2f& q : line.inliers)
                if (std::hypot(q.x - P.pp0.x, q.y - P.pp0.y) < maxRadius) inside.push_back(q);
            const size_t count = inside.size();
            if (count < 2 * kHeldOutStride) continue;
            const size_t stride = std::max<size_t>(1, count / kMaxPointsPerLine);
            FitLine L;
            size_t k = 0;
            for (size_t i = 0; i < count; i += stride, ++k) {
                const int id = static_cast<int>(P.x.size());
                P.x.push_back(inside[i].x);
                P.y.push_back(inside[i].y);
                (k % kHeldOutStride == kHeldOutStride - 1 ? L.held : L.train).push_back(id);
            }
            P.lines.push_back(L);
        }
    }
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
        fit.principalPointSigma =
            Q.withPP ? Point2d(std::sqrt(C.at<double>(1, 1)), std::sqrt(C.at<double>(2, 2)))
                     : Point2d();
        const int o = Q.withPP ? 3 : 1;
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
            const int o = Q.withPP ? 3 : 1;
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

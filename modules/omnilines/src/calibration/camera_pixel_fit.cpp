// SPDX-License-Identifier: Apache-2.0
// The variable-projection fit of a camera to line-image pixels (camera_pixel_fit.hpp).
#include "calibration/camera_pixel_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "geometry/line_image_geometry.hpp"
#include "models/radial_distortion.hpp"

namespace cv {
namespace omnilines {
namespace pixelfit {

using detection::ModelEval;
using detection::PointRays;

Camera unpack(const Problem& P, const double* x) {
    Camera c;
    c.R = P.R0 * x[0];
    c.f = P.withFocal ? P.f * std::exp(x[P.focalIndex()]) : P.f;
    c.pp = P.pp0;
    if (P.withPP) c.pp += Point2d(x[P.pointIndex()], x[P.pointIndex() + 1]);
    const int o = P.termIndex();
    c.d.assign(x + o, x + o + P.terms);
    return c;
}

bool evaluate(const Problem& P, const Camera& c, bool heldOut, double& sum, size_t& count,
              std::vector<double>* residuals, std::vector<Vec3d>* normals) {
    sum = 0;
    count = 0;
    ModelEval m;
    try {
        m = ModelEval(P.model, c.f, models::RadialDistortion(c.d));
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

namespace {

double objective(unsigned, const double* x, double*, void* data) {
    const Problem& P = *static_cast<const Problem*>(data);
    double sum = 0;
    size_t count = 0;
    if (!evaluate(P, unpack(P, x), false, sum, count)) return kInvalidCost;
    return sum;
}

}  // namespace

Solution solve(const Problem& P, std::vector<double> start, bool covariance, int maxEvaluations) {
    const int n = static_cast<int>(start.size());
    std::vector<double> lo(n), hi(n), step(n);
    lo[0] = 0.7;
    hi[0] = 1.3;
    step[0] = 0.005;
    if (P.withFocal) {
        // log(f / f0): a factor of 8 either way from the start (xi from about 0.1 to 0.999
        // for a start near xi = 0.7).
        const int i = P.focalIndex();
        lo[i] = -std::log(8.0);
        hi[i] = std::log(8.0);
        step[i] = 0.05;
    }
    if (P.withPP) {
        const double range = std::max(10.0, 0.08 * P.R0);
        for (int i = P.pointIndex(); i < P.pointIndex() + 2; ++i) {
            lo[i] = -range;
            hi[i] = range;
            step[i] = 0.5;
        }
    }
    for (int i = P.termIndex(); i < n; ++i) {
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
        const bool point = P.withPP && j >= P.pointIndex() && j < P.pointIndex() + 2;
        const double h = point ? 1e-2 : 1e-5;
        std::vector<double> xp = s.x, xm = s.x;
        xp[j] += h;
        xm[j] -= h;
        std::vector<double> rp, rm;
        double sp, sm;
        size_t cp, cm;
        const bool plus = evaluate(P, unpack(P, xp.data()), false, sp, cp, &rp) && rp.size() == M;
        const bool minus = evaluate(P, unpack(P, xm.data()), false, sm, cm, &rm) && rm.size() == M;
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

double correlation(const Mat& C, int a, int b) {
    const double v = C.at<double>(a, a) * C.at<double>(b, b);
    return v > 0 ? C.at<double>(a, b) / std::sqrt(v) : 0.0;
}

void gatherPixels(const std::vector<DetectionResult>& detections, Problem& P) {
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
    P.R0 = median(rvls);
    P.pp0 = Point2d(median(us), median(vs));
    // Only pixels inside the fitted part of the domain at the start (ModelEval::maxFitRadius():
    // 10 deg inside the elevation limit, 140 deg at most), as the detector fits: at the limit
    // itself (orthographic's r = r_vl) the cost ends at a wall.
    const double maxRadius = 0.98 * ModelEval(P.model, P.f).maxFitRadius(P.R0);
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
}

}  // namespace pixelfit
}  // namespace omnilines
}  // namespace cv

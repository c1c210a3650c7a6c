// SPDX-License-Identifier: Apache-2.0
// The line-image geometry kernel (line_image_geometry.hpp): rays at a given r_vl [BC eq 10],
// the canonical distance and its derivatives [BC eq 21-22], the normal of the plane through the
// rays [BC eq 11] with first-order geometric weights, and r_vl fitted to a single line-image.
#include "geometry/line_image_geometry.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace cv {
namespace omnilines {
namespace detection {

ModelEval::ModelEval(int modelType, double f, const models::RadialDistortion& radial)
    : ops(&models::modelOps(modelType)), type(modelType), hyperFocal(f), distortion(radial) {
    sign = ops->mirrorSign;
}

double ModelEval::maxRadius(double R) const {
    const double r = distortion.active() ? models::distortedMaxRadius(*ops, params(R), distortion)
                                         : ops->maxRadius(params(R));
    return std::isfinite(r) && r > 0 && r < 1e12 ? r : models::kInf;
}

double ModelEval::maxFitRadius(double R) const {
    const models::ModelParams p = params(R);
    const double theta = std::min(kMaxFitElevation, ops->maxElevation(p) - 10 * models::kPi / 180);
    double r = ops->radius(theta, p);
    if (distortion.active()) {
        const double folded = distortion.foldRatio() * R, distorted = distortion.distort(r, R);
        r = std::isfinite(distorted) ? std::min(distorted, folded) : folded;
    }
    return std::isfinite(r) && r > 0 && r < 1e12 ? r : models::kInf;
}

// Both are the model's own jet (camera_models.hpp), which shares its sines and roots between
// alpha and its derivatives; alphaSlope skips alpha''.
void ModelEval::alphaSlope(double r, double R, double& alpha, double& k) const {
    models::AlphaJet j;
    if (distortion.active())
        models::distortedJet(*ops, params(R), distortion, r, false, j);
    else
        ops->slope(r, params(R), j);
    alpha = j.alpha;
    k = j.k;
}

void ModelEval::alphaDerivatives(double r, double R, double& alpha, double& d1, double& d2) const {
    models::AlphaJet j;
    if (distortion.active())
        models::distortedJet(*ops, params(R), distortion, r, true, j);
    else
        ops->jet(r, params(R), j);
    alpha = j.alpha;
    d1 = j.d1;
    d2 = j.d2;
}

void computeRays(const ModelEval& model, double R, const float* x, const float* y,
                 const std::vector<int>& idx, Point2d pp, PointRays& rays) {
    const size_t n = idx.size();
    rays.resize(n);
    const double rMax = model.maxRadius(R);
    // Radii first (into az), then alpha and k of all of them in one call of the model's batch.
    for (size_t i = 0; i < n; ++i) {
        const double cx = x[idx[i]] - pp.x, cy = y[idx[i]] - pp.y;
        const double r = std::sqrt(cx * cx + cy * cy);
        rays.ax[i] = cx;
        rays.ay[i] = model.sign * cy;
        rays.valid[i] = r < rMax * (1 - 1e-9);
        rays.az[i] = rays.valid[i] ? r : 0.0;
    }
    if (model.distortion.active()) {
        for (size_t i = 0; i < n; ++i) {
            models::AlphaJet j;
            models::distortedJet(*model.ops, model.params(R), model.distortion, rays.az[i], false,
                                 j);
            rays.az[i] = j.alpha;
            rays.k[i] = j.k;
        }
    } else {
        model.ops->slopes(rays.az.data(), static_cast<int>(n), model.params(R), rays.az.data(),
                          rays.k.data());
    }
    for (size_t i = 0; i < n; ++i) {
        if (!rays.valid[i]) {
            rays.az[i] = rays.k[i] = 0;
            continue;
        }
        // ray (x, s y, -alpha(r)); k = alpha'(r) / r -> alpha''(0) at the centre [BC eq 21-22]
        rays.az[i] = -rays.az[i];
        rays.valid[i] = std::isfinite(rays.az[i]) && std::isfinite(rays.k[i]);
    }
}

//! Weighted scatter of the valid rays; weights 1 / |grad d|^2 for @p n (unit weights if n = 0).
//! The six distinct sums are accumulated as scalars: this loop is the detector's hottest
//! (doc/video.md, profile), and a 3x3 rank-one update per ray costs half as much again.
static int scatter(const PointRays& rays, const Vec3d& n, Eigen::Matrix3d& M) {
    const bool weighted = n[0] != 0 || n[1] != 0 || n[2] != 0;
    double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
    int used = 0;
    const size_t count = rays.ax.size();
    for (size_t i = 0; i < count; ++i) {
        if (!rays.valid[i]) continue;
        const double ax = rays.ax[i], ay = rays.ay[i], az = rays.az[i];
        double w = 1;
        if (weighted) {
            const double nk = n[2] * rays.k[i];
            const double gx = n[0] - nk * ax, gy = n[1] - nk * ay;
            w = 1 / std::max(gx * gx + gy * gy, 1e-12);
        }
        const double wx = w * ax, wy = w * ay, wz = w * az;
        sxx += wx * ax;
        sxy += wx * ay;
        sxz += wx * az;
        syy += wy * ay;
        syz += wy * az;
        szz += wz * az;
        ++used;
    }
    M << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
    return used;
}

//! Smallest eigenpair of a symmetric 3x3 matrix.
static double smallestEigen(const Eigen::Matrix3d& M, Vec3d& v) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(M);
    const Eigen::Vector3d e = es.eigenvectors().col(0);
    v = Vec3d(e[0], e[1], e[2]);
    return es.eigenvalues()[0];
}

bool fitNormal(const PointRays& rays, int iterations, Vec3d& normal) {
    Vec3d n = normal;
    const double len = norm(n);
    if (!(len > 0) || !std::isfinite(len))
        n = Vec3d(0, 0, 0);
    else
        n /= len;
    for (int it = 0; it <= std::max(0, iterations); ++it) {
        Eigen::Matrix3d M;
        if (scatter(rays, n, M) < 2) return false;
        // Scale-free: the scatter grows with the point count and the squared radius.
        const double scale = M.trace();
        if (!(scale > 0) || !std::isfinite(scale)) return false;
        Vec3d v;
        smallestEigen(M / scale, v);
        if (!std::isfinite(v[0] + v[1] + v[2])) return false;
        n = v[2] < 0 ? -v : v;
    }
    normal = n;
    return true;
}

namespace {
//! The coarse search of fitLineRvl() uses every other point while at least this many remain.
const size_t kMinCoarsePoints = 16;
//! Tolerances of fitLineRvl()'s searches, relative to log R (about 6 for R of some hundred
//! pixels): the coarse one to about 0.3 % of R, inside the fine search's +-2 %; the fine one to
//! about 1e-5 of R, far below the r_vl uncertainty of any line-image (1e-3 and more) and within
//! the 2e-5 of the exact-recovery test (test_detector_stages.cpp).
const double kCoarseTolerance = 5e-4;
const double kFineTolerance = 2e-6;
//! The fine search's window about the coarse minimum, and about a seed (fitLineRvlNear()). The
//! seed's is wider: a line's r_vl moves by up to 10-20 % when its inliers are reselected or its
//! chain's continuation is added (measured on a rendered equiangular frame: 129 of 193 seeded
//! searches end inside +-10 %, 187 inside +-20 %), and a search that ends on the window's edge
//! costs the whole search again.
const double kFineWindow = 1.02, kSeedWindow = 1.2;
//! A fine search around a seed whose minimum lies this close (in log R) to an edge of its window
//! has its minimum outside: the whole search runs instead.
const double kWindowEdge = 1e-3;
}  // namespace

/** fitLineRvl() and fitLineRvlNear(): with @p seed > 0 the coarse search is skipped while the
    fine one, around the seed, finds its minimum inside its window. */
static double fitLineRvlFrom(const ModelEval& model, const float* x, const float* y,
                             const std::vector<int>& idx, Point2d pp, double seed, double lo,
                             double hi, Vec3d& normal, int maxPoints,
                             const ScalarMinimiser* minimiser) {
    // At most maxPoints evenly spread points: enough for one r_vl.
    std::vector<int> sub;
    const size_t stride = std::max<size_t>(1, idx.size() / std::max(3, maxPoints));
    for (size_t i = 0; i < idx.size(); i += stride) sub.push_back(idx[i]);
    double maxR = 0;
    for (int i : sub) maxR = std::max(maxR, double(std::hypot(x[i] - pp.x, y[i] - pp.y)));
    // Every point must stay inside the fitted part of the domain (ModelEval::maxFitRadius());
    // its radius scales with R for all models but hyper.
    const double perUnit = model.maxFitRadius(1.0);
    if (std::isfinite(perUnit) && model.ops->scalesWithRvl)
        lo = std::max(lo, maxR / perUnit * (1 + 1e-6));
    if (!(hi > lo)) return std::max(lo, hi);
    // The first search only has to find the basin that the second one polishes within 2 %:
    // every other point of the subsample is enough for it.
    std::vector<int> coarse;
    for (size_t i = 0; i < sub.size(); i += sub.size() >= 2 * kMinCoarsePoints ? 2 : 1)
        coarse.push_back(sub[i]);
    PointRays rays;
    Vec3d n = normal;
    const std::vector<int>* points = &coarse;
    // The residual of the best plane at R: the smallest eigenvalue of the weighted scatter.
    auto cost = [&](double logR) {
        computeRays(model, std::exp(logR), x, y, *points, pp, rays);
        for (unsigned char v : rays.valid)
            if (!v) return std::numeric_limits<double>::infinity();
        Eigen::Matrix3d M;
        if (scatter(rays, n, M) < 3) return std::numeric_limits<double>::infinity();
        Vec3d v;
        return smallestEigen(M, v);
    };
    // Why Brent's search and not NLopt's (already a dependency): measured by
    // `build/bench/bench_line_rvl_search --images 4` on the 680 line-images of 24 rendered
    // corridor images (every model), each refitted as detector_impl.cpp refits a line's own r_vl.
    // NLopt's bounded local optimisers find the same r_vl to a median 3e-6 (relative) and fit
    // about as many lines better as worse (BOBYQA: 156 better, 127 worse by more than 1e-6 in
    // RMS), but need more cost evaluations (each one a computeRays() and a scatter of up to 256
    // points) and now and then stop in another minimum: BOBYQA 25.5 evaluations and 111 us a
    // call, largest r_vl difference 0.47 %; COBYLA 43.6 and 183 us, 17 %; Sbplx 53.2 and 208 us,
    // 22 %; against Brent's 16.7 evaluations and 69 us (18.3 and 94 us before the coarse search
    // used half the points and looser tolerances). This search runs several times per line-image
    // in every detection (RANSAC, joining, the curved-contour test, the per-line r_vl): slower
    // and moved results for no gain in accuracy keep it.
    auto search = [&](double a, double b, double tol) {
        return minimiser ? (*minimiser)(cost, a, b, tol) : brentMinimum(cost, a, b, tol);
    };
    // The fine search in R0 * [1 / window, window] with the weights of the normal at R0; false
    // when its minimum lies on an edge of that window that is not one of [lo, hi] (the minimum
    // is outside the window).
    auto fine = [&](double R0, double window, double& R) {
        R = R0;
        points = &sub;
        computeRays(model, R0, x, y, sub, pp, rays);
        if (!fitNormal(rays, 2, n)) return true;
        const double lo2 = std::max(lo, R0 / window), hi2 = std::min(hi, R0 * window);
        if (!(hi2 > lo2)) return true;
        const double u = search(std::log(lo2), std::log(hi2), kFineTolerance);
        R = std::exp(u);
        computeRays(model, R, x, y, sub, pp, rays);
        fitNormal(rays, 2, n);
        const double edge = kWindowEdge;
        return !((lo2 > lo && u - std::log(lo2) < edge) || (hi2 < hi && std::log(hi2) - u < edge));
    };
    double R = 0;
    if (seed > lo && seed < hi && fine(seed, kSeedWindow, R)) {
        normal = n;
        return R;
    }
    n = normal;
    points = &coarse;
    // The weights of the scatter come from the normal: a second search with the normal of the
    // first one's minimum, in a narrower interval, removes the bias of a poor starting normal.
    fine(std::exp(search(std::log(lo), std::log(hi), kCoarseTolerance)), kFineWindow, R);
    normal = n;
    return R;
}

double fitLineRvl(const ModelEval& model, const float* x, const float* y,
                  const std::vector<int>& idx, Point2d pp, double lo, double hi, Vec3d& normal,
                  int maxPoints, const ScalarMinimiser* minimiser) {
    return fitLineRvlFrom(model, x, y, idx, pp, 0, lo, hi, normal, maxPoints, minimiser);
}

double fitLineRvlNear(const ModelEval& model, const float* x, const float* y,
                      const std::vector<int>& idx, Point2d pp, double seed, double lo, double hi,
                      Vec3d& normal, int maxPoints) {
    return fitLineRvlFrom(model, x, y, idx, pp, seed, lo, hi, normal, maxPoints, nullptr);
}

void greatCircleAngles(const PointRays& rays, const Vec3d& n, std::vector<double>& angles,
                       size_t maxRays) {
    Vec3d e1 = Vec3d(std::abs(n[2]) < 0.9 ? 0 : 1, 0, std::abs(n[2]) < 0.9 ? 1 : 0).cross(n);
    e1 /= norm(e1);
    const Vec3d e2 = n.cross(e1);
    angles.clear();
    const size_t stride = std::max<size_t>(1, rays.ax.size() / std::max<size_t>(1, maxRays));
    for (size_t i = 0; i < rays.ax.size(); i += stride) {
        if (!rays.valid[i]) continue;
        const Vec3d a(rays.ax[i], rays.ay[i], rays.az[i]);
        angles.push_back(std::atan2(a.dot(e2), a.dot(e1)));
    }
    std::sort(angles.begin(), angles.end());
}

void coveredArc(const PointRays& rays, const Vec3d& n, double& start, double& width) {
    std::vector<double> a;
    greatCircleAngles(rays, n, a);
    start = width = 0;
    if (a.empty()) return;
    // The largest gap, the wrap-around one included; the arc starts after it.
    double gap = a.front() + 2 * models::kPi - a.back();
    start = a.front();
    for (size_t i = 1; i < a.size(); ++i)
        if (a[i] - a[i - 1] > gap) {
            gap = a[i] - a[i - 1];
            start = a[i];
        }
    width = 2 * models::kPi - gap;
}

double extentDegrees(const PointRays& rays, const Vec3d& n) {
    std::vector<double> angles;
    greatCircleAngles(rays, n, angles, 512);
    if (angles.size() < 2) return 0;
    double gap = angles.front() + 2 * models::kPi - angles.back();
    for (size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
    return (2 * models::kPi - gap) * 180 / models::kPi;
}

double fitShare(const PointRays& rays, const Vec3d& n, double threshold) {
    int in = 0, all = 0;
    for (size_t i = 0; i < rays.ax.size(); ++i) {
        if (!rays.valid[i]) continue;
        ++all;
        in += approximateDistance(rays, i, n) < threshold;
    }
    return all ? double(in) / all : 0;
}

double rmsDistance(const PointRays& rays, const Vec3d& n) {
    double sq = 0;
    int used = 0;
    for (size_t i = 0; i < rays.ax.size(); ++i) {
        if (!rays.valid[i]) continue;
        const double e = approximateDistance(rays, i, n);
        sq += e * e;
        ++used;
    }
    return used ? std::sqrt(sq / used) : -1;
}

void residualStructure(const PointRays& rays, const Vec3d& n, double& amplitude, double& noise) {
    amplitude = noise = 0;
    std::vector<double> e;
    for (size_t i = 0; i < rays.ax.size(); ++i) {
        if (!rays.valid[i]) continue;
        const double d = n[0] * rays.ax[i] + n[1] * rays.ay[i] + n[2] * rays.az[i];
        const double gx = n[0] - n[2] * rays.k[i] * rays.ax[i];
        const double gy = n[1] - n[2] * rays.k[i] * rays.ay[i];
        const double g = std::sqrt(gx * gx + gy * gy);
        e.push_back(g > 0 ? d / g : 0);
    }
    const size_t m = e.size();
    if (m < 8) return;
    // Least squares of e on 1, t, t^2, t^3 (Legendre-like conditioning from t in [-1, 1]).
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    for (size_t i = 0; i < m; ++i) {
        const double t = 2.0 * i / (m - 1) - 1;
        const Eigen::Vector4d p(1, t, t * t, t * t * t);
        A += p * p.transpose();
        b += p * e[i];
    }
    const Eigen::Vector4d c = A.ldlt().solve(b);
    double fit = 0, rest = 0;
    for (size_t i = 0; i < m; ++i) {
        const double t = 2.0 * i / (m - 1) - 1;
        const double f = c[0] + t * (c[1] + t * (c[2] + t * c[3]));
        fit += f * f;
        rest += (e[i] - f) * (e[i] - f);
    }
    amplitude = std::sqrt(fit / m);
    noise = std::sqrt(rest / m);
}

void alphaAndRDerivatives(const ModelEval& m, double r, double R, AlphaTerms& t) {
    models::AlphaJet j;
    if (m.distortion.active()) {
        models::distortedJet(*m.ops, m.params(R), m.distortion, r, true, j);
        t.alpha = j.alpha;
        t.k = j.k;
        models::distortedRvlDerivatives(*m.ops, m.params(R), m.distortion, r, j, &t.dAlphaDR,
                                        &t.dkDR);
        return;
    }
    m.ops->jet(r, m.params(R), j);
    t.alpha = j.alpha;
    t.k = r > 1e-9 ? j.d1 / r : j.d2;  // alpha'(r) / r -> alpha''(0)
    j.k = t.k;
    m.ops->rvlDerivatives(r, m.params(R), j, &t.dAlphaDR, &t.dkDR);
}

double residualAndGradient(const ModelEval& m, double cx, double cy, double R, const Vec3d& n,
                           Vec3d* dn, double* dR) {
    const double r = std::sqrt(cx * cx + cy * cy);
    AlphaTerms t;
    alphaAndRDerivatives(m, r, R, t);
    const double ax = cx, ay = m.sign * cy, az = -t.alpha;
    const double d = n[0] * ax + n[1] * ay + n[2] * az;
    const double gx = n[0] - n[2] * t.k * ax, gy = n[1] - n[2] * t.k * ay;
    const double g = std::sqrt(gx * gx + gy * gy);
    const double e = d / g;
    if (dn) {
        // de/dn = a / g - d / g^2 dg/dn, dg/dn = (gx, gy, -k (gx ax + gy ay)) / g
        const double s = gx * ax + gy * ay;
        *dn = Vec3d(ax / g - e * gx / (g * g), ay / g - e * gy / (g * g),
                    az / g + e * t.k * s / (g * g));
    }
    if (dR) {
        // dd/dR = -n_z dalpha/dR; dg/dR = -n_z dk/dR (gx ax + gy ay) / g
        const double dd = -n[2] * t.dAlphaDR;
        const double dg = -n[2] * t.dkDR * (gx * ax + gy * ay) / g;
        *dR = dd / g - e * dg / g;
    }
    return e;
}

double residualWithPointGradient(const ModelEval& m, double cx, double cy, double R, const Vec3d& n,
                                 Vec3d* dn, double* dR, Vec2d* dc) {
    const double e = residualAndGradient(m, cx, cy, R, n, dn, dR);
    if (!dc) return e;
    const double r = std::sqrt(cx * cx + cy * cy);
    double alpha, d1, d2;
    m.alphaDerivatives(r, R, alpha, d1, d2);
    const double k = r > 1e-9 ? d1 / r : d2;
    // kr = k'(r) / r = (alpha'' - k) / r^2, so that dk/dcx = kr cx and dk/dcy = kr cy; it is
    // bounded at r = 0 (alpha is even) and its contribution vanishes with r there.
    const double kr = r > 1e-3 ? (d2 - k) / (r * r) : 0.0;
    const double s = m.sign;
    const double ax = cx, ay = s * cy;
    const double gx = n[0] - n[2] * k * ax, gy = n[1] - n[2] * k * ay;
    const double g = std::sqrt(gx * gx + gy * gy);
    // d = n_x cx + n_y s cy - n_z alpha(r): dd/dcx = n_x - n_z k cx = gx, dd/dcy = s gy.
    const double ddx = gx, ddy = s * gy;
    // gx = n_x - n_z k cx, gy = n_y - n_z k s cy.
    const double dgxdx = -n[2] * (kr * cx * ax + k), dgxdy = -n[2] * kr * cy * ax;
    const double dgydx = -n[2] * kr * cx * ay, dgydy = -n[2] * (kr * cy * ay + k * s);
    const double dgx = (gx * dgxdx + gy * dgydx) / g, dgy = (gx * dgxdy + gy * dgydy) / g;
    *dc = Vec2d(ddx / g - e * dgx / g, ddy / g - e * dgy / g);
    return e;
}

void basisOf(const Vec3d& n, Vec3d& e1, Vec3d& e2) {
    Vec3d a = std::abs(n[2]) < 0.9 ? Vec3d(0, 0, 1) : Vec3d(1, 0, 0);
    e1 = a.cross(n);
    e1 /= norm(e1);
    e2 = n.cross(e1);
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

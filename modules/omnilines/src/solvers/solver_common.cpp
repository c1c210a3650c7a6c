// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the minimal solvers (see solver_common.hpp).
#include "solvers/solver_common.hpp"

namespace cv {
namespace omnilines {
namespace solvers {

void requireSolvableModel(int model, double hyperFocal, const char* who) {
    if (!models::isRegistered(model))
        CV_Error_(Error::StsBadArg, ("%s: unknown camera model id %d", who, model));
    const models::ModelOps& m = models::modelOps(model);
    if (!m.hasRvl)
        CV_Error(Error::StsBadArg, std::string(who) + ": " + m.name +
                                       " line-images are straight and carry no "
                                       "calibration (r_vl is infinite)");
    if (m.needsFocal && !(hyperFocal > 0 && std::isfinite(hyperFocal)))
        CV_Error_(Error::StsBadArg, ("%s: the %s model needs a finite focal f > 0 (got %g)", who,
                                     m.name, hyperFocal));
}

bool prepareWorkPoints(const Point2d* centred, int count, int mirrorSign, WorkPoint* work,
                       double* scale) {
    double s = 0;
    for (int i = 0; i < count; ++i) {
        const Point2d& p = centred[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
        s = std::max(s, std::hypot(p.x, p.y));
    }
    if (!(s > 0) || !std::isfinite(s)) return false;
    for (int i = 0; i < count; ++i) {
        work[i].x = centred[i].x / s;
        work[i].y = mirrorSign * centred[i].y / s;
        work[i].rho = std::hypot(work[i].x, work[i].y);
    }
    for (int i = 0; i < count; ++i)
        for (int j = i + 1; j < count; ++j)
            if (std::hypot(work[i].x - work[j].x, work[i].y - work[j].y) <= kCoincidentTolerance)
                return false;
    *scale = s;
    return true;
}

bool prepareWorkGradients(const std::vector<Vec2d>& gradients, int count, int mirrorSign,
                          const WorkPoint* work, WorkGradient* out) {
    if (static_cast<int>(gradients.size()) < count) return false;
    for (int i = 0; i < count; ++i) {
        const double gx = gradients[i][0], gy = mirrorSign * gradients[i][1];
        const double len = std::hypot(gx, gy);
        if (!(len > 0) || !std::isfinite(len)) return false;
        WorkGradient& g = out[i];
        g.gx = gx / len;
        g.gy = gy / len;
        g.c = work[i].x * g.gy - work[i].y * g.gx;
        g.cOverRho = work[i].rho > 1e-12 ? g.c / work[i].rho : 0.0;
    }
    return true;
}

bool threePointCofactors(const WorkPoint* p, double l[3]) {
    // [BC eq 13]: l1 = x2 y3 - x3 y2, l2 = x3 y1 - x1 y3, l3 = x1 y2 - x2 y1
    l[0] = p[1].x * p[2].y - p[2].x * p[1].y;
    l[1] = p[2].x * p[0].y - p[0].x * p[2].y;
    l[2] = p[0].x * p[1].y - p[1].x * p[0].y;
    const double big = std::max(std::abs(l[0]), std::max(std::abs(l[1]), std::abs(l[2])));
    return big > kRadialTolerance;
}

bool insideDomain(int model, double rvl, const WorkPoint* p, int count) {
    const models::ModelOps& m = models::modelOps(model);
    const double limit = m.maxRadius(models::ModelParams{rvl, 0.0});
    for (int i = 0; i < count; ++i) {
        if (m.radiusIsClosed ? p[i].rho > limit : p[i].rho >= limit) return false;
    }
    return true;
}

//! The row (x~, y~, -alpha~(rho)) of [BC eq 11], normalised; false if alpha is not finite.
static bool unitRay(int model, double rvl, double focal, const WorkPoint& p, double ray[3]) {
    const double alpha = models::modelOps(model).alpha(p.rho, models::ModelParams{rvl, focal});
    if (!std::isfinite(alpha)) return false;
    const double len = std::sqrt(p.rho * p.rho + alpha * alpha);
    if (!(len > 0)) return false;
    ray[0] = p.x / len;
    ray[1] = p.y / len;
    ray[2] = -alpha / len;
    return true;
}

static void cross(const double a[3], const double b[3], double c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

bool canonicalUnitNormal(double nx, double ny, double nz, Vec3d* normal) {
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (!(len > 0) || !std::isfinite(len)) return false;
    double sign = 1;
    if (nz != 0)
        sign = nz > 0 ? 1 : -1;
    else if (ny != 0)
        sign = ny > 0 ? 1 : -1;
    else
        sign = nx > 0 ? 1 : -1;
    *normal = Vec3d(sign * nx / len, sign * ny / len, sign * nz / len);
    return true;
}

//! Parallel unit rays: the sine of their angle is below this.
static const double kParallelRays = 1e-12;

bool normalFromTwoWorkPoints(int model, double rvl, double focal, const WorkPoint& a,
                             const WorkPoint& b, Vec3d* normal) {
    double ra[3], rb[3], n[3];
    if (!unitRay(model, rvl, focal, a, ra) || !unitRay(model, rvl, focal, b, rb)) return false;
    cross(ra, rb, n);  // [BC eq 12]
    if (!(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) > kParallelRays)) return false;
    return canonicalUnitNormal(n[0], n[1], n[2], normal);
}

bool normalFromThreeWorkPoints(int model, double rvl, double focal, const WorkPoint* p,
                               Vec3d* normal) {
    double rays[3][3];
    for (int i = 0; i < 3; ++i)
        if (!unitRay(model, rvl, focal, p[i], rays[i])) return false;
    double best[3] = {0, 0, 0}, bestLen = 0;
    for (int i = 0; i < 3; ++i) {
        double n[3];
        cross(rays[i], rays[(i + 1) % 3], n);
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > bestLen) {
            bestLen = len;
            std::copy(n, n + 3, best);
        }
    }
    if (!(bestLen > kParallelRays)) return false;
    return canonicalUnitNormal(best[0], best[1], best[2], normal);
}

int pushThreePointCandidate(int model, double rvlScaled, double focalScaled, double scale,
                            const WorkPoint* p, std::vector<LineImageCandidate>* out) {
    if (!std::isfinite(rvlScaled) || !rvlAdmissible(model, rvlScaled, p, 3)) return 0;
    LineImageCandidate c;
    if (!normalFromThreeWorkPoints(model, rvlScaled, focalScaled, p, &c.normal)) return 0;
    c.rvl = rvlScaled * scale;
    if (!(c.rvl > 0) || !std::isfinite(c.rvl)) return 0;
    out->push_back(c);
    return 1;
}

}  // namespace solvers
}  // namespace omnilines
}  // namespace cv

// SPDX-License-Identifier: Apache-2.0
// FacePainter: the grey level of a scene face at a point, with its curved distractors (filled
// ellipses, cables hanging as catenaries or snaking as sinusoids) over its patches and tiles.
#include "simulation/synthetic_scene_painter.hpp"

#include <algorithm>
#include <cmath>

namespace cv {
namespace omnilines {
namespace scene_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite(std::initializer_list<double> values) {
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

//! Roots in [lo, hi] of A s^2 + B s + C = 0 (A > 0), appended to @p out.
void quadraticRoots(double A, double B, double C, std::vector<double>& out) {
    const double disc = B * B - 4 * A * C;
    if (!(A > 0) || disc < 0) return;
    const double q = std::sqrt(disc);
    out.push_back((-B - q) / (2 * A));
    out.push_back((-B + q) / (2 * A));
}

//! Where the line "coordinate fixed = value" crosses the circle |ab - centre| = radius.
void circleCrossings(int fixed, double value, Point2d centre, double radius,
                     std::vector<double>& out) {
    const double d = value - (fixed == 0 ? centre.x : centre.y);
    const double h2 = radius * radius - d * d;
    if (h2 < 0) return;
    const double m = fixed == 0 ? centre.y : centre.x, h = std::sqrt(h2);
    out.push_back(m - h);
    out.push_back(m + h);
}

}  // namespace

EllipseShape::EllipseShape(const SceneEllipse& e) : e_(e) {
    if (!finite({e.center.x, e.center.y, e.semiAxes.width, e.semiAxes.height, e.angleDegrees,
                 e.intensity}) ||
        !(e.semiAxes.width > 0 && e.semiAxes.height > 0))
        CV_Error(Error::StsBadArg,
                 "SceneEllipse: the centre, angle and intensity must be finite and the semi-axes "
                 "positive");
    cosA_ = std::cos(e.angleDegrees * kPi / 180);
    sinA_ = std::sin(e.angleDegrees * kPi / 180);
    const double ra = e.semiAxes.width, rb = e.semiAxes.height;
    const double ex = std::sqrt(ra * ra * cosA_ * cosA_ + rb * rb * sinA_ * sinA_);
    const double ey = std::sqrt(ra * ra * sinA_ * sinA_ + rb * rb * cosA_ * cosA_);
    const double pad = 1e-9 * (ex + ey);
    bounds_ = Rect2d(e.center.x - ex - pad, e.center.y - ey - pad, 2 * (ex + pad), 2 * (ey + pad));
}

bool EllipseShape::contains(Point2d ab) const {
    if (!(ab.x >= bounds_.x && ab.x <= bounds_.x + bounds_.width && ab.y >= bounds_.y &&
          ab.y <= bounds_.y + bounds_.height))
        return false;
    const double dx = ab.x - e_.center.x, dy = ab.y - e_.center.y;
    const double qx = (cosA_ * dx + sinA_ * dy) / e_.semiAxes.width;
    const double qy = (-sinA_ * dx + cosA_ * dy) / e_.semiAxes.height;
    return qx * qx + qy * qy < 1;
}

void EllipseShape::crossings(Point2d p, Point2d d, std::vector<double>& s) const {
    const double ra = e_.semiAxes.width, rb = e_.semiAxes.height;
    const double px = p.x - e_.center.x, py = p.y - e_.center.y;
    const double qx = (cosA_ * px + sinA_ * py) / ra, qy = (-sinA_ * px + cosA_ * py) / rb;
    const double dx = (cosA_ * d.x + sinA_ * d.y) / ra, dy = (-sinA_ * d.x + cosA_ * d.y) / rb;
    quadraticRoots(dx * dx + dy * dy, 2 * (qx * dx + qy * dy), qx * qx + qy * qy - 1, s);
}

Point2d EllipseShape::outline(double t, Point2d& normal) const {
    const double ra = e_.semiAxes.width, rb = e_.semiAxes.height;
    const double lx = ra * std::cos(t), ly = rb * std::sin(t);
    double nx = std::cos(t) / ra, ny = std::sin(t) / rb;
    const double nn = std::hypot(nx, ny);
    nx /= nn;
    ny /= nn;
    normal = Point2d(cosA_ * nx - sinA_ * ny, sinA_ * nx + cosA_ * ny);
    return Point2d(e_.center.x + cosA_ * lx - sinA_ * ly, e_.center.y + sinA_ * lx + cosA_ * ly);
}

CableShape::CableShape(const SceneCable& c) : c_(c) {
    if (!finite({c.start, c.end, c.base, c.sag, c.amplitude, c.wavelength, c.phase, c.halfWidth,
                 c.intensity}) ||
        !(c.along == 0 || c.along == 1) || !(c.end > c.start) || !(c.halfWidth > 0) ||
        !(c.sag >= 0) || !(c.wavelength > 0))
        CV_Error(Error::StsBadArg,
                 "SceneCable: along must be 0 or 1, end > start, halfWidth and wavelength > 0, "
                 "sag >= 0 and every value finite");
    const double L = c.end - c.start;
    middle_ = 0.5 * (c.start + c.end);
    halfSpan_ = 0.5 * L;
    if (c.sag > 0) {
        // c (cosh(L / 2c) - 1) = sag decreases in c; bracket it and bisect geometrically.
        double lo = 1e-6 * L, hi = 10 * L * L / (8 * c.sag) + 10 * L;
        for (int i = 0; i < 200; ++i) {
            const double mid = std::sqrt(lo * hi);
            const double g = mid * (std::cosh(halfSpan_ / mid) - 1) - c.sag;
            (g > 0 ? lo : hi) = mid;
        }
        catenary_ = std::sqrt(lo * hi);
    }
    // Bounds: sampled extremes, padded by the largest half-thickness and by the change of the
    // curve between samples (at most max|slope| half a step).
    const int n = 1024;
    const double step = L / n;
    double sMin = 1e300, sMax = -1e300, maxSlope = 0, maxThick = 0;
    for (int i = 0; i <= n; ++i) {
        const double t = c.start + i * step;
        const double s = curve(t);
        sMin = std::min(sMin, s);
        sMax = std::max(sMax, s);
        maxSlope = std::max(maxSlope, std::abs(slope(t)));
        maxThick = std::max(maxThick, thickness(t));
    }
    const double pad = 1.05 * (maxThick + maxSlope * step / 2) + c.halfWidth + 1e-9;
    const double t0 = c.start - c.halfWidth, t1 = c.end + c.halfWidth;
    const double s0 = sMin - pad, s1 = sMax + pad;
    bounds_ = c.along == 0 ? Rect2d(t0, s0, t1 - t0, s1 - s0) : Rect2d(s0, t0, s1 - s0, t1 - t0);
}

double CableShape::curve(double t) const {
    double s = c_.base;
    if (catenary_ > 0) {
        // hang = c (cosh(h / c) - cosh(u / c)) = 2 c sinh((h + u) / 2c) sinh((h - u) / 2c),
        // the product form has no cancellation when the cable is nearly taut.
        const double u = t - middle_;
        s -= 2 * catenary_ * std::sinh((halfSpan_ + u) / (2 * catenary_)) *
             std::sinh((halfSpan_ - u) / (2 * catenary_));
    }
    if (c_.amplitude != 0)
        s += c_.amplitude * std::sin(2 * kPi * (t - c_.start) / c_.wavelength + c_.phase);
    return s;
}

double CableShape::slope(double t) const {
    double d = catenary_ > 0 ? std::sinh((t - middle_) / catenary_) : 0;
    if (c_.amplitude != 0)
        d += c_.amplitude * 2 * kPi / c_.wavelength *
             std::cos(2 * kPi * (t - c_.start) / c_.wavelength + c_.phase);
    return d;
}

double CableShape::thickness(double t) const {
    const double d = slope(t);
    return c_.halfWidth * std::sqrt(1 + d * d);
}

Point2d CableShape::toFace(double t, double s) const {
    return c_.along == 0 ? Point2d(t, s) : Point2d(s, t);
}

void CableShape::coverBoxes(double step, std::vector<Rect2d>& out) const {
    // On [t - h/2, t + h/2] the band lies within thickness of a curve that moves at most
    // max|slope| h/2 from curve(t); h <= halfWidth keeps the slope's own change negligible, and
    // the margins (10 %, half a width) cover it.
    const double w = c_.halfWidth;
    const double h = std::min(step, w);
    const int n = std::max(1, static_cast<int>(std::ceil((c_.end - c_.start) / h)));
    const double dt = (c_.end - c_.start) / n;
    for (int i = 0; i < n; ++i) {
        const double t0 = c_.start + i * dt, t1 = t0 + dt, tm = 0.5 * (t0 + t1);
        double thick = 0, slopeMax = 0;
        for (double t : {t0, tm, t1}) {
            thick = std::max(thick, thickness(t));
            slopeMax = std::max(slopeMax, std::abs(slope(t)));
        }
        const double pad = 1.1 * (thick + slopeMax * dt / 2) + 0.5 * w;
        const double m = curve(tm);
        const Rect2d local(t0 - 0.5 * w, m - pad, dt + w, 2 * pad);
        out.push_back(c_.along == 0 ? local : Rect2d(local.y, local.x, local.height, local.width));
    }
    for (double e : {c_.start, c_.end}) {
        const Point2d centre = toFace(e, curve(e));
        out.push_back(Rect2d(centre.x - 1.5 * w, centre.y - 1.5 * w, 3 * w, 3 * w));
    }
}

bool CableShape::contains(Point2d ab) const {
    if (!(ab.x >= bounds_.x && ab.x <= bounds_.x + bounds_.width && ab.y >= bounds_.y &&
          ab.y <= bounds_.y + bounds_.height))
        return false;
    const double t = c_.along == 0 ? ab.x : ab.y, s = c_.along == 0 ? ab.y : ab.x;
    if (t >= c_.start && t <= c_.end && std::abs(s - curve(t)) < thickness(t)) return true;
    const double r2 = c_.halfWidth * c_.halfWidth;
    for (double e : {c_.start, c_.end}) {
        const double dt = t - e, ds = s - curve(e);
        if (dt * dt + ds * ds < r2) return true;
    }
    return false;
}

void CableShape::crossings(int fixed, double value, double lo, double hi,
                           std::vector<double>& out) const {
    std::vector<double> s;
    for (double e : {c_.start, c_.end})
        circleCrossings(fixed, value, toFace(e, curve(e)), c_.halfWidth, s);
    if (fixed == c_.along) {
        // The line crosses the cable: the band's two edges at t = value.
        if (value >= c_.start && value <= c_.end) {
            const double m = curve(value), h = thickness(value);
            s.push_back(m - h);
            s.push_back(m + h);
        }
    } else {
        // The line runs along the cable: roots of curve(t) +- thickness(t) = value.
        const double across0 = c_.along == 0 ? bounds_.y : bounds_.x;
        const double across1 = across0 + (c_.along == 0 ? bounds_.height : bounds_.width);
        if (value >= across0 && value <= across1) {
            s.push_back(c_.start);
            s.push_back(c_.end);
            const int n = static_cast<int>(
                std::min(1e6, std::ceil((c_.end - c_.start) / (0.25 * c_.halfWidth))));
            for (int sign : {-1, 1}) {
                const auto g = [&](double t) { return curve(t) + sign * thickness(t) - value; };
                double t0 = c_.start, g0 = g(t0);
                for (int i = 1; i <= n; ++i) {
                    const double t1 = c_.start + (c_.end - c_.start) * i / n, g1 = g(t1);
                    if ((g0 < 0) != (g1 < 0)) {
                        double a = t0, b = t1, ga = g0;
                        for (int k = 0; k < 60; ++k) {
                            const double m = 0.5 * (a + b), gm = g(m);
                            if ((gm < 0) == (ga < 0)) {
                                a = m;
                                ga = gm;
                            } else {
                                b = m;
                            }
                        }
                        s.push_back(0.5 * (a + b));
                    }
                    t0 = t1;
                    g0 = g1;
                }
            }
        }
    }
    for (double v : s)
        if (v >= lo && v <= hi) out.push_back(v);
}

FacePainter::FacePainter(const SceneFace& face, bool indexed) : face_(&face) {
    for (const SceneEllipse& e : face.ellipses) ellipses_.emplace_back(e);
    for (const SceneCable& c : face.cables) cables_.emplace_back(c);
    const int n = static_cast<int>(ellipses_.size() + cables_.size());
    for (int d = 0; d < n; ++d) all_.push_back(d);
    indexed_ = indexed && n > 0;
    if (!indexed_) return;
    const Rect2d& ext = face.extent;
    cell_ = std::max({0.25, ext.width / 512, ext.height / 512});
    invCell_ = 1 / cell_;
    cols_ = std::max(1, static_cast<int>(std::ceil(ext.width / cell_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(ext.height / cell_)));
    // Each shape in the cells its bounding box meets; a cable, whose box is mostly empty, only in
    // the cells its band meets. Filled per cell first, then packed (offsets and indices).
    std::vector<std::vector<int> > cells(static_cast<size_t>(cols_) * rows_);
    const int ne = static_cast<int>(ellipses_.size());
    std::vector<Rect2d> boxes;
    for (int d = 0; d < n; ++d) {
        boxes.clear();
        if (d < ne)
            boxes.push_back(ellipses_[d].bounds());
        else
            cables_[d - ne].coverBoxes(0.25 * cell_, boxes);
        for (const Rect2d& b : boxes)
            for (int j = cellRow(b.y); j <= cellRow(b.y + b.height); ++j)
                for (int i = cellCol(b.x); i <= cellCol(b.x + b.width); ++i) {
                    std::vector<int>& c = cells[static_cast<size_t>(j) * cols_ + i];
                    if (c.empty() || c.back() != d) c.push_back(d);
                }
    }
    cellStart_.assign(1, 0);
    for (const std::vector<int>& c : cells) {
        cellItems_.insert(cellItems_.end(), c.begin(), c.end());
        cellStart_.push_back(static_cast<int>(cellItems_.size()));
    }
}

bool FacePainter::distractorContains(int d, Point2d ab) const {
    const int ne = static_cast<int>(ellipses_.size());
    return d < ne ? ellipses_[d].contains(ab) : cables_[d - ne].contains(ab);
}

int FacePainter::topDistractor(Point2d ab, const int* begin, const int* end) const {
    for (const int* p = end; p != begin;) {
        --p;
        if (distractorContains(*p, ab)) return *p;
    }
    return -1;
}

int FacePainter::distractorAt(Point2d ab, double& intensity) const {
    const int* begin = all_.data();
    const int* end = begin + all_.size();
    if (indexed_) {
        const size_t cell = static_cast<size_t>(cellRow(ab.y)) * cols_ + cellCol(ab.x);
        begin = cellItems_.data() + cellStart_[cell];
        end = cellItems_.data() + cellStart_[cell + 1];
    }
    const int d = topDistractor(ab, begin, end);
    if (d >= 0) {
        const int ne = static_cast<int>(ellipses_.size());
        intensity = d < ne ? ellipses_[d].ellipse().intensity : cables_[d - ne].cable().intensity;
    }
    return d;
}

void FacePainter::distractorCrossings(int fixed, double value, double lo, double hi,
                                      std::vector<double>& out) const {
    std::vector<double> s;
    for (const EllipseShape& e : ellipses_) {
        const Rect2d& b = e.bounds();
        const double v0 = fixed == 0 ? b.x : b.y, v1 = v0 + (fixed == 0 ? b.width : b.height);
        if (value < v0 || value > v1) continue;
        e.crossings(fixed == 0 ? Point2d(value, 0) : Point2d(0, value),
                    fixed == 0 ? Point2d(0, 1) : Point2d(1, 0), s);
    }
    for (double v : s)
        if (v >= lo && v <= hi) out.push_back(v);
    for (const CableShape& c : cables_) c.crossings(fixed, value, lo, hi, out);
}

}  // namespace scene_detail
}  // namespace omnilines
}  // namespace cv

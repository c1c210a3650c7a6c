// SPDX-License-Identifier: Apache-2.0
// Edge points near known curves and clipped perspective images of 3D segments.
#include "simulation/vanishing_edges.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace cv {
namespace omnilines {
namespace vanishing_detail {

EdgeImage detectEdges(const Mat& gray, double low, double high, const Mat& valid) {
    CV_Assert(gray.type() == CV_8UC1);
    EdgeImage e;
    Mat dx16, dy16;
    Sobel(gray, dx16, CV_16S, 1, 0, 3);
    Sobel(gray, dy16, CV_16S, 0, 1, 3);
    Canny(dx16, dy16, e.edges, low, high, true);
    dx16.convertTo(e.gradX, CV_32F);
    dy16.convertTo(e.gradY, CV_32F);
    magnitude(e.gradX, e.gradY, e.magnitude);
    if (!valid.empty()) {
        CV_Assert(valid.size() == gray.size() && valid.type() == CV_8UC1);
        erode(valid, e.valid, getStructuringElement(MORPH_ELLIPSE, Size(7, 7)));
        e.edges.setTo(0, e.valid == 0);
    }
    return e;
}

static float bilinear(const Mat& m, double x, double y) {
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= m.cols || y0 + 1 >= m.rows) return 0.f;
    const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
    const float* r0 = m.ptr<float>(y0);
    const float* r1 = m.ptr<float>(y0 + 1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
           fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

bool refineEdgeSubpixel(const EdgeImage& e, Point p, Point2d* refined) {
    const double gx = e.gradX.at<float>(p), gy = e.gradY.at<float>(p);
    const double g = std::hypot(gx, gy);
    if (!(g > 0)) return false;
    const double ux = gx / g, uy = gy / g;
    const double m0 = e.magnitude.at<float>(p);
    const double mm = bilinear(e.magnitude, p.x - ux, p.y - uy);
    const double mp = bilinear(e.magnitude, p.x + ux, p.y + uy);
    const double curvature = mm - 2 * m0 + mp;
    if (!(curvature < 0)) return false;
    // Vertex of the parabola through the samples at -1, 0, +1. Canny keeps staircase pixels
    // of a slanted edge up to ~0.7 px off the ridge, so the vertex may be up to a pixel away.
    const double t = 0.5 * (mm - mp) / curvature;
    if (!(std::abs(t) <= 1.0)) return false;
    *refined = Point2d(p.x + t * ux, p.y + t * uy);
    return true;
}

double distanceToPolyline(const std::vector<Point2d>& curve, Point2d p, double* arcLength) {
    double best = std::numeric_limits<double>::infinity(), bestArc = 0, arc = 0;
    if (curve.size() == 1) best = std::hypot(p.x - curve[0].x, p.y - curve[0].y);
    for (size_t i = 0; i + 1 < curve.size(); ++i) {
        const Point2d a = curve[i], d = curve[i + 1] - curve[i];
        const double len2 = d.dot(d), len = std::sqrt(len2);
        const double t = len2 > 0 ? std::min(1.0, std::max(0.0, (p - a).dot(d) / len2)) : 0.0;
        const Point2d q = a + t * d;
        const double dist = std::hypot(p.x - q.x, p.y - q.y);
        if (dist < best) {
            best = dist;
            bestArc = arc + t * len;
        }
        arc += len;
    }
    if (arcLength) *arcLength = bestArc;
    return best;
}

static double polylineLength(const std::vector<Point2d>& c) {
    double s = 0;
    for (size_t i = 0; i + 1 < c.size(); ++i)
        s += std::hypot(c[i + 1].x - c[i].x, c[i + 1].y - c[i].y);
    return s;
}

static void drawBand(Mat& mask, const std::vector<Point2d>& curve, double band) {
    std::vector<Point> pts;
    pts.reserve(curve.size());
    for (const Point2d& p : curve) pts.emplace_back(cvRound(p.x), cvRound(p.y));
    if (pts.empty()) return;
    const int thickness = 2 * static_cast<int>(std::ceil(band)) + 1;
    polylines(mask, pts, false, Scalar(255), thickness, LINE_8);
}

std::vector<Point2d> edgePointsNearCurve(const EdgeImage& e,
                                         const std::vector<std::vector<Point2d> >& curves,
                                         size_t index, double band, double endMargin) {
    CV_Assert(index < curves.size());
    const std::vector<Point2d>& curve = curves[index];
    std::vector<Point2d> out;
    if (curve.size() < 2) return out;
    // Pixels near any other curve are ambiguous: mark the bands of all the others.
    Mat others = Mat::zeros(e.edges.size(), CV_8UC1);
    for (size_t i = 0; i < curves.size(); ++i)
        if (i != index) drawBand(others, curves[i], band + 1);
    Mat own = Mat::zeros(e.edges.size(), CV_8UC1);
    drawBand(own, curve, band + 1);
    const double length = polylineLength(curve);
    for (int v = 0; v < own.rows; ++v) {
        const uchar* o = own.ptr<uchar>(v);
        const uchar* x = others.ptr<uchar>(v);
        const uchar* ed = e.edges.ptr<uchar>(v);
        for (int u = 0; u < own.cols; ++u) {
            if (!o[u] || x[u] || !ed[u]) continue;
            Point2d q;
            if (!refineEdgeSubpixel(e, Point(u, v), &q)) continue;
            double arc = 0;
            if (distanceToPolyline(curve, q, &arc) > band) continue;
            if (arc < endMargin || arc > length - endMargin) continue;
            out.push_back(q);
        }
    }
    return out;
}

//! Liang-Barsky clipping of the segment a b to the box [lo, hi].
static bool clipToBox(Point2d* a, Point2d* b, Point2d lo, Point2d hi) {
    double t0 = 0, t1 = 1;
    const Point2d d = *b - *a;
    const double p[4] = {-d.x, d.x, -d.y, d.y};
    const double q[4] = {a->x - lo.x, hi.x - a->x, a->y - lo.y, hi.y - a->y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const Point2d a0 = *a;
    *a = a0 + t0 * d;
    *b = a0 + t1 * d;
    return true;
}

bool perspectiveSegment(const RectifiedView& view, const Vec3d& p0, const Vec3d& p1, Point2d* a,
                        Point2d* b) {
    const Matx33d rt = view.rotation().t();
    Vec3d q0 = rt * p0, q1 = rt * p1;
    const double eps = 1e-3 * std::max(norm(q0), norm(q1));
    if (q0[2] < eps && q1[2] < eps) return false;
    // Clip the 3D segment at depth eps so that both ends project in front of the view.
    if (q0[2] < eps) q0 = q1 + (q0 - q1) * ((q1[2] - eps) / (q1[2] - q0[2]));
    if (q1[2] < eps) q1 = q0 + (q1 - q0) * ((q0[2] - eps) / (q0[2] - q1[2]));
    const Matx33d k = view.cameraMatrix();
    const auto project = [&](const Vec3d& q) {
        return Point2d(k(0, 0) * q[0] / q[2] + k(0, 2), k(1, 1) * q[1] / q[2] + k(1, 2));
    };
    *a = project(q0);
    *b = project(q1);
    const Size s = view.size();
    return clipToBox(a, b, Point2d(-0.5, -0.5), Point2d(s.width - 0.5, s.height - 0.5));
}

}  // namespace vanishing_detail
}  // namespace omnilines
}  // namespace cv

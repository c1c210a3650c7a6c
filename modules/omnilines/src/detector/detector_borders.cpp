// SPDX-License-Identifier: Apache-2.0
// The outer border and the inner occlusion of an omnidirectional image (detector_borders.hpp):
// a Hough vote for the common centre of circles, the radii where radial-gradient edges go round
// that centre, a geometric circle fit of each, and a classification by the texture on either
// side of each circle.
#include "detector/detector_borders.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace cv {
namespace omnilines {
namespace detection {

namespace {

const double kPi = 3.14159265358979323846;
//! Azimuth bins of the coverage and texture measures (1 deg).
const int kAzimuthBins = 360;
//! An edge pixel is on a circle about c when its gradient is within this angle of radial.
const double kRadialCos = 0.978;  // cos 12 deg
//! ... and a texture pixel when it is farther than this from radial.
const double kTextureCos = 0.95;  // cos 18 deg
//! Circles kept for classification when their coverage reaches this share.
const double kMinCoverage = 0.35;
//! A border needs this share of its in-frame azimuths covered, and 60 deg of them in the frame.
const double kBorderCoverage = 0.45;
const int kMinInFrameBins = 60;
//! No texture: fewer than this share of the azimuths show a non-circular edge pixel.
const double kNoTexture = 0.06;
//! Azimuth bins of the outer envelope (0.5 deg).
const int kEnvelopeBins = 720;
//! RANSAC attempts of the envelope circle.
const int kEnvelopeAttempts = 400;

struct EdgePixel {
    float x, y, gx, gy;  // position and unit gradient
};

void collectEdgePixels(const Mat& edges, const Mat& gradX, const Mat& gradY,
                       std::vector<EdgePixel>& out) {
    out.clear();
    for (int r = 0; r < edges.rows; ++r) {
        const uchar* e = edges.ptr<uchar>(r);
        const short* gx = gradX.ptr<short>(r);
        const short* gy = gradY.ptr<short>(r);
        for (int c = 0; c < edges.cols; ++c) {
            if (!e[c]) continue;
            const float m = std::sqrt(float(gx[c]) * gx[c] + float(gy[c]) * gy[c]);
            if (m > 0) out.push_back(EdgePixel{float(c), float(r), gx[c] / m, gy[c] / m});
        }
    }
}

int azimuthBin(double dx, double dy) {
    const int a =
        static_cast<int>(std::floor((std::atan2(dy, dx) + kPi) / (2 * kPi) * kAzimuthBins));
    return std::min(kAzimuthBins - 1, std::max(0, a));
}

using AzimuthSet = std::bitset<kAzimuthBins>;

//! cos and sin of the centre angles of the azimuth bins.
struct AzimuthTable {
    double c[kAzimuthBins], s[kAzimuthBins];
    AzimuthTable() {
        for (int a = 0; a < kAzimuthBins; ++a) {
            const double phi = -kPi + (a + 0.5) * 2 * kPi / kAzimuthBins;
            c[a] = std::cos(phi);
            s[a] = std::sin(phi);
        }
    }
};
const AzimuthTable& azimuthTable() {
    static const AzimuthTable table;
    return table;
}

//! The azimuth bins (centre angles) whose point at radius rho about c lies inside the frame.
AzimuthSet inFrameBins(Point2d c, double rho, Size size) {
    const AzimuthTable& t = azimuthTable();
    AzimuthSet in;
    for (int a = 0; a < kAzimuthBins; ++a) {
        const double x = c.x + rho * t.c[a], y = c.y + rho * t.s[a];
        in[a] = x >= 1 && y >= 1 && x <= size.width - 2 && y <= size.height - 2;
    }
    return in;
}

//! Share of the in-frame azimuths of the circle (c, rho) that @p hit covers; 0 with fewer than
//! kMinInFrameBins in the frame.
double inFrameShare(const AzimuthSet& hit, Point2d c, double rho, Size size) {
    const AzimuthSet in = inFrameBins(c, rho, size);
    const size_t n = in.count();
    return n >= static_cast<size_t>(kMinInFrameBins) ? double((hit & in).count()) / n : 0.0;
}

/** Candidate radii about c: where radial-gradient edge pixels cover at least kMinCoverage of the
    in-frame azimuths (within +-1.5 px), local maxima at least 4 px apart. */
std::vector<double> candidateRadii(const std::vector<EdgePixel>& px, Point2d c, Size size) {
    const double maxR =
        std::hypot(std::max(c.x, size.width - c.x), std::max(c.y, size.height - c.y));
    const double binW = 0.5;
    const int nb = static_cast<int>(maxR / binW) + 2;
    std::vector<AzimuthSet> bits(nb);
    for (const EdgePixel& p : px) {
        const double dx = p.x - c.x, dy = p.y - c.y, r = std::hypot(dx, dy);
        if (r < 3) continue;
        if (std::abs(p.gx * dx + p.gy * dy) < kRadialCos * r) continue;
        const int b = static_cast<int>(r / binW + 0.5);
        if (b < nb) bits[b].set(azimuthBin(dx, dy));
    }
    std::vector<double> coverage(nb, 0);
    const int half = 3;  // +-1.5 px
    for (int b = half; b + half < nb; ++b) {
        AzimuthSet any;
        for (int k = b - half; k <= b + half; ++k) any |= bits[k];
        // Fewer hits than the coverage needs of a full circle: not worth the in-frame count.
        if (any.count() < kMinCoverage * kMinInFrameBins) continue;
        coverage[b] = inFrameShare(any, c, b * binW, size);
    }
    std::vector<double> radii;
    const int window = 8;  // 4 px
    for (int b = 0; b < nb; ++b) {
        if (coverage[b] < kMinCoverage) continue;
        bool isMax = true;
        for (int k = std::max(0, b - window); k <= std::min(nb - 1, b + window) && isMax; ++k)
            isMax = coverage[k] < coverage[b] || (coverage[k] == coverage[b] && k >= b);
        if (isMax) radii.push_back(b * binW);
    }
    return radii;
}

/** Geometric circle fit (Gauss-Newton on |p - c| - rho) to the radial-gradient edge pixels near
    the circle (c, rho); three passes, each keeping the pixels within a shrinking band. */
bool fitCircle(const std::vector<EdgePixel>& px, Point2d& c, double& rho) {
    const double bands[3] = {2 + 0.01 * rho, 1.5, 1.0};
    for (double band : bands) {
        Matx33d A = Matx33d::zeros();
        Vec3d b(0, 0, 0);
        int used = 0;
        for (const EdgePixel& p : px) {
            const double dx = p.x - c.x, dy = p.y - c.y, r = std::hypot(dx, dy);
            if (r < 1 || std::abs(r - rho) > band) continue;
            if (std::abs(p.gx * dx + p.gy * dy) < kTextureCos * r) continue;
            // residual e = r - rho; de/dc = -(dx, dy) / r, de/drho = -1
            const Vec3d J(-dx / r, -dy / r, -1);
            const double e = r - rho;
            for (int i = 0; i < 3; ++i) {
                b[i] -= J[i] * e;
                for (int k = 0; k < 3; ++k) A(i, k) += J[i] * J[k];
            }
            ++used;
        }
        if (used < 30) return false;
        Vec3d step;
        if (!solve(A, b, step, DECOMP_CHOLESKY)) return false;
        c += Point2d(step[0], step[1]);
        rho += step[2];
        if (!(rho > 2) || !std::isfinite(rho)) return false;
    }
    return true;
}

//! Coverage and polarity of the circle: edge pixels within 1.5 px with a gradient along its
//! normal, as a share of the in-frame azimuths; 0 when fewer than kMinInFrameBins are in frame.
void measureCircle(const std::vector<EdgePixel>& px, Size size, BorderCircle& circle) {
    AzimuthSet hit;
    int brighterInside = 0, darkerInside = 0;
    for (const EdgePixel& p : px) {
        const double dx = p.x - circle.centre.x, dy = p.y - circle.centre.y;
        const double r = std::hypot(dx, dy);
        if (r < 1 || std::abs(r - circle.radius) > 1.5) continue;
        const double along = p.gx * dx + p.gy * dy;
        if (std::abs(along) < kRadialCos * r) continue;
        hit.set(azimuthBin(dx, dy));
        (along < 0 ? brighterInside : darkerInside) += 1;
    }
    circle.coverage = inFrameShare(hit, circle.centre, circle.radius, size);
    circle.polarity = brighterInside >= darkerInside ? 1 : -1;
}

/** Texture on either side of the circle: the share of the in-frame azimuths with a
    non-circular edge pixel in the annuli [rho + d, rho + d + w] and [rho - d - w, rho - d]. */
void measureTexture(const std::vector<EdgePixel>& px, Size size, BorderCircle& circle) {
    const double rho = circle.radius;
    const double d = 2 + 0.015 * rho, w = std::max(5.0, 0.04 * rho);
    AzimuthSet out, in;
    for (const EdgePixel& p : px) {
        const double dx = p.x - circle.centre.x, dy = p.y - circle.centre.y;
        const double r = std::hypot(dx, dy);
        const bool outside = r > rho + d && r < rho + d + w;
        const bool inside = r < rho - d && r > rho - d - w;
        if (!outside && !inside) continue;
        if (std::abs(p.gx * dx + p.gy * dy) >= kTextureCos * r) continue;  // circular
        (outside ? out : in).set(azimuthBin(dx, dy));
    }
    circle.textureOutside = inFrameShare(out, circle.centre, rho + d + 0.5 * w, size);
    circle.textureInside = inFrameShare(in, circle.centre, std::max(1.0, rho - d - 0.5 * w), size);
}

/** The outermost circle of the edges about @p c: per azimuth bin, the farthest edge pixel
    (bins whose farthest pixel is near the image frame are dropped: the scene runs on beyond the
    frame there); a RANSAC circle through those points, refined by least squares on its inliers.
    A lens circle or a mirror rim bounds every edge of the scene, so its points are the envelope
    wherever it is visible; a notch (a dark scene region at the rim) or a flare beyond the rim
    are outliers. False when less than 30 % of the circle's in-frame azimuths support it. */
bool envelopeCircle(const std::vector<EdgePixel>& px, Size size, Point2d c, double side,
                    BorderCircle& out) {
    std::vector<double> far(kEnvelopeBins, -1);
    std::vector<Point2d> at(kEnvelopeBins);
    for (const EdgePixel& p : px) {
        const double dx = p.x - c.x, dy = p.y - c.y, r = std::hypot(dx, dy);
        const int a = std::min(kEnvelopeBins - 1, static_cast<int>((std::atan2(dy, dx) + kPi) /
                                                                   (2 * kPi) * kEnvelopeBins));
        if (r > far[a]) {
            far[a] = r;
            at[a] = Point2d(p.x, p.y);
        }
    }
    std::vector<Point2d> samples;
    const double frameBand = 3 + 0.01 * side;
    for (int a = 0; a < kEnvelopeBins; ++a) {
        if (far[a] < 0) continue;
        const Point2d& q = at[a];
        const double toFrame =
            std::min(std::min(q.x, size.width - 1 - q.x), std::min(q.y, size.height - 1 - q.y));
        if (toFrame > frameBand) samples.push_back(q);
    }
    if (samples.size() < 30) return false;
    RNG rng(0x0b5e55edull);
    const int n = static_cast<int>(samples.size());
    int bestInliers = 0;
    Point2d bestC;
    double bestR = 0;
    for (int it = 0; it < kEnvelopeAttempts; ++it) {
        const Point2d& p1 = samples[rng.uniform(0, n)];
        const Point2d& p2 = samples[rng.uniform(0, n)];
        const Point2d& p3 = samples[rng.uniform(0, n)];
        // Circumcentre of the three points.
        const double d = 2 * (p1.x * (p2.y - p3.y) + p2.x * (p3.y - p1.y) + p3.x * (p1.y - p2.y));
        if (std::abs(d) < 1e-6) continue;
        const double s1 = p1.dot(p1), s2 = p2.dot(p2), s3 = p3.dot(p3);
        const Point2d cc((s1 * (p2.y - p3.y) + s2 * (p3.y - p1.y) + s3 * (p1.y - p2.y)) / d,
                         (s1 * (p3.x - p2.x) + s2 * (p1.x - p3.x) + s3 * (p2.x - p1.x)) / d);
        const double rr = norm(p1 - cc);
        if (norm(cc - c) > 0.2 * side || rr < 0.25 * side) continue;
        const double tol = 1.5 + 0.005 * rr;
        int inliers = 0;
        for (const Point2d& q : samples) inliers += std::abs(norm(q - cc) - rr) < tol;
        if (inliers > bestInliers) {
            bestInliers = inliers;
            bestC = cc;
            bestR = rr;
        }
    }
    if (bestInliers < 20) return false;
    // Least squares on the inliers (Gauss-Newton on the geometric distance).
    for (int pass = 0; pass < 3; ++pass) {
        const double tol = 1.5 + 0.005 * bestR;
        Matx33d A = Matx33d::zeros();
        Vec3d b(0, 0, 0);
        int used = 0;
        for (const Point2d& q : samples) {
            const Point2d d = q - bestC;
            const double r = norm(d);
            if (!(r > 0) || std::abs(r - bestR) > tol) continue;
            const Vec3d J(-d.x / r, -d.y / r, -1);
            for (int i = 0; i < 3; ++i) {
                b[i] -= J[i] * (r - bestR);
                for (int k = 0; k < 3; ++k) A(i, k) += J[i] * J[k];
            }
            ++used;
        }
        Vec3d step;
        if (used < 20 || !solve(A, b, step, DECOMP_CHOLESKY)) break;
        bestC += Point2d(step[0], step[1]);
        bestR += step[2];
    }
    // Support: the share of the circle's in-frame azimuths with an inlier sample.
    const double tol = 1.5 + 0.005 * bestR;
    AzimuthSet hit;
    for (const Point2d& q : samples) {
        const Point2d d = q - bestC;
        if (std::abs(norm(d) - bestR) < tol) hit.set(azimuthBin(d.x, d.y));
    }
    if (inFrameShare(hit, bestC, bestR, size) < 0.3) return false;
    out.centre = bestC;
    out.radius = bestR;
    return true;
}

}  // namespace

void findImageBorders(const Mat& edges, const Mat& gradX, const Mat& gradY, Point2d centreGuess,
                      ImageBorders& borders) {
    CV_Assert(edges.type() == CV_8UC1 && gradX.type() == CV_16SC1 && gradY.type() == CV_16SC1 &&
              edges.size() == gradX.size() && edges.size() == gradY.size());
    borders = ImageBorders();
    const Size size = edges.size();
    const double side = std::min(size.width, size.height);
    if (side < 32) return;
    std::vector<EdgePixel> px;
    collectEdgePixels(edges, gradX, gradY, px);
    if (px.size() < 50) return;
    // The outermost circle, found twice: the second time about the first one's centre, so that
    // the azimuth bins are centred where the circle is.
    BorderCircle envelope;
    bool haveEnvelope = envelopeCircle(px, size, centreGuess, side, envelope);
    if (haveEnvelope) haveEnvelope = envelopeCircle(px, size, envelope.centre, side, envelope);
    const Point2d centre = haveEnvelope ? envelope.centre : centreGuess;
    // The circles about that centre.
    for (double rho : candidateRadii(px, centre, size)) {
        BorderCircle circle;
        circle.centre = centre;
        circle.radius = rho;
        if (!fitCircle(px, circle.centre, circle.radius)) continue;
        if (norm(circle.centre - centre) > 0.05 * side) continue;  // drifted to another curve
        measureCircle(px, size, circle);
        if (circle.coverage < kMinCoverage) continue;
        bool duplicate = false;
        for (BorderCircle& other : borders.circles)
            if (std::abs(other.radius - circle.radius) < 2 &&
                norm(other.centre - circle.centre) < 3) {
                if (circle.coverage > other.coverage) other = circle;
                duplicate = true;
            }
        if (!duplicate) borders.circles.push_back(circle);
    }
    if (haveEnvelope) {
        // The envelope is the outer border unless a circle of the list is the same one.
        measureCircle(px, size, envelope);
        int same = -1;
        for (size_t i = 0; i < borders.circles.size(); ++i)
            if (std::abs(borders.circles[i].radius - envelope.radius) < 2 + 0.01 * envelope.radius)
                same = static_cast<int>(i);
        if (same < 0) borders.circles.push_back(envelope);
    }
    std::sort(borders.circles.begin(), borders.circles.end(),
              [](const BorderCircle& a, const BorderCircle& b) { return a.radius < b.radius; });
    for (BorderCircle& c : borders.circles) measureTexture(px, size, c);
    if (haveEnvelope) {
        // The scene ends at the envelope, or before it at the first large circle with texture
        // inside and a band without texture outside (the black mount ring of a mirror, seen
        // through by the camera beyond it; a bright rim band inside a lens circle).
        for (size_t i = 0; i < borders.circles.size(); ++i) {
            const BorderCircle& c = borders.circles[i];
            // The envelope ends the scene only when nothing lies beyond it: on a full-frame
            // fisheye the outermost arcs of the scene's own bright surfaces can line up into
            // a partial circle (coverage 0.3, texture 0.09 outside it on a rendered corridor
            // looking 5 deg off its axis), which taken as the lens circle moved the principal
            // point by 70 px; every real lens circle and mirror rim measured has none outside.
            const bool isEnvelope =
                std::abs(c.radius - envelope.radius) < 2 + 0.01 * envelope.radius &&
                c.textureOutside <= kNoTexture;
            const bool endsScene = c.coverage >= kBorderCoverage &&
                                   c.radius >= 0.5 * envelope.radius &&
                                   c.textureOutside <= kNoTexture &&
                                   c.textureInside >= std::max(0.04, 2 * c.textureOutside);
            if (isEnvelope || endsScene) {
                borders.outer = static_cast<int>(i);
                break;
            }
        }
    }
    // Inner occlusion: no texture inside, texture outside, well inside the outer border.
    const double innerLimit =
        borders.outer >= 0 ? 0.5 * borders.circles[borders.outer].radius : 0.3 * side;
    for (size_t i = 0; i < borders.circles.size(); ++i) {
        const BorderCircle& c = borders.circles[i];
        if (c.radius < innerLimit && c.coverage >= kBorderCoverage &&
            c.textureInside <= kNoTexture && c.textureOutside >= 0.04)
            borders.inner = static_cast<int>(i);  // the largest such (sorted by radius)
    }
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

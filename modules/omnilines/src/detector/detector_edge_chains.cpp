// SPDX-License-Identifier: Apache-2.0
// Edge chains of LineImageDetector [BC §5]: Canny edges and Sobel gradients, linked into
// connected chains ("boundaries") with a low-pass filtered gradient orientation, then split
// where the orientation jumps ("sub-boundaries").
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/detector_internal.hpp"

namespace cv {
namespace omnilines {
namespace detection {

// 4-neighbours first so that a staircase is followed along its steps.
static const int kNx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
static const int kNy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

//! Follows unvisited edge pixels (value 1 in @p work) from @p start, marking them 2.
static void follow(Mat& work, Point start, std::vector<Point>& out) {
    Point cur = start;
    for (;;) {
        bool moved = false;
        for (int k = 0; k < 8; ++k) {
            const Point nb(cur.x + kNx[k], cur.y + kNy[k]);
            uchar& v = work.at<uchar>(nb);
            if (v == 1) {
                v = 2;
                out.push_back(nb);
                cur = nb;
                moved = true;
                break;
            }
        }
        if (!moved) return;
    }
}

static int neighbourCount(const Mat& work, Point p) {
    int n = 0;
    for (int k = 0; k < 8; ++k) n += work.at<uchar>(p.y + kNy[k], p.x + kNx[k]) != 0;
    return n;
}

/** Sub-pixel edge position: a parabola through the gradient magnitude at the pixel and its two
    neighbours across the edge (the direction Canny's non-maximum suppression used), as in
    Devernay's correction of Canny. */
static Point2f subPixel(const Mat& gx, const Mat& gy, Point p) {
    const short ux = gx.at<short>(p), uy = gy.at<short>(p);
    const double ax = std::abs(ux), ay = std::abs(uy);
    int sx, sy;
    // tan(22.5 deg) = 0.4142: the same sectors as Canny.
    if (ay <= 0.4142 * ax) {
        sx = 1;
        sy = 0;
    } else if (ax <= 0.4142 * ay) {
        sx = 0;
        sy = 1;
    } else {
        sx = 1;
        sy = (ux > 0) == (uy > 0) ? 1 : -1;
    }
    if (p.x - sx < 0 || p.x + sx >= gx.cols || p.y - sy < 0 || p.y + sy >= gx.rows)
        return Point2f(float(p.x), float(p.y));
    auto mag = [&](int x, int y) {
        const double a = gx.at<short>(y, x), b = gy.at<short>(y, x);
        return std::sqrt(a * a + b * b);
    };
    const double m0 = mag(p.x, p.y), mm = mag(p.x - sx, p.y - sy), mp = mag(p.x + sx, p.y + sy);
    const double den = mm - 2 * m0 + mp;
    double t = 0;
    if (den < 0) t = std::max(-0.5, std::min(0.5, 0.5 * (mm - mp) / den));
    return Point2f(float(p.x + t * sx), float(p.y + t * sy));
}

//! Low-pass filter of the unit gradient directions: a box over +-w samples, renormalised.
static void smoothDirections(const float* rx, const float* ry, int n, int w, float* ox, float* oy) {
    double sx = 0, sy = 0;
    int lo = 0, hi = -1;  // current window [lo, hi]
    for (int i = 0; i < n; ++i) {
        const int a = std::max(0, i - w), b = std::min(n - 1, i + w);
        while (hi < b) {
            ++hi;
            sx += rx[hi];
            sy += ry[hi];
        }
        while (lo < a) {
            sx -= rx[lo];
            sy -= ry[lo];
            ++lo;
        }
        const double len = std::hypot(sx, sy);
        ox[i] = len > 0 ? float(sx / len) : rx[i];
        oy[i] = len > 0 ? float(sy / len) : ry[i];
    }
}

/** Split points of one chain: where the filtered orientation at i - h and i + h differs by more
    than the threshold, at the local maximum of that turn. */
static void splitPoints(const float* dx, const float* dy, int n, int h, double cosThreshold,
                        std::vector<int>& cuts) {
    cuts.clear();
    int runStart = -1;
    double best = 2;
    int bestAt = -1;
    for (int i = h; i + h < n; ++i) {
        const double c = double(dx[i - h]) * dx[i + h] + double(dy[i - h]) * dy[i + h];
        if (c < cosThreshold) {
            if (runStart < 0) {
                runStart = i;
                best = 2;
            }
            if (c < best) {
                best = c;
                bestAt = i;
            }
        } else if (runStart >= 0) {
            cuts.push_back(bestAt);
            runStart = -1;
        }
    }
    if (runStart >= 0) cuts.push_back(bestAt);
}

void computeEdges(const Mat& gray, const LineImageDetector::Params& params, EdgeBuffers& buf) {
    CV_Assert(gray.type() == CV_8UC1);
    if (params.blurSigma > 0)
        GaussianBlur(gray, buf.blurred, Size(0, 0), params.blurSigma);
    else
        gray.copyTo(buf.blurred);
    Sobel(buf.blurred, buf.gradX, CV_16S, 1, 0, 3);
    Sobel(buf.blurred, buf.gradY, CV_16S, 0, 1, 3);
    Canny(buf.gradX, buf.gradY, buf.edges, params.cannyLow, params.cannyHigh, true);
}

void extractEdgeChains(const Mat& gray, const Mat& valid, const LineImageDetector::Params& params,
                       EdgeBuffers& buf, EdgeChains& chains) {
    CV_Assert(valid.size() == gray.size());
    computeEdges(gray, params, buf);
    linkEdgeChains(valid, params, buf, chains);
}

void linkEdgeChains(const Mat& valid, const LineImageDetector::Params& params, EdgeBuffers& buf,
                    EdgeChains& chains) {
    CV_Assert(valid.size() == buf.edges.size());
    chains.clear();
    // work: 0 background, 1 unvisited edge, 2 visited; a cleared one-pixel frame removes
    // every bounds check of the linking.
    const int W = valid.cols, H = valid.rows;
    bitwise_and(buf.edges, valid, buf.work);
    threshold(buf.work, buf.work, 0, 1, THRESH_BINARY);
    buf.work.row(0).setTo(0);
    buf.work.row(H - 1).setTo(0);
    buf.work.col(0).setTo(0);
    buf.work.col(W - 1).setTo(0);
    std::vector<Point>& pixels = buf.pixels;
    pixels.clear();
    findNonZero(buf.work, pixels);  // raster order

    // Link: first from end points (one neighbour), then whatever is left (closed loops),
    // following both ways from the start.
    EdgeChains& raw = buf.raw;
    raw.clear();
    std::vector<Point>& trace = buf.trace;
    std::vector<Point> back;
    auto emit = [&](const std::vector<Point>& pts) {
        if (static_cast<int>(pts.size()) < params.minChainLength) return;
        for (const Point& p : pts) {
            const Point2f s = subPixel(buf.gradX, buf.gradY, p);
            const double gx = buf.gradX.at<short>(p), gy = buf.gradY.at<short>(p);
            const double len = std::sqrt(gx * gx + gy * gy);
            raw.x.push_back(s.x);
            raw.y.push_back(s.y);
            raw.dx.push_back(len > 0 ? float(gx / len) : 0.f);
            raw.dy.push_back(len > 0 ? float(gy / len) : 0.f);
        }
        raw.begin.push_back(static_cast<int>(raw.x.size()));
    };
    for (int pass = 0; pass < 2; ++pass) {
        for (const Point& p : pixels) {
            uchar& w = buf.work.at<uchar>(p);
            if (w != 1) continue;
            if (pass == 0 && neighbourCount(buf.work, p) != 1) continue;
            w = 2;
            trace.assign(1, p);
            follow(buf.work, p, trace);
            if (pass == 1) {
                back.clear();
                follow(buf.work, p, back);
                std::reverse(back.begin(), back.end());
                back.insert(back.end(), trace.begin(), trace.end());
                trace.swap(back);
            }
            emit(trace);
        }
    }

    // Filter the orientation and split where it jumps.
    const int h = std::max(1, params.orientationWindow);
    const double cosThreshold = std::cos(params.splitAngleDegrees * models::kPi / 180);
    std::vector<float> sdx, sdy;
    std::vector<int> cuts;
    for (int c = 0; c < raw.count(); ++c) {
        const int b = raw.begin[c], n = raw.size(c);
        sdx.resize(n);
        sdy.resize(n);
        smoothDirections(&raw.dx[b], &raw.dy[b], n, params.orientationWindow, sdx.data(),
                         sdy.data());
        splitPoints(sdx.data(), sdy.data(), n, h, cosThreshold, cuts);
        cuts.push_back(n);
        int start = 0;
        for (int cut : cuts) {
            // The few samples about a cut belong to neither side.
            const int end = cut == n ? n : cut - h / 2;
            if (end - start >= params.minChainLength) {
                for (int i = start; i < end; ++i) {
                    chains.x.push_back(raw.x[b + i]);
                    chains.y.push_back(raw.y[b + i]);
                    chains.dx.push_back(sdx[i]);
                    chains.dy.push_back(sdy[i]);
                }
                chains.begin.push_back(static_cast<int>(chains.x.size()));
            }
            start = cut + h / 2 + 1;
        }
    }
}

}  // namespace detection
}  // namespace omnilines
}  // namespace cv

// SPDX-License-Identifier: Apache-2.0
// LineImageDetector stages on constructed inputs with exact answers: edge chains (sub-pixel
// positions, splitting at corners), the valid area, kappa selection, circles about the
// principal point, the per-line fits and the derivatives of the refinement residual.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/detector_internal.hpp"
#include "geometry/line_image_geometry.hpp"
#include "numerics/robust_statistics.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using namespace cv::omnilines::detection;

namespace {

const double kPi = 3.14159265358979323846;

//! Chains made of given point lists (unit gradient (1, 0) everywhere).
EdgeChains chainsOf(const std::vector<std::vector<cv::Point2d> >& pts) {
    EdgeChains c;
    for (const auto& chain : pts) {
        for (const cv::Point2d& p : chain) {
            c.x.push_back(static_cast<float>(p.x));
            c.y.push_back(static_cast<float>(p.y));
            c.dx.push_back(1);
            c.dy.push_back(0);
        }
        c.begin.push_back(static_cast<int>(c.x.size()));
    }
    return c;
}

std::vector<cv::Point2d> arc(cv::Point2d centre, double radius, double a0, double a1, int n) {
    std::vector<cv::Point2d> out;
    for (int i = 0; i < n; ++i) {
        const double a = a0 + (a1 - a0) * i / (n - 1);
        out.emplace_back(centre.x + radius * std::cos(a), centre.y + radius * std::sin(a));
    }
    return out;
}

//! An anti-aliased filled disk: each pixel is the covered fraction, from 8 x 8 samples.
cv::Mat diskImage(cv::Size size, cv::Point2d c, double radius, int inside, int outside) {
    cv::Mat img(size, CV_8UC1);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            int hits = 0;
            for (int sy = 0; sy < 8; ++sy)
                for (int sx = 0; sx < 8; ++sx) {
                    const double px = x - 0.5 + (sx + 0.5) / 8, py = y - 0.5 + (sy + 0.5) / 8;
                    hits += std::hypot(px - c.x, py - c.y) < radius;
                }
            img.at<uchar>(y, x) =
                cv::saturate_cast<uchar>(outside + (inside - outside) * hits / 64.0);
        }
    return img;
}

}  // namespace

TEST_CASE("kappa selection keeps the largest kappa up to the fraction", "[detector]") {
    // total 100; sorted 40 (idx 1), 30 (idx 2): 70 >= 50 after the second.
    CHECK(selectChainsByKappa({10, 40, 30, 20}, 0.5) == std::vector<int>{1, 2});
    CHECK(selectChainsByKappa({10, 40, 30, 20}, 0.4) == std::vector<int>{1});
    CHECK(selectChainsByKappa({10, 40, 30, 20}, 1.0) == std::vector<int>{1, 2, 3, 0});
    // Ties: lower index first, so the choice never depends on sort stability.
    CHECK(selectChainsByKappa({5, 5, 5, 5}, 0.5) == std::vector<int>{0, 1});
    CHECK(selectChainsByKappa({0, 0}, 0.5).empty());
    CHECK(selectChainsByKappa({}, 0.5).empty());
}

TEST_CASE("weighted median", "[detector]") {
    CHECK(robust::weightedMedian({3, 1, 2}, {1, 1, 1}) == 2);
    CHECK(robust::weightedMedian({1, 2, 3, 4}, {1, 1, 1, 1}) == 2);  // lower median
    CHECK(robust::weightedMedian({1, 2, 3}, {0, 0, 5}) == 3);
    CHECK(robust::weightedMedian({10, 20, 30}, {1, 1, 3}) == 30);  // 5/2 is only reached at 30
    CHECK(robust::weightedMedian({10, 20, 30}, {0, 0, 0}) == 20);  // no weight: plain median
}

TEST_CASE("kappa is size times the azimuth covered about the principal point", "[detector]") {
    const cv::Point2d pp(100, 80);
    // A quarter circle about pp: kappa = n * pi / 2 exactly (up to float storage).
    const EdgeChains c = chainsOf({arc(pp, 60, 0.3, 0.3 + kPi / 2, 200),
                                   arc(pp + cv::Point2d(300, 0), 60, 0, 2 * kPi * 0.999, 400)});
    CHECK(chainKappa(c, 0, pp) == Approx(200 * kPi / 2).epsilon(1e-6));
    // A full circle far from pp covers a small azimuth: asin(60 / 300) each side.
    CHECK(chainKappa(c, 1, pp) == Approx(400 * 2 * std::asin(0.2)).epsilon(2e-3));
    std::vector<int> idx;
    for (int i = 0; i < 100; ++i) idx.push_back(i);  // the first half of the quarter circle
    CHECK(pointsKappa(c, idx, pp) == Approx(100 * (kPi / 2) * 99 / 199).epsilon(1e-6));
}

TEST_CASE("circles about the principal point are recognised, line-images are not", "[detector]") {
    const cv::Point2d pp(320, 240);
    const CameraModel para(MODEL_PARA, 300, pp);
    // A para line-image is a circle of radius R / cos(beta) centred R tan(beta) from pp.
    auto paraLine = [&](double betaDeg) {
        const double b = betaDeg * kPi / 180;
        return arc(pp + cv::Point2d(300 * std::tan(b), 0), 300 / std::cos(b), 2.0, 3.0, 300);
    };
    const EdgeChains c = chainsOf({arc(pp, 200, 0, 1.5, 400),                       // image circle
                                   arc(pp + cv::Point2d(2, -1), 200, 0, 1.5, 400),  // pp 2 px off
                                   arc(pp, 200, 0, 0.2, 100),                       // too short
                                   paraLine(10), paraLine(1)});
    CHECK(isConcentricCircle(c, 0, pp, 3.0, 20 * kPi / 180));
    CHECK(isConcentricCircle(c, 1, pp, 3.0, 20 * kPi / 180));
    CHECK_FALSE(isConcentricCircle(c, 2, pp, 3.0, 20 * kPi / 180));
    CHECK_FALSE(isConcentricCircle(c, 3, pp, 3.0, 20 * kPi / 180));
    // Within 1.7 deg of the vanishing line a line-image is indistinguishable from the rim.
    CHECK(isConcentricCircle(c, 4, pp, 3.0, 20 * kPi / 180));
}

TEST_CASE("the spread of points about a circle centred near the principal point", "[detector]") {
    const cv::Point2d pp(320, 240);
    const double span = 48 * kPi / 180, minArc = 20 * kPi / 180;
    // A catadioptric rim arc at r = 210 (elevation 137 deg for an equiangular r_vl of 140 px),
    // about a centre 4.5 px from pp, with +-0.3 px of seeded noise.
    cv::RNG rng(7);
    std::vector<cv::Point2d> rim = arc(pp + cv::Point2d(4, -2), 210, 0.2, 0.2 + span, 180);
    for (cv::Point2d& p : rim) p += cv::Point2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    // The real line-image that runs tangent to that circle: n = (sin b, 0, cos b) with
    // cot(theta_0) = -tan b at azimuth 0, over the same 48 deg of azimuth.
    const CameraModel equiangular(MODEL_EQUIANGULAR, 140, pp);
    const double b = 47 * kPi / 180;
    std::vector<cv::Point2d> line;
    for (int i = 0; i < 180; ++i) {
        const double phi = -span / 2 + span * i / 179;
        const double theta = std::atan2(1.0, -std::tan(b) * std::cos(phi));  // cot = -tan b cos
        cv::Point2d px;
        REQUIRE(equiangular.rayToPixel(cv::Vec3d(std::sin(theta) * std::cos(phi),
                                                 std::sin(theta) * std::sin(phi), std::cos(theta)),
                                       px));
        line.push_back(px);
    }
    const EdgeChains c = chainsOf({rim, line, arc(pp, 210, 0, 0.15, 60),  // rim, line, short arc
                                   arc(pp + cv::Point2d(20, 0), 210, 0.2, 0.2 + span, 180)});
    std::vector<std::vector<int> > idx(4);
    for (int k = 0; k < 4; ++k)
        for (int i = c.begin[k]; i < c.begin[k + 1]; ++i) idx[k].push_back(i);
    const auto spread = [&](const std::vector<int>& i) {
        return concentricCircleSpread(c, i, pp, 3.0, minArc);
    };
    // The rim: the noise's RMS, 0.3 / sqrt(3) * sqrt(2) = 0.24 px at most (measured 0.18).
    CHECK(spread(idx[0]) < 0.25);
    // The line bends 44 px (1 - cos(24 deg)) = 3.8 px away from the circle at its ends, less
    // what a centre within 6 px absorbs: measured 1.04 px.
    CHECK(spread(idx[1]) > 0.8);
    CHECK(std::isinf(spread(idx[2])));  // 8.6 deg of azimuth: too short to tell
    CHECK(spread(idx[3]) > 1.0);        // a circle whose centre is 20 px off: measured 1.14 px
    // The same line over 12 deg of azimuth only is not tested (ambiguous).
    const std::vector<int> middle(idx[1].begin() + 67, idx[1].begin() + 112);
    CHECK(std::isinf(spread(middle)));
}

TEST_CASE("rings of a border are told from line-images near it by their curvature", "[detector]") {
    const cv::Point2d pp(320, 240);
    const double R = 140;  // equiangular r_vl: r = 210 is theta = 135 deg
    ValidArea area;
    area.outerFound = area.innerFound = true;
    area.outerCentre = pp + cv::Point2d(0.6, -0.4);  // a rim centred 0.7 px off the point
    area.outerRadius = 225;
    area.innerCentre = pp + cv::Point2d(-0.8, 0.5);
    area.innerRadius = 55;
    cv::RNG rng(11);
    const auto noisy = [&](std::vector<cv::Point2d> pts) {
        for (cv::Point2d& p : pts) p += cv::Point2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
        return pts;
    };
    // The line-image with its farthest point from pp at radius rApex, azimuth phi0, over
    // +-halfSpan of azimuth: n = (sin b, 0, cos b) rotated to phi0, cot(theta) = -tan b cos.
    const CameraModel camera(MODEL_EQUIANGULAR, R, pp);
    const auto lineImage = [&](double rApex, double phi0, double halfSpan) {
        const double b = rApex / R * kPi / 2 - kPi / 2;
        std::vector<cv::Point2d> out;
        for (int i = 0; i < 200; ++i) {
            const double phi = -halfSpan + 2 * halfSpan * i / 199;
            const double theta = std::atan2(1.0, -std::tan(b) * std::cos(phi));
            cv::Point2d px;
            REQUIRE(camera.rayToPixel(
                cv::Vec3d(std::sin(theta) * std::cos(phi + phi0),
                          std::sin(theta) * std::sin(phi + phi0), std::cos(theta)),
                px));
            out.push_back(px);
        }
        return out;
    };
    const double deg = kPi / 180;
    const EdgeChains c = chainsOf({
        noisy(arc(area.outerCentre, 212, 0.3, 0.3 + 15 * deg, 120)),  // a ring of the rim
        noisy(lineImage(210, 1.0, 20 * deg)),                         // a real line by the rim
        noisy(lineImage(120, 1.0, 20 * deg)),                         // a real line far from it
        noisy(arc(area.innerCentre, 62, 2.0, 2.0 + 40 * deg, 120)),   // the reflection's halo
    });
    const ModelEval model(MODEL_EQUIANGULAR, 0);
    std::vector<bool> ring;
    for (int k = 0; k < c.count(); ++k) {
        std::vector<int> idx;
        for (int i = c.begin[k]; i < c.begin[k + 1]; ++i) idx.push_back(i);
        PointRays rays;
        computeRays(model, R, c.x.data(), c.y.data(), idx, pp, rays);
        cv::Vec3d n(0, 0, 0);
        REQUIRE(fitNormal(rays, 3, n));
        ring.push_back(isBorderRing(c, model, R, n, idx, pp, area));
    }
    CHECK(ring[0]);
    // 40 deg of azimuth bend 22 px (1 - cos(20 deg)) = 1.3 px from the circle about the rim's
    // centre through its apex: about 0.4 px RMS against its 0.12 px residual.
    CHECK_FALSE(ring[1]);
    CHECK_FALSE(ring[2]);  // not near a border
    CHECK(ring[3]);
    // Without a border found there are no rings.
    ValidArea none;
    std::vector<int> idx0;
    for (int i = c.begin[0]; i < c.begin[1]; ++i) idx0.push_back(i);
    CHECK_FALSE(isBorderRing(c, model, R, cv::Vec3d(0, 0, 1), idx0, pp, none));
}

TEST_CASE("edge chains of a disk: one closed chain on the circle, sub-pixel", "[detector]") {
    const cv::Point2d c(160.3, 119.7);
    const double radius = 70;
    const cv::Mat img = diskImage(cv::Size(320, 240), c, radius, 200, 60);
    LineImageDetector::Params params;
    const cv::Mat valid(img.size(), CV_8UC1, cv::Scalar(255));
    EdgeBuffers buf;
    EdgeChains chains;
    extractEdgeChains(img, valid, params, buf, chains);
    REQUIRE(chains.count() == 1);
    // Between an 8-connected path (2 pi r / sqrt2 points at worst) and a 4-connected one
    // (|cos| + |sin| points per unit length, 8 r in total): measured 516.
    CHECK(chains.size(0) > 2 * kPi * radius / std::sqrt(2.0));
    CHECK(chains.size(0) <= 8 * radius);
    double sq = 0, worstAngle = 0;
    for (int i = 0; i < chains.size(0); ++i) {
        const double dx = chains.x[i] - c.x, dy = chains.y[i] - c.y;
        const double e = std::hypot(dx, dy) - radius;
        sq += e * e;
        // The filtered gradient points inward (bright inside): along -(dx, dy).
        const double cosA = -(chains.dx[i] * dx + chains.dy[i] * dy) / std::hypot(dx, dy);
        worstAngle = std::max(worstAngle, std::acos(std::min(1.0, cosA)) * 180 / kPi);
    }
    const double rms = std::sqrt(sq / chains.size(0));
    CHECK(rms < 0.1);         // measured 0.047 px; integer pixels alone give ~0.3 px
    CHECK(worstAngle < 3.0);  // measured 1.5 deg
}

TEST_CASE("edge chains split at the corners of a square", "[detector]") {
    cv::Mat img(240, 320, CV_8UC1, cv::Scalar(50));
    cv::rectangle(img, cv::Rect(80, 60, 150, 110), cv::Scalar(190), cv::FILLED);
    cv::GaussianBlur(img, img, cv::Size(0, 0), 0.7);
    LineImageDetector::Params params;
    const cv::Mat valid(img.size(), CV_8UC1, cv::Scalar(255));
    EdgeBuffers buf;
    EdgeChains chains;
    extractEdgeChains(img, valid, params, buf, chains);
    REQUIRE(chains.count() == 4);
    for (int k = 0; k < 4; ++k) {
        // Each piece is one straight side: horizontal or vertical within 0.5 px.
        float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
        for (int i = chains.begin[k]; i < chains.begin[k + 1]; ++i) {
            x0 = std::min(x0, chains.x[i]);
            x1 = std::max(x1, chains.x[i]);
            y0 = std::min(y0, chains.y[i]);
            y1 = std::max(y1, chains.y[i]);
        }
        CHECK(std::min(x1 - x0, y1 - y0) < 0.5f);
        CHECK(std::max(x1 - x0, y1 - y0) > 80);
    }
    // Edges outside the valid area are never linked.
    cv::Mat half(img.size(), CV_8UC1, cv::Scalar(0));
    half(cv::Rect(0, 0, 160, 240)).setTo(255);
    extractEdgeChains(img, half, params, buf, chains);
    for (size_t i = 0; i < chains.x.size(); ++i) CHECK(chains.x[i] < 160);
}

TEST_CASE("valid area: dark surround, camera reflection, user mask, dark corners", "[detector]") {
    const cv::Size size(320, 240);
    const cv::Point2d centre(160, 120);
    LineImageDetector::Params params;
    params.maskMargin = 4;
    // A scene disk of radius 100 on black, with a stripe pattern and a dark reflection blob of
    // radius 15 on the principal point.
    cv::Mat img = diskImage(size, centre, 100, 170, 0);
    for (int x = 60; x < 260; x += 24)
        cv::line(img, cv::Point(x, 0), cv::Point(x, 239), cv::Scalar(110), 3);
    img.setTo(0, diskImage(size, centre, 100, 0, 255));
    cv::circle(img, cv::Point(160, 120), 15, cv::Scalar(10), cv::FILLED);
    cv::Mat valid;
    EdgeBuffers edges;
    ValidArea info;
    computeEdges(img, params, edges);
    computeValidArea(img, edges, cv::Mat(), centre, params, valid, info);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const double r = std::hypot(x - centre.x, y - centre.y);
            INFO("pixel " << x << "," << y << " r=" << r);
            if (r > 100 - 3) CHECK(valid.at<uchar>(y, x) == 0);  // rim and beyond
            if (r < 15 + 3) CHECK(valid.at<uchar>(y, x) == 0);   // reflection
            // The square margin (4 px, +1 for the half-resolution surround) reaches
            // 5 sqrt2 = 7.1 px along the diagonals.
            if (r > 15 + 9 && r < 100 - 9) CHECK(valid.at<uchar>(y, x) == 255);
        }
    // A user mask replaces the automatic area, eroded by the margin.
    cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
    mask(cv::Rect(40, 30, 200, 150)).setTo(255);
    computeValidArea(img, edges, mask, centre, params, valid, info);
    CHECK(cv::countNonZero(valid) == (200 - 8) * (150 - 8));
    CHECK(valid.at<uchar>(34, 44) == 255);
    CHECK(valid.at<uchar>(33, 44) == 0);
    // No surround: a dark scene region in a corner (a door) stays valid.
    cv::Mat room(size, CV_8UC1, cv::Scalar(180));
    room(cv::Rect(250, 0, 70, 100)).setTo(55);
    computeEdges(room, params, edges);
    computeValidArea(room, edges, cv::Mat(), centre, params, valid, info);
    CHECK(valid.at<uchar>(50, 290) == 255);
    CHECK(valid.at<uchar>(2, 2) == 0);  // the margin along the image frame
    CHECK(valid.at<uchar>(10, 10) == 255);
}

TEST_CASE("fitNormal, fitLineRvl and fitLineRvlNear recover exact line-images", "[detector]") {
    const cv::Point2d pp(400.5, 300.25);
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        const double R = 380;
        const CameraModel cam(type, R, pp, type == MODEL_HYPER ? 500 : 0);
        const ModelEval m(type, cam.hyperFocal());
        const cv::Vec3d n = cv::normalize(cv::Vec3d(0.4, -0.3, 0.6));
        const LineImage li(cam, n);
        std::vector<float> x, y;
        for (const auto& piece : li.samplePolylines(1.0, std::min(0.95 * cam.maxRadius(), 2 * R)))
            for (const cv::Point2d& p : piece) {
                x.push_back(static_cast<float>(p.x));
                y.push_back(static_cast<float>(p.y));
            }
        REQUIRE(x.size() > 100);
        std::vector<int> idx;
        for (size_t i = 0; i < x.size(); i += 3) idx.push_back(static_cast<int>(i));
        INFO(omnilines_test::describe(cam));
        PointRays rays;
        computeRays(m, R, x.data(), y.data(), idx, pp, rays);
        cv::Vec3d fitted(0, 0, 0);
        REQUIRE(fitNormal(rays, 2, fitted));
        // Points are stored as floats: ~1e-5 px, so ~1e-7 rad on the normal.
        CHECK(cv::norm(fitted - n) < 1e-5);
        cv::Vec3d start = cv::normalize(n + cv::Vec3d(0.01, 0, 0));
        const double Rfit = fitLineRvl(m, x.data(), y.data(), idx, pp, R / 1.3, R * 1.25, start);
        CHECK(Rfit == Approx(R).epsilon(2e-5));
        CHECK(cv::norm(start - n) < 1e-4);
        // From a seed: 10 % off (inside the seed's window), 40 % off (its window misses R, the
        // whole search runs), and with the window cut by [lo, hi].
        for (double seed : {1.1 * R, 0.6 * R, 1.3 * R}) {
            INFO("seed " << seed);
            cv::Vec3d fromSeed = cv::normalize(n + cv::Vec3d(0.01, 0, 0));
            const double lo = seed == 1.3 * R ? R / 1.1 : R / 2, hi = 1.4 * R;
            const double Rnear =
                fitLineRvlNear(m, x.data(), y.data(), idx, pp, seed, lo, hi, fromSeed);
            CHECK(Rnear == Approx(R).epsilon(2e-5));
            CHECK(cv::norm(fromSeed - n) < 1e-4);
        }
    }
}

TEST_CASE("refinement residual: analytic derivatives match central differences", "[detector]") {
    const cv::Point2d pts[] = {{120.0, -40.0}, {-35.5, 210.0}, {300.0, 160.0}, {3.0, -2.0}};
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        const double R = 400;
        const ModelEval m(type, type == MODEL_HYPER ? 350 : 0);
        const cv::Vec3d n = cv::normalize(cv::Vec3d(0.3, 0.5, 0.7));
        for (const cv::Point2d& p : pts) {
            INFO("model " << type << " point " << p);
            cv::Vec3d dn;
            double dR;
            const double e = residualAndGradient(m, p.x, p.y, R, n, &dn, &dR);
            REQUIRE(std::isfinite(e));
            const double h = 1e-6;
            const double eRp = residualAndGradient(m, p.x, p.y, R + h * R, n, nullptr, nullptr);
            const double eRm = residualAndGradient(m, p.x, p.y, R - h * R, n, nullptr, nullptr);
            CHECK(dR == Approx((eRp - eRm) / (2 * h * R)).epsilon(1e-5).margin(1e-9));
            for (int k = 0; k < 3; ++k) {
                cv::Vec3d np = n, nm = n;
                np[k] += h;
                nm[k] -= h;
                const double ep = residualAndGradient(m, p.x, p.y, R, np, nullptr, nullptr);
                const double em = residualAndGradient(m, p.x, p.y, R, nm, nullptr, nullptr);
                CHECK(dn[k] == Approx((ep - em) / (2 * h)).epsilon(1e-5).margin(1e-6));
            }
        }
    }
}

TEST_CASE("alphaSlope and alphaDerivatives equal the model functions", "[detector]") {
    for (int type = 1; type < CAMERA_MODEL_COUNT; ++type) {
        const double R = 420;
        const CameraModel cam(type, R, cv::Point2d(0, 0), type == MODEL_HYPER ? 250 : 0);
        const ModelEval m(type, cam.hyperFocal());
        const double rMax = std::min(0.99 * cam.maxRadius(), 3 * R);
        for (double r : {0.0, 1e-6, 0.5, 37.0, 200.0, 0.7 * rMax, rMax}) {
            INFO(omnilines_test::describe(cam) << " r " << r);
            double alpha, k;
            m.alphaSlope(r, R, alpha, k);
            CHECK(alpha == Approx(cam.alpha(r)).epsilon(1e-12).margin(1e-9));
            const double kRef = r > 1e-9 ? cam.dAlpha(r) / r : cam.d2Alpha(0);
            CHECK(k == Approx(kRef).epsilon(1e-9).margin(1e-12));
            double a, d1, d2;
            m.alphaDerivatives(r, R, a, d1, d2);
            CHECK(a == Approx(cam.alpha(r)).epsilon(1e-12).margin(1e-9));
            CHECK(d1 == Approx(cam.dAlpha(r)).epsilon(1e-9).margin(1e-12));
            CHECK(d2 == Approx(cam.d2Alpha(r)).epsilon(1e-9).margin(1e-12));
        }
    }
}

TEST_CASE("extent on the great circle, in any order", "[detector]") {
    // Rays of a plane at angles 10..130 deg (120 deg), shuffled; and a full circle.
    const cv::Vec3d n = cv::normalize(cv::Vec3d(0.2, -0.4, 0.9));
    cv::Vec3d e1 = cv::normalize(cv::Vec3d(0, 0, 1).cross(n)), e2 = n.cross(e1);
    PointRays rays;
    cv::RNG rng(5);
    std::vector<double> angles;
    for (int i = 0; i <= 120; ++i) angles.push_back((10 + i) * kPi / 180);
    for (size_t i = angles.size() - 1; i > 0; --i)
        std::swap(angles[i], angles[static_cast<size_t>(rng.uniform(0, static_cast<int>(i) + 1))]);
    for (double a : angles) {
        const cv::Vec3d r = 300 * (std::cos(a) * e1 + std::sin(a) * e2);
        rays.ax.push_back(r[0]);
        rays.ay.push_back(r[1]);
        rays.az.push_back(r[2]);
        rays.k.push_back(0);
        rays.valid.push_back(1);
    }
    CHECK(extentDegrees(rays, n) == Approx(120).epsilon(1e-9));
    rays.valid[0] = 0;  // invalid rays do not count
    CHECK(extentDegrees(rays, n) <= 120 + 1e-9);
    CHECK(extentDegrees(PointRays(), n) == 0);
}

TEST_CASE("pieces of one line-image in several chains are joined, a piece beside them is not",
          "[detector]") {
    const cv::Point2d pp(400, 300);
    const double R = 400;
    const CameraModel cam(MODEL_EQUIANGULAR, R, pp);
    const cv::Vec3d n = cv::normalize(cv::Vec3d(0.3, -0.2, 0.8));
    // A plane 0.1 deg away: its curve is within 1.5 px of the first one here.
    const cv::Vec3d e = cv::normalize(n.cross(cv::Vec3d(1, 0, 0)));
    const cv::Vec3d nBeside = cv::normalize(n + std::tan(0.1 * kPi / 180) * e);
    auto piece = [&](const cv::Vec3d& normal, double t0, double t1) {
        std::vector<cv::Point2d> pts;
        const LineImage li(cam, normal);
        for (int i = 0; i < 15; ++i) {
            cv::Point2d p;
            REQUIRE(li.pointAt(t0 + (t1 - t0) * i / 14, p));
            pts.push_back(p);
        }
        return pts;
    };
    // Three short pieces of one curve (15 points each, too few for a line-image alone) and a
    // piece of the neighbouring plane beside the first one.
    const EdgeChains chains = chainsOf({piece(n, 0.20, 0.30), piece(n, 0.45, 0.55),
                                        piece(n, 0.70, 0.80), piece(nBeside, 0.20, 0.30)});
    LineImageDetector::Params params;  // minInliers 30, minExtentDegrees 8
    std::vector<ChainLine> lines;
    mergePieces(chains, ModelEval(MODEL_EQUIANGULAR, 0), R, pp, params, lines);
    REQUIRE(lines.size() == 1u);
    CHECK(lines[0].inliers.size() == 45u);
    for (int g : lines[0].inliers) CHECK(g < 45);  // the fourth chain is not part of it
    // Float storage of the points: the joint normal within 1e-4 rad.
    CHECK(std::abs(lines[0].normal.dot(n)) > std::cos(1e-4));
}

TEST_CASE("chain seeds are deterministic and distinct", "[detector]") {
    CHECK(chainSeed(1, 0) == chainSeed(1, 0));
    CHECK(chainSeed(1, 0) != chainSeed(1, 1));
    CHECK(chainSeed(1, 0) != chainSeed(2, 0));
    CHECK(chainSeed(0, 0) != 0u);
}

// SPDX-License-Identifier: Apache-2.0
// CATPARB and DLE [BA §4, §5.4]: the constraint matrix Upsilon with the corrected third row of
// [BA eq 22], exact recovery, and the accuracy ordering of [BA Fig 9].
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/catparb_fitter.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

using namespace cv;
using namespace cv::omnilines;
typedef std::complex<double> cplx;

static double conicGap(const Conic& a, const Conic& b) {
    const Vec6d x = a.normalized().coefficients(), y = b.normalized().coefficients();
    return std::min(norm(x - y), norm(x + y));
}

//! RMS distance from the whole true line-image (the great circle inside the 180 deg FOV) to c.
static double wholeLineRms(const ParacatadioptricIntrinsics& intr, const Vec3d& n, const Conic& c) {
    double s = 0;
    const std::vector<Point2d> pts = paracatadioptricLineImageSamples(intr, n, 181);
    for (const Point2d& p : pts) s += std::pow(c.distance(p), 2);
    return std::sqrt(s / pts.size());
}

TEST_CASE("[BA eq 22]: Upsilon w = 0 for line-images with the bilinear third row",
          "[catparb][derivation]") {
    // doc/derivations/barreto-eq22.md
    RNG rng(41);
    const ParacatadioptricIntrinsics intr(1.1, 245, 4.0, 330, 238);
    const Matx<double, 3, 6> U = catparbConstraintMatrix(intr);
    const Matx33d H = intr.matrix();
    // G = H (1, 0, -i), H = H (1, 0, i) as complex 3-vectors.
    cplx g[3], h[3];
    for (int k = 0; k < 3; ++k) {
        g[k] = cplx(H(k, 0), -H(k, 2));
        h[k] = cplx(H(k, 0), H(k, 2));
    }
    // The third row as printed: (gx hx, gx gy + hx hy, gy hy, gx gz + hx hz, gy gz + hy hz, gz hz).
    const cplx printed[6] = {g[0] * h[0],
                             g[0] * g[1] + h[0] * h[1],
                             g[1] * h[1],
                             g[0] * g[2] + h[0] * h[2],
                             g[1] * g[2] + h[1] * h[2],
                             g[2] * h[2]};
    for (int k = 0; k < 20; ++k) {
        Vec3d n(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
        const Vec6d w = paracatadioptricLineImage(intr, n).coefficients();
        const Vec3d r = U * w;
        double scale = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 6; ++j) scale = std::max(scale, std::abs(U(i, j) * w[j]));
        CHECK(norm(r) < 1e-12 * scale);
        cplx p = 0;
        for (int j = 0; j < 6; ++j) p += printed[j] * w[j];
        CHECK(std::abs(p) > 1e-3 * scale);  // the printed row is violated
    }
    // Conversely the null space holds only line-images: any w in it is the conic of its normal
    // (on a unit-scale calibration, so that a plain SVD of Upsilon is well conditioned).
    const ParacatadioptricIntrinsics unit(1.1, 1.2, 0.05, 0.3, -0.2);
    const Matx<double, 3, 6> U1 = catparbConstraintMatrix(unit);
    Mat Um(3, 6, CV_64F);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 6; ++j) Um.at<double>(i, j) = U1(i, j);
    Mat w, u, vt;
    SVD::compute(Um, w, u, vt, SVD::FULL_UV);
    for (int k = 0; k < 5; ++k) {
        const double k3 = rng.gaussian(1), k4 = rng.gaussian(1), k5 = rng.gaussian(1);
        Vec6d x;
        for (int j = 0; j < 6; ++j)
            x[j] = k3 * vt.at<double>(3, j) + k4 * vt.at<double>(4, j) + k5 * vt.at<double>(5, j);
        const Conic c(x);
        CHECK(conicGap(c, paracatadioptricLineImage(unit, paracatadioptricNormal(unit, c))) < 1e-9);
    }
}

TEST_CASE("CATPARB and DLE recover a noise-free line-image from a short arc, 200..8000 px",
          "[catparb]") {
    for (double fc : {200.0, 1000.0, 8000.0}) {
        const ParacatadioptricIntrinsics intr(1.05, fc, 0.01 * fc, 1.4 * fc, 1.1 * fc);
        ParacatadioptricSimulationParams sp;
        sp.lines = 10;
        sp.pointsPerLine = 12;
        sp.arcDegrees = 25;
        sp.seed = 7;
        for (int method : {CATPARB_EIGEN, CATPARB_DLE}) {
            CatParbFitter::Params p;
            p.method = method;
            p.intrinsics = intr;
            const auto fitter = CatParbFitter::create(p);
            for (const auto& l : simulateParacatadioptricLines(intr, sp)) {
                INFO("method " << method << " f_c " << fc);
                Conic c;
                Vec3d n;
                REQUIRE(fitter->fit(l.points, c, n) == CONIC_FIT_OK);
                CHECK(conicGap(c, l.conic) < 1e-8);
                CHECK(std::min(norm(n - l.normal), norm(n + l.normal)) < 1e-8);
                CHECK(wholeLineRms(intr, l.normal, c) < 1e-7 * fc);
            }
        }
        // Two points determine a line-image (2 DOF).
        const auto l = simulateParacatadioptricLines(intr, sp)[0];
        CatParbFitter::Params p;
        p.intrinsics = intr;
        Conic c;
        Vec3d n;
        REQUIRE(CatParbFitter::create(p)->fit(std::vector<Point2d>{l.points[0], l.points[11]}, c,
                                              n) == CONIC_FIT_OK);
        CHECK(conicGap(c, l.conic) < 1e-8);
    }
}

TEST_CASE("[BA Fig 9] at theta = 80, N = 40, sigma = 2: CATPARB < DLE < AMS, FF", "[catparb]") {
    const ParacatadioptricIntrinsics intr(1.0, 245, 0, 330, 238);
    CatParbFitter::Params p;
    p.intrinsics = intr;
    const auto catparb = CatParbFitter::create(p);
    p.method = CATPARB_DLE;
    const auto dle = CatParbFitter::create(p);
    ParacatadioptricSimulationParams sp;
    sp.lines = 60;
    sp.pointsPerLine = 40;
    sp.arcDegrees = 80;
    sp.sigma = 2;
    sp.seed = 99;
    std::vector<double> e[4];
    for (const auto& l : simulateParacatadioptricLines(intr, sp)) {
        Conic c;
        Vec3d n;
        REQUIRE(catparb->fit(l.points, c, n) == CONIC_FIT_OK);
        e[0].push_back(wholeLineRms(intr, l.normal, c));
        REQUIRE(dle->fit(l.points, c, n) == CONIC_FIT_OK);
        e[1].push_back(wholeLineRms(intr, l.normal, c));
        REQUIRE(fitConic(l.points, CONIC_FIT_AMS, c) == CONIC_FIT_OK);
        e[2].push_back(wholeLineRms(intr, l.normal, c));
        REQUIRE(fitConic(l.points, CONIC_FIT_FF, c) == CONIC_FIT_OK);
        e[3].push_back(wholeLineRms(intr, l.normal, c));
    }
    double med[4];
    for (int k = 0; k < 4; ++k) {
        std::nth_element(e[k].begin(), e[k].begin() + 30, e[k].end());
        med[k] = e[k][30];
    }
    INFO("median RMS distance over the whole line-image: CATPARB "
         << med[0] << ", DLE " << med[1] << ", AMS " << med[2] << ", FF " << med[3]);
    // Target: CATPARB below 0.8 px and at least 20x below AMS and FF.
    CHECK(med[0] < 0.8);
    CHECK(med[0] < med[1]);
    CHECK(med[1] < med[2]);
    CHECK(20 * med[0] < med[2]);
    CHECK(20 * med[0] < med[3]);
}

TEST_CASE("CatParbFitter rejects bad input", "[catparb]") {
    CatParbFitter::Params p;
    p.intrinsics = ParacatadioptricIntrinsics(1, 300, 0, 320, 240);
    const auto f = CatParbFitter::create(p);
    Conic c(1, 0, 1, 0, 0, -1);
    Vec3d n(0, 0, 1);
    CHECK(f->fit(std::vector<Point2d>{Point2d(3, 4), Point2d(3, 4)}, c, n) ==
          CONIC_FIT_TOO_FEW_POINTS);
    CHECK(c.coefficients() == Vec6d(1, 0, 1, 0, 0, -1));
    CHECK_THROWS_AS(f->fit(std::vector<Point2d>{Point2d(NAN, 4), Point2d(3, 4)}, c, n),
                    cv::Exception);
    p.method = 7;
    CHECK_THROWS_AS(CatParbFitter::create(p), cv::Exception);
    p.method = CATPARB_EIGEN;
    p.intrinsics.fc = 0;
    CHECK_THROWS_AS(CatParbFitter::create(p), cv::Exception);
}

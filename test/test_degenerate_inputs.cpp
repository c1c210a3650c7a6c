// SPDX-License-Identifier: Apache-2.0
// Near-degenerate configurations (issue 7) the other suites do not cover: near-radial
// line-images, near-coincident conics, K line-images of parallel 3D lines (all through the same
// two vanishing points), very short arcs and very few points. Every fitter and the calibrator
// either succeed with a finite, sound result or report failure (a status, an empty result);
// never NaN or an unflagged garbage value.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

using namespace cv;
using namespace cv::omnilines;

namespace {

const ParacatadioptricIntrinsics kTruth(1.0, 300, 0, 320, 240);

bool finite(const Conic& c) {
    const Vec6d w = c.coefficients();
    for (int k = 0; k < 6; ++k)
        if (!std::isfinite(w[k])) return false;
    return norm(w) > 0;
}

bool finite(const ParacatadioptricIntrinsics& p) {
    return std::isfinite(p.rc) && std::isfinite(p.fc) && std::isfinite(p.sk) &&
           std::isfinite(p.cx) && std::isfinite(p.cy) && p.rc > 0 && p.fc > 0;
}

//! @p n points of the line-image of @p normal, over the great-circle angles [t0, t0 + arc],
//! with Gaussian noise @p sigma (seeded).
std::vector<Point2d> arcOf(const Vec3d& normal, double t0, double arcDegrees, int n, double sigma,
                           uint64 seed) {
    const Vec3d nz = normalize(normal);
    Vec3d e1 = Vec3d(0, 0, 1).cross(nz);
    e1 = norm(e1) < 1e-12 ? Vec3d(1, 0, 0) : normalize(e1);
    const Vec3d e2 = nz.cross(e1);
    RNG rng(seed);
    std::vector<Point2d> out;
    for (int i = 0; i < n; ++i) {
        const double t = t0 + arcDegrees * CV_PI / 180 * i / (n - 1);
        Point2d p;
        if (!paracatadioptricProject(kTruth, std::cos(t) * e1 + std::sin(t) * e2, p)) continue;
        out.emplace_back(p.x + rng.gaussian(sigma), p.y + rng.gaussian(sigma));
    }
    return out;
}

//! A calibration: either a failure status with @p res untouched, or a finite result.
int calibrate(const std::vector<std::vector<Point2d> >& lines,
              const ParacatadioptricCalibrator::Params& params, ParacatadioptricCalibration& res) {
    res = ParacatadioptricCalibration();
    res.intrinsics.fc = -7;  // a marker: written only on success
    const int status = ParacatadioptricCalibrator::create(params)->calibrate(lines, res);
    if (status == PARA_CALIB_OK) {
        CHECK(finite(res.intrinsics));
        CHECK(std::isfinite(res.rmsDistance));
    } else {
        CHECK(res.intrinsics.fc == -7);
    }
    return status;
}

ParacatadioptricCalibrator::Params skewless() {
    ParacatadioptricCalibrator::Params p;
    p.zeroSkew = true;
    p.aspectRatio = 1;
    return p;
}

}  // namespace

TEST_CASE("near-radial line-images: CATPARB, the fitters and the calibrator stay finite",
          "[degenerate][para][catparb]") {
    CatParbFitter::Params cp;
    cp.intrinsics = kTruth;
    const auto catparb = CatParbFitter::create(cp);
    for (double nz : {1e-3, 1e-6, 0.0}) {
        INFO("n_z " << nz);
        const Vec3d normal = normalize(Vec3d(0.6, 0.8, nz));
        const std::vector<Point2d> pts = arcOf(normal, 0.2, 60, 30, 0.5, 3);
        REQUIRE(pts.size() == 30u);
        Conic conic;
        Vec3d n;
        const int status = catparb->fit(pts, conic, n);
        if (status == CONIC_FIT_OK) {
            CHECK(finite(conic));
            CHECK(std::abs(norm(n) - 1) < 1e-9);
            CHECK(n[2] >= 0);
            // The plane is still found: within 1 degree (measured 0.2 degrees).
            CHECK(std::abs(n.dot(normal)) > std::cos(CV_PI / 180));
        }
        for (int m :
             {CONIC_FIT_LMS, CONIC_FIT_AMS, CONIC_FIT_FF, CONIC_FIT_GRAD, CONIC_FIT_ORTHO}) {
            Conic c;
            const int s = fitConic(pts, m, c);
            if (s == CONIC_FIT_OK || s == CONIC_FIT_NOT_CONVERGED) CHECK(finite(c));
        }
        // Two sound lines and the near-radial one.
        std::vector<std::vector<Point2d> > lines = {
            arcOf(Vec3d(0.2, 0.1, 0.9), 0, 120, 40, 0.5, 4),
            arcOf(Vec3d(-0.5, 0.3, 0.6), 0, 120, 40, 0.5, 5), pts};
        ParacatadioptricCalibration res;
        calibrate(lines, ParacatadioptricCalibrator::Params(), res);
        calibrate(lines, skewless(), res);
    }
}

TEST_CASE("near-coincident line-images: intersections and calibration report it",
          "[degenerate][para][conic]") {
    const Vec3d n1 = normalize(Vec3d(0.3, -0.2, 0.8));
    for (double eps : {1e-5, 1e-9, 0.0}) {
        INFO("normals " << eps << " rad apart");
        const Vec3d n2 = normalize(n1 + eps * normalize(Vec3d(1, 1, 0).cross(n1)));
        const Conic c1 = paracatadioptricLineImage(kTruth, n1);
        const Conic c2 = paracatadioptricLineImage(kTruth, n2);
        std::vector<ComplexPoint> meet;
        const int count = intersectConics(c1, c2, &meet);
        CHECK(count == static_cast<int>(meet.size()));
        for (const ComplexPoint& p : meet)
            for (int k = 0; k < 3; ++k) CHECK((std::isfinite(p.re[k]) && std::isfinite(p.im[k])));
        // Table 1 on three conics, two of them (nearly) the same: a failure or a finite result.
        const Conic c3 = paracatadioptricLineImage(kTruth, Vec3d(-0.4, 0.5, 0.7));
        ParacatadioptricIntrinsics got(1, -7, 0, 0, 0);
        const int st = calibrateFromLineImages({c1, c2, c3}, &got);
        if (st == PARA_CALIB_OK) {
            CHECK(finite(got));
        } else {
            CHECK(got.fc == -7);
        }
        if (eps == 0.0) CHECK(st != PARA_CALIB_OK);  // only two distinct line-images
        // From points: the same two lines sampled on different arcs.
        std::vector<std::vector<Point2d> > lines = {
            arcOf(n1, 0, 90, 40, 0.3, 6), arcOf(n2, 0.5, 90, 40, 0.3, 7),
            arcOf(Vec3d(-0.4, 0.5, 0.7), 0, 90, 40, 0.3, 8)};
        ParacatadioptricCalibration res;
        calibrate(lines, ParacatadioptricCalibrator::Params(), res);
        calibrate(lines, skewless(), res);
    }
}

TEST_CASE("K line-images of parallel 3D lines: no image centre, the calibration fails",
          "[degenerate][para]") {
    // Normals all perpendicular to one direction d: the conics all pass through the images of
    // +d and -d, every mu_ij of Table 1 step 3 is the same line and the centre is undetermined.
    const Vec3d d = normalize(Vec3d(0.3, 0.2, 0.5));
    const Vec3d a = normalize(d.cross(Vec3d(1, 0, 0))), b = d.cross(a);
    for (int K : {3, 4, 6}) {
        INFO("K = " << K);
        std::vector<Conic> conics;
        std::vector<std::vector<Point2d> > lines;
        for (int k = 0; k < K; ++k) {
            const double t = 0.3 + CV_PI * k / K;
            Vec3d n = std::cos(t) * a + std::sin(t) * b;
            if (n[2] < 0) n = -n;
            conics.push_back(paracatadioptricLineImage(kTruth, n));
            lines.push_back(arcOf(n, 0.1, 150, 40, 0, 10 + k));
        }
        ParacatadioptricIntrinsics got(1, -7, 0, 0, 0);
        CHECK(calibrateFromLineImages(conics, &got) != PARA_CALIB_OK);
        CHECK(got.fc == -7);
        ParacatadioptricCalibration res;
        CHECK(calibrate(lines, skewless(), res) != PARA_CALIB_OK);
        calibrate(lines, ParacatadioptricCalibrator::Params(), res);
    }
}

TEST_CASE("very short arcs: a status or a finite conic, never NaN", "[degenerate][conic]") {
    const Vec3d normal = normalize(Vec3d(0.2, 0.4, 0.7));
    for (double arc : {2.0, 0.5, 0.01}) {
        for (double sigma : {0.0, 0.5}) {
            INFO("arc " << arc << " deg, sigma " << sigma);
            const std::vector<Point2d> pts = arcOf(normal, 0.4, arc, 20, sigma, 12);
            for (int m :
                 {CONIC_FIT_LMS, CONIC_FIT_AMS, CONIC_FIT_FF, CONIC_FIT_GRAD, CONIC_FIT_ORTHO}) {
                Conic c;
                const int s = fitConic(pts, m, c);
                if (s == CONIC_FIT_OK || s == CONIC_FIT_NOT_CONVERGED) CHECK(finite(c));
            }
            CatParbFitter::Params cp;
            cp.intrinsics = kTruth;
            Conic c;
            Vec3d n;
            if (CatParbFitter::create(cp)->fit(pts, c, n) == CONIC_FIT_OK) {
                CHECK(finite(c));
                CHECK(std::abs(norm(n) - 1) < 1e-9);
                // Noise-free: the exact plane even from the shortest arc (measured 1e-7 rad).
                if (sigma == 0) CHECK(std::abs(n.dot(normal)) > 1 - 1e-6);
            }
        }
        // The calibrator on three such arcs.
        std::vector<std::vector<Point2d> > lines = {
            arcOf(normal, 0.4, arc, 20, 0.3, 13),
            arcOf(Vec3d(-0.5, 0.1, 0.8), 0.1, arc, 20, 0.3, 14),
            arcOf(Vec3d(0.4, -0.6, 0.5), 0.9, arc, 20, 0.3, 15)};
        ParacatadioptricCalibration res;
        calibrate(lines, ParacatadioptricCalibrator::Params(), res);
        calibrate(lines, skewless(), res);
    }
}

TEST_CASE("very few points: the minimum works, one fewer is a status", "[degenerate][para]") {
    const Vec3d normals[] = {Vec3d(0.2, 0.1, 0.9), Vec3d(-0.5, 0.3, 0.6), Vec3d(0.4, -0.6, 0.5)};
    std::vector<std::vector<Point2d> > lines;
    for (int k = 0; k < 3; ++k) lines.push_back(arcOf(normals[k], 0.2, 120, 5, 0, 20 + k));
    // Five noise-free points per line are enough for the skewless closed form.
    ParacatadioptricCalibration res;
    REQUIRE(calibrate(lines, skewless(), res) == PARA_CALIB_OK);
    CHECK(res.intrinsics.fc == Approx(kTruth.fc).epsilon(1e-6));
    // Four points on one line, or five with two the same: PARA_CALIB_BAD_LINE.
    std::vector<std::vector<Point2d> > four = lines;
    four[1].pop_back();
    CHECK(calibrate(four, skewless(), res) == PARA_CALIB_BAD_LINE);
    std::vector<std::vector<Point2d> > repeated = lines;
    repeated[2][4] = repeated[2][3];
    CHECK(calibrate(repeated, ParacatadioptricCalibrator::Params(), res) == PARA_CALIB_BAD_LINE);
    // CATPARB: two distinct points determine a line-image [BA §4]; one does not.
    CatParbFitter::Params cp;
    cp.intrinsics = kTruth;
    const auto catparb = CatParbFitter::create(cp);
    Conic c;
    Vec3d n;
    REQUIRE(catparb->fit(std::vector<Point2d>(lines[0].begin(), lines[0].begin() + 2), c, n) ==
            CONIC_FIT_OK);
    CHECK(std::abs(n.dot(normalize(normals[0]))) > 1 - 1e-9);
    CHECK(catparb->fit(std::vector<Point2d>(1, lines[0][0]), c, n) == CONIC_FIT_TOO_FEW_POINTS);
    // Three-point solvers on nearly coincident points: no solution or a finite one.
    for (double gap : {1e-3, 1e-8, 1e-13}) {
        const std::vector<Point2d> three = {{100, 40}, {100 + gap, 40 + gap}, {100, 40 + 2 * gap}};
        for (int model : {MODEL_PARA, MODEL_EQUIANGULAR, MODEL_EQUISOLID, MODEL_ORTHOGRAPHIC}) {
            std::vector<LineImageCandidate> out;
            solveLineImageThreePoints(model, 0, three, &out);
            for (const LineImageCandidate& s : out) {
                CHECK(std::isfinite(s.rvl));
                CHECK(s.rvl > 0);
                CHECK(std::abs(norm(s.normal) - 1) < 1e-9);
            }
        }
    }
}

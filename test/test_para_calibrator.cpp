// SPDX-License-Identifier: Apache-2.0
// ParacatadioptricCalibrator [BA §3]: exact recovery on noise-free data on both paths and at
// image scales 200..8000 px, the construction of Table 1 against the closed form of the
// corrected eq. 10, accuracy under noise, and failures reported as statuses.
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

using namespace cv;
using namespace cv::omnilines;

typedef std::vector<std::vector<Point2d> > PointSets;

static PointSets simulate(const ParacatadioptricIntrinsics& intr, int K, int N, double arc,
                          double sigma, uint64 seed,
                          std::vector<SimulatedParacatadioptricLine>* truth = nullptr) {
    ParacatadioptricSimulationParams p;
    p.lines = K;
    p.pointsPerLine = N;
    p.arcDegrees = arc;
    p.sigma = sigma;
    p.seed = seed;
    p.minNormalZ = 0.1;
    const auto lines = simulateParacatadioptricLines(intr, p);
    if (truth) *truth = lines;
    PointSets out;
    for (const auto& l : lines) out.push_back(l.points);
    return out;
}

static ParacatadioptricCalibrator::Params skewless(double aspect) {
    ParacatadioptricCalibrator::Params p;
    p.zeroSkew = true;
    p.aspectRatio = aspect;
    return p;
}

static void checkExact(const ParacatadioptricIntrinsics& got, const ParacatadioptricIntrinsics& t,
                       double tol) {
    CHECK(got.rc == Approx(t.rc).epsilon(tol));
    CHECK(got.fc == Approx(t.fc).epsilon(tol));
    CHECK(std::abs(got.sk - t.sk) < tol * t.fc);
    CHECK(std::abs(got.cx - t.cx) < tol * t.fc);
    CHECK(std::abs(got.cy - t.cy) < tol * t.fc);
}

TEST_CASE("Table 1 recovers H_c from exact line-image conics", "[para][calib]") {
    RNG rng(31);
    const ParacatadioptricIntrinsics t(1.1, 245, 4.0, 330, 238);
    for (int K : {3, 4, 7}) {
        std::vector<Conic> conics;
        for (int k = 0; k < K; ++k) {
            Vec3d n(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
            conics.push_back(paracatadioptricLineImage(t, n));
        }
        ParacatadioptricIntrinsics got;
        Point2d centre;
        REQUIRE(calibrateFromLineImages(conics, &got, &centre) == PARA_CALIB_OK);
        checkExact(got, t, 1e-8);
        CHECK(norm(centre - Point2d(t.cx, t.cy)) < 1e-6);
    }
}

TEST_CASE("noise-free points: both paths recover H_c exactly, 200 px to 8000 px", "[para][calib]") {
    for (double fc : {200.0, 1000.0, 8000.0}) {
        INFO("f_c " << fc);
        const ParacatadioptricIntrinsics sq(1.0, fc, 0, 1.3 * fc, 0.95 * fc);
        const ParacatadioptricIntrinsics general(1.1, fc, 0.02 * fc, 1.3 * fc, 0.95 * fc);
        for (int K : {3, 5}) {
            ParacatadioptricCalibration res;
            REQUIRE(ParacatadioptricCalibrator::create(skewless(1.0))
                        ->calibrate(simulate(sq, K, 30, 90, 0, 40 + K), res) == PARA_CALIB_OK);
            checkExact(res.intrinsics, sq, 1e-7);
            CHECK(res.rmsDistance < 1e-7 * fc);
            REQUIRE(ParacatadioptricCalibrator::create()->calibrate(
                        simulate(general, K, 30, 120, 0, 50 + K), res) == PARA_CALIB_OK);
            checkExact(res.intrinsics, general, 1e-6);
        }
    }
}

TEST_CASE("skewless, known aspect ratio: [BA §5.2] accuracy at theta = 170, N = 300",
          "[para][calib]") {
    // The setting of [BA Fig 5]: r_c = 1.21 (aspect 1.4641), f_c = 245, c = (330, 238).
    const ParacatadioptricIntrinsics t(1.21, 245, 0, 330, 238);
    const auto cal = ParacatadioptricCalibrator::create(skewless(1.21 * 1.21));
    std::vector<double> ef, ec;
    for (int run = 0; run < 30; ++run) {
        ParacatadioptricCalibration res;
        REQUIRE(cal->calibrate(simulate(t, 3, 300, 170, 1.0, 100 + run), res) == PARA_CALIB_OK);
        ef.push_back(std::abs(res.intrinsics.fc - t.fc) / t.fc);
        ec.push_back(std::hypot(res.intrinsics.cx - t.cx, res.intrinsics.cy - t.cy) / t.fc);
        CHECK(res.intrinsics.sk == Approx(0).margin(1e-9));
        CHECK(res.intrinsics.rc == Approx(1.21).epsilon(1e-12));
    }
    std::nth_element(ef.begin(), ef.begin() + 15, ef.end());
    std::nth_element(ec.begin(), ec.begin() + 15, ec.end());
    // Targets: median f_c error < 0.2 %, centre < 0.3 % of f_c. Measured: see doc/barreto.md.
    INFO("median f_c error " << ef[15] << ", centre " << ec[15]);
    CHECK(ef[15] < 0.002);
    CHECK(ec[15] < 0.003);
}

TEST_CASE("general case: K = 7 lines of 140 points at sigma = 1 px", "[para][calib]") {
    const ParacatadioptricIntrinsics t(1.1, 245, 3.0, 330, 238);
    ParacatadioptricCalibration res;
    REQUIRE(ParacatadioptricCalibrator::create()->calibrate(simulate(t, 7, 140, 140, 1.0, 7),
                                                            res) == PARA_CALIB_OK);
    // Measured on this seed: see the INFO; the bounds are 5x the typical errors of [BA Fig 7].
    INFO("r_c " << res.intrinsics.rc << " f_c " << res.intrinsics.fc << " s_k " << res.intrinsics.sk
                << " c " << res.intrinsics.cx << "," << res.intrinsics.cy);
    CHECK(std::abs(res.intrinsics.rc - t.rc) < 0.02);
    CHECK(std::abs(res.intrinsics.fc - t.fc) < 0.03 * t.fc);
    CHECK(std::abs(res.intrinsics.sk - t.sk) < 5);
    CHECK(std::hypot(res.intrinsics.cx - t.cx, res.intrinsics.cy - t.cy) < 0.03 * t.fc);
}

TEST_CASE("calibration failures are statuses, never NaN", "[para][calib]") {
    const auto cal = ParacatadioptricCalibrator::create();
    ParacatadioptricCalibration res;
    res.intrinsics.fc = 123;
    const ParacatadioptricIntrinsics t(1, 300, 0, 320, 240);
    PointSets two = simulate(t, 2, 30, 90, 0, 1);
    CHECK(cal->calibrate(two, res) == PARA_CALIB_TOO_FEW_LINES);
    PointSets bad = simulate(t, 3, 30, 90, 0, 2);
    bad[1].resize(4);
    CHECK(cal->calibrate(bad, res) == PARA_CALIB_BAD_LINE);
    PointSets collinear = simulate(t, 3, 30, 90, 0, 3);
    for (size_t i = 0; i < collinear[2].size(); ++i) collinear[2][i] = Point2d(i, 2.0 * i);
    CHECK(cal->calibrate(collinear, res) == PARA_CALIB_BAD_LINE);
    // Three concentric circles are not the images of lines of any paracatadioptric camera.
    PointSets circles(3);
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 40; ++i)
            circles[k].emplace_back(320 + (50 + 40 * k) * std::cos(i * 0.15),
                                    240 + (50 + 40 * k) * std::sin(i * 0.15));
    const int st = ParacatadioptricCalibrator::create(skewless(1))->calibrate(circles, res);
    CHECK(st != PARA_CALIB_OK);
    CHECK(res.intrinsics.fc == 123);  // untouched
    PointSets nan = simulate(t, 3, 30, 90, 0, 4);
    nan[0][3].y = NAN;
    CHECK_THROWS_AS(cal->calibrate(nan, res), cv::Exception);
    ParacatadioptricCalibrator::Params p;
    p.aspectRatio = -1;
    CHECK_THROWS_AS(ParacatadioptricCalibrator::create(p), cv::Exception);
}

// SPDX-License-Identifier: Apache-2.0
// Image-size study (issue 7): the same noisy scene scaled to 200, 1000, 4000 and 8000 px gives
// the same relative accuracy (errors divided by the image size) for the conic fitters [BA §2.2],
// CATPARB [BA §4], the paracatadioptric calibrator [BA §3] and the three-point minimal solvers
// [BC §4.1]: they normalise the pixel coordinates before fitting (Hartley conditioning), so a
// scaled problem is solved as well as the original. Noise is 1 px at 1000 px, scaled with the
// image, from the same seeded generator: the scaled problems are exact copies of each other.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

using namespace cv;
using namespace cv::omnilines;

namespace {

const double kSizes[] = {200, 1000, 4000, 8000};

//! Largest over smallest of @p values (all > 0): 1 when the relative errors agree exactly.
double spread(const std::vector<double>& values) {
    const auto mm = std::minmax_element(values.begin(), values.end());
    REQUIRE(*mm.first > 0);
    return *mm.second / *mm.first;
}

std::string list(const std::vector<double>& values) {
    std::string s;
    for (double v : values) s += std::to_string(v) + " ";
    return s;
}

//! Points of the ellipse @p box on the arc [t0, t0 + arc] of its parametric angle, with noise
//! sigma (x then y drawn from @p rng).
std::vector<Point2d> ellipseArc(const RotatedRect& box, double t0, double arc, int n, double sigma,
                                RNG& rng) {
    const double th = box.angle * CV_PI / 180;
    const Matx22d rotation(std::cos(th), -std::sin(th), std::sin(th), std::cos(th));
    const Vec2d centre(box.center.x, box.center.y);
    std::vector<Point2d> out(n);
    for (int i = 0; i < n; ++i) {
        const double t = t0 + arc * i / (n - 1);
        const Vec2d q = centre + rotation * Vec2d(box.size.width / 2.0 * std::cos(t),
                                                  box.size.height / 2.0 * std::sin(t));
        const double dx = rng.gaussian(sigma), dy = rng.gaussian(sigma);
        out[i] = Point2d(q[0] + dx, q[1] + dy);
    }
    return out;
}

//! Largest distance of the true points to the fitted conic, over the image size.
double relativeDistance(const std::vector<Point2d>& truth, const Conic& fit, double size) {
    double worst = 0;
    for (const Point2d& p : truth) worst = std::max(worst, fit.distance(p));
    return worst / size;
}

//! [BA §5.1] settings: @p K lines of @p N points on an arc of @p arc degrees (sigma set later).
ParacatadioptricSimulationParams simulation(int K, int N, double arc, uint64 seed) {
    ParacatadioptricSimulationParams p;
    p.lines = K;
    p.pointsPerLine = N;
    p.arcDegrees = arc;
    p.seed = seed;
    p.minNormalZ = 0.1;
    return p;
}

ParacatadioptricIntrinsics scaledIntrinsics(double size) {
    return ParacatadioptricIntrinsics(1.1, 0.3 * size, 0.004 * size, 0.52 * size, 0.47 * size);
}

}  // namespace

TEST_CASE("image sizes 200..8000 px: conic fitters keep their relative accuracy",
          "[sizes][conic][fit]") {
    for (int m : {CONIC_FIT_LMS, CONIC_FIT_AMS, CONIC_FIT_FF, CONIC_FIT_GRAD, CONIC_FIT_ORTHO}) {
        std::vector<double> errors;
        for (double size : kSizes) {
            RNG rng(17);
            const RotatedRect box(Point2f(float(0.55 * size), float(0.45 * size)),
                                  Size2f(float(0.6 * size), float(0.3 * size)), 25);
            RNG none(1);
            const std::vector<Point2d> truth = ellipseArc(box, 0.3, 2.0, 60, 0, none);
            const std::vector<Point2d> noisy = ellipseArc(box, 0.3, 2.0, 60, 1e-3 * size, rng);
            Conic c;
            REQUIRE(fitConic(noisy, m, c) == CONIC_FIT_OK);
            errors.push_back(relativeDistance(truth, c, size));
        }
        INFO(conicFitMethodName(m) << " relative errors " << list(errors));
        // measured: the four relative errors agree to 1 + 2.7e-12 (every method); an
        // unconditioned fit at 8000 px would not (its design matrix spans 1 .. 4e15).
        CHECK(spread(errors) < 1 + 1e-6);
        CHECK(errors[0] < 2e-3);  // the fit is sound: measured 0.70e-3 .. 0.81e-3
    }
}

TEST_CASE("image sizes 200..8000 px: CATPARB and DLE keep their relative accuracy",
          "[sizes][catparb]") {
    ParacatadioptricSimulationParams sim = simulation(1, 40, 80, 9);
    for (int method : {CATPARB_EIGEN, CATPARB_DLE}) {
        std::vector<double> errors, angles;
        for (double size : kSizes) {
            const ParacatadioptricIntrinsics intr = scaledIntrinsics(size);
            sim.sigma = 1e-3 * size;
            const auto lines = simulateParacatadioptricLines(intr, sim);
            CatParbFitter::Params p;
            p.method = method;
            p.intrinsics = intr;
            Conic conic;
            Vec3d normal;
            REQUIRE(CatParbFitter::create(p)->fit(lines[0].points, conic, normal) == CONIC_FIT_OK);
            errors.push_back(relativeDistance(lines[0].truePoints, conic, size));
            angles.push_back(std::acos(std::min(1.0, std::abs(normal.dot(lines[0].normal)))));
        }
        INFO("method " << method << " relative errors " << list(errors) << " angles "
                       << list(angles));
        // measured: agree to 1 + 1e-12 (distances) and 1 + 1.1e-10 (normal angles).
        CHECK(spread(errors) < 1 + 1e-6);
        CHECK(spread(angles) < 1 + 1e-6);
    }
}

TEST_CASE("image sizes 200..8000 px: the para calibrator keeps its relative accuracy",
          "[sizes][para][calib]") {
    ParacatadioptricCalibrator::Params skewless;
    skewless.zeroSkew = true;
    skewless.aspectRatio = 1.21;
    ParacatadioptricSimulationParams sim = simulation(5, 60, 120, 21);
    for (const ParacatadioptricCalibrator::Params& params :
         {ParacatadioptricCalibrator::Params(), skewless}) {
        std::vector<double> focal, centre;
        for (double size : kSizes) {
            ParacatadioptricIntrinsics intr = scaledIntrinsics(size);
            if (params.zeroSkew) intr.sk = 0;
            std::vector<std::vector<Point2d> > points;
            sim.sigma = 1e-3 * size;
            for (const auto& l : simulateParacatadioptricLines(intr, sim))
                points.push_back(l.points);
            ParacatadioptricCalibration res;
            REQUIRE(ParacatadioptricCalibrator::create(params)->calibrate(points, res) ==
                    PARA_CALIB_OK);
            focal.push_back(std::abs(res.intrinsics.fc - intr.fc) / size);
            centre.push_back(std::hypot(res.intrinsics.cx - intr.cx, res.intrinsics.cy - intr.cy) /
                             size);
        }
        INFO((params.zeroSkew ? "skewless" : "general")
             << ": relative f_c errors " << list(focal) << " centre " << list(centre));
        // measured: agree to 1 + 1.8e-7 (general: Levenberg-Marquardt stops on a relative cost
        // decrease) and 1 + 1.6e-8 (skewless).
        CHECK(spread(focal) < 1 + 1e-6);
        CHECK(spread(centre) < 1 + 1e-6);
    }
}

TEST_CASE("image sizes 200..8000 px: three-point solvers keep their relative accuracy",
          "[sizes][solvers]") {
    const Vec3d n = normalize(Vec3d(0.3, -0.5, 0.6));
    for (int model : {MODEL_PARA, MODEL_HYPER, MODEL_EQUIANGULAR, MODEL_STEREOGRAPHIC,
                      MODEL_ORTHOGRAPHIC, MODEL_EQUISOLID}) {
        std::vector<double> errors;
        for (double size : kSizes) {
            const double rvl = 0.35 * size, focal = model == MODEL_HYPER ? 0.5 * size : 0;
            const CameraModel camera(model, rvl, Point2d(0, 0), focal);
            const LineImage line(camera, n);
            RNG rng(5);
            // Three points spread over the visible part of the line-image.
            std::vector<Point2d> visible, pts;
            for (int i = 0; i < 360; ++i) {
                Point2d p;
                if (line.pointAt(i * CV_PI / 180, p)) visible.push_back(p);
            }
            REQUIRE(visible.size() > 60u);
            for (size_t k : {visible.size() / 6, visible.size() / 2, 5 * visible.size() / 6})
                pts.emplace_back(visible[k].x + rng.gaussian(1e-3 * size),
                                 visible[k].y + rng.gaussian(1e-3 * size));
            std::vector<LineImageCandidate> out;
            REQUIRE(solveLineImageThreePoints(model, focal, pts, &out) > 0);
            double best = HUGE_VAL;
            for (const LineImageCandidate& c : out) best = std::min(best, std::abs(c.rvl - rvl));
            errors.push_back(best / size);
        }
        INFO(cameraModelName(model) << " relative r_vl errors " << list(errors));
        // measured: agree to 1 + 2.7e-12 or better on every model.
        CHECK(spread(errors) < 1 + 1e-6);
    }
}

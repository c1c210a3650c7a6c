// SPDX-License-Identifier: Apache-2.0
// The paracatadioptric model of [BA §2.1] (eq. 1-5), its frame relative to ours, the corrected
// last row of [BA eq 10] with what rests on it (the system after eq. 13, eq. 14), and the
// simulation scheme of [BA §5.1].
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>

using namespace cv;
using namespace cv::omnilines;

static Vec3d randomNormal(RNG& rng) {
    Vec3d n(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
    return n / norm(n);
}

static double conicGap(const Conic& a, const Conic& b) {
    const Vec6d x = a.normalized().coefficients(), y = b.normalized().coefficients();
    return std::min(norm(x - y), norm(x + y));
}

TEST_CASE("[BA eq 1-5] with r_c = 1, s_k = 0 is our para model with r_vl = f_c", "[para]") {
    RNG rng(21);
    for (double fc : {200.0, 700.0, 8000.0}) {
        const Point2d c(0.6 * fc, 0.45 * fc);
        const ParacatadioptricIntrinsics intr(1, fc, 0, c.x, c.y);
        const CameraModel cam(MODEL_PARA, fc, c);
        for (int k = 0; k < 20; ++k) {
            const Vec3d n = randomNormal(rng);
            // Same conic as LineImage (our mirrored frame: Barreto's normal is (n_x, -n_y, n_z)).
            CHECK(conicGap(paracatadioptricLineImage(intr, n),
                           Conic::fromMatrix(LineImage(cam, n).conic())) < 1e-12);
            // Same pixel for the same ray, and back.
            Vec3d ray = randomNormal(rng);
            if (ray[2] < -0.9) ray[2] = -ray[2];
            Point2d a, b;
            REQUIRE(paracatadioptricProject(intr, ray, a));
            REQUIRE(cam.rayToPixel(ray, b));
            CHECK(norm(a - b) < 1e-9 * fc);
            CHECK(norm(paracatadioptricBackProject(intr, a) - ray) < 1e-9);
        }
    }
}

TEST_CASE("line-image conics of a full H_c: points, normals, the line at infinity", "[para]") {
    RNG rng(22);
    const ParacatadioptricIntrinsics intr(1.1, 245, 3.5, 330, 238);
    for (int k = 0; k < 30; ++k) {
        const Vec3d n = randomNormal(rng);
        const Conic c = paracatadioptricLineImage(intr, n);
        CHECK(c.isEllipse());
        for (int i = 0; i < 12; ++i) {
            // Rays of the plane project onto the conic (a 1e-12 relative Sampson distance).
            Vec3d e = n.cross(randomNormal(rng));
            e /= norm(e);
            Point2d p;
            if (!paracatadioptricProject(intr, e, p)) continue;
            CHECK(c.sampsonDistance(p) < 1e-9 * (1 + norm(p)));
        }
        const Vec3d back = paracatadioptricNormal(intr, c);
        CHECK(std::min(norm(back - n), norm(back + n)) < 1e-9);
    }
    CHECK(norm(ParacatadioptricIntrinsics::fromMatrix(intr.matrix()).matrix() - intr.matrix()) <
          1e-12);
    CHECK_THROWS_AS(ParacatadioptricIntrinsics::fromMatrix(Matx33d(1, 0, 0, 0.5, 1, 0, 0, 0, 1)),
                    cv::Exception);
    CHECK_THROWS_AS(ParacatadioptricIntrinsics(1, -5, 0, 0, 0).validate(), cv::Exception);
}

TEST_CASE("[BA eq 10]: the printed rows a-e hold, the last row is corrected",
          "[para][derivation]") {
    // doc/derivations/barreto-eq10.md. Conics from eq. 3-4 exactly as printed (eq. 3 has the
    // factor n_z, so a = -n_z^2 / (r_c^2 f_c^2)).
    RNG rng(23);
    for (int trial = 0; trial < 20; ++trial) {
        const double r = rng.uniform(0.8, 1.3), f = rng.uniform(150.0, 3000.0),
                     s = rng.uniform(-10.0, 10.0), cx = rng.uniform(100.0, 2000.0),
                     cy = rng.uniform(100.0, 2000.0);
        const ParacatadioptricIntrinsics intr(r, f, s, cx, cy);
        const Vec3d n = randomNormal(rng);
        const double nx = n[0], ny = -n[1], nz = n[2];  // Barreto's frame
        const Matx33d Ob(-nz * nz, 0, nx * nz, 0, -nz * nz, ny * nz, nx * nz, ny * nz, nz * nz);
        const Matx33d Hi = intr.matrix().inv();
        const Conic w = Conic::fromMatrix(Hi.t() * Ob * Hi);
        const double a = w.a(), b = w.b(), c = w.c(), d = w.d(), e = w.e(), fw = w.f();
        const double scale = std::abs(a) * f * f;  // ~ |f|
        // Rows a..e as printed.
        CHECK(a == Approx(-nz * nz / (r * r * f * f)).epsilon(1e-9));
        CHECK(b == Approx(-r * s / f * a).epsilon(1e-9).margin(1e-12 * scale));
        CHECK(c == Approx((r * r * s * s / (f * f) + std::pow(r, 4)) * a).epsilon(1e-9));
        CHECK(d == Approx(nx * nz / (r * f) - nz * nz * (r * s * cy - f * cx) / (r * r * f * f * f))
                       .epsilon(1e-9)
                       .margin(1e-12 * scale));
        CHECK(e == Approx(r * ny * nz / f + (r * r * nz * nz * cy - s * nx * nz) / (f * f) +
                          s * nz * nz * (r * s * cy - f * cx) / (r * f * f * f * f))
                       .epsilon(1e-9)
                       .margin(1e-12 * scale));
        // The printed last row f = -r^2 f^2 a - c_x d - c_y e does not hold ...
        const double printed = -r * r * f * f * a - cx * d - cy * e;
        CHECK(std::abs(fw - printed) > 1e-3 * std::abs(fw));
        // ... the re-derived one does: f = -kappa a - 2 c_x d - 2 c_y e with
        // kappa = r^2 f^2 + c^T Q c, Q = [1 beta; beta gamma] (= [a b; b c] / a).
        const double kappa = r * r * f * f + cx * cx + 2 * (b / a) * cx * cy + (c / a) * cy * cy;
        CHECK(fw == Approx(-kappa * a - 2 * cx * d - 2 * cy * e).epsilon(1e-9));
    }
}

TEST_CASE("[BA eq 13-14]: the system after eq. 13 gives (kappa, 2 c_x, 2 c_y); nu_i = 0",
          "[para][derivation]") {
    RNG rng(24);
    const ParacatadioptricIntrinsics intr(1.05, 640, -2.0, 1010, 770);
    std::vector<Conic> w;
    for (int k = 0; k < 6; ++k) w.push_back(paracatadioptricLineImage(intr, randomNormal(rng)));
    Matx33d Phi;
    Vec3d Gamma;
    for (int i = 0; i < 3; ++i) {
        Phi(i, 0) = w[i].a();
        Phi(i, 1) = w[i].d();
        Phi(i, 2) = w[i].e();
        Gamma[i] = w[i].f();
    }
    const Vec3d x = -(Phi.inv() * Gamma);
    const double r = intr.rc, f = intr.fc, beta = w[0].b() / w[0].a(), gamma = w[0].c() / w[0].a();
    const double kappa = r * r * f * f + intr.cx * intr.cx + 2 * beta * intr.cx * intr.cy +
                         gamma * intr.cy * intr.cy;
    CHECK(x[0] == Approx(kappa).epsilon(1e-9));
    CHECK(x[1] == Approx(2 * intr.cx).epsilon(1e-9));
    CHECK(x[2] == Approx(2 * intr.cy).epsilon(1e-9));
    // The printed reading (r_c^2 f_c^2, c_x, c_y) is wrong by far.
    CHECK(std::abs(x[1] - intr.cx) > 0.5 * intr.cx);
    CHECK(std::abs(x[0] - r * r * f * f) > 0.5 * r * r * f * f);
    // eq. 14 with the corrected reading: nu_i = [a d e f] . [x; 1] = 0 for i >= 4.
    for (int i = 3; i < 6; ++i) {
        const double nu = w[i].a() * x[0] + w[i].d() * x[1] + w[i].e() * x[2] + w[i].f();
        CHECK(std::abs(nu) < 1e-9 * std::abs(w[i].f()) + 1e-15);
    }
}

TEST_CASE("[BA §5.1] simulation: points on their conics, seeded, arc and noise as asked",
          "[para][simulation]") {
    const ParacatadioptricIntrinsics intr(1.21, 245, 0, 330, 238);
    ParacatadioptricSimulationParams p;
    p.lines = 5;
    p.pointsPerLine = 40;
    p.arcDegrees = 120;
    const auto lines = simulateParacatadioptricLines(intr, p);
    REQUIRE(lines.size() == 5u);
    for (const auto& l : lines) {
        REQUIRE(l.points.size() == 40u);
        for (size_t i = 0; i < l.points.size(); ++i) {
            CHECK(l.points[i] == l.truePoints[i]);
            CHECK(l.conic.sampsonDistance(l.points[i]) < 1e-9);
            // Inside the 180 deg field of view: the ray has z >= 0.
            CHECK(paracatadioptricBackProject(intr, l.points[i])[2] > -1e-9);
        }
        // Consecutive samples are theta / (N - 1) apart on the sphere.
        const Vec3d r0 = paracatadioptricBackProject(intr, l.points[0]),
                    r1 = paracatadioptricBackProject(intr, l.points.back());
        CHECK(std::acos(std::max(-1.0, std::min(1.0, r0.dot(r1)))) ==
              Approx(120 * CV_PI / 180).epsilon(1e-9));
    }
    p.sigma = 2;
    const auto a = simulateParacatadioptricLines(intr, p),
               b = simulateParacatadioptricLines(intr, p);
    double s2 = 0;
    int n = 0;
    for (size_t k = 0; k < a.size(); ++k)
        for (size_t i = 0; i < a[k].points.size(); ++i) {
            CHECK(a[k].points[i] == b[k].points[i]);
            const Point2d e = a[k].points[i] - a[k].truePoints[i];
            s2 += e.dot(e);
            n += 2;
        }
    CHECK(std::sqrt(s2 / n) == Approx(2.0).epsilon(0.1));  // 400 samples of N(0, 4)
    p.fovDegrees = 400;
    CHECK_THROWS_AS(simulateParacatadioptricLines(intr, p), cv::Exception);
}

// SPDX-License-Identifier: Apache-2.0
// The paracatadioptric projection of [BA §2.1, eq 1-5] and its line-images (eq 3-4).
//
// Frames: [BA eq 1] uses a frame with the image y axis not mirrored; ours mirrors it
// (mirrorSign() = -1 for para, [BC eq 2]). A ray (x, y, z) of ours is (x, -y, z) in [BA], a
// normal (n_x, n_y, n_z) is (n_x, -n_y, n_z). With r_c = 1, s_k = 0 this makes
// paracatadioptricLineImage() the conic of LineImage(CameraModel(MODEL_PARA, f_c, c), n).
#include <cmath>

#include "conics/conic_internal.hpp"
#include "opencv2/omnilines/paracatadioptric_calibrator.hpp"

namespace cv {
namespace omnilines {

void ParacatadioptricIntrinsics::validate() const {
    auto bad = [](const char* what) {
        CV_Error(Error::StsBadArg, std::string("ParacatadioptricIntrinsics: ") + what);
    };
    if (!(std::isfinite(rc) && rc > 0)) bad("r_c must be finite and > 0");
    if (!(std::isfinite(fc) && fc > 0)) bad("f_c must be finite and > 0");
    if (!std::isfinite(sk)) bad("s_k must be finite");
    if (!std::isfinite(cx) || !std::isfinite(cy)) bad("the image centre must be finite");
}

Matx33d ParacatadioptricIntrinsics::matrix() const {
    // [BA eq 5]
    return Matx33d(rc * fc, sk, cx, 0, fc / rc, cy, 0, 0, 1);
}

ParacatadioptricIntrinsics ParacatadioptricIntrinsics::fromMatrix(const Matx33d& Hin) {
    for (int i = 0; i < 9; ++i)
        if (!std::isfinite(Hin.val[i]))
            CV_Error(Error::StsBadArg, "ParacatadioptricIntrinsics::fromMatrix: H is not finite");
    if (!(std::abs(Hin(2, 2)) > 0))
        CV_Error(Error::StsBadArg, "ParacatadioptricIntrinsics::fromMatrix: H(2,2) is zero");
    const Matx33d H = Hin * (1.0 / Hin(2, 2));
    const double scale = std::abs(H(0, 0)) + std::abs(H(1, 1)) + 1;
    if (std::abs(H(1, 0)) > 1e-9 * scale || std::abs(H(2, 0)) * scale > 1e-9 ||
        std::abs(H(2, 1)) * scale > 1e-9)
        CV_Error(Error::StsBadArg,
                 "ParacatadioptricIntrinsics::fromMatrix: H must be upper triangular (eq. 5)");
    if (!(H(0, 0) > 0 && H(1, 1) > 0))
        CV_Error(Error::StsBadArg,
                 "ParacatadioptricIntrinsics::fromMatrix: the diagonal of H must be positive");
    ParacatadioptricIntrinsics p;
    p.rc = std::sqrt(H(0, 0) / H(1, 1));
    p.fc = std::sqrt(H(0, 0) * H(1, 1));
    p.sk = H(0, 1);
    p.cx = H(0, 2);
    p.cy = H(1, 2);
    return p;
}

Conic paracatadioptricLineImage(const ParacatadioptricIntrinsics& intr, const Vec3d& normal) {
    intr.validate();
    const double len = norm(normal);
    if (!(len > 0) || !std::isfinite(len))
        CV_Error(Error::StsBadArg,
                 "paracatadioptricLineImage: the normal must be finite, non-zero");
    const double nx = normal[0] / len, ny = -normal[1] / len, nz = normal[2] / len;
    // [BA eq 3] / n_z, then eq. 4.
    const Matx33d Ob(-nz, 0, nx, 0, -nz, ny, nx, ny, nz);
    const Matx33d Hi = intr.matrix().inv();
    return Conic::fromMatrix(Hi.t() * Ob * Hi).normalized();
}

Vec3d paracatadioptricNormal(const ParacatadioptricIntrinsics& intr, const Conic& conic) {
    intr.validate();
    if (!conic.isValid()) CV_Error(Error::StsBadArg, "paracatadioptricNormal: invalid conic");
    const Matx33d H = intr.matrix();
    const Matx33d Ob = H.t() * conic.matrix() * H;  // ~ [-n_z 0 n_x; 0 -n_z n_y; n_x n_y n_z]
    const double nz = 0.5 * (Ob(2, 2) - 0.5 * (Ob(0, 0) + Ob(1, 1)));
    Vec3d n(0.5 * (Ob(0, 2) + Ob(2, 0)), -0.5 * (Ob(1, 2) + Ob(2, 1)), nz);
    const double len = norm(n);
    if (!(len > 0)) return Vec3d(0, 0, 1);
    n *= 1.0 / len;
    if (n[2] < 0) n = -n;
    return n;
}

bool paracatadioptricProject(const ParacatadioptricIntrinsics& intr, const Vec3d& ray,
                             Point2d& pixel) {
    intr.validate();
    const double len = norm(ray);
    if (!(len > 0) || !std::isfinite(len)) return false;
    // [BA eq 1] in Barreto's frame (x, -y, z), then eq. 2.
    const Vec3d xb(ray[0] / len, -ray[1] / len, ray[2] / len + 1);
    if (!(xb[2] > 1e-12)) return false;
    const Vec3d p = intr.matrix() * xb;
    pixel = Point2d(p[0] / p[2], p[1] / p[2]);
    return std::isfinite(pixel.x) && std::isfinite(pixel.y);
}

Vec3d paracatadioptricBackProject(const ParacatadioptricIntrinsics& intr, Point2d pixel) {
    intr.validate();
    if (!(std::isfinite(pixel.x) && std::isfinite(pixel.y)))
        CV_Error(Error::StsBadArg, "paracatadioptricBackProject: the pixel must be finite");
    const Vec3d xb = intr.matrix().inv() * Vec3d(pixel.x, pixel.y, 1);
    // h^-1 of [BA eq 25]: (2 x z, 2 y z, z^2 - x^2 - y^2)
    const Vec3d r(2 * xb[0] * xb[2], 2 * xb[1] * xb[2],
                  xb[2] * xb[2] - xb[0] * xb[0] - xb[1] * xb[1]);
    const Vec3d ours(r[0], -r[1], r[2]);
    return ours * (1.0 / norm(ours));
}

std::string paracatadioptricCalibrationStatusMessage(int status) {
    switch (status) {
        case PARA_CALIB_OK:
            return "ok";
        case PARA_CALIB_TOO_FEW_LINES:
            return "fewer than 3 line-images";
        case PARA_CALIB_BAD_LINE:
            return "a line-image has fewer than 5 distinct points or collinear points";
        case PARA_CALIB_FIT_FAILED:
            return "the conic fits failed (degenerate point sets)";
        case PARA_CALIB_CONSTRUCTION_FAILED:
            return "the geometric construction failed (the line-images do not meet in an "
                   "image centre)";
        case PARA_CALIB_NOT_POSITIVE_DEFINITE:
            return "the image of the absolute conic is not positive definite (the line-images "
                   "are not consistent with a paracatadioptric camera)";
        default:
            return "unknown status " + std::to_string(status);
    }
}

}  // namespace omnilines
}  // namespace cv

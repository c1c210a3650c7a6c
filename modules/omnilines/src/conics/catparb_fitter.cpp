// SPDX-License-Identifier: Apache-2.0
// CATPARB [BA §4] and its baseline DLE [BA §5.4, eq 25-26].
#include "opencv2/omnilines/catparb_fitter.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "conics/conic_internal.hpp"

namespace cv {
namespace omnilines {

using namespace conic_detail;

namespace {

//! b(u, v) of catparb_fitter.hpp: u^T W v as a row in w (eq. 6 order).
Vector6 bilinearRow(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    Vector6 r;
    r << u(0) * v(0), u(0) * v(1) + u(1) * v(0), u(1) * v(1), u(0) * v(2) + u(2) * v(0),
        u(1) * v(2) + u(2) * v(1), u(2) * v(2);
    return r;
}

Eigen::Matrix<double, 3, 6> upsilon(const Eigen::Matrix3d& H) {
    const Eigen::Vector3d h1 = H.col(0), h2 = H.col(1), h3 = H.col(2);
    Eigen::Matrix<double, 3, 6> U;
    // Re(I^T W I) and Im(I^T W I) / 2 for I = h1 + i h2: both circular points (J = conj I).
    U.row(0) = (bilinearRow(h1, h1) - bilinearRow(h2, h2)).transpose();
    U.row(1) = bilinearRow(h1, h2).transpose();
    // G^T W H with G = h1 - i h3, H = h1 + i h3: = h1^T W h1 + h3^T W h3 (real) [corrected eq 22].
    U.row(2) = (bilinearRow(h1, h1) + bilinearRow(h3, h3)).transpose();
    return U;
}

int fitCatparb(const std::vector<Point2d>& raw, const ParacatadioptricIntrinsics& intr,
               Conic* conic) {
    const Conditioning cond = conditioningOf(raw);
    std::vector<Point2d> pts;
    for (const Point2d& p : raw) pts.push_back(cond.apply(p));
    // In conditioned coordinates the calibration is T H_c.
    const Eigen::Matrix3d Hp = toEigen(Matx33d(cond.T() * intr.matrix()));
    Eigen::Matrix<double, 3, 6> U = upsilon(Hp);
    for (int i = 0; i < 3; ++i) U.row(i).normalize();
    // The null space of Upsilon: the last three right singular vectors (eq. 23).
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(U, Eigen::ComputeFullV);
    const Eigen::MatrixXd V0 = svd.matrixV().rightCols(3);
    // eq. 24: the eigenvector of Lambda^T Lambda = V0^T A^T A V0 with the smallest eigenvalue.
    const Eigen::Matrix3d L = V0.transpose() * scatterMatrix(pts) * V0;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(L);
    const Eigen::Vector3d ev = es.eigenvalues();
    if (!(ev(1) > 1e-14 * std::max(ev(2), 1e-300))) return CONIC_FIT_DEGENERATE;
    const Vector6 w = V0 * es.eigenvectors().col(0);
    *conic = cond.unapply(Conic(toCv(w))).normalized();
    return conic->isValid() ? CONIC_FIT_OK : CONIC_FIT_DEGENERATE;
}

int fitDle(const std::vector<Point2d>& raw, const ParacatadioptricIntrinsics& intr, Vec3d* normal) {
    // eq. 25: x_i = h^-1(H_c^-1 x_i) (Barreto's frame), then the perspective plane z = 1.
    const Matx33d Hi = intr.matrix().inv();
    std::vector<Point2d> persp;
    for (const Point2d& p : raw) {
        const Vec3d xb = Hi * Vec3d(p.x, p.y, 1);
        const Vec3d r(2 * xb[0] * xb[2], 2 * xb[1] * xb[2],
                      xb[2] * xb[2] - xb[0] * xb[0] - xb[1] * xb[1]);
        if (!(std::abs(r[2]) > 1e-12 * norm(r))) continue;  // on the horizon: at infinity
        persp.emplace_back(r[0] / r[2], r[1] / r[2]);
    }
    if (countDistinct(persp) < 2) return CONIC_FIT_TOO_FEW_POINTS;
    // eq. 26: the least-squares line of the rows (x, y, 1), on conditioned points.
    const Conditioning cond = conditioningOf(persp);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (const Point2d& p : persp) {
        const Point2d q = cond.apply(p);
        const Eigen::Vector3d row(q.x, q.y, 1);
        M += row * row.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
    if (!(es.eigenvalues()(1) > 1e-14 * es.eigenvalues()(2))) return CONIC_FIT_DEGENERATE;
    const Eigen::Vector3d lc = es.eigenvectors().col(0);
    const Vec3d l = cond.T().t() * Vec3d(lc(0), lc(1), lc(2));  // the line in (x/z, y/z, 1)
    Vec3d n(l[0], -l[1], l[2]);                                 // to our frame
    const double len = norm(n);
    if (!(len > 0) || !std::isfinite(len)) return CONIC_FIT_DEGENERATE;
    n *= 1.0 / len;
    if (n[2] < 0) n = -n;
    *normal = n;
    return CONIC_FIT_OK;
}

void validateParams(const CatParbFitter::Params& p) {
    if (p.method != CATPARB_EIGEN && p.method != CATPARB_DLE)
        CV_Error(Error::StsBadArg, "CatParbFitter: method must be CATPARB_EIGEN or CATPARB_DLE");
    p.intrinsics.validate();
}

class CatParbFitterImpl : public CatParbFitter {
  public:
    explicit CatParbFitterImpl(const Params& p) : params_(p) { validateParams(p); }
    Params getParams() const override { return params_; }
    void setParams(const Params& p) override {
        validateParams(p);
        params_ = p;
    }
    int fit(InputArray pointsArr, Conic& conic, Vec3d& normal) const override {
        const std::vector<Point2d> pts = readPoints(pointsArr, "CatParbFitter");
        const int distinct = countDistinct(pts);
        if (distinct < 2) return CONIC_FIT_TOO_FEW_POINTS;
        // CATPARB fits the conic and reads the normal off it; DLE fits the normal and draws
        // its conic.
        const bool eigen = params_.method == CATPARB_EIGEN;
        Conic c;
        Vec3d n;
        const int s =
            eigen ? fitCatparb(pts, params_.intrinsics, &c) : fitDle(pts, params_.intrinsics, &n);
        if (s != CONIC_FIT_OK) return s;
        if (eigen)
            n = paracatadioptricNormal(params_.intrinsics, c);
        else
            c = paracatadioptricLineImage(params_.intrinsics, n);
        conic = c;
        normal = n;
        return CONIC_FIT_OK;
    }

  private:
    Params params_;
};

}  // namespace

Matx<double, 3, 6> catparbConstraintMatrix(const ParacatadioptricIntrinsics& intr) {
    intr.validate();
    const Eigen::Matrix<double, 3, 6> U = upsilon(toEigen(intr.matrix()));
    Matx<double, 3, 6> out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 6; ++j) out(i, j) = U(i, j);
    return out;
}

void CatParbFitter::Params::read(const FileNode& fn) {
    if (fn.empty()) return;
    if (!fn["method"].empty()) method = static_cast<int>(fn["method"]);
    const FileNode in = fn["intrinsics"];
    if (!in.empty()) {
        intrinsics.rc = static_cast<double>(in["r_c"]);
        intrinsics.fc = static_cast<double>(in["f_c"]);
        intrinsics.sk = static_cast<double>(in["s_k"]);
        intrinsics.cx = static_cast<double>(in["c_x"]);
        intrinsics.cy = static_cast<double>(in["c_y"]);
    }
}

void CatParbFitter::Params::write(FileStorage& fs) const {
    fs << "method" << method << "intrinsics"
       << "{"
       << "r_c" << intrinsics.rc << "f_c" << intrinsics.fc << "s_k" << intrinsics.sk << "c_x"
       << intrinsics.cx << "c_y" << intrinsics.cy << "}";
}

Ptr<CatParbFitter> CatParbFitter::create(const Params& params) {
    return makePtr<CatParbFitterImpl>(params);
}

}  // namespace omnilines
}  // namespace cv

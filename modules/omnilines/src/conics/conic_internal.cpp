// SPDX-License-Identifier: Apache-2.0
// Data conditioning and design matrices for the conic fitters [BA §2.2].
#include "conics/conic_internal.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

namespace cv {
namespace omnilines {
namespace conic_detail {

Conic Conditioning::unapply(const Conic& c) const {
    const Matx33d t = T();
    return Conic::fromMatrix(t.t() * c.matrix() * t);
}

static Conditioning fromSums(double n, Point2d sum, const std::vector<const Point2d*>& pts) {
    Conditioning c;
    if (n <= 0) return c;
    c.mean = sum * (1.0 / n);
    double dist = 0;
    for (const Point2d* p : pts) dist += std::hypot(p->x - c.mean.x, p->y - c.mean.y);
    dist /= n;
    c.scale = dist > 0 ? std::sqrt(2.0) / dist : 1.0;
    return c;
}

Conditioning conditioningOf(const std::vector<Point2d>& points) {
    std::vector<const Point2d*> pts;
    Point2d sum;
    for (const Point2d& p : points) {
        pts.push_back(&p);
        sum += p;
    }
    return fromSums(static_cast<double>(pts.size()), sum, pts);
}

Conditioning conditioningOf(const std::vector<std::vector<Point2d> >& sets) {
    std::vector<const Point2d*> pts;
    Point2d sum;
    for (const auto& s : sets)
        for (const Point2d& p : s) {
            pts.push_back(&p);
            sum += p;
        }
    return fromSums(static_cast<double>(pts.size()), sum, pts);
}

Matrix6 scatterMatrix(const std::vector<Point2d>& points) {
    Matrix6 S = Matrix6::Zero();
    for (const Point2d& p : points) {
        const Vector6 r = designRow(p.x, p.y);
        S.selfadjointView<Eigen::Upper>().rankUpdate(r);
    }
    return S.selfadjointView<Eigen::Upper>();
}

Matrix6 taubinMatrix(const std::vector<Point2d>& points) {
    Matrix6 N = Matrix6::Zero();
    for (const Point2d& p : points) {
        const Vector6 rx = designRowDx(p.x, p.y), ry = designRowDy(p.x, p.y);
        N.selfadjointView<Eigen::Upper>().rankUpdate(rx);
        N.selfadjointView<Eigen::Upper>().rankUpdate(ry);
    }
    return N.selfadjointView<Eigen::Upper>();
}

std::vector<Point2d> readPoints(InputArray points, const char* who) {
    std::vector<Point2d> out;
    if (points.empty()) return out;
    Mat m = points.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        CV_Error(Error::StsBadArg, std::string(who) + ": points must be CV_32F or CV_64F");
    if (m.channels() == 2) {
        if (m.rows != 1 && m.cols != 1)
            CV_Error(Error::StsBadArg, std::string(who) + ": 2-channel points must be 1xN or Nx1");
        m = m.reshape(1, static_cast<int>(m.total()));
    } else if (!(m.channels() == 1 && m.cols == 2)) {
        CV_Error(Error::StsBadArg, std::string(who) + ": points must be Nx2 or 2-channel");
    }
    Mat d;
    m.convertTo(d, CV_64F);
    out.reserve(d.rows);
    for (int i = 0; i < d.rows; ++i) {
        const Point2d p(d.at<double>(i, 0), d.at<double>(i, 1));
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            CV_Error(Error::StsBadArg,
                     std::string(who) + ": point " + std::to_string(i) + " is not finite");
        out.push_back(p);
    }
    return out;
}

int countDistinct(const std::vector<Point2d>& points) {
    std::vector<Point2d> s(points);
    std::sort(s.begin(), s.end(), [](const Point2d& a, const Point2d& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    int n = 0;
    for (size_t i = 0; i < s.size(); ++i)
        if (i == 0 || s[i] != s[i - 1]) ++n;
    return n;
}

bool pointsAreCollinear(const std::vector<Point2d>& points) {
    if (points.size() < 3) return true;
    Point2d m;
    for (const Point2d& p : points) m += p;
    m *= 1.0 / points.size();
    double sxx = 0, sxy = 0, syy = 0;
    for (const Point2d& p : points) {
        const Point2d q = p - m;
        sxx += q.x * q.x;
        sxy += q.x * q.y;
        syy += q.y * q.y;
    }
    // Eigenvalues of the 2x2 scatter: collinear when the small one vanishes against the large.
    const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
    const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double big = tr / 2 + disc, small = std::max(0.0, tr / 2 - disc);
    return !(big > 0) || small <= 1e-20 * big;
}

std::vector<double> realPolynomialRoots(std::vector<double> p) {
    double big = 0;
    for (double c : p) big = std::max(big, std::abs(c));
    while (p.size() > 1 && std::abs(p.back()) <= 1e-13 * big) p.pop_back();
    std::vector<double> roots;
    const int n = static_cast<int>(p.size()) - 1;
    if (n < 1) return roots;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) C(0, i) = -p[n - 1 - i] / p[n];
    for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    for (int i = 0; i < n; ++i) {
        const std::complex<double> z = es.eigenvalues()(i);
        if (!(std::abs(z.imag()) <= 1e-6 * (1 + std::abs(z.real())))) continue;
        // Newton polish of the real root on the original polynomial.
        double t = z.real();
        for (int it = 0; it < 4; ++it) {
            double v = 0, dv = 0;
            for (int k = n; k >= 0; --k) {
                dv = dv * t + v;
                v = v * t + p[k];
            }
            if (!(dv != 0)) break;
            const double nt = t - v / dv;
            if (!std::isfinite(nt) || std::abs(nt - t) > 1e-3 * (1 + std::abs(t))) break;
            t = nt;
        }
        roots.push_back(t);
    }
    return roots;
}

bool smallestGeneralizedEigenvector(const Eigen::MatrixXd& M, const Eigen::MatrixXd& N,
                                    Eigen::VectorXd* x, double* value) {
    // N = L L^T, then L^-1 M L^-T y = lambda y (symmetric), x = L^-T y.
    Eigen::LLT<Eigen::MatrixXd> llt(N);
    if (llt.info() != Eigen::Success) return false;
    const Eigen::MatrixXd L = llt.matrixL();
    const double diagMin = L.diagonal().cwiseAbs().minCoeff(),
                 diagMax = L.diagonal().cwiseAbs().maxCoeff();
    if (!(diagMin > 1e-12 * diagMax)) return false;
    Eigen::MatrixXd Y = llt.matrixL().solve(M);
    Eigen::MatrixXd W = llt.matrixL().solve(Y.transpose()).transpose();
    W = 0.5 * (W + W.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(W);
    if (es.info() != Eigen::Success) return false;
    Eigen::VectorXd y = es.eigenvectors().col(0);
    *x = llt.matrixL().transpose().solve(y);
    if (!x->allFinite()) return false;
    if (value) *value = es.eigenvalues()(0);
    return true;
}

}  // namespace conic_detail
}  // namespace omnilines
}  // namespace cv

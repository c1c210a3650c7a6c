// SPDX-License-Identifier: Apache-2.0
// ParacatadioptricCalibrator [BA §3]: joint line-image fit, then the construction of Table 1.
#include <cmath>

#include "conics/conic_fitting_internal.hpp"
#include "conics/para_internal.hpp"
#include "opencv2/omnilines/paracatadioptric_calibrator.hpp"

namespace cv {
namespace omnilines {

using namespace conic_detail;

void ParacatadioptricCalibrator::Params::read(const FileNode& fn) {
    if (fn.empty()) return;
    if (!fn["zero_skew"].empty()) zeroSkew = static_cast<int>(fn["zero_skew"]) != 0;
    if (!fn["aspect_ratio"].empty()) aspectRatio = static_cast<double>(fn["aspect_ratio"]);
    if (!fn["max_iterations"].empty()) maxIterations = static_cast<int>(fn["max_iterations"]);
    if (!fn["tolerance"].empty()) tolerance = static_cast<double>(fn["tolerance"]);
    if (!fn["closed_form_start"].empty())
        closedFormStart = static_cast<int>(fn["closed_form_start"]) != 0;
}

void ParacatadioptricCalibrator::Params::write(FileStorage& fs) const {
    fs << "zero_skew" << static_cast<int>(zeroSkew) << "aspect_ratio" << aspectRatio
       << "max_iterations" << maxIterations << "tolerance" << tolerance << "closed_form_start"
       << static_cast<int>(closedFormStart);
}

static void validateParams(const ParacatadioptricCalibrator::Params& p) {
    if (!std::isfinite(p.aspectRatio) || p.aspectRatio < 0)
        CV_Error(Error::StsBadArg,
                 "ParacatadioptricCalibrator: aspectRatio must be finite and > 0 (0: unknown)");
    if (p.maxIterations < 1)
        CV_Error(Error::StsBadArg, "ParacatadioptricCalibrator: maxIterations must be >= 1");
    if (!(p.tolerance > 0) || !std::isfinite(p.tolerance))
        CV_Error(Error::StsBadArg, "ParacatadioptricCalibrator: tolerance must be > 0");
}

class ParacatadioptricCalibratorImpl : public ParacatadioptricCalibrator {
  public:
    explicit ParacatadioptricCalibratorImpl(const Params& p) : params_(p) { validateParams(p); }
    Params getParams() const override { return params_; }
    void setParams(const Params& p) override {
        validateParams(p);
        params_ = p;
    }
    int calibrate(InputArrayOfArrays lines, ParacatadioptricCalibration& result) const override;

  private:
    Params params_;
};

Ptr<ParacatadioptricCalibrator> ParacatadioptricCalibrator::create(const Params& params) {
    return makePtr<ParacatadioptricCalibratorImpl>(params);
}

int ParacatadioptricCalibratorImpl::calibrate(InputArrayOfArrays linesArr,
                                              ParacatadioptricCalibration& result) const {
    std::vector<std::vector<Point2d> > raw;
    if (!linesArr.empty()) {
        const int K = static_cast<int>(linesArr.total());
        for (int k = 0; k < K; ++k)
            raw.push_back(readPoints(linesArr.getMat(k), "ParacatadioptricCalibrator"));
    }
    if (raw.size() < 3) return PARA_CALIB_TOO_FEW_LINES;
    for (const auto& l : raw)
        if (checkPointSet(l) != CONIC_FIT_OK) return PARA_CALIB_BAD_LINE;
    // One isotropic conditioning for all lines keeps the structure of eq. 10.
    const Conditioning cond = conditioningOf(raw);
    std::vector<std::vector<Point2d> > pts(raw.size());
    std::vector<para_detail::LineData> data;
    for (size_t k = 0; k < raw.size(); ++k) {
        for (const Point2d& p : raw[k]) pts[k].push_back(cond.apply(p));
        data.push_back(para_detail::makeLineData(pts[k]));
    }
    const double rc = params_.aspectRatio > 0 ? std::sqrt(params_.aspectRatio) : 0.0;
    para_detail::JointFitResult fit;
    bool ok = false;
    if (params_.zeroSkew && rc > 0) {
        ok = para_detail::fitSkewlessKnownAspect(data, rc, params_.maxIterations, params_.tolerance,
                                                 &fit);
    } else {
        std::vector<Vector6> start(raw.size());
        for (size_t k = 0; k < raw.size(); ++k)
            if (fitAms(pts[k], &start[k]) != CONIC_FIT_OK) return PARA_CALIB_FIT_FAILED;
        ok = para_detail::fitGeneral(data, start, params_.zeroSkew, rc, params_.closedFormStart,
                                     params_.maxIterations, params_.tolerance, &fit);
    }
    if (!ok) return PARA_CALIB_FIT_FAILED;
    // Table 1 on the estimated conics (conditioned coordinates).
    std::vector<Eigen::Matrix3d> C;
    for (const Vector6& w : fit.conics) C.push_back(toEigen(Conic(toCv(w)).matrix()));
    Eigen::Matrix3d H, W;
    Eigen::Vector3d O;
    const int status = para_detail::constructCalibrationConditioned(C, &H, &O, &W);
    if (status != PARA_CALIB_OK) return status;
    const Matx33d Ti = cond.Tinv();
    ParacatadioptricCalibration out;
    try {
        out.intrinsics = ParacatadioptricIntrinsics::fromMatrix(Ti * toCv(H));
    } catch (const cv::Exception&) {
        return PARA_CALIB_NOT_POSITIVE_DEFINITE;
    }
    const Vec3d o = Ti * Vec3d(O(0), O(1), O(2));
    out.imageCenter = Point2d(o[0] / o[2], o[1] / o[2]);
    out.absoluteConic = cond.unapply(Conic::fromMatrix(toCv(W))).normalized();
    double sum2 = 0;
    size_t n = 0;
    for (size_t k = 0; k < raw.size(); ++k) {
        const Conic c = cond.unapply(Conic(toCv(fit.conics[k]))).normalized();
        out.conics.push_back(c);
        for (const Point2d& p : raw[k]) {
            const double d = c.distance(p);
            sum2 += std::isfinite(d) ? d * d : c.sampsonDistance(p) * c.sampsonDistance(p);
            ++n;
        }
    }
    out.rmsDistance = std::sqrt(sum2 / std::max<size_t>(n, 1));
    out.iterations = fit.iterations;
    out.converged = fit.converged;
    result = out;
    return PARA_CALIB_OK;
}

}  // namespace omnilines
}  // namespace cv

// SPDX-License-Identifier: Apache-2.0
// A camera fitted to the pixels of detected line-images by variable projection, shared by
// fitRadialDistortion() and estimateHyperFocal(): the camera (r_vl, optionally the hyper focal,
// the principal point and radial distortion terms) is the variable of NLopt's BOBYQA; at each
// camera every line-image's normal is the minimiser of its squared first-order distances
// [BC eq 11, 21-22] (detection::fitNormal(), re-weighted to the geometric distance), so the cost
// is a function of the camera alone.
#ifndef OMNILINES_SRC_CALIBRATION_CAMERA_PIXEL_FIT_HPP
#define OMNILINES_SRC_CALIBRATION_CAMERA_PIXEL_FIT_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <vector>

namespace cv {
namespace omnilines {
namespace pixelfit {

//! Pixels per line-image at most (evenly subsampled along its inliers).
const size_t kMaxPointsPerLine = 200;
//! Every kHeldOutStride-th pixel of a line-image is held out of the fits.
const size_t kHeldOutStride = 5;
//! Returned for a camera outside the domain (a fold, a pixel outside the model's image).
const double kInvalidCost = 1e30;

//! The pixels of one line-image (indices into Problem::x, y): fitted, and held out.
struct FitLine {
    std::vector<int> train, held;
};

struct Problem {
    int model = 0;
    double f = 0;  //!< the hyper focal (the start with withFocal)
    std::vector<float> x, y;
    std::vector<FitLine> lines;
    double R0 = 0;
    Point2d pp0;
    bool withFocal = false;  //!< the hyper focal is a variable (estimateHyperFocal())
    bool withPP = false;
    int terms = 0;
    //! Index in x of log(f / f0), of the point's offset and of d_1.
    int focalIndex() const { return 1; }
    int pointIndex() const { return withFocal ? 2 : 1; }
    int termIndex() const { return pointIndex() + (withPP ? 2 : 0); }
    int size() const { return termIndex() + terms; }
};

struct Camera {
    double R = 0, f = 0;
    Point2d pp;
    std::vector<double> d;
};

//! x = (R / R0, [log(f / f0)], [u0 - u0', v0 - v0'], d_1..d_N).
Camera unpack(const Problem& P, const double* x);

/** Sum of squared first-order distances over the training pixels (or, with @p heldOut, over
    the held-out pixels with the normals fitted to the training ones); the residuals and each
    line's normal when asked. False when the camera is invalid for these pixels. */
bool evaluate(const Problem& P, const Camera& c, bool heldOut, double& sum, size_t& count,
              std::vector<double>* residuals = nullptr, std::vector<Vec3d>* normals = nullptr);

struct Solution {
    std::vector<double> x;
    double trainMse = 0, heldMse = 0;
    bool ok = false;
    Mat covariance;  //!< of x, from the Gauss-Newton Hessian
};

/** The minimum of the training cost from @p start (P.size() numbers) and, with
    @p covariance, its covariance; at most @p maxEvaluations cost evaluations. */
Solution solve(const Problem& P, std::vector<double> start, bool covariance = true,
               int maxEvaluations = 3000);

//! The correlation of the variables @p a and @p b of the covariance @p C.
double correlation(const Mat& C, int a, int b);

/** The pixels of the detections' line-images within 0.98 of the model's largest fitted radius
    at the start (P.model, P.f; ModelEval::maxFitRadius()), at most kMaxPointsPerLine per
    line-image, every kHeldOutStride-th held out; line-images with fewer than 2 kHeldOutStride
    such pixels are left out. P.R0 and P.pp0 become the medians of the detections' r_vl and
    principal points. */
void gatherPixels(const std::vector<DetectionResult>& detections, Problem& P);

}  // namespace pixelfit
}  // namespace omnilines
}  // namespace cv

#endif

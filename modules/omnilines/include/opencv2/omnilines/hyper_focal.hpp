// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_HYPER_FOCAL_HPP
#define OPENCV_OMNILINES_HYPER_FOCAL_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <string>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

/** @brief The focal f of a hypercatadioptric camera from three edge points of one line-image and
their image gradients [BC App. B, eq 45].

At an edge point the image gradient is normal to the line-image, so (∇I_x, ∇I_y) is parallel to
the gradient of n . (x, s y, -alpha(r)) [BC eq 23]; three such points make a 3x3 linear system in n
whose determinant vanishes: sum_i w_i alpha'(r_i) / r_i = 0 [BC eq 41], with
w_1 = (∇I_x2 ∇I_y3 - ∇I_x3 ∇I_y2)(x_1 ∇I_y1 - y_1 ∇I_x1) and cyclically [BC eq 42-44]. For the hyper
model alpha'(r) / r = f / (r_vl sqrt(r^2 + f^2)), so r_vl (and the mirror's chi) drop out:
sum_i w_i / sqrt(r_i^2 + f^2) = 0 [BC eq 45], one equation in f alone. It is solved here by
bracketing its sign changes on a logarithmic grid of [fMin, fMax] and bisection, not through the
bi-quartic of [BC eq 46-51] (whose coefficients the text conversion garbled); the derivation is
in doc/derivations/hyper-focal.md.

@param centred three points relative to the principal point (pixels).
@param gradients their image gradients (any scale, any sign per point: each w_i changes sign with
       all the others when one gradient does).
@param fMin, fMax the search interval of f (pixels), 0 < fMin < fMax.
@param[out] roots every root in the interval, increasing.
@return the number of roots.
@throws cv::Exception (StsBadArg) for other than three points or gradients, or a bad interval. */
CV_EXPORTS_W int hyperFocalFromGradients(const std::vector<Point2d>& centred,
                                         const std::vector<Point2d>& gradients, double fMin,
                                         double fMax, CV_OUT std::vector<double>& roots);

//! What estimateHyperFocal() found.
struct CV_EXPORTS_W_SIMPLE HyperFocalFit {
    CV_PROP_RW double hyperFocal = 0;       //!< f of [BC Table 2], pixels (0: not estimated)
    CV_PROP_RW double hyperFocalSigma = 0;  //!< its standard deviation, pixels
    CV_PROP_RW double xi = 0;               //!< cos(chi) = f / sqrt(r_vl^2 + f^2)
    CV_PROP_RW double rvl = 0;              //!< r_vl refined with f, pixels
    CV_PROP_RW double rvlSigma = 0;         //!< its standard deviation, pixels
    CV_PROP_RW double rvlCorrelation = 0;   //!< correlation of f with r_vl at the minimum
    /** False when the line-images do not fix f: its sd above a fifth of it, or the minimum at
        the bound of the search (a factor 8 from the seed). A hyperbolic mirror close to a
        parabolic one (xi near 1) has line-images that fit any large f within their noise. */
    CV_PROP_RW bool determined = false;
    CV_PROP_RW Point2d principalPoint;       //!< refined (or kept, see principalPointRefined)
    CV_PROP_RW Point2d principalPointSigma;  //!< standard deviations (0 when kept)
    CV_PROP_RW bool principalPointRefined = false;
    //! The median over triples of edge points of hyperFocalFromGradients() (0: no triple had
    //! exactly one root, or no images were given), and the triples that gave it.
    CV_PROP_RW double gradientSeed = 0;
    CV_PROP_RW int gradientTriples = 0;
    //! The f of the best camera of a scan of xi in [0.2, 0.98] (r_vl refined at each).
    CV_PROP_RW double scanSeed = 0;
    //! RMS of the first-order distance of the line-images' pixels at the fit (pixels).
    CV_PROP_RW double rms = 0;
    CV_PROP_RW int lineCount = 0;   //!< line-images used
    CV_PROP_RW int pointCount = 0;  //!< their pixels used
    //! One line on the outcome: what was estimated from what, or why nothing could be.
    CV_PROP_RW std::string status;
    //! The fitted hyper camera: r_vl, principal point and f.
    CV_WRAP CameraModel camera() const;
};

/** @brief The hyper focal f, r_vl and (optionally) the principal point of a hypercatadioptric
camera from detected line-images, when f is not known [BC §4.1 (c), App. B].

1. Seeds: the median of hyperFocalFromGradients() over triples of inlier pixels spread along each
   line-image (gradients by a Sobel filter of @p images), and a scan of xi = cos(chi) over
   [0.2, 0.98] with r_vl refined at each (the line-images' own fit); the seed with the lower cost
   starts
2. the joint refinement of (r_vl, f, [principal point]) on the line-images' pixels, every
   line-image's normal the exact minimiser at each camera (NLopt BOBYQA, as fitRadialDistortion()),
   with the standard deviations of the Gauss-Newton Hessian.
The detections may come from any model with an r_vl (a parabolic detection is a good start: the
hyper model tends to it as f grows); only their inliers, r_vl and principal points are used.

@param detections detections of one camera (same image size), each with its line-images.
@param images the grey images of the detections, in order, for the gradient seed; may be empty
       (then only the scan seeds the fit).
@param refinePrincipalPoint refine the principal point too (else it stays the detections').
@param[out] fit the result; fit.hyperFocal is 0 with fewer than 3 line-images or when the fit
       fails, and fit.status says why.
@throws cv::Exception (StsBadArg) for no detections, a detection with nothing found, detections
       of different image sizes, or images that do not match the detections. */
CV_EXPORTS_W void estimateHyperFocal(const std::vector<DetectionResult>& detections,
                                     InputArrayOfArrays images, bool refinePrincipalPoint,
                                     CV_OUT HyperFocalFit& fit);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif

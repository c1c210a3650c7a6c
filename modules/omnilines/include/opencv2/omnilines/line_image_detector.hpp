// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_LINE_IMAGE_DETECTOR_HPP
#define OPENCV_OMNILINES_LINE_IMAGE_DETECTOR_HPP

#include <opencv2/core.hpp>
#include <opencv2/omnilines/camera_description.hpp>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/minimal_solvers.hpp>
#include <vector>

namespace cv {
namespace omnilines {

//! @addtogroup omnilines
//! @{

//! One line-image found by LineImageDetector.
struct CV_EXPORTS_W_SIMPLE DetectedLineImage {
    /** Unit normal of the plane through the viewpoint and the 3D line, in the camera frame of
        CameraModel (x right, y down, z along the axis). The sign is chosen with n_z >= 0. */
    CV_PROP_RW Vec3d normal;
    //! The edge pixels (u, v) that support the line-image, in the order of their edge chain.
    CV_PROP_RW std::vector<Point2f> inliers;
    /** r_vl fitted to this line-image alone (pixels): the r_vl whose best line-image through
        the inliers has the smallest residual. Poorly conditioned for nearly radial lines. */
    CV_PROP_RW double rvl = 0;
    //! RMS of the first-order geometric distance of the inliers to the curve, pixels, under the
    //! final calibration of DetectionResult.
    CV_PROP_RW double residual = 0;
    //! Angle (degrees) between the extreme inlier rays on the plane's great circle.
    CV_PROP_RW double extentDegrees = 0;
    //! Index of the edge chain the line-image came from (see LineImageDetector::getEdgeChains).
    CV_PROP_RW int chain = -1;
    //! True when the line-image took part in the estimation of r_vl (a kappa-selected chain).
    CV_PROP_RW bool usedForCalibration = false;
};

//! How the valid image area was obtained (ValidArea::source).
enum ValidAreaSource {
    VALID_AREA_AUTOMATIC = 0,      //!< found from the image: borders and dark surround
    VALID_AREA_MASK = 1,           //!< the given mask, non-zero = valid
    VALID_AREA_MASK_INVERTED = 2,  //!< the given mask, zero = valid
};

//! Polarity of a user mask (LineImageDetector::Params::maskPolarity).
enum MaskPolarity {
    MASK_POLARITY_AUTO = 0,     //!< decided from the image: the valid side holds the scene
    MASK_NONZERO_IS_VALID = 1,  //!< non-zero pixels are valid
    MASK_ZERO_IS_VALID = 2,     //!< zero pixels are valid (the toolbox's .pbm masks)
};

/** @brief The valid image area of a detection: where edges may feed line-images.

The outer border is the lens circle of a fisheye or the mirror rim of a catadioptric camera, the
inner occlusion the camera's own reflection; both are circles about (nearly) the principal point,
found from the image's edges (and given masks are used as they are). The area is the annulus
between them (the frame where there is no outer border), without the dark surround, shrunk by
marginPx. */
struct CV_EXPORTS_W_SIMPLE ValidArea {
    CV_PROP_RW int source = VALID_AREA_AUTOMATIC;  //!< a ValidAreaSource
    CV_PROP_RW bool outerFound = false;            //!< a circular outer border was found
    CV_PROP_RW Point2d outerCentre;                //!< its centre, pixels
    CV_PROP_RW double outerRadius = 0;             //!< its radius, pixels
    CV_PROP_RW bool innerFound = false;            //!< an inner occlusion was found
    CV_PROP_RW Point2d innerCentre;                //!< its centre, pixels
    CV_PROP_RW double innerRadius = 0;             //!< its radius, pixels
    CV_PROP_RW double marginPx = 0;                //!< the shrink margin, pixels
    CV_PROP_RW double validFraction = 0;           //!< share of the image's pixels that are valid
};

/** @brief Why candidates were not reported as line-images, counted by reason, in one detect().
Each candidate is counted once, at the first test it fails. */
struct CV_EXPORTS_W_SIMPLE RejectionCounts {
    //! Edge chains that were circles about the principal point (rims and rings of the mirror).
    CV_PROP_RW int concentricChains = 0;
    //! Candidates whose plane is (nearly) perpendicular to the axis: a circle about the
    //! principal point, in practice the rim, the occlusion or a ring [BC eq 10 with n = z];
    //! and line-images near a border that a circle about its centre fits as well
    //! (Params::rejectBorderRings).
    CV_PROP_RW int concentric = 0;
    //! Curved contours that only locally fit a line-image: the residual grows along the arc.
    CV_PROP_RW int curved = 0;
    //! Candidates with too few inliers or too small an extent on their great circle.
    CV_PROP_RW int tooShort = 0;
    //! Line-images whose own r_vl disagreed with the consensus: not used for r_vl.
    CV_PROP_RW int rvlOutliers = 0;
};

/** @brief What LineImageDetector::detect() found in one image.

The inputs (model, principal point, hyper focal) are repeated here so that the result describes
a complete camera: camera() returns it.
*/
struct CV_EXPORTS_W_SIMPLE DetectionResult {
    CV_PROP_RW int model = MODEL_EQUIANGULAR;  //!< CameraModelType
    CV_PROP_RW Size imageSize;                 //!< size of the input image
    CV_PROP_RW Point2d principalPoint;         //!< the principal point used, pixels
    CV_PROP_RW double hyperFocal = 0;          //!< the hyper focal used (MODEL_HYPER), else 0
    //! The radial distortion terms of the camera detected with (CameraDescription::distortion);
    //! empty for the ideal model.
    CV_PROP_RW std::vector<double> distortion;
    //! The estimated r_vl in pixels (after refinement when it succeeded); 0 if nothing was found.
    CV_PROP_RW double rvl = 0;
    //! Median of the per-line-image r_vl of the RANSAC stage @cite BermudezCameo2015 §5.
    CV_PROP_RW double rvlMedian = 0;
    //! True when the joint refinement converged and its r_vl was used.
    CV_PROP_RW bool refined = false;
    //! The model's own parameter for rvl (CameraModel::nativeParameter()), 0 if rvl is 0.
    CV_PROP_RW double nativeParameter = 0;
    //! Sphere-model xi (CameraModel::xi()), 0 if rvl is 0.
    CV_PROP_RW double xi = 0;
    //! The line-images, longest first.
    CV_PROP_RW std::vector<DetectedLineImage> lines;
    CV_PROP_RW int chainCount = 0;            //!< edge chains after splitting
    CV_PROP_RW int selectedChainCount = 0;    //!< chains kept by the kappa selection
    CV_PROP_RW int calibrationLineCount = 0;  //!< line-images r_vl was estimated from
    /** Standard deviation of rvl (pixels): the spread of the line-images' own r_vl about the
        consensus, each weighted by the information it carries (see doc/detector.md). */
    CV_PROP_RW double rvlSigma = 0;
    CV_PROP_RW ValidArea validArea;       //!< the valid image area that was used
    CV_PROP_RW RejectionCounts rejected;  //!< what was not reported, by reason
    /** The factor from the working resolution to the image's (1 when the detection ran on the
        image itself, 2^k on a pyramid level chosen for sharp edges). */
    CV_PROP_RW double workingScale = 1;

    //! True when at least one line-image was found and rvl is valid.
    CV_WRAP bool found() const { return rvl > 0 && !lines.empty(); }
    /** @brief The calibrated camera: model, rvl, principal point, hyper focal, distortion.
        @throws cv::Exception if nothing was found (rvl is 0). */
    CV_WRAP CameraModel camera() const;
};

/** @brief Finds line-images and r_vl in one uncalibrated omnidirectional image
@cite BermudezCameo2015 §5, Fig. 13, Algorithm 1.

The pipeline:
1. Canny edges on a slightly blurred image, with its Sobel gradients;
2. the valid image area: a given mask, or found automatically (the dark surround of fisheye and
   catadioptric images is removed, and the camera's own reflection around the principal point
   when it shows as a dark hole), eroded by a margin so that the rim never yields edges;
3. connected edge chains with a low-pass filtered gradient orientation, split where the
   orientation jumps; chains that are circles about the principal point are dropped;
4. kappa selection: kappa = chain size * angle covered about the principal point; the chains with
   the largest kappa that make up kappaFraction of the total are kept;
5. per chain (cv::parallel_for_, one seeded generator per chain), RANSAC with a minimal solver
   (solveLineImageThreePoints() or solveLineImageTwoPointsGradients()), the dynamic threshold
   of @cite BermudezCameo2015 Fig. 15, repeated while the chain still holds a line-image;
6. r_vl = median over the line-images, then a joint robust refinement of r_vl and all normals
   (NLopt), then re-extraction of the line-images of every chain with the refined calibration,
   and the pieces of one line-image spread over several chains joined.

Results depend only on the image, the inputs and Params (seed included), not on the number of
threads. An instance keeps its buffers between calls, so reuse one instance for video.
*/
class CV_EXPORTS_W LineImageDetector : public Algorithm {
  public:
    //! Settings of the detector; every field has a working default for 0.5-2 Mpx images.
    struct CV_EXPORTS_W_SIMPLE Params {
        CV_WRAP Params() {}

        // Edges
        CV_PROP_RW double blurSigma = 1.0;     //!< Gaussian blur before Sobel/Canny (0: none)
        CV_PROP_RW double cannyLow = 20;       //!< Canny low threshold on the L2 Sobel magnitude
        CV_PROP_RW double cannyHigh = 40;      //!< Canny high threshold
        CV_PROP_RW int orientationWindow = 3;  //!< half width of the orientation low-pass filter
        CV_PROP_RW double splitAngleDegrees = 25;  //!< split a chain where its orientation turns
                                                   //!< more than this over 2 windows
        CV_PROP_RW int minChainLength = 16;        //!< shorter chains are dropped (pixels)
        // Valid area
        CV_PROP_RW int maskMargin = 5;  //!< edges closer than this to the valid-area border go
        //! Polarity of a given mask: a MaskPolarity (MASK_POLARITY_AUTO decides from the image).
        CV_PROP_RW int maskPolarity = MASK_POLARITY_AUTO;
        /** Find the outer border (lens circle, mirror rim) and the inner occlusion from the
            image's edges and exclude them (without a mask). */
        CV_PROP_RW bool findBorders = true;
        CV_PROP_RW double darkThreshold = 0;  //!< automatic area: grey level of the surround
                                              //!< (0: chosen from the image)
        CV_PROP_RW bool rejectConcentricChains = true;  //!< drop circles about the principal point
        /** Reject line-images near the outer border or the inner occlusion that a circle about
            that border's centre fits as well as their line-image: rings of the rim, its bright
            band, the camera's reflection (counted in RejectionCounts::concentric). */
        CV_PROP_RW bool rejectBorderRings = true;
        /** Candidates whose plane is within this angle (degrees) of perpendicular to the axis
            are rejected: their image is (nearly) a circle about the principal point, the rim,
            the occlusion or a ring of the mirror in practice. 0 keeps them. */
        CV_PROP_RW double concentricTiltDegrees = 4;
        /** Candidates whose residual along the arc has a systematic (cubic) part above this
            (pixels) are curved contours that only locally fit a line-image: rejected. 0 keeps
            them. */
        CV_PROP_RW double maxSystematicResidualPx = 0.2;
        // Kappa selection
        CV_PROP_RW double kappaFraction = 1.0;  //!< share of accumulated kappa kept
        // RANSAC
        CV_PROP_RW int solver = SOLVER_3PT;  //!< a MinimalSolverType
        //! The focal f of MODEL_HYPER for the shorthand forms of detect() that take a model id.
        //! A camera is described by CameraDescription (which carries its own hyperFocal); this
        //! field is read only when the description's is 0, and is kept for those shorthands.
        CV_PROP_RW double hyperFocal = 0;
        CV_PROP_RW int ransacIterations = 150;   //!< attempts per extracted line-image (at most)
        CV_PROP_RW double thresholdPx = 1.5;     //!< delta_px of @cite BermudezCameo2015 Fig. 15
        CV_PROP_RW int minInliers = 30;          //!< fewer inliers: not a line-image
        CV_PROP_RW double minExtentDegrees = 8;  //!< smaller angle on the great circle: dropped
        CV_PROP_RW int maxLinesPerChain = 6;     //!< line-images extracted from one chain at most
        /** A prior range for r_vl (pixels): RANSAC candidates outside it are discarded. 0 and 0
            mean [0.1, 10] times the image half-diagonal. */
        CV_PROP_RW double rvlMin = 0;
        CV_PROP_RW double rvlMax = 0;
        // Refinement and re-extraction
        CV_PROP_RW bool refine = true;              //!< joint refinement of r_vl and the normals
        CV_PROP_RW double robustScalePx = 1.0;      //!< scale of the Cauchy loss, pixels
        CV_PROP_RW int refineMaxEvaluations = 300;  //!< NLopt evaluation budget
        CV_PROP_RW bool reextract = true;           //!< re-extract every chain with the final r_vl
        /** After the re-extraction, join the pieces of one line-image spread over several
            chains (a line cut by occluders or by the corners of a checkerboard). */
        CV_PROP_RW bool mergePieces = true;
        CV_PROP_RW int seed = 1;  //!< seed of every random generator
        // Working resolution
        /** The detection runs on the pyramid level 2^-k of the image (cv::pyrDown), and every
            result is reported in the image's own pixels. 0 = automatic: the smallest k for
            which the longer side is at most maxWorkingSide. The pixel settings above
            (thresholds, lengths, blur) are for edges one or two pixels wide, which a frame a
            thousand or two pixels across has; a 12-30 MP frame of the same optics has edges
            several pixels wide, on which they fail (issue 13, item 8). 1, 2, 4, 8: that
            factor. */
        CV_PROP_RW int workingScale = 0;
        CV_PROP_RW int maxWorkingSide = 1600;  //!< of the automatic working scale, pixels

        //! Reads the fields present in @p node (others keep their value); validates them.
        void read(const FileNode& node);
        //! Writes every field as a map body.
        void write(FileStorage& fs) const;
        //! Throws cv::Exception (StsBadArg) naming the first invalid field.
        void validate() const;
    };

    /** @brief A detector with the given settings.
        @throws cv::Exception if a setting is invalid. */
    CV_WRAP static Ptr<LineImageDetector> create(const Params& params = Params());

    /** @brief Finds the line-images and r_vl of one image.
    @param image 8-bit grey or BGR image (other depths are scaled to 8 bits).
    @param model a CameraModelType other than MODEL_PERSPECTIVE.
    @param principalPoint (u0, v0) in pixels, inside the image.
    @param[out] result the line-images and the calibration; result.found() is false when no
           line-image was found (an image without lines is not an error).
    @param mask optional 8-bit mask of the valid image area (non-zero = valid), of the image's
           size. Without it the area is found automatically.
    @throws cv::Exception (StsBadArg) for an empty image, a mask of another size, an unknown
           model, a principal point that is not finite or outside the image, MODEL_HYPER without
           a positive Params::hyperFocal.
    */
    CV_WRAP virtual void detect(InputArray image, int model, Point2d principalPoint,
                                CV_OUT DetectionResult& result, InputArray mask = noArray()) = 0;

    /** @brief detect() for the camera @p camera: its model, its principal point (known or the
    start of an estimate: detect() uses it as it is, estimatePrincipalPoint() estimates it) and
    its hyper focal (CameraDescription::hyperFocal; when 0, Params::hyperFocal).
    @throws cv::Exception (StsBadArg) for an invalid description (CameraDescription::validate()),
           no principal point set, or as detect(). */
    CV_WRAP virtual void detect(InputArray image, const CameraDescription& camera,
                                CV_OUT DetectionResult& result, InputArray mask = noArray()) = 0;

    /** @brief The valid area of @p image as detect() finds it at @p principalPoint, without
    looking for line-images: the user mask (its polarity decided as in detect()), or the dark
    surround, the outer border and the inner occlusion found from the edges. Cheap next to
    detect() (the edges are its main cost), and the edges are kept: a detect() of the same
    image that follows does not compute them again. estimatePrincipalPoint() starts from the
    outer border's centre found this way.
    @param image, principalPoint, mask as in detect().
    @param[out] area what was found.
    @param[out] valid the valid-area mask (255 = valid), eroded by Params::maskMargin.
    @throws cv::Exception (StsBadArg) as detect() for the image, the point and the mask. */
    CV_WRAP virtual void findValidArea(InputArray image, Point2d principalPoint,
                                       CV_OUT ValidArea& area, OutputArray valid = noArray(),
                                       InputArray mask = noArray()) = 0;

    CV_WRAP virtual Params getParams() const = 0;
    //! @throws cv::Exception if a setting is invalid.
    CV_WRAP virtual void setParams(const Params& params) = 0;

    /** @brief The valid-area mask (255 = valid) the last detect() used, already eroded by
        Params::maskMargin. Passed back as the mask of later frames with maskMargin = 0 it gives
        the same area without computing it again (with the default margin it shrinks once more). */
    CV_WRAP virtual void getValidArea(OutputArray mask) const = 0;
    /** @brief The edge chains of the last detect() (after splitting) and, for each, whether
        the kappa selection kept it. Indices match DetectedLineImage::chain. */
    CV_WRAP virtual void getEdgeChains(CV_OUT std::vector<std::vector<Point2f> >& chains,
                                       CV_OUT std::vector<int>& selected) const = 0;
    /** @brief The wall time of each stage of the last detect() call, in the order they ran:
        "input" (checks, grey conversion, pyramid level), "valid area" (with the Sobel and
        Canny edges, unless those of the same pixels were kept from the previous call),
        "edge chains", "chain selection", "ransac", "curved", "join" (when pieces were
        joined), "votes", "refinement", "re-extraction", "line statistics". Empty before the
        first call. For profiling: bench_detect prints them as a table. */
    CV_WRAP virtual void getStageTimes(CV_OUT std::vector<String>& stages,
                                       CV_OUT std::vector<double>& milliseconds) const = 0;
};

/** @brief Draws a detection over an image (converted to BGR if it is grey).

Each line-image is drawn as its whole curve inside the field of view (thin) with its inlier
arc drawn over it (thick); the vanishing-line circle (radius r_vl about the principal point) is
dashed, the principal point is a cross.
@param image the image to draw on, 8-bit, 1 or 3 channels, of result.imageSize.
@param result a detection; nothing but the principal point is drawn if nothing was found.
@param thickness line width of the inlier arcs in pixels (the full curves use half).
*/
CV_EXPORTS_W void drawDetection(InputOutputArray image, const DetectionResult& result,
                                int thickness = 2);

//! @}

}  // namespace omnilines
}  // namespace cv

#endif

// SPDX-License-Identifier: Apache-2.0
// The real-image measurements shared by bench/exp_real_images.cpp and the CTest test
// test_real_calibrated.cpp: the camera sets of ../shared/data/real-calibrated with their
// chessboard references (the one place they are written down in code), running the omnicalib
// binary on a set (detect with the principal point given or estimated, calibrate-images) and
// reading its YAML results with cv::FileStorage, and the statistics of one set.
#ifndef OMNILINES_TEST_REAL_IMAGE_RUNS_HPP
#define OMNILINES_TEST_REAL_IMAGE_RUNS_HPP

#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace omnilines_test {

//! One camera: the images of one camera and lens setting, with its reference if there is one.
struct CameraSet {
    std::string name;       //!< short name, used in tables and file names (e.g. "fisheye190")
    std::string source;     //!< "real-calibrated" or "real"
    std::string model;      //!< omnicalib --model
    double hyperFocal = 0;  //!< --hyper-focal (0: not given)
    double referenceRvl = std::nan("");   //!< chessboard reference r_vl (NaN: none)
    double idealModelRvl = std::nan("");  //!< r_vl of the closest ideal model's r(theta) fit
    cv::Point2d referencePoint{std::nan(""), std::nan("")};  //!< reference principal point
    std::vector<std::string> images;                         //!< full paths, sorted
    std::vector<std::string> masks;                          //!< per image: a mask path or ""
    std::vector<cv::Point2d> givenPoints;  //!< per image: the point of the given-point run
    std::string givenPointSource;          //!< where givenPoints come from
    bool hasReference() const { return std::isfinite(referenceRvl); }
};

/** The sets of ../shared/data/real-calibrated (its README's table: reference r_vl, principal
    point and the closest ideal model with its r_vl), with the images found in the folder @p
   dir/NAME (its .jpg files); the given point of every image is the reference point. A folder that
   is missing or holds no image gives a set with no images. */
std::vector<CameraSet> calibratedSets(const std::string& dir);

//! What the YAML of one `omnicalib detect` run says, and how long the process took.
struct DetectionRun {
    std::string image;
    int exitCode = -1;
    std::string error;  //!< stderr of a failed run
    double wallSeconds = std::nan("");
    double cpuSeconds = std::nan("");  //!< user + system time of the process (sequential runs)
    double rvl = std::nan("");
    double rvlSigma = std::nan("");
    cv::Point2d principalPoint{std::nan(""), std::nan("")};
    std::string principalPointStatus;
    int lines = 0;
    //! Kept line-images whose plane normal is within kAxisNormalDegrees of the axis: a plane
    //! nearly perpendicular to the axis, whose image is nearly a circle about the principal
    //! point near the vanishing-line circle (a rim there, or a real line near the horizon).
    int axisNormalLines = 0;
    //! Kept line-images that hug the border of the valid area: a concentric arc on the rim or
    //! the occlusion circle whatever its plane (isBorderArc()).
    int borderLines = 0;
    //! The border arcs that are rings of the border (isBorderRing()): concentric with it.
    int ringLines = 0;
    // rejected {...} of the YAML
    int rejectedConcentricChains = 0, rejectedConcentric = 0, rejectedCurved = 0,
        rejectedTooShort = 0, rejectedRvlOutliers = 0;
    std::string validAreaSource;
    bool found() const { return exitCode == 0 && std::isfinite(rvl); }
};

//! The angle between a plane normal and the axis under which a line-image counts in
//! DetectionRun::axisNormalLines.
constexpr double kAxisNormalDegrees = 10;

/** A border arc: at least kBorderInlierShare of the line-image's inliers lie within
    kBorderBand * R of the valid area's outer circle (radius R, distances from its centre), or
    within kBorderBand * R outside its inner circle, and their distances from that centre vary by
    at most kBorderRadiusVariation of their mean: a piece of a circle concentric with the rim or
    the occlusion, next to it. A short arc of a real line can look the same; the count is an
    upper bound of the rim line-images. */
constexpr double kBorderBand = 0.1;
constexpr double kBorderInlierShare = 0.9;
constexpr double kBorderRadiusVariation = 0.03;

//! The border circles of a detection's valid area (radius 0: not found).
struct BorderCircles {
    cv::Point2d outerCentre, innerCentre;
    double outerRadius = 0, innerRadius = 0;
};

//! Whether the line-image with @p inliers is a border arc of @p circles (see kBorderBand).
bool isBorderArc(const std::vector<cv::Point2f>& inliers, const BorderCircles& circles);

/** A ring of a border: a border arc whose points a circle about that border's centre (its
    centre as found, the radius free) fits within kRingAmbiguity times the line-image's RMS
    residual @p residualPx plus kRingFloorPx. A real line near a border is more curved there than
    the circle about the centre through it and misfits such a circle by several times its
    residual (measured on kaidan-omni and fisheye190: 0.3-2.5 px against 0.1-0.3 px); a rim's
    own ring fits it as well as any line-image. */
constexpr double kRingAmbiguity = 1.5;
constexpr double kRingFloorPx = 0.1;
bool isBorderRing(const std::vector<cv::Point2f>& inliers, const BorderCircles& circles,
                  double residualPx);

//! How to run detect on a set.
struct DetectSetOptions {
    std::string omnicalib;   //!< the binary
    std::string outputDir;   //!< one NAME.yaml per image is written here (must exist)
    bool givenPoint = true;  //!< --principal-point the set's givenPoints; else estimated
    int jobs = 1;            //!< > 1: one batch call `detect IMAGES --jobs N` (needs no per-image
                             //!< mask or point): no per-image time
    int threads = 1;         //!< --threads of every run
    std::vector<std::string> overlays;  //!< per image: an --overlay path or "" (jobs == 1 only)
    int timeoutSeconds = 600;
};

/** Runs `omnicalib detect` on every image of @p set and reads the results. A run that fails
    (exit code != 0) is kept with its exit code and stderr. Throws std::runtime_error when the
    binary cannot be started or an option asks for what the batch mode cannot do. */
std::vector<DetectionRun> detectSet(const CameraSet& set, const DetectSetOptions& options);

//! Reads one detection YAML of omnicalib detect (the fields above); false if it cannot.
bool readDetectionRun(const std::string& yamlPath, DetectionRun& run);

//! What `omnicalib calibrate-images` on a set gave.
struct CalibrationRun {
    int exitCode = -1;
    std::string error;
    double wallSeconds = std::nan("");
    double cpuSeconds = std::nan("");
    double rvl = std::nan("");
    double rvlSigma = std::nan("");
    cv::Point2d principalPoint{std::nan(""), std::nan("")};
    std::string principalPointStatus;
    int imagesUsed = 0, inputImages = 0;
};

/** Runs `omnicalib calibrate-images` on all images of @p set (two or more; the masks only when
    every image has the same mask file), with @p givenPoint the set's first given point, else
    estimated. A set of fewer than two images gives exitCode -1 and error "one image". */
CalibrationRun calibrateSet(const CameraSet& set, const std::string& omnicalib,
                            const std::string& outputYaml, bool givenPoint, int threads);

//! The statistics of one set over its images (NaN where undefined).
struct SetStatistics {
    int images = 0, found = 0;
    double medianRvl = std::nan("");
    //! median r_vl / reference - 1, in percent (NaN without a reference)
    double medianErrorPercent = std::nan("");
    //! (max - min) / median of the per-image r_vl, in percent (NaN for fewer than 2 images)
    double rangePercent = std::nan("");
    //! 1.4826 * MAD / median of the per-image r_vl, in percent (NaN for fewer than 2 images)
    double robustSpreadPercent = std::nan("");
    //! median over the images of r_vl_sigma / r_vl, in percent
    double medianSigmaPercent = std::nan("");
    int medianLines = 0, keptLines = 0;
    int axisNormalImages = 0, axisNormalLines = 0;  //!< images with any, and the lines
    int borderImages = 0, borderLines = 0;          //!< images with any, and the lines
    int ringImages = 0, ringLines = 0;              //!< images with any, and the lines
    int rejectedConcentricChains = 0, rejectedConcentric = 0, rejectedCurved = 0,
        rejectedTooShort = 0, rejectedRvlOutliers = 0;
    //! median / max distance of the principal point to @p referencePoints (px)
    double medianPointErrorPx = std::nan(""), maxPointErrorPx = std::nan("");
    double medianWallSeconds = std::nan(""), medianCpuSeconds = std::nan("");
};

/** The statistics of @p runs; the principal-point error is measured against @p points (one per
    run; e.g. the reference point, or the given point of a set without a reference). */
SetStatistics setStatistics(const std::vector<DetectionRun>& runs, double referenceRvl,
                            const std::vector<cv::Point2d>& points);

//! The median of the finite values of @p v (NaN when none).
double medianOf(std::vector<double> v);

}  // namespace omnilines_test

#endif

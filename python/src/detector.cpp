// SPDX-License-Identifier: Apache-2.0
// LineImageDetector, its Params and results, the principal-point estimate, model selection and
// drawDetection for Python. detect() releases the GIL; one detector serialises its own calls.
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/principal_point.hpp>

#include "bindings.hpp"
#include "convert.hpp"
#include "detection.hpp"

namespace omnipy {

using namespace cv::omnilines;
using Params = LineImageDetector::Params;

namespace {

//! Seconds of the C++ work of the last detect() call of this process (python/bench/overhead.py).
std::atomic<double> lastDetectSeconds{0};

//! A C++ detector keeps buffers between calls, so one instance runs one detection at a time.
struct Detector {
    cv::Ptr<LineImageDetector> impl;
    std::mutex busy;
};

struct Inputs {
    cv::Mat image, mask;
    bool autoModel = false;
    int model = MODEL_EQUIANGULAR;
    bool pointGiven = false;
    cv::Point2d point;
};

Inputs readInputs(py::handle image, py::handle model, py::handle pp, py::handle mask) {
    Inputs in;
    in.image = imageArg(image, "image");
    in.mask = imageArg(mask, "mask", true);
    if (in.mask.channels() != 1) throw py::value_error("mask must be a 2-D uint8 array (H, W)");
    in.autoModel = py::isinstance<py::str>(model) && model.cast<std::string>() == "auto";
    if (!in.autoModel) in.model = modelArg(model);
    in.pointGiven = !pp.is_none();
    if (in.pointGiven) in.point = pairArg(pp, "principal_point");
    return in;
}

//! As omnicalib detect: the model selected under "auto", the principal point estimated when
//! it is not given (the CLI's own detectWithChoices(), with this detector's instance).
Detection run(Detector& d, const Inputs& in) {
    Detection out;
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(d.busy);
    const auto t0 = std::chrono::steady_clock::now();
    const Params p = d.impl->getParams();
    out.solver = p.solver;
    out.seed = p.seed;
    PrincipalPointEstimate& est = out.choices.principalPoint;
    if (in.autoModel) {
        ModelSelectionParams sp;
        sp.estimatePrincipalPoint = !in.pointGiven;
        sp.principalPoint = in.point;
        selectCameraModel(d.impl, in.image, sp, out.result, out.choices.selection, est, in.mask);
        out.choices.modelSelected = true;
    } else if (in.pointGiven) {
        d.impl->detect(in.image, in.model, in.point, out.result, in.mask);
        est.principalPoint = est.start = in.point;
        est.status = PRINCIPAL_POINT_GIVEN;
    } else {
        estimatePrincipalPoint(d.impl, in.image, in.model, out.result, est, in.mask);
    }
    lastDetectSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

py::dict rejectedDict(const RejectionCounts& r) {
    py::dict d;
    d["concentric_chains"] = r.concentricChains;
    d["concentric"] = r.concentric;
    d["curved"] = r.curved;
    d["too_short"] = r.tooShort;
    d["rvl_outliers"] = r.rvlOutliers;
    return d;
}

void bindParams(py::class_<Detector, std::shared_ptr<Detector>>& detector) {
    py::class_<Params> p(detector, "Params",
                         "Settings of the detector (LineImageDetector::Params, doc/detector.md); "
                         "every field has a working default for 0.5-2 Mpx images. "
                         "Params(**fields) sets some.");
    p.def(py::init([](py::kwargs kw) { return fromKwargs<Params>(kw); }));
#define OMNIPY_FIELD(cxx, name, doc) p.def_readwrite(name, &Params::cxx, doc)
    OMNIPY_FIELD(blurSigma, "blur_sigma", "Gaussian blur before Sobel/Canny (0: none).");
    OMNIPY_FIELD(cannyLow, "canny_low", "Canny low threshold on the L2 Sobel magnitude.");
    OMNIPY_FIELD(cannyHigh, "canny_high", "Canny high threshold.");
    OMNIPY_FIELD(orientationWindow, "orientation_window",
                 "Half width of the orientation low-pass filter.");
    OMNIPY_FIELD(splitAngleDegrees, "split_angle_degrees",
                 "Split a chain where its orientation turns more than this over 2 windows.");
    OMNIPY_FIELD(minChainLength, "min_chain_length", "Shorter chains are dropped (pixels).");
    OMNIPY_FIELD(maskMargin, "mask_margin", "Edges closer than this to the valid-area border go.");
    OMNIPY_FIELD(maskPolarity, "mask_polarity",
                 "0 auto, 1 non-zero is valid, 2 zero is valid (MaskPolarity).");
    OMNIPY_FIELD(findBorders, "find_borders",
                 "Find and exclude the outer border and the inner occlusion (without a mask).");
    OMNIPY_FIELD(darkThreshold, "dark_threshold",
                 "Grey level of the dark surround (0: chosen from the image).");
    OMNIPY_FIELD(rejectConcentricChains, "reject_concentric_chains",
                 "Drop chains that are circles about the principal point.");
    OMNIPY_FIELD(rejectBorderRings, "reject_border_rings",
                 "Reject line-images near a border that a circle about its centre fits as well.");
    OMNIPY_FIELD(concentricTiltDegrees, "concentric_tilt_degrees",
                 "Reject candidates whose plane is within this angle of perpendicular to the "
                 "axis (0 keeps them).");
    OMNIPY_FIELD(maxSystematicResidualPx, "max_systematic_residual_px",
                 "Reject curved contours whose systematic residual exceeds this (0 keeps them).");
    OMNIPY_FIELD(kappaFraction, "kappa_fraction", "Share of accumulated kappa kept.");
    OMNIPY_FIELD(solver, "solver",
                 "Minimal solver: 0 three points, 1 two points first order, "
                 "2 two points second order.");
    OMNIPY_FIELD(hyperFocal, "hyper_focal", "The focal f of hyper (required for hyper).");
    OMNIPY_FIELD(ransacIterations, "ransac_iterations", "Attempts per line-image at most.");
    OMNIPY_FIELD(thresholdPx, "threshold_px", "delta_px of [BC Fig. 15].");
    OMNIPY_FIELD(minInliers, "min_inliers", "Fewer inliers: not a line-image.");
    OMNIPY_FIELD(minExtentDegrees, "min_extent_degrees",
                 "Smaller angle on the great circle: dropped.");
    OMNIPY_FIELD(maxLinesPerChain, "max_lines_per_chain", "Line-images per chain at most.");
    OMNIPY_FIELD(rvlMin, "rvl_min", "Prior range of r_vl, pixels (0 and 0: automatic).");
    OMNIPY_FIELD(rvlMax, "rvl_max", "Prior range of r_vl, pixels.");
    OMNIPY_FIELD(refine, "refine", "Joint refinement of r_vl and the normals.");
    OMNIPY_FIELD(robustScalePx, "robust_scale_px", "Scale of the Cauchy loss, pixels.");
    OMNIPY_FIELD(refineMaxEvaluations, "refine_max_evaluations", "NLopt evaluation budget.");
    OMNIPY_FIELD(reextract, "reextract", "Re-extract every chain with the final r_vl.");
    OMNIPY_FIELD(mergePieces, "merge_pieces",
                 "Join the pieces of one line-image spread over several chains.");
    OMNIPY_FIELD(seed, "seed", "Seed of every random generator.");
    OMNIPY_FIELD(workingScale, "working_scale",
                 "Pyramid factor of the working resolution (0: automatic, 1, 2, 4, 8).");
    OMNIPY_FIELD(maxWorkingSide, "max_working_side",
                 "Longer side of the automatic working resolution, pixels.");
#undef OMNIPY_FIELD
    p.def("validate", &Params::validate, "ValueError naming the first invalid field.");
}

}  // namespace

void bindDetector(py::module_& m) {
    py::class_<DetectedLineImage>(m, "DetectedLineImage", "One line-image found by detect().")
        .def_property_readonly(
            "normal", [](const DetectedLineImage& l) { return vecResult(l.normal.val, 3); },
            "Unit normal (3,) of the plane through the viewpoint and the 3D line, camera "
            "frame, n_z >= 0.")
        .def_property_readonly(
            "inliers", [](const DetectedLineImage& l) { return pointsResult(l.inliers); },
            "The edge pixels (u, v) that support it, (N, 2) float32, in chain order.")
        .def_readonly("r_vl", &DetectedLineImage::rvl,
                      "r_vl fitted to this line-image alone, pixels.")
        .def_readonly("residual", &DetectedLineImage::residual,
                      "RMS first-order geometric distance of the inliers, pixels.")
        .def_readonly("extent_degrees", &DetectedLineImage::extentDegrees,
                      "Angle between the extreme inlier rays on the plane's great circle.")
        .def_readonly("chain", &DetectedLineImage::chain, "Index of its edge chain.")
        .def_readonly("used_for_calibration", &DetectedLineImage::usedForCalibration,
                      "It took part in the estimation of r_vl.");

    py::class_<ValidArea>(m, "ValidArea", "The valid image area of a detection.")
        .def_property_readonly("source",
                               [](const ValidArea& a) {
                                   return a.source == VALID_AREA_MASK            ? "mask"
                                          : a.source == VALID_AREA_MASK_INVERTED ? "mask_inverted"
                                                                                 : "automatic";
                               })
        .def_readonly("outer_found", &ValidArea::outerFound)
        .def_property_readonly("outer_centre",
                               [](const ValidArea& a) { return pointResult(a.outerCentre); })
        .def_readonly("outer_radius", &ValidArea::outerRadius)
        .def_readonly("inner_found", &ValidArea::innerFound)
        .def_property_readonly("inner_centre",
                               [](const ValidArea& a) { return pointResult(a.innerCentre); })
        .def_readonly("inner_radius", &ValidArea::innerRadius)
        .def_readonly("margin_px", &ValidArea::marginPx)
        .def_readonly("valid_fraction", &ValidArea::validFraction);

    py::class_<PrincipalPointParams>(m, "PrincipalPointParams",
                                     "Settings of estimate_principal_point(); "
                                     "PrincipalPointParams(**fields).")
        .def(py::init([](py::kwargs kw) { return fromKwargs<PrincipalPointParams>(kw); }))
        .def_readwrite("rounds", &PrincipalPointParams::rounds)
        .def_readwrite("step_px", &PrincipalPointParams::stepPx)
        .def_readwrite("search_fraction", &PrincipalPointParams::searchFraction)
        .def_readwrite("max_standard_deviation_px", &PrincipalPointParams::maxStandardDeviationPx)
        .def_readwrite("max_lines", &PrincipalPointParams::maxLines)
        .def_readwrite("convergence_px", &PrincipalPointParams::convergencePx)
        .def_readwrite("border_centre_fraction", &PrincipalPointParams::borderCentreFraction)
        .def_readwrite("model_mismatch_fraction", &PrincipalPointParams::modelMismatchFraction)
        .def_readwrite("start_from_valid_area", &PrincipalPointParams::startFromValidArea)
        .def_readwrite("start_from_image_centre", &PrincipalPointParams::startFromImageCentre);

    py::class_<PrincipalPointEstimate>(m, "PrincipalPointEstimate",
                                       "Where the principal point of a detection came from.")
        .def_property_readonly(
            "status",
            [](const PrincipalPointEstimate& e) { return principalPointStatusName(e.status); },
            "'given', 'estimated' or 'ill_conditioned'.")
        .def_property_readonly(
            "principal_point",
            [](const PrincipalPointEstimate& e) { return pointResult(e.principalPoint); })
        .def_property_readonly(
            "refined_point",
            [](const PrincipalPointEstimate& e) { return pointResult(e.refinedPoint); })
        .def_property_readonly("start",
                               [](const PrincipalPointEstimate& e) { return pointResult(e.start); })
        .def_readonly("start_name", &PrincipalPointEstimate::startName)
        .def_readonly("standard_deviation_px", &PrincipalPointEstimate::standardDeviationPx)
        .def_readonly("rounds", &PrincipalPointEstimate::rounds)
        .def_readonly("score", &PrincipalPointEstimate::score)
        .def_readonly("reason", &PrincipalPointEstimate::reason)
        .def_readonly("border_prior_used", &PrincipalPointEstimate::borderPriorUsed);

    py::class_<ModelCandidate>(m, "ModelCandidate", "One candidate of a model selection.")
        .def_property_readonly("model",
                               [](const ModelCandidate& c) { return cameraModelName(c.model); })
        .def_readonly("family", &ModelCandidate::family)
        .def_readonly("score", &ModelCandidate::score)
        .def_readonly("r_vl", &ModelCandidate::rvl)
        .def_readonly("lines", &ModelCandidate::lines)
        .def_property_readonly("principal_point", [](const ModelCandidate& c) {
            return pointResult(c.principalPoint);
        });
    py::class_<ModelSelection>(m, "ModelSelection", "What select_camera_model() chose.")
        .def_property_readonly("model",
                               [](const ModelSelection& s) -> py::object {
                                   if (s.model < 0) return py::none();
                                   return py::str(cameraModelName(s.model));
                               })
        .def_readonly("family", &ModelSelection::family)
        .def_readonly("score", &ModelSelection::score, "Lower is better, px^2.")
        .def_readonly("runner_up_family", &ModelSelection::runnerUpFamily)
        .def_readonly("runner_up_score", &ModelSelection::runnerUpScore)
        .def_readonly("candidates", &ModelSelection::candidates);

    py::class_<Detection>(
        m, "DetectionResult",
        "What detect() found in one image: the line-images, r_vl and the principal point used "
        "(given or estimated), which together describe a camera (camera()).")
        .def(
            "found", [](const Detection& d) { return d.result.found(); },
            "True when at least one line-image was found and r_vl is valid.")
        .def(
            "camera", [](const Detection& d) { return d.result.camera(); },
            "The calibrated CameraModel; ValueError if nothing was found.")
        .def_property_readonly("model",
                               [](const Detection& d) { return cameraModelName(d.result.model); })
        .def_property_readonly(
            "image_size",
            [](const Detection& d) {
                return py::make_tuple(d.result.imageSize.width, d.result.imageSize.height);
            },
            "(width, height).")
        .def_property_readonly(
            "principal_point",
            [](const Detection& d) { return pointResult(d.result.principalPoint); },
            "(u0, v0) used, pixels.")
        .def_property_readonly(
            "principal_point_status",
            [](const Detection& d) {
                return principalPointStatusName(d.choices.principalPoint.status);
            },
            "'given', 'estimated' or 'ill_conditioned' (the start kept: the line-images do not "
            "fix the point).")
        .def_property_readonly(
            "principal_point_estimate", [](const Detection& d) { return d.choices.principalPoint; },
            "The PrincipalPointEstimate (start, standard deviation, reason).")
        .def_property_readonly(
            "model_selection",
            [](const Detection& d) -> py::object {
                if (!d.choices.modelSelected) return py::none();
                return py::cast(d.choices.selection);
            },
            "The ModelSelection of model='auto', else None.")
        .def_property_readonly(
            "r_vl", [](const Detection& d) { return d.result.rvl; },
            "The estimated r_vl, pixels; 0 if nothing was found.")
        .def_property_readonly(
            "r_vl_sigma", [](const Detection& d) { return d.result.rvlSigma; },
            "Standard deviation of r_vl, pixels.")
        .def_property_readonly("r_vl_median", [](const Detection& d) { return d.result.rvlMedian; })
        .def_property_readonly("refined", [](const Detection& d) { return d.result.refined; })
        .def_property_readonly("hyper_focal",
                               [](const Detection& d) { return d.result.hyperFocal; })
        .def_property_readonly("native_parameter",
                               [](const Detection& d) { return d.result.nativeParameter; })
        .def_property_readonly("xi", [](const Detection& d) { return d.result.xi; })
        .def_property_readonly(
            "lines", [](const Detection& d) { return d.result.lines; },
            "The line-images (DetectedLineImage), longest first.")
        .def_property_readonly("chain_count",
                               [](const Detection& d) { return d.result.chainCount; })
        .def_property_readonly("selected_chain_count",
                               [](const Detection& d) { return d.result.selectedChainCount; })
        .def_property_readonly("calibration_line_count",
                               [](const Detection& d) { return d.result.calibrationLineCount; })
        .def_property_readonly("valid_area", [](const Detection& d) { return d.result.validArea; })
        .def_property_readonly("rejected",
                               [](const Detection& d) { return rejectedDict(d.result.rejected); })
        .def_property_readonly("working_scale",
                               [](const Detection& d) { return d.result.workingScale; })
        .def("__repr__", [](const Detection& d) {
            return cv::format(
                "<DetectionResult %s: %zu line-images, r_vl %.2f, principal point "
                "(%.2f, %.2f) %s>",
                cameraModelName(d.result.model).c_str(), d.result.lines.size(), d.result.rvl,
                d.result.principalPoint.x, d.result.principalPoint.y,
                principalPointStatusName(d.choices.principalPoint.status).c_str());
        });

    py::class_<Detector, std::shared_ptr<Detector>> detector(
        m, "LineImageDetector",
        "Finds line-images and r_vl in one uncalibrated omnidirectional image [BC §5]. Create "
        "with LineImageDetector.create(params). One detector runs one detection at a time "
        "(concurrent calls on it wait); use one detector per thread to run in parallel.");
    bindParams(detector);
    detector
        .def_static(
            "create",
            [](py::object params) {
                auto d = std::make_shared<Detector>();
                d->impl =
                    LineImageDetector::create(params.is_none() ? Params() : params.cast<Params>());
                return d;
            },
            py::arg("params") = py::none(),
            "A detector with the given Params (None: the defaults). ValueError naming an "
            "invalid setting.")
        .def(
            "detect",
            [](Detector& d, py::handle image, py::handle model, py::handle pp, py::handle mask) {
                const Inputs in = readInputs(image, model, pp, mask);
                return run(d, in);
            },
            py::arg("image"), py::arg("model"), py::arg("principal_point") = py::none(),
            py::arg("mask") = py::none(),
            "detect(image, model, principal_point=None, mask=None) -> DetectionResult\n\n"
            "image: uint8 (H, W) grey or (H, W, 3) BGR array, as cv2.imread returns.\n"
            "model: a model name ('equiangular', 'para', ...), an id, or 'auto' to select the "
            "model family as omnicalib detect --model auto does.\n"
            "principal_point: (u0, v0) in pixels, or None to estimate it from the line-images "
            "as omnicalib detect does without --principal-point (principal_point_status tells "
            "whether it is well determined).\n"
            "mask: optional uint8 (H, W) valid-area mask, non-zero = valid (see "
            "Params.mask_polarity).\n"
            "An image without line-images is not an error: result.found() is False. The GIL is "
            "released while it runs.")
        .def_property(
            "params", [](const Detector& d) { return d.impl->getParams(); },
            [](Detector& d, const Params& p) { d.impl->setParams(p); },
            "The detector's Params (a copy; assign to change them).");

    m.def(
        "estimate_principal_point",
        [](Detector& d, py::handle image, py::handle model, py::handle mask, py::object params) {
            Inputs in = readInputs(image, model, py::none(), mask);
            const PrincipalPointParams pp =
                params.is_none() ? PrincipalPointParams() : params.cast<PrincipalPointParams>();
            Detection out;
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(d.busy);
            estimatePrincipalPoint(d.impl, in.image, in.model, out.result,
                                   out.choices.principalPoint, in.mask, pp);
            out.solver = d.impl->getParams().solver;
            out.seed = d.impl->getParams().seed;
            return out;
        },
        py::arg("detector"), py::arg("image"), py::arg("model"), py::arg("mask") = py::none(),
        py::arg("params") = py::none(),
        "Detects line-images and estimates the principal point with them, from the centre of "
        "the outer border and the image centre (PrincipalPointParams). Returns the "
        "DetectionResult at the point; its principal_point_estimate tells how well determined "
        "it is.");

    m.def(
        "select_camera_model",
        [](Detector& d, py::handle image, py::handle pp, py::object candidates, py::handle mask,
           double tau) {
            Inputs in = readInputs(image, py::str("auto"), pp, mask);
            ModelSelectionParams sp;
            if (!candidates.is_none())
                for (py::handle c : candidates) sp.candidates.push_back(modelArg(c));
            sp.estimatePrincipalPoint = !in.pointGiven;
            sp.principalPoint = in.point;
            sp.tauPx = tau;
            Detection out;
            out.choices.modelSelected = true;
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(d.busy);
            selectCameraModel(d.impl, in.image, sp, out.result, out.choices.selection,
                              out.choices.principalPoint, in.mask);
            out.solver = d.impl->getParams().solver;
            out.seed = d.impl->getParams().seed;
            return out;
        },
        py::arg("detector"), py::arg("image"), py::arg("principal_point") = py::none(),
        py::arg("candidates") = py::none(), py::arg("mask") = py::none(), py::arg("tau_px") = 1.5,
        "Detects with every candidate model (names or ids; None: para, equiangular, "
        "orthographic, equisolid, and hyper when Params.hyper_focal is set) and picks the one "
        "whose curves fit best the line-images all found. Returns the chosen detection; its "
        "model_selection has every score. principal_point None: estimated per candidate.");

    m.def(
        "draw_detection",
        [](py::handle image, const Detection& d, int thickness) {
            cv::Mat canvas = imageArg(image, "image").clone();
            drawDetection(canvas, d.result, thickness);
            return imageResult(canvas);
        },
        py::arg("image"), py::arg("result"), py::arg("thickness") = 2,
        "A BGR copy of the image with the detection drawn over it: each line-image's curve "
        "(thin) and inlier arc (thick), the vanishing-line circle (dashed) and the principal "
        "point. The input is not modified.");

    m.def(
        "_last_detect_seconds", []() { return lastDetectSeconds.load(); },
        "For python/bench/overhead.py: the seconds the C++ calls of the last detect() took.");
    m.def(
        "_time_detect_cpp",
        [](Detector& d, py::handle image, py::handle model, py::handle pp, int repeats) {
            const Inputs in = readInputs(image, model, pp, py::none());
            std::vector<double> seconds;
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(d.busy);
            for (int i = 0; i < repeats; ++i) {
                DetectionResult r;
                const auto t0 = std::chrono::steady_clock::now();
                d.impl->detect(in.image, in.model, in.point, r, in.mask);
                seconds.push_back(
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            }
            return seconds;
        },
        py::arg("detector"), py::arg("image"), py::arg("model"), py::arg("principal_point"),
        py::arg("repeats"),
        "For python/bench/overhead.py: the seconds of each of `repeats` C++ detect() calls "
        "alone, timed in C++.");
}

}  // namespace omnipy

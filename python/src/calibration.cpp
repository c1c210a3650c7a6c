// SPDX-License-Identifier: Apache-2.0
// Joint calibration of one camera from several of its images (multi_image_calibration.hpp).
#include <pybind11/stl.h>

#include <opencv2/omnilines/multi_image_calibration.hpp>
#include <opencv2/omnilines/principal_point.hpp>

#include "bindings.hpp"
#include "convert.hpp"
#include "detection.hpp"

namespace omnipy {

using namespace cv::omnilines;
using MIParams = MultiImageCalibrationParams;

void bindCalibration(py::module_& m) {
    py::class_<MIParams>(m, "MultiImageCalibrationParams",
                         "Settings of calibrate_from_detections() and calibrate_from_images(); "
                         "MultiImageCalibrationParams(**fields).")
        .def(py::init([](py::kwargs kw) { return fromKwargs<MIParams>(kw); }))
        .def_readwrite("refine_principal_point", &MIParams::refinePrincipalPoint,
                       "Refine one principal point for all images together with r_vl.")
        .def_readwrite("reject_sigmas", &MIParams::rejectSigmas,
                       "Reject an image whose r_vl is this many robust sigmas from the median.")
        .def_readwrite("reject_relative", &MIParams::rejectRelative,
                       "... and this share of the median.")
        .def_readwrite("robust_scale_px", &MIParams::robustScalePx)
        .def_readwrite("max_lines_per_image", &MIParams::maxLinesPerImage)
        .def_readwrite("points_per_line", &MIParams::pointsPerLine)
        .def_readwrite("max_evaluations", &MIParams::maxEvaluations)
        .def_readwrite("reextraction_prior", &MIParams::reextractionPrior)
        .def("validate", &MIParams::validate);

    py::class_<ImageCalibrationEstimate>(m, "ImageCalibrationEstimate",
                                         "What the joint calibration did with one image.")
        .def_readonly("r_vl", &ImageCalibrationEstimate::rvl, "The image's own r_vl.")
        .def_readonly("lines", &ImageCalibrationEstimate::lines)
        .def_readonly("used", &ImageCalibrationEstimate::used)
        .def_readonly("reason", &ImageCalibrationEstimate::reason, "Why it was rejected.");

    py::class_<MultiImageCalibration>(m, "MultiImageCalibration",
                                      "One calibration of a camera from several of its images.")
        .def("found", &MultiImageCalibration::found)
        .def("camera", &MultiImageCalibration::camera,
             "The CameraModel; ValueError if nothing was found.")
        .def_property_readonly(
            "model", [](const MultiImageCalibration& c) { return cameraModelName(c.model); })
        .def_property_readonly("image_size",
                               [](const MultiImageCalibration& c) {
                                   return py::make_tuple(c.imageSize.width, c.imageSize.height);
                               })
        .def_property_readonly(
            "principal_point",
            [](const MultiImageCalibration& c) { return pointResult(c.principalPoint); })
        .def_readonly("principal_point_refined", &MultiImageCalibration::principalPointRefined)
        .def_readonly("hyper_focal", &MultiImageCalibration::hyperFocal)
        .def_readonly("r_vl", &MultiImageCalibration::rvl, "The joint r_vl (0: failed).")
        .def_readonly("r_vl_median", &MultiImageCalibration::rvlMedian)
        .def_readonly("refined", &MultiImageCalibration::refined)
        .def_readonly("r_vl_sigma_spread", &MultiImageCalibration::rvlSigmaSpread)
        .def_readonly("r_vl_sigma_curvature", &MultiImageCalibration::rvlSigmaCurvature)
        .def_property_readonly(
            "principal_point_sigma",
            [](const MultiImageCalibration& c) { return pointResult(c.principalPointSigma); })
        .def_readonly("rms_residual", &MultiImageCalibration::rmsResidual)
        .def_readonly("used_images", &MultiImageCalibration::usedImages)
        .def_readonly("used_lines", &MultiImageCalibration::usedLines)
        .def_readonly("images", &MultiImageCalibration::images,
                      "One ImageCalibrationEstimate per input, in input order.");

    m.def(
        "calibrate_from_detections",
        [](const std::vector<Detection>& detections, py::object params) {
            std::vector<DetectionResult> results;
            for (const Detection& d : detections) results.push_back(d.result);
            const MIParams p = params.is_none() ? MIParams() : params.cast<MIParams>();
            MultiImageCalibration out;
            py::gil_scoped_release release;
            calibrateFromDetections(results, out, p);
            return out;
        },
        py::arg("detections"), py::arg("params") = py::none(),
        "One r_vl (and, with params.refine_principal_point, one principal point) refined over "
        "the line-images of the DetectionResults of several images of one camera; images that "
        "disagree are rejected with a reason. ValueError for no input or mixed models.");

    m.def(
        "calibrate_from_images",
        [](py::sequence images, py::handle model, py::handle pp, py::object detectorParams,
           py::object params, py::handle mask) {
            std::vector<cv::Mat> mats;
            for (py::handle im : images) mats.push_back(imageArg(im, "every image"));
            if (mats.empty()) throw py::value_error("calibrate_from_images needs images");
            const int type = modelArg(model);
            const cv::Mat maskMat = imageArg(mask, "mask", true);
            const LineImageDetector::Params dp =
                detectorParams.is_none() ? LineImageDetector::Params()
                                         : detectorParams.cast<LineImageDetector::Params>();
            MIParams p = params.is_none() ? MIParams() : params.cast<MIParams>();
            const bool pointGiven = !pp.is_none();
            cv::Point2d point = pointGiven ? pairArg(pp, "principal_point") : cv::Point2d();
            MultiImageCalibration out;
            std::vector<DetectionResult> detections;
            {
                py::gil_scoped_release release;
                if (!pointGiven) {
                    // As omnicalib calibrate-images: the start is the principal point
                    // estimated in the first image with line-images, refined jointly.
                    const cv::Ptr<LineImageDetector> detector = LineImageDetector::create(dp);
                    for (const cv::Mat& im : mats) {
                        DetectionResult r;
                        PrincipalPointEstimate e;
                        estimatePrincipalPoint(detector, im, type, r, e, maskMat);
                        point = e.principalPoint;
                        if (r.found()) break;
                    }
                    p.refinePrincipalPoint = true;
                }
                calibrateFromImages(mats, type, point, dp, out, p, &detections, maskMat);
            }
            py::list dets;
            for (const DetectionResult& r : detections) {
                Detection d;
                d.result = r;
                d.choices.principalPoint.principalPoint = d.choices.principalPoint.start =
                    r.principalPoint;
                d.solver = dp.solver;
                d.seed = dp.seed;
                dets.append(d);
            }
            return py::make_tuple(out, dets);
        },
        py::arg("images"), py::arg("model"), py::arg("principal_point") = py::none(),
        py::arg("detector_params") = py::none(), py::arg("params") = py::none(),
        py::arg("mask") = py::none(),
        "calibrate_from_images(images, model, principal_point=None, detector_params=None, "
        "params=None, mask=None) -> (MultiImageCalibration, [DetectionResult])\n\n"
        "Detection in every image (a list of uint8 arrays of one camera), a joint calibration, "
        "detection again with the joint principal point and a narrow r_vl prior, and a second "
        "joint calibration. principal_point None: estimated in the first image with "
        "line-images and refined over all images (as omnicalib calibrate-images). The "
        "detections are the second pass's, in input order. The GIL is released.");
}

}  // namespace omnipy

// SPDX-License-Identifier: Apache-2.0
// The hyper focal from line-images (hyper_focal.hpp): the three-point gradient condition of
// [BC App. B] and estimateHyperFocal().
#include <pybind11/stl.h>

#include <opencv2/omnilines/hyper_focal.hpp>

#include "bindings.hpp"
#include "convert.hpp"
#include "detection.hpp"

namespace omnipy {

using namespace cv::omnilines;

void bindHyperFocal(py::module_& m) {
    py::class_<HyperFocalFit>(m, "HyperFocalFit",
                              "What estimate_hyper_focal() found (doc/hyper-focal.md).")
        .def_readonly("hyper_focal", &HyperFocalFit::hyperFocal, "f, pixels (0: not estimated).")
        .def_readonly("hyper_focal_sigma", &HyperFocalFit::hyperFocalSigma)
        .def_readonly("xi", &HyperFocalFit::xi, "cos(chi) = f / sqrt(r_vl^2 + f^2).")
        .def_readonly("r_vl", &HyperFocalFit::rvl)
        .def_readonly("r_vl_sigma", &HyperFocalFit::rvlSigma)
        .def_readonly("r_vl_correlation", &HyperFocalFit::rvlCorrelation)
        .def_readonly("determined", &HyperFocalFit::determined,
                      "False when the line-images do not fix f.")
        .def_property_readonly("principal_point",
                               [](const HyperFocalFit& f) { return pointResult(f.principalPoint); })
        .def_readonly("principal_point_refined", &HyperFocalFit::principalPointRefined)
        .def_readonly("gradient_seed", &HyperFocalFit::gradientSeed)
        .def_readonly("gradient_triples", &HyperFocalFit::gradientTriples)
        .def_readonly("scan_seed", &HyperFocalFit::scanSeed)
        .def_readonly("rms", &HyperFocalFit::rms)
        .def_readonly("line_count", &HyperFocalFit::lineCount)
        .def_readonly("point_count", &HyperFocalFit::pointCount)
        .def_readonly("status", &HyperFocalFit::status)
        .def("camera", &HyperFocalFit::camera, "The fitted hyper CameraModel.");

    m.def(
        "hyper_focal_from_gradients",
        [](py::handle points, py::handle gradients, double fMin, double fMax) {
            const std::vector<cv::Point2d> p = point2Arg(points, "points");
            const std::vector<cv::Point2d> g = point2Arg(gradients, "gradients");
            std::vector<double> roots;
            hyperFocalFromGradients(p, g, fMin, fMax, roots);
            return roots;
        },
        py::arg("points"), py::arg("gradients"), py::arg("f_min"), py::arg("f_max"),
        "The roots f in [f_min, f_max] of [BC App. B, eq 45] for three points (centred on the "
        "principal point) of one line-image and their image gradients, each (3, 2).");

    m.def(
        "estimate_hyper_focal",
        [](const std::vector<Detection>& detections, py::object images, bool refinePrincipalPoint) {
            std::vector<DetectionResult> results;
            for (const Detection& d : detections) results.push_back(d.result);
            std::vector<cv::Mat> mats;
            if (!images.is_none())
                for (py::handle im : images) mats.push_back(imageArg(im, "images").clone());
            HyperFocalFit fit;
            py::gil_scoped_release release;
            estimateHyperFocal(results, mats, refinePrincipalPoint, fit);
            return fit;
        },
        py::arg("detections"), py::arg("images") = py::none(),
        py::arg("refine_principal_point") = false,
        "The hyper focal f, r_vl and (with refine_principal_point) the principal point of a "
        "hypercatadioptric camera from detections of its images (any model with an r_vl, e.g. "
        "'para'); images (the same order) give the gradient seed of [BC App. B].");
}

}  // namespace omnipy

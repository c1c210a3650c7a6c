// SPDX-License-Identifier: Apache-2.0
// Radial distortion fitted to line-images (radial_distortion.hpp): fitRadialDistortion().
#include <pybind11/stl.h>

#include <opencv2/omnilines/radial_distortion.hpp>

#include "bindings.hpp"
#include "convert.hpp"
#include "detection.hpp"

namespace omnipy {

using namespace cv::omnilines;

void bindDistortion(py::module_& m) {
    py::class_<DistortionFit>(m, "DistortionFit",
                              "What fit_radial_distortion() found (doc/distortion.md).")
        .def_readonly("terms", &DistortionFit::terms, "Number of terms (0: the ideal model).")
        .def_readonly("coefficients", &DistortionFit::coefficients, "d_1..d_N.")
        .def_readonly("sigmas", &DistortionFit::sigmas)
        .def_readonly("rvl_correlation", &DistortionFit::rvlCorrelation)
        .def_readonly("r_vl", &DistortionFit::rvl)
        .def_readonly("r_vl_sigma", &DistortionFit::rvlSigma)
        .def_property_readonly("principal_point",
                               [](const DistortionFit& f) { return pointResult(f.principalPoint); })
        .def_readonly("principal_point_refined", &DistortionFit::principalPointRefined)
        .def_readonly("rms_ideal", &DistortionFit::rmsIdeal)
        .def_readonly("rms_fitted", &DistortionFit::rmsFitted)
        .def_readonly("held_out_cost", &DistortionFit::heldOutCost)
        .def_readonly("covered_elevation_degrees", &DistortionFit::coveredElevationDegrees)
        .def_readonly("line_count", &DistortionFit::lineCount)
        .def_readonly("point_count", &DistortionFit::pointCount)
        .def_readonly("status", &DistortionFit::status)
        .def("camera", &DistortionFit::camera, "The fitted CameraModel, with its terms.");

    m.def(
        "fit_radial_distortion",
        [](const std::vector<Detection>& detections, int terms, bool refinePrincipalPoint) {
            std::vector<DetectionResult> results;
            for (const Detection& d : detections) results.push_back(d.result);
            DistortionFit fit;
            py::gil_scoped_release release;
            fitRadialDistortion(results, terms, refinePrincipalPoint, fit);
            return fit;
        },
        py::arg("detections"), py::arg("terms") = -1, py::arg("refine_principal_point") = false,
        "r_vl, the principal point (with refine_principal_point) and the radial distortion terms "
        "of one camera fitted to the line-images of its detections; terms -1 chooses their "
        "number by held-out line-images, 0..3 fits that many (doc/distortion.md).");
}

}  // namespace omnipy

// SPDX-License-Identifier: Apache-2.0
// [BA] for Python: conics, the paracatadioptric calibration H_c, ParacatadioptricCalibrator
// and CatParbFitter. A failed calibration or fit raises RuntimeError with omnicalib's message.
#include <pybind11/stl.h>

#include <opencv2/omnilines/catparb_fitter.hpp>
#include <opencv2/omnilines/conic.hpp>
#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>

#include "bindings.hpp"
#include "convert.hpp"
#include "detection.hpp"

namespace omnipy {

using namespace cv::omnilines;
using Intrinsics = ParacatadioptricIntrinsics;

namespace {

struct Calibrator {
    cv::Ptr<ParacatadioptricCalibrator> impl;
};
struct Fitter {
    cv::Ptr<CatParbFitter> impl;
};

}  // namespace

void bindBarreto(py::module_& m) {
    py::class_<Conic>(m, "Conic",
                      "A conic a x^2 + b x y + c y^2 + d x + e y + f = 0 (coefficients w of "
                      "[BA eq 6]).")
        .def(py::init([](py::handle w) {
                 std::vector<py::ssize_t> shape;
                 const std::vector<double> v = pointsArg(w, 6, "coefficients", &shape);
                 if (!shape.empty()) throw py::value_error("coefficients must have the shape (6,)");
                 return Conic(v[0], v[1], v[2], v[3], v[4], v[5]);
             }),
             py::arg("coefficients"))
        .def_property_readonly(
            "coefficients", [](const Conic& c) { return vecResult(c.coefficients().val, 6); },
            "(a, b, c, d, e, f).")
        .def(
            "matrix", [](const Conic& c) { return matResult(c.matrix()); },
            "The symmetric 3x3 matrix.")
        .def(
            "evaluate",
            [](const Conic& c, py::handle p) { return c.evaluate(pairArg(p, "point")); },
            py::arg("point"), "w . (x^2, xy, y^2, x, y, 1).")
        .def(
            "distance",
            [](const Conic& c, py::handle p) { return c.distance(pairArg(p, "point")); },
            py::arg("point"), "Orthogonal distance of a point, pixels.");

    py::class_<Intrinsics>(m, "ParacatadioptricIntrinsics",
                           "The paracatadioptric calibration H_c = [r_c f_c, s_k, c_x; 0, f_c / "
                           "r_c, c_y; 0, 0, 1] of [BA eq 5].")
        .def(py::init<double, double, double, double, double>(), py::arg("rc") = 1.0,
             py::arg("fc") = 1.0, py::arg("sk") = 0.0, py::arg("cx") = 0.0, py::arg("cy") = 0.0)
        .def_readwrite("rc", &Intrinsics::rc, "Square root of the aspect ratio.")
        .def_readwrite("fc", &Intrinsics::fc, "Focal length, pixels (the r_vl of para).")
        .def_readwrite("sk", &Intrinsics::sk, "Skew, pixels.")
        .def_readwrite("cx", &Intrinsics::cx)
        .def_readwrite("cy", &Intrinsics::cy)
        .def(
            "matrix", [](const Intrinsics& k) { return matResult(k.matrix()); }, "H_c.")
        .def("validate", &Intrinsics::validate)
        .def("__repr__", [](const Intrinsics& k) {
            return cv::format(
                "ParacatadioptricIntrinsics(rc=%.6g, fc=%.6g, sk=%.6g, cx=%.6g, cy=%.6g)", k.rc,
                k.fc, k.sk, k.cx, k.cy);
        });

    py::class_<ParacatadioptricCalibration>(m, "ParacatadioptricCalibration",
                                            "The result of ParacatadioptricCalibrator.calibrate().")
        .def_readonly("intrinsics", &ParacatadioptricCalibration::intrinsics)
        .def_readonly("conics", &ParacatadioptricCalibration::conics,
                      "The estimated line-images, input order.")
        .def_property_readonly(
            "image_center",
            [](const ParacatadioptricCalibration& c) { return pointResult(c.imageCenter); })
        .def_readonly("absolute_conic", &ParacatadioptricCalibration::absoluteConic)
        .def_readonly("iterations", &ParacatadioptricCalibration::iterations)
        .def_readonly("converged", &ParacatadioptricCalibration::converged)
        .def_readonly("rms_distance", &ParacatadioptricCalibration::rmsDistance,
                      "RMS orthogonal distance of the points, pixels.");

    py::class_<Calibrator> calibrator(
        m, "ParacatadioptricCalibrator",
        "Calibrates a paracatadioptric camera from the points of K >= 3 line-images [BA §3].");
    using CalParams = ParacatadioptricCalibrator::Params;
    py::class_<CalParams>(calibrator, "Params", "Params(**fields).")
        .def(py::init([](py::kwargs kw) { return fromKwargs<CalParams>(kw); }))
        .def_readwrite("zero_skew", &CalParams::zeroSkew, "s_k = 0 is known.")
        .def_readwrite("aspect_ratio", &CalParams::aspectRatio, "r_c^2 when known; 0 unknown.")
        .def_readwrite("max_iterations", &CalParams::maxIterations)
        .def_readwrite("tolerance", &CalParams::tolerance)
        .def_readwrite("closed_form_start", &CalParams::closedFormStart);
    calibrator
        .def_static(
            "create",
            [](py::object params) {
                return Calibrator{ParacatadioptricCalibrator::create(
                    params.is_none() ? CalParams() : params.cast<CalParams>())};
            },
            py::arg("params") = py::none(), "ValueError for invalid settings.")
        .def(
            "calibrate",
            [](const Calibrator& c, py::sequence lines) {
                std::vector<std::vector<cv::Point2d>> pts;
                for (py::handle l : lines) pts.push_back(point2Arg(l, "every line"));
                ParacatadioptricCalibration out;
                int status;
                {
                    py::gil_scoped_release release;
                    status = c.impl->calibrate(pts, out);
                }
                if (status != PARA_CALIB_OK)
                    throw std::runtime_error("calibration failed: " +
                                             paracatadioptricCalibrationStatusMessage(status));
                return out;
            },
            py::arg("lines"),
            "calibrate(lines) -> ParacatadioptricCalibration: one (N, 2) point array per "
            "line-image. RuntimeError with the reason when it fails (fewer than 3 lines, "
            "degenerate data, ...).");

    py::class_<Fitter> fitter(m, "CatParbFitter",
                              "Fits the line-image of one 3D line in a calibrated "
                              "paracatadioptric image [BA §4.2]: CATPARB or DLE.");
    using FitParams = CatParbFitter::Params;
    m.attr("CATPARB_EIGEN") = static_cast<int>(CATPARB_EIGEN);
    m.attr("CATPARB_DLE") = static_cast<int>(CATPARB_DLE);
    py::class_<FitParams>(fitter, "Params", "Params(method=CATPARB_EIGEN, intrinsics=...).")
        .def(py::init([](py::kwargs kw) { return fromKwargs<FitParams>(kw); }))
        .def_readwrite("method", &FitParams::method, "CATPARB_EIGEN or CATPARB_DLE.")
        .def_readwrite("intrinsics", &FitParams::intrinsics, "The calibration H_c.");
    fitter
        .def_static(
            "create",
            [](py::object params) {
                return Fitter{CatParbFitter::create(params.is_none() ? FitParams()
                                                                     : params.cast<FitParams>())};
            },
            py::arg("params") = py::none(),
            "ValueError for an unknown method or invalid intrinsics.")
        .def(
            "fit",
            [](const Fitter& f, py::handle points) {
                const std::vector<cv::Point2d> pts = point2Arg(points, "points");
                Conic conic;
                cv::Vec3d normal;
                const int status = f.impl->fit(pts, conic, normal);
                if (status != CONIC_FIT_OK)
                    throw std::runtime_error("fitting failed: " + conicFitStatusMessage(status));
                return py::make_tuple(conic, vecResult(normal.val, 3));
            },
            py::arg("points"),
            "fit(points) -> (Conic, normal): points (N, 2); RuntimeError when they are too few "
            "or degenerate.");
}

}  // namespace omnipy

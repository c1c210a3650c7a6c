// SPDX-License-Identifier: Apache-2.0
// CameraModel, LineImage and the model registry's names for Python, with the vectorised
// pixel_to_ray / ray_to_pixel over arrays of any leading shape.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <opencv2/omnilines/camera_model.hpp>
#include <opencv2/omnilines/line_image.hpp>

#include "bindings.hpp"
#include "convert.hpp"

namespace omnipy {

using namespace cv::omnilines;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

DoubleArray pixelsToRays(const CameraModel& cam, py::handle pixels) {
    std::vector<py::ssize_t> shape;
    const std::vector<double> in = pointsArg(pixels, 2, "pixels", &shape);
    std::vector<double> out(in.size() / 2 * 3, kNaN);
    {
        py::gil_scoped_release release;
        for (size_t i = 0; 2 * i < in.size(); ++i) {
            cv::Vec3d ray;
            if (cam.pixelToRay(cv::Point2d(in[2 * i], in[2 * i + 1]), ray))
                for (int k = 0; k < 3; ++k) out[3 * i + k] = ray[k];
        }
    }
    return arrayResult(shape, 3, out.data());
}

DoubleArray raysToPixels(const CameraModel& cam, py::handle rays) {
    std::vector<py::ssize_t> shape;
    const std::vector<double> in = pointsArg(rays, 3, "rays", &shape);
    std::vector<double> out(in.size() / 3 * 2, kNaN);
    {
        py::gil_scoped_release release;
        for (size_t i = 0; 3 * i < in.size(); ++i) {
            cv::Point2d p;
            if (cam.rayToPixel(cv::Vec3d(in[3 * i], in[3 * i + 1], in[3 * i + 2]), p)) {
                out[2 * i] = p.x;
                out[2 * i + 1] = p.y;
            }
        }
    }
    return arrayResult(shape, 2, out.data());
}

//! f(pixel) for every pixel of an array (..., 2): an array of the leading shape.
template <class F>
py::object overPixels(py::handle pixels, F f) {
    std::vector<py::ssize_t> shape;
    const std::vector<double> in = pointsArg(pixels, 2, "pixels", &shape);
    std::vector<double> out(in.size() / 2);
    for (size_t i = 0; i < out.size(); ++i) out[i] = f(cv::Point2d(in[2 * i], in[2 * i + 1]));
    if (shape.empty()) return py::float_(out[0]);
    DoubleArray a(shape);
    std::copy(out.begin(), out.end(), a.mutable_data());
    return std::move(a);
}

}  // namespace

void bindCamera(py::module_& m) {
    m.attr("MODEL_PERSPECTIVE") = static_cast<int>(MODEL_PERSPECTIVE);
    m.attr("MODEL_PARA") = static_cast<int>(MODEL_PARA);
    m.attr("MODEL_HYPER") = static_cast<int>(MODEL_HYPER);
    m.attr("MODEL_EQUIANGULAR") = static_cast<int>(MODEL_EQUIANGULAR);
    m.attr("MODEL_STEREOGRAPHIC") = static_cast<int>(MODEL_STEREOGRAPHIC);
    m.attr("MODEL_ORTHOGRAPHIC") = static_cast<int>(MODEL_ORTHOGRAPHIC);
    m.attr("MODEL_EQUISOLID") = static_cast<int>(MODEL_EQUISOLID);
    m.def("camera_model_names", &cameraModelNames,
          "All model names, in id order (perspective, para, hyper, equiangular, stereographic, "
          "orthographic, equisolid).");
    m.def("camera_model_name", &cameraModelName, py::arg("model"),
          "The command-line name of a model id. ValueError for an unknown id.");
    m.def(
        "camera_model_from_name", [](const std::string& n) { return cameraModelFromName(n); },
        py::arg("name"),
        "The id of a model name or alias ('equidistant' is equiangular). ValueError naming the "
        "valid names otherwise.");
    m.def("camera_model_description", &cameraModelDescription, py::arg("model"),
          "One line: the model's projection and its own parameter.");

    py::class_<CameraModel>(
        m, "CameraModel",
        "One calibrated central camera with revolution symmetry [BC §2]: a model, r_vl (the "
        "radius in pixels of the image of the vanishing line, phi = 90 deg), the principal point "
        "and, for hyper, the focal f of [BC Table 2] (hyper_focal; the focal length for "
        "perspective).\n\nCamera frame: x right, y down, z along the axis toward the scene.")
        .def(py::init([](py::handle model, double rvl, py::handle pp, double hyperFocal) {
                 return CameraModel(modelArg(model), rvl, pairArg(pp, "principal_point"),
                                    hyperFocal);
             }),
             py::arg("model"), py::arg("r_vl"), py::arg("principal_point"),
             py::arg("hyper_focal") = 0.0,
             "CameraModel(model, r_vl, principal_point, hyper_focal=0): model a name "
             "('equiangular') or id. ValueError for a parameter that is not finite or out of "
             "range.")
        .def_static(
            "perspective",
            [](double focal, py::handle pp) {
                return CameraModel::perspective(focal, pairArg(pp, "principal_point"));
            },
            py::arg("focal"), py::arg("principal_point"),
            "A perspective camera with focal length `focal` pixels.")
        .def_static(
            "from_native_parameter",
            [](py::handle model, double native, py::handle pp, double xi) {
                return CameraModel::fromNativeParameter(modelArg(model), native,
                                                        pairArg(pp, "principal_point"), xi);
            },
            py::arg("model"), py::arg("native"), py::arg("principal_point"), py::arg("xi") = 0.0,
            "A camera from the model's own parameter (f of [BC Table 1]; for hyper the focal f "
            "and the mirror parameter xi).")
        .def_property_readonly("model", &CameraModel::type, "The CameraModelType id.")
        .def_property_readonly("name", &CameraModel::name, "The model name ('equiangular').")
        .def_property_readonly("r_vl", &CameraModel::rvl, "r_vl in pixels; inf for perspective.")
        .def_property_readonly(
            "principal_point", [](const CameraModel& c) { return pointResult(c.principalPoint()); },
            "(u0, v0) in pixels.")
        .def_property_readonly("hyper_focal", &CameraModel::hyperFocal,
                               "The hyper focal f (hyper), the focal length (perspective), 0 "
                               "otherwise.")
        .def_property_readonly("mirror_sign", &CameraModel::mirrorSign,
                               "+1 for dioptric models, -1 for para and hyper [BC eq 2].")
        .def_property_readonly("is_catadioptric", &CameraModel::isCatadioptric)
        .def_property_readonly("native_parameter", &CameraModel::nativeParameter,
                               "The model's own parameter (f of [BC Table 1], f p = r_vl / 2 for "
                               "para, the focal f for hyper and perspective).")
        .def_property_readonly("xi", &CameraModel::xi, "Sphere-model xi.")
        .def_property_readonly("max_elevation", &CameraModel::maxElevation,
                               "The largest elevation the model images, radians.")
        .def_property_readonly("max_radius", &CameraModel::maxRadius,
                               "The largest image radius of the model's domain, pixels.")
        .def("with_r_vl", &CameraModel::withRvl, py::arg("r_vl"), "A copy with another r_vl.")
        .def(
            "with_principal_point",
            [](const CameraModel& c, py::handle pp) {
                return c.withPrincipalPoint(pairArg(pp, "principal_point"));
            },
            py::arg("principal_point"), "A copy with another principal point.")
        .def("with_distortion", &CameraModel::withDistortion, py::arg("terms"),
             "A copy with the radial distortion terms [d1, ...] (at most 3; [] is the ideal "
             "model): the pixel at radius r sees what the ideal model sees at "
             "r (1 + sum d_i (t^(2 i + 2) - t^2)), t = r / r_vl "
             "(doc/derivations/radial-distortion.md).")
        .def_property_readonly("distortion", &CameraModel::distortion,
                               "The radial distortion terms [d1, ...] ([] for the ideal model).")
        .def("alpha", py::vectorize(&CameraModel::alpha), py::arg("r"),
             "alpha(r) = -r cot(phi(r)) [BC eq 5, Table 2], elementwise over r.")
        .def("elevation_from_radius", py::vectorize(&CameraModel::elevationFromRadius),
             py::arg("r"),
             "Elevation phi (radians) of the rays imaged at radius r; NaN outside "
             "the domain. Elementwise.")
        .def("radius_from_elevation", py::vectorize(&CameraModel::radiusFromElevation),
             py::arg("phi"), "Image radius of the rays at elevation phi; NaN outside the domain.")
        .def("pixel_to_ray", &pixelsToRays, py::arg("pixels"),
             "Back-projects pixels to unit rays in the camera frame.\n\npixels: float32/float64 "
             "array of shape (..., 2) (a single (2,) point, (N, 2), or an (H, W, 2) grid).\n"
             "Returns float64 rays of shape (..., 3); rows of pixels outside the model's domain "
             "are NaN.")
        .def("ray_to_pixel", &raysToPixels, py::arg("rays"),
             "Projects rays (any length > 0) of shape (..., 3) to pixels (..., 2), float64; rows "
             "of rays outside the field of view are NaN. An (H, W, 3) grid of rays gives the "
             "maps of cv2.remap (see doc/python.md).")
        .def("__repr__", [](const CameraModel& c) {
            return cv::format(
                "CameraModel('%s', r_vl=%.6g, principal_point=(%.6g, %.6g)%s)%s", c.name().c_str(),
                c.rvl(), c.principalPoint().x, c.principalPoint().y,
                c.hyperFocal() > 0 ? cv::format(", hyper_focal=%.6g", c.hyperFocal()).c_str() : "",
                c.distortion().empty() ? "" : ".with_distortion([...])");
        });

    py::class_<LineImage>(
        m, "LineImage",
        "The image of a straight 3D line: the curve of the plane through the viewpoint with "
        "unit normal n [BC §3]. A pixel with centred coordinates (x, y) lies on it when "
        "n_x x + s n_y y - n_z alpha(r) = 0 (eq. 6, 10).")
        .def(py::init([](const CameraModel& cam, py::handle normal) {
                 return LineImage(cam, vec3Arg(normal, "normal"));
             }),
             py::arg("camera"), py::arg("normal"),
             "LineImage(camera, normal): the normal is normalised; ValueError if it is zero or "
             "not finite.")
        .def_property_readonly("camera", &LineImage::camera)
        .def_property_readonly(
            "normal", [](const LineImage& l) { return vecResult(l.normal().val, 3); },
            "Unit normal of the plane (camera frame).")
        .def(
            "algebraic_distance",
            [](const LineImage& l, py::handle px) {
                return overPixels(px, [&](cv::Point2d p) { return l.algebraicDistance(p); });
            },
            py::arg("pixels"),
            "The algebraic distance of [BC eq 10] of pixels (..., 2), pixels; NaN outside the "
            "domain.")
        .def(
            "approximate_distance",
            [](const LineImage& l, py::handle px) {
                return overPixels(px, [&](cv::Point2d p) { return l.approximateDistance(p); });
            },
            py::arg("pixels"),
            "First-order geometric distance |d| / |grad d| of pixels (..., 2), pixels.")
        .def(
            "sample_polylines",
            [](const LineImage& l, double maxStep, double maxRadius) {
                py::list out;
                for (const auto& poly : l.samplePolylines(maxStep, maxRadius))
                    out.append(pointsResult(poly));
                return out;
            },
            py::arg("max_step") = 2.0, py::arg("max_radius") = 1e9,
            "The visible parts of the curve as a list of (N, 2) float64 polylines.")
        .def_property_readonly("has_conic", &LineImage::hasConic,
                               "True for para, hyper, stereographic and orthographic.")
        .def(
            "conic", [](const LineImage& l) { return matResult(l.conic()); },
            "The 3x3 conic of the line-image in pixel coordinates [BC Appendix A]; ValueError "
            "for the other models.")
        .def_static(
            "normal_from_pixels",
            [](const CameraModel& cam, py::handle px) -> py::object {
                cv::Vec3d n;
                if (!LineImage::normalFromPixels(cam, point2Arg(px, "pixels"), n))
                    return py::none();
                return vecResult(n.val, 3);
            },
            py::arg("camera"), py::arg("pixels"),
            "The normal of the plane through the rays of two or more pixels (N, 2) [BC eq "
            "11-12]; None for a degenerate set.");
}

}  // namespace omnipy

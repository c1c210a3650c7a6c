// SPDX-License-Identifier: Apache-2.0
// numpy <-> OpenCV conversions of the Python module, with the checks that turn wrong inputs into
// TypeError / ValueError instead of crashes, and the exception translation (doc/python.md).
#ifndef OMNILINES_PYTHON_CONVERT_HPP
#define OMNILINES_PYTHON_CONVERT_HPP

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace omnipy {

namespace py = pybind11;

//! A C-contiguous float64 array of doubles, the type every returned array of numbers has.
using DoubleArray = py::array_t<double, py::array::c_style>;

/** @brief An 8-bit grey (H, W) / (H, W, 1) or colour (H, W, 3) numpy image as a cv::Mat that
    shares its memory (the array must outlive the Mat). None gives an empty Mat when
    @p allowNone. TypeError for a non-array or a dtype other than uint8, ValueError for another
    shape or a non-contiguous array. */
cv::Mat imageArg(py::handle obj, const char* what, bool allowNone = false);

//! A copy of @p m (8-bit, 1 or 3 channels) as a new numpy array (H, W) or (H, W, 3).
py::array imageResult(const cv::Mat& m);

/** @brief An array of points (..., @p dim) of float32 or float64 (lists are converted) as
    doubles; @p shape receives the leading dimensions. TypeError for another dtype, ValueError
    for a last dimension other than @p dim. */
std::vector<double> pointsArg(py::handle obj, int dim, const char* what,
                              std::vector<py::ssize_t>* shape);

//! Points (N, 2) of float32 or float64 as cv::Point2d.
std::vector<cv::Point2d> point2Arg(py::handle obj, const char* what);

//! A pair (x, y) of finite or non-finite numbers (tuple, list or array of two).
cv::Point2d pairArg(py::handle obj, const char* what);
//! A vector of three numbers.
cv::Vec3d vec3Arg(py::handle obj, const char* what);

//! A model given as a name ("equiangular", "equidistant", ...) or a CameraModelType id.
int modelArg(py::handle obj);

//! An array of @p shape (leading dims) + trailing @p dim, filled from @p values.
DoubleArray arrayResult(const std::vector<py::ssize_t>& shape, int dim, const double* values);
//! (N, 2) float32 of Point2f.
py::array pointsResult(const std::vector<cv::Point2f>& pts);
//! (N, 2) float64 of Point2d.
py::array pointsResult(const std::vector<cv::Point2d>& pts);
//! (3,) float64.
py::array vecResult(const double* v, int n);
//! (rows, cols) float64 of a cv::Matx.
template <int R, int C>
py::array matResult(const cv::Matx<double, R, C>& m) {
    DoubleArray a({R, C});
    for (int i = 0; i < R * C; ++i) a.mutable_data()[i] = m.val[i];
    return std::move(a);
}
inline py::tuple pointResult(const cv::Point2d& p) {
    return py::make_tuple(p.x, p.y);
}

//! Registers the translation of cv::Exception and omnicalib::CliError (module.cpp).
void registerExceptions(py::module_& m);

}  // namespace omnipy

#endif

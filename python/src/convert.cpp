// SPDX-License-Identifier: Apache-2.0
// numpy <-> OpenCV conversions and exception translation of the Python module (convert.hpp).
#include "convert.hpp"

#include <opencv2/omnilines/camera_model.hpp>

#include "cli_common.hpp"

namespace omnipy {

namespace {

std::string typeName(py::handle obj) {
    return py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>();
}

std::string dtypeName(const py::array& a) {
    return py::str(a.dtype()).cast<std::string>();
}

std::string shapeText(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
        s += (i ? ", " : "") + std::to_string(a.shape(i)) + (a.ndim() == 1 ? "," : "");
    return s + ")";
}

//! A numpy array of any floating dtype, or a list converted to float64; TypeError otherwise.
py::array floatArray(py::handle obj, const char* what) {
    if (obj.is_none()) throw py::type_error(std::string(what) + " must be an array, not None");
    py::array a;
    if (py::isinstance<py::array>(obj)) {
        a = py::reinterpret_borrow<py::array>(obj);
        const char kind = a.dtype().kind();
        if (kind != 'f')
            throw py::type_error(std::string(what) + " must be a float32 or float64 array, not " +
                                 dtypeName(a));
    } else if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
        try {
            a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
        } catch (const py::error_already_set&) {
            a = py::array();
        }
        if (!a) throw py::type_error(std::string(what) + " must hold numbers only");
    } else {
        throw py::type_error(std::string(what) + " must be a numpy array or a list, not " +
                             typeName(obj));
    }
    return a;
}

}  // namespace

cv::Mat imageArg(py::handle obj, const char* what, bool allowNone) {
    if (obj.is_none()) {
        if (allowNone) return cv::Mat();
        throw py::type_error(std::string(what) + " must be a numpy array, not None");
    }
    if (!py::isinstance<py::array>(obj))
        throw py::type_error(std::string(what) +
                             " must be a numpy array (as cv2.imread returns), not " +
                             typeName(obj));
    const py::array a = py::reinterpret_borrow<py::array>(obj);
    if (!a.dtype().is(py::dtype::of<uint8_t>()))
        throw py::type_error(std::string(what) + " must be a uint8 array, not " + dtypeName(a));
    const bool colourShape = a.ndim() == 3 && (a.shape(2) == 1 || a.shape(2) == 3);
    if (a.ndim() != 2 && !colourShape)
        throw py::value_error(std::string(what) +
                              " must have the shape (H, W), (H, W, 1) or (H, W, 3), not " +
                              shapeText(a));
    if (!(a.flags() & py::array::c_style))
        throw py::value_error(std::string(what) +
                              " must be C-contiguous (use numpy.ascontiguousarray)");
    const int rows = static_cast<int>(a.shape(0));
    const int cols = static_cast<int>(a.shape(1));
    const int channels = a.ndim() == 3 ? static_cast<int>(a.shape(2)) : 1;
    if (rows == 0 || cols == 0) return cv::Mat();
    return cv::Mat(rows, cols, CV_8UC(channels), const_cast<void*>(a.data()));
}

py::array imageResult(const cv::Mat& m) {
    CV_Assert(m.depth() == CV_8U && (m.channels() == 1 || m.channels() == 3));
    std::vector<py::ssize_t> shape{m.rows, m.cols};
    if (m.channels() == 3) shape.push_back(3);
    py::array_t<uint8_t> out(shape);
    cv::Mat view(m.rows, m.cols, m.type(), out.mutable_data());
    m.copyTo(view);
    return std::move(out);
}

std::vector<double> pointsArg(py::handle obj, int dim, const char* what,
                              std::vector<py::ssize_t>* shape) {
    const py::array a = floatArray(obj, what);
    if (a.ndim() < 1 || a.shape(a.ndim() - 1) != dim)
        throw py::value_error(std::string(what) + " must have the shape (N, " +
                              std::to_string(dim) + ") (or (..., " + std::to_string(dim) +
                              ")), not " + shapeText(a));
    const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    if (shape) shape->assign(a.shape(), a.shape() + a.ndim() - 1);
    return std::vector<double>(d.data(), d.data() + d.size());
}

std::vector<cv::Point2d> point2Arg(py::handle obj, const char* what) {
    std::vector<py::ssize_t> shape;
    const std::vector<double> v = pointsArg(obj, 2, what, &shape);
    if (shape.size() != 1) throw py::value_error(std::string(what) + " must have the shape (N, 2)");
    std::vector<cv::Point2d> pts(v.size() / 2);
    for (size_t i = 0; i < pts.size(); ++i) pts[i] = cv::Point2d(v[2 * i], v[2 * i + 1]);
    return pts;
}

cv::Point2d pairArg(py::handle obj, const char* what) {
    if (py::isinstance<py::array>(obj) || py::isinstance<py::list>(obj) ||
        py::isinstance<py::tuple>(obj)) {
        const py::array a = py::array::ensure(obj);
        if (a && a.size() == 2 &&
            (a.dtype().kind() == 'f' || a.dtype().kind() == 'i' || a.dtype().kind() == 'u')) {
            const auto d = py::array_t<double, py::array::forcecast>::ensure(a);
            return cv::Point2d(d.data()[0], d.data()[1]);
        }
    }
    throw py::type_error(std::string(what) + " must be a pair of numbers (x, y), not " +
                         py::repr(obj).cast<std::string>());
}

cv::Vec3d vec3Arg(py::handle obj, const char* what) {
    if (py::isinstance<py::array>(obj) || py::isinstance<py::list>(obj) ||
        py::isinstance<py::tuple>(obj)) {
        const py::array a = py::array::ensure(obj);
        if (a && a.size() == 3 && (a.dtype().kind() == 'f' || a.dtype().kind() == 'i')) {
            const auto d = py::array_t<double, py::array::forcecast>::ensure(a);
            return cv::Vec3d(d.data()[0], d.data()[1], d.data()[2]);
        }
    }
    throw py::type_error(std::string(what) + " must be three numbers (x, y, z), not " +
                         py::repr(obj).cast<std::string>());
}

int modelArg(py::handle obj) {
    if (py::isinstance<py::str>(obj))
        return cv::omnilines::cameraModelFromName(obj.cast<std::string>());
    if (py::isinstance<py::int_>(obj) && !py::isinstance<py::bool_>(obj)) {
        const int id = obj.cast<int>();
        cv::omnilines::cameraModelName(id);  // throws StsBadArg for an unknown id
        return id;
    }
    throw py::type_error("model must be a model name such as 'equiangular' or an id, not " +
                         typeName(obj));
}

DoubleArray arrayResult(const std::vector<py::ssize_t>& shape, int dim, const double* values) {
    std::vector<py::ssize_t> s = shape;
    s.push_back(dim);
    DoubleArray a(s);
    std::copy(values, values + a.size(), a.mutable_data());
    return a;
}

py::array pointsResult(const std::vector<cv::Point2f>& pts) {
    py::array_t<float> a({static_cast<py::ssize_t>(pts.size()), py::ssize_t(2)});
    float* out = a.mutable_data();
    for (size_t i = 0; i < pts.size(); ++i) {
        out[2 * i] = pts[i].x;
        out[2 * i + 1] = pts[i].y;
    }
    return std::move(a);
}

py::array pointsResult(const std::vector<cv::Point2d>& pts) {
    DoubleArray a({static_cast<py::ssize_t>(pts.size()), py::ssize_t(2)});
    double* out = a.mutable_data();
    for (size_t i = 0; i < pts.size(); ++i) {
        out[2 * i] = pts[i].x;
        out[2 * i + 1] = pts[i].y;
    }
    return std::move(a);
}

py::array vecResult(const double* v, int n) {
    DoubleArray a(std::vector<py::ssize_t>{n});
    std::copy(v, v + n, a.mutable_data());
    return std::move(a);
}

void registerExceptions(py::module_& m) {
    (void)m;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const omnicalib::CliError& e) {
            // The CLI's exit code 2 (bad input) is a ValueError, 1 (could not be done) a
            // RuntimeError; the text is the CLI's message.
            if (e.code() == omnicalib::EXIT_BAD_INPUT)
                PyErr_SetString(PyExc_ValueError, e.what());
            else
                PyErr_SetString(PyExc_RuntimeError, e.what());
        } catch (const cv::Exception& e) {
            // What omnicalib prints after "omnicalib: error: ": the message without the
            // function, file and line. Bad arguments are ValueErrors, the rest RuntimeErrors.
            const bool bad =
                e.code == cv::Error::StsBadArg || e.code == cv::Error::StsOutOfRange ||
                e.code == cv::Error::StsBadSize || e.code == cv::Error::StsUnmatchedSizes ||
                e.code == cv::Error::StsUnmatchedFormats || e.code == cv::Error::BadNumChannels ||
                e.code == cv::Error::BadDepth || e.code == cv::Error::StsBadFlag;
            PyErr_SetString(bad ? PyExc_ValueError : PyExc_RuntimeError, e.err.c_str());
        }
    });
}

}  // namespace omnipy

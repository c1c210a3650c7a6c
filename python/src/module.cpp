// SPDX-License-Identifier: Apache-2.0
// The Python module omnilines (doc/python.md): cv::omnilines for numpy arrays, beside cv2.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "convert.hpp"

PYBIND11_MODULE(omnilines, m) {
    m.doc() =
        "omnilines: find the images of straight lines (line-images) in fisheye and catadioptric "
        "images and calibrate the camera from them [BC], and the paracatadioptric calibration "
        "and CATPARB of [BA].\n\nImages are numpy uint8 arrays as cv2.imread returns them, "
        "points float arrays of shape (N, 2). Bad arguments raise TypeError or ValueError, "
        "failures RuntimeError, with the messages of omnicalib. See doc/python.md.";
    m.attr("__version__") = OMNILINES_VERSION;
    omnipy::registerExceptions(m);
    omnipy::bindCamera(m);
    omnipy::bindDetector(m);
    omnipy::bindCalibration(m);
    omnipy::bindDistortion(m);
    omnipy::bindHyperFocal(m);
    omnipy::bindBarreto(m);
    omnipy::bindFiles(m);
}

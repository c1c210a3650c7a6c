// SPDX-License-Identifier: Apache-2.0
// What the Python module's detect() returns: the C++ DetectionResult with the principal-point
// estimate (and model selection) that omnicalib detect records beside it.
#ifndef OMNILINES_PYTHON_DETECTION_HPP
#define OMNILINES_PYTHON_DETECTION_HPP

#include <pybind11/pybind11.h>

#include <opencv2/omnilines/line_image_detector.hpp>
#include <opencv2/omnilines/model_selection.hpp>
#include <opencv2/omnilines/principal_point.hpp>
#include <string>

#include "detect_choices.hpp"

namespace omnipy {

//! A detection and how its principal point (and model, under "auto") were chosen.
struct Detection {
    cv::omnilines::DetectionResult result;
    omnicalib::DetectionChoices choices;     //!< principal point estimate, model selection
    int solver = cv::omnilines::SOLVER_3PT;  //!< of the detector's Params, for the YAML file
    int seed = 1;
};

/** @brief kwargs of a Params-like constructor set as attributes of a default T; TypeError for
    a name T has not. */
template <class T>
T fromKwargs(const pybind11::kwargs& kw) {
    pybind11::object o = pybind11::cast(T());
    for (const auto& item : kw) {
        const std::string key = pybind11::str(item.first);
        if (!pybind11::hasattr(o, key.c_str()))
            throw pybind11::type_error("unexpected keyword argument '" + key + "'");
        pybind11::setattr(o, key.c_str(), item.second);
    }
    return o.cast<T>();
}

}  // namespace omnipy

#endif

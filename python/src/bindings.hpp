// SPDX-License-Identifier: Apache-2.0
// The parts of the Python module omnilines, one function per source file, called by module.cpp.
#ifndef OMNILINES_PYTHON_BINDINGS_HPP
#define OMNILINES_PYTHON_BINDINGS_HPP

#include <pybind11/pybind11.h>

namespace omnipy {

void bindCamera(pybind11::module_& m);       //!< camera.cpp: CameraModel, LineImage, model names
void bindDetector(pybind11::module_& m);     //!< detector.cpp: LineImageDetector and results
void bindCalibration(pybind11::module_& m);  //!< calibration.cpp: several images of one camera
void bindDistortion(pybind11::module_& m);   //!< distortion.cpp: radial distortion fit
void bindHyperFocal(pybind11::module_& m);   //!< hyper_focal.cpp: the hyper focal [BC App. B]
void bindBarreto(pybind11::module_& m);      //!< barreto.cpp: [BA] calibrator, CATPARB, Conic
void bindFiles(pybind11::module_& m);        //!< files.cpp: omnicalib's YAML files

}  // namespace omnipy

#endif

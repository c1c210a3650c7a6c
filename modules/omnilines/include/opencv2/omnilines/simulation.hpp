// SPDX-License-Identifier: Apache-2.0
// This file is part of the omnilines module (cv::omnilines).
#ifndef OPENCV_OMNILINES_SIMULATION_HPP
#define OPENCV_OMNILINES_SIMULATION_HPP

/** @file
@brief The simulator of omnilines: synthetic scenes rendered through any camera model with
their ground truth (synthetic_scene.hpp), points of synthetic line-images (synthetic_lines.hpp)
and the paracatadioptric point simulation of @cite Barreto2006 §5
(paracatadioptric_simulation.hpp).

It is a library of its own, omnilines::sim (CMake: find_package(omnilines COMPONENTS sim);
pkg-config: omnilines-sim), used by omnicalib simulate, the tests and the benchmarks, and not
part of the product's API: opencv2/omnilines.hpp does not include it.
*/

#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/paracatadioptric_simulation.hpp>
#include <opencv2/omnilines/synthetic_lines.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#endif

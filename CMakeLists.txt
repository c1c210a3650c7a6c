# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.16)
project(omnilines VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Line-images and self-calibration of omnidirectional cameras")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the omnilines library as a shared library" ON)
option(OMNILINES_BUILD_APPS "Build the omnicalib command-line tool" ON)
option(OMNILINES_BUILD_SAMPLES "Build the sample programs" ON)
option(OMNILINES_BUILD_TESTS "Build the Catch2 test suite" ON)
option(OMNILINES_BUILD_BENCHMARKS "Build the benchmark and experiment programs" ON)
option(OMNILINES_WERROR "Treat compiler warnings as errors" OFF)
option(OMNILINES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMNILINES_FUZZ "Build libFuzzer targets (needs clang)" OFF)

option(OMNILINES_CCACHE "Compile through ccache when it is installed (as OpenCV's ENABLE_CCACHE)" ON)
if(OMNILINES_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(OMNILINES_CCACHE_PROGRAM ccache)
  if(OMNILINES_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${OMNILINES_CCACHE_PROGRAM})
  endif()
endif()

include(cmake/OmnilinesWarnings.cmake)
include(GNUInstallDirs)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)

add_subdirectory(modules/omnilines)
# The licence travels with binaries (Apache-2.0 section 4a), where OpenCV puts its own.
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/licenses/omnilines)

if(OMNILINES_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps/omnicalib)
endif()
# The Python module `omnilines` (python/, doc/python.md): OMNILINES_PYTHON=AUTO|ON|OFF; decided
# here, before test/ (whose package tests import the installed module), added below.
include(cmake/OmnilinesPython.cmake)
if(OMNILINES_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(OMNILINES_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(OMNILINES_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(test)
  # cv::omnidir (opencv_contrib's ccalib, in Debian's libopencv-contrib-dev) checks the exported
  # Mei model (test_export.cpp); OpenCV's package config imports every module it has as a target.
  if(TARGET opencv_ccalib)
    target_link_libraries(omnilines_tests PRIVATE opencv_ccalib)
    target_compile_definitions(omnilines_tests PRIVATE OMNILINES_HAVE_CCALIB)
  endif()
endif()
if(OMNILINES_FUZZ)
  add_subdirectory(fuzz)
endif()
if(omnilines_python_build)
  add_subdirectory(python)
elseif(OMNILINES_BUILD_TESTS)
  # Shown as skipped, with the reason, rather than silently missing from the suite.
  add_test(NAME python_skipped
           COMMAND ${CMAKE_COMMAND} -E echo "Python tests skipped: ${omnilines_python_why}")
  set_tests_properties(python_skipped PROPERTIES LABELS python SKIP_REGULAR_EXPRESSION
                       "Python tests skipped")
endif()

add_subdirectory(doc)

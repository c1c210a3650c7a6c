# SPDX-License-Identifier: Apache-2.0
# cv::omnilines: line-images and self-calibration of omnidirectional cameras.
#
# Two ways in:
#  * in-tree, as an OpenCV contrib module (OPENCV_EXTRA_MODULES_PATH=.../modules): OpenCV's
#    ocv_define_module() does everything and Eigen/NLopt are found here;
#  * standalone (this repository's top-level CMakeLists.txt): a normal library target
#    omnilines::omnilines with an installed CMake package config.

if(COMMAND ocv_define_module)
  set(the_description "Line-image extraction and self-calibration for omnidirectional cameras")
  find_package(NLopt QUIET)
  if(NOT NLopt_FOUND OR NOT HAVE_EIGEN)
    ocv_module_disable(omnilines)
  endif()
  ocv_define_module(omnilines opencv_core opencv_imgproc WRAP python)
  # The module is C++17; OpenCV 4.x builds its modules as C++11 (CMAKE_CXX_STANDARD 11).
  set_target_properties(${the_module} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  if(TARGET NLopt::nlopt_cxx)
    ocv_target_link_libraries(${the_module} PRIVATE NLopt::nlopt_cxx)
  else()
    ocv_target_link_libraries(${the_module} PRIVATE NLopt::nlopt)
  endif()
  return()
endif()

# src/ has one folder per subsystem (doc/architecture.md): models/, geometry/, numerics/,
# solvers/, detector/, calibration/, conics/, export/, rectification/, and simulation/ (its own
# library, below).
file(GLOB_RECURSE omnilines_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB omnilines_headers CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/include/opencv2/omnilines.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/opencv2/omnilines/*.hpp)

# The simulator: synthetic scenes and their rendering with ground truth, synthetic line-image
# points, the paracatadioptric point simulation of [BA §5] and the edge measurements of the
# experiments. It is not part of the product's API (opencv2/omnilines.hpp does not include it):
# its own library omnilines::sim, with opencv2/omnilines/simulation.hpp, which omnicalib
# simulate, the tests, the benchmarks and the render sample link.
file(GLOB omnilines_sim_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/simulation/*.cpp)
set(omnilines_sim_headers "")
foreach(name simulation synthetic_lines synthetic_scene paracatadioptric_simulation)
  list(APPEND omnilines_sim_headers
       ${CMAKE_CURRENT_SOURCE_DIR}/include/opencv2/omnilines/${name}.hpp)
endforeach()
list(REMOVE_ITEM omnilines_sources ${omnilines_sim_sources})
list(REMOVE_ITEM omnilines_headers ${omnilines_sim_headers})

add_library(omnilines ${omnilines_sources} ${omnilines_headers})
add_library(omnilines::omnilines ALIAS omnilines)
set_target_properties(omnilines PROPERTIES
  OUTPUT_NAME omnilines
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(omnilines PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(omnilines PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(omnilines PUBLIC opencv_core opencv_imgproc)
if(TARGET NLopt::nlopt_cxx)
  set(omnilines_nlopt NLopt::nlopt_cxx)
else()
  set(omnilines_nlopt NLopt::nlopt)
endif()
# Eigen is header-only and appears in no public header, so it is a build-time need only: a
# static library's exported link interface then names NLopt, not Eigen.
target_link_libraries(omnilines PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> ${omnilines_nlopt}
                      $<BUILD_INTERFACE:omnilines_build_flags>)
# Installed, the library finds OpenCV and NLopt from a non-system folder (a self-built OpenCV)
# without LD_LIBRARY_PATH, as OpenCV's own libraries do.
set_target_properties(omnilines PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
if(BUILD_SHARED_LIBS)
  set(omnilines_static FALSE)
else()
  set(omnilines_static TRUE)
endif()

add_library(omnilines_sim ${omnilines_sim_sources} ${omnilines_sim_headers})
add_library(omnilines::sim ALIAS omnilines_sim)
set_target_properties(omnilines_sim PROPERTIES
  OUTPUT_NAME omnilines_sim
  EXPORT_NAME sim
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON
  INSTALL_RPATH_USE_LINK_PATH ON)
target_include_directories(omnilines_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(omnilines_sim PUBLIC omnilines
                      PRIVATE $<BUILD_INTERFACE:omnilines_build_flags>)
if(BUILD_SHARED_LIBS)
  # Beside libomnilines in the same folder: found through $ORIGIN when installed.
  set_target_properties(omnilines_sim PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()

include(CMakePackageConfigHelpers)
install(TARGETS omnilines EXPORT omnilinesTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(omnilines_sim_patterns "")
foreach(h ${omnilines_sim_headers})
  get_filename_component(h ${h} NAME)
  list(APPEND omnilines_sim_patterns PATTERN ${h} EXCLUDE)
endforeach()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${omnilines_sim_patterns})
set(omnilines_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/omnilines)
install(EXPORT omnilinesTargets NAMESPACE omnilines:: DESTINATION ${omnilines_cmake_dir})
# The simulator is the install component "sim" (omnicalib simulate needs it): its own export
# set, so that an install without it still gives a complete omnilines package, and
# find_package(omnilines COMPONENTS sim) fails cleanly where it is missing.
install(TARGETS omnilines_sim EXPORT omnilinesSimTargets COMPONENT sim
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${omnilines_sim_headers} COMPONENT sim
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/opencv2/omnilines)
install(EXPORT omnilinesSimTargets NAMESPACE omnilines:: COMPONENT sim
        DESTINATION ${omnilines_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/omnilinesConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/omnilinesConfig.cmake INSTALL_DESTINATION ${omnilines_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/omnilinesConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/omnilinesConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/omnilinesConfigVersion.cmake
        DESTINATION ${omnilines_cmake_dir})

# pkg-config: omnilines.pc, written at install time for the prefix installed to. OpenCV is a
# public requirement (the headers use it); a static library also needs NLopt when linking.
string(REPLACE "NLopt::" "" omnilines_nlopt_pc ${omnilines_nlopt})
set(omnilines_pc_requires "opencv4 >= 4.0")
if(omnilines_static)
  string(APPEND omnilines_pc_requires " ${omnilines_nlopt_pc}")
endif()
install(CODE "
  set(OMNILINES_PC_TEMPLATE \"${PROJECT_SOURCE_DIR}/cmake/omnilines.pc.in\")
  set(OMNILINES_PC_OUTPUT \"${CMAKE_CURRENT_BINARY_DIR}/omnilines.pc\")
  set(OMNILINES_PC_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(OMNILINES_PC_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(OMNILINES_PC_VERSION \"${PROJECT_VERSION}\")
  set(OMNILINES_PC_DESCRIPTION \"${PROJECT_DESCRIPTION}\")
  set(OMNILINES_PC_REQUIRES \"${omnilines_pc_requires}\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/OmnilinesPkgConfig.cmake\")")
# omnilines-sim.pc for the simulator (Requires: omnilines).
install(CODE "
  set(OMNILINES_PC_TEMPLATE \"${PROJECT_SOURCE_DIR}/cmake/omnilines-sim.pc.in\")
  set(OMNILINES_PC_OUTPUT \"${CMAKE_CURRENT_BINARY_DIR}/omnilines-sim.pc\")
  set(OMNILINES_PC_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(OMNILINES_PC_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(OMNILINES_PC_VERSION \"${PROJECT_VERSION}\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/OmnilinesPkgConfig.cmake\")" COMPONENT sim)

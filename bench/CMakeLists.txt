# SPDX-License-Identifier: Apache-2.0
# Benchmarks and experiment programs: every bench_*.cpp and exp_*.cpp here is one executable.
# They are built with the project but never run by CTest (speed is measured, never asserted).
file(GLOB omnilines_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/exp_*.cpp)
foreach(src ${omnilines_bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE omnilines::omnilines omnilines::sim Eigen3::Eigen ${OpenCV_LIBS}
                        omnilines_build_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/modules/omnilines/src
                             ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# bench_line_rvl_search times the detector's one-dimensional search against NLopt's.
if(TARGET NLopt::nlopt_cxx)
  target_link_libraries(bench_line_rvl_search PRIVATE NLopt::nlopt_cxx)
else()
  target_link_libraries(bench_line_rvl_search PRIVATE NLopt::nlopt)
endif()
# The real-image benchmark runs the omnicalib binary through the test suite's process runner and
# shares its set table, YAML reading and statistics with the test test_real_calibrated.cpp.
target_sources(exp_real_images PRIVATE ${PROJECT_SOURCE_DIR}/test/cli_runner.cpp
               ${PROJECT_SOURCE_DIR}/test/real_image_runs.cpp)
target_include_directories(exp_real_images PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_compile_definitions(exp_real_images PRIVATE OMNILINES_BINARY_DIR="${PROJECT_BINARY_DIR}")
if(TARGET omnicalib)
  add_dependencies(exp_real_images omnicalib)
endif()

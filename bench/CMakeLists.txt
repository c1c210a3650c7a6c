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

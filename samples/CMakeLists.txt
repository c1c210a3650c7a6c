# SPDX-License-Identifier: Apache-2.0
# Small programs that show the API. They build inside this repository and, unchanged, as a
# separate project against an installed omnilines (find_package), which a CTest test checks.
cmake_minimum_required(VERSION 3.16)
if(NOT TARGET omnilines::omnilines)
  project(omnilines_samples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(omnilines REQUIRED COMPONENTS sim)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
endif()

file(GLOB sample_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${sample_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(omnilines_sample_${name} ${src})
  target_link_libraries(omnilines_sample_${name} PRIVATE omnilines::omnilines ${OpenCV_LIBS})
  if(name STREQUAL "render_corridor")  # the only sample that uses the simulator
    target_link_libraries(omnilines_sample_${name} PRIVATE omnilines::sim)
  endif()
  if(TARGET omnilines_build_flags)
    target_link_libraries(omnilines_sample_${name} PRIVATE omnilines_build_flags)
  endif()
endforeach()

# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (clang only): the points CSV reader, the calibration YAML readers and the
# line-image detector on small images. tools/fuzz.sh configures, builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OMNILINES_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# Coverage feedback from the library too, not only from the fuzz drivers.
target_compile_options(omnilines PRIVATE -fsanitize=fuzzer-no-link)

set(omnicalib_dir ${PROJECT_SOURCE_DIR}/apps/omnicalib)
# The CLI sources the targets exercise, compiled in directly (no CLI11 needed).
set(fuzz_cli_sources ${omnicalib_dir}/cli_common.cpp ${omnicalib_dir}/points_csv.cpp
    ${omnicalib_dir}/calibration_yaml.cpp ${omnicalib_dir}/para_calibration_file.cpp
    ${omnicalib_dir}/yaml_guard.cpp)

foreach(target fuzz_points_csv fuzz_calibration_yaml fuzz_detector)
  add_executable(${target} ${target}.cpp ${fuzz_cli_sources})
  target_include_directories(${target} PRIVATE ${omnicalib_dir})
  target_link_libraries(${target} PRIVATE omnilines::omnilines ${OpenCV_LIBS}
                        omnilines_build_flags)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# SPDX-License-Identifier: Apache-2.0
# Installs the build in BUILD_DIR into WORK_DIR/prefix, then builds SAMPLES_DIR as a separate
# project that finds the library with find_package(omnilines). Run with cmake -P.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SAMPLES_DIR} -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring samples/ against the installed package failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building samples/ against the installed package failed (${rc})")
endif()
file(GLOB samples ${WORK_DIR}/build/omnilines_sample_*)
list(LENGTH samples n)
if(n EQUAL 0)
  message(FATAL_ERROR "no sample program was built")
endif()
# Run the camera-model sample; it must load the installed shared library and succeed.
execute_process(COMMAND ${WORK_DIR}/build/omnilines_sample_camera_models RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed sample failed to run (${rc}): ${out}")
endif()
message(STATUS "downstream consumer OK: ${n} samples built against the installed package")

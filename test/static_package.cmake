# SPDX-License-Identifier: Apache-2.0
# The static package: configures and builds SOURCE_DIR with BUILD_SHARED_LIBS=OFF in
# STATIC_BUILD_DIR (the library and omnicalib only; the folder is kept, so a second run only
# rebuilds what changed, and ccache serves the first from the shared build's objects, unless a
# ccache base_dir is set: then the two builds' relative paths differ and nothing is shared), then
# checks its install with downstream_consumer.cmake: find_package and pkg-config consumers
# must link NLopt through the package. Also in: BUILD_TYPE, WERROR, LAUNCHER (may be empty),
# and everything downstream_consumer.cmake needs except BUILD_DIR and LIBRARY_KIND.
foreach(var SOURCE_DIR STATIC_BUILD_DIR BUILD_TYPE WERROR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "static_package: -D${var}=... is required")
  endif()
endforeach()
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${STATIC_BUILD_DIR}
                        -DBUILD_SHARED_LIBS=OFF -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
                        -DOMNILINES_WERROR=${WERROR} -DCMAKE_CXX_COMPILER=${CXX} ${launcher}
                        -DOMNILINES_BUILD_TESTS=OFF -DOMNILINES_BUILD_BENCHMARKS=OFF
                        -DOMNILINES_BUILD_SAMPLES=OFF -DOMNILINES_BUILD_APPS=ON
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the static build failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${STATIC_BUILD_DIR} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the static library and omnicalib failed (${rc})")
endif()
set(BUILD_DIR ${STATIC_BUILD_DIR})
set(LIBRARY_KIND static)
include(${CMAKE_CURRENT_LIST_DIR}/downstream_consumer.cmake)

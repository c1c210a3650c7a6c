# SPDX-License-Identifier: Apache-2.0
# Catch2 test suite. Every test_*.cpp file here is one Catch2 executable-part; they are linked
# into a single runner and each TEST_CASE is registered with CTest through catch_discover_tests.
include(Catch)

file(GLOB omnilines_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# test_model_registry.cpp adds an eighth camera model to the registry: its own runner keeps the
# main suite on the seven built-in ones.
list(REMOVE_ITEM omnilines_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_model_registry.cpp)
# Two self-contained pieces of the CLI are unit-tested directly: the portable FileStorage text
# (storage_document.cpp) and the progress printer (progress.cpp).
add_executable(omnilines_tests test_main.cpp test_support.cpp cli_runner.cpp
               storage_crosscheck.cpp real_image_runs.cpp ${omnilines_test_sources}
               ${PROJECT_SOURCE_DIR}/apps/omnicalib/storage_document.cpp
               ${PROJECT_SOURCE_DIR}/apps/omnicalib/progress.cpp)
target_link_libraries(omnilines_tests PRIVATE omnilines::omnilines omnilines::sim Catch2::Catch2 Eigen3::Eigen
                      ${OpenCV_LIBS} omnilines_build_flags)
target_include_directories(omnilines_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/omnilines/src
                           ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/apps/omnicalib)
target_compile_definitions(omnilines_tests PRIVATE
  OMNILINES_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real"
  OMNILINES_BINARY_DIR="${PROJECT_BINARY_DIR}"
  OMNILINES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET omnicalib)
  add_dependencies(omnilines_tests omnicalib)
  target_compile_definitions(omnilines_tests PRIVATE OMNICALIB_PATH="$<TARGET_FILE:omnicalib>")
endif()
catch_discover_tests(omnilines_tests TEST_PREFIX "unit: " PROPERTIES LABELS unit
                     SKIP_REGULAR_EXPRESSION "\\[SKIPPED\\]")
add_executable(omnilines_registry_tests test_main.cpp test_model_registry.cpp)
target_link_libraries(omnilines_registry_tests PRIVATE omnilines::omnilines omnilines::sim
                      Catch2::Catch2
                      Eigen3::Eigen ${OpenCV_LIBS} omnilines_build_flags)
target_include_directories(omnilines_registry_tests PRIVATE
                           ${PROJECT_SOURCE_DIR}/modules/omnilines/src)
catch_discover_tests(omnilines_registry_tests TEST_PREFIX "unit: " PROPERTIES LABELS unit)
# The soak tests (Catch2 tag [soak], hidden from the run above) run only when asked for:
# `ctest -C soak -L soak` (a test restricted to the configuration "soak" is not run otherwise).
add_test(NAME soak_detection_2000_frames COMMAND omnilines_tests "[soak]"
         CONFIGURATIONS soak)
set_tests_properties(soak_detection_2000_frames PROPERTIES LABELS soak TIMEOUT 1800)

# The installed package, as users meet it (test/downstream_consumer.cmake): this build installed
# into a scratch prefix off the loader path; the installed omnicalib --version; test/consumer
# built through find_package(omnilines) and through pkg-config, and run; samples/ built unchanged.
set(package_test_args -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DCXX=${CMAKE_CXX_COMPILER} -DVERSION=${PROJECT_VERSION})
if(omnilines_python_build)
  # The installed Python module must import from the prefix (its RUNPATH, or the static library
  # linked in).
  list(APPEND package_test_args -DPYTHON=${Python3_EXECUTABLE}
       -DPYTHON_DIR=${OMNILINES_PYTHON_INSTALL_DIR})
endif()
if(NOT OMNILINES_SANITIZE)
  if(BUILD_SHARED_LIBS)
    set(package_kind shared)
  else()
    set(package_kind static)
  endif()
  add_test(NAME package_${package_kind}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DLIBRARY_KIND=${package_kind}
                   -DSAMPLES_DIR=${PROJECT_SOURCE_DIR}/samples
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-${package_kind}
                   ${package_test_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream_consumer.cmake)
  set_tests_properties(package_${package_kind} PROPERTIES LABELS "integration;package" TIMEOUT 600)
  # The other kind, static, needs a second build of the library and omnicalib (in
  # test/package-static-build, kept between runs): not in the default run, but in .ci/run:
  # `ctest --test-dir build -C static -L static` (as the soak test, restricted to a configuration).
  if(BUILD_SHARED_LIBS)
    add_test(NAME package_static
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DSTATIC_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-static-build
                     -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DWERROR=${OMNILINES_WERROR}
                     "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-static
                     ${package_test_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/static_package.cmake
             CONFIGURATIONS static)
    set_tests_properties(package_static PROPERTIES LABELS "integration;package;static"
                         TIMEOUT 1800)
  endif()
endif()

# Licence: every source file starts with its SPDX line (check_spdx.cmake, over the tracked and new
# files, so that files added later are caught); a fixture with two bad files shows it can fail.
add_test(NAME licence_spdx_lines
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DEXCLUDE_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake)
set(spdx_fixture ${CMAKE_CURRENT_BINARY_DIR}/spdx_fixture)
file(REMOVE_RECURSE ${spdx_fixture})
file(WRITE ${spdx_fixture}/good.cpp "// SPDX-License-Identifier: Apache-2.0\nint good;\n")
file(WRITE ${spdx_fixture}/CMakeLists.txt "# SPDX-License-Identifier: Apache-2.0\n")
file(WRITE ${spdx_fixture}/tools/run "#!/bin/sh\n# SPDX-License-Identifier: Apache-2.0\nexit 0\n")
file(WRITE ${spdx_fixture}/no_line.hpp "// A header without its licence line.\nint bad;\n")
file(WRITE ${spdx_fixture}/tools/wrong_marker.sh "// SPDX-License-Identifier: Apache-2.0\n")
file(WRITE ${spdx_fixture}/notes.md "not a source file\n")
add_test(NAME licence_spdx_check_catches_missing
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${spdx_fixture}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake)
set_tests_properties(licence_spdx_check_catches_missing PROPERTIES
  PASS_REGULAR_EXPRESSION
  "no SPDX line: no_line\\.hpp\n[^\n]*no SPDX line: tools/wrong_marker\\.sh\n[^\n]*2 of 5 source files"
  FAIL_REGULAR_EXPRESSION "no SPDX line: (good|CMakeLists|tools/run|notes)")
set_tests_properties(licence_spdx_lines licence_spdx_check_catches_missing PROPERTIES
                     LABELS licence)

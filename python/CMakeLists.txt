# SPDX-License-Identifier: Apache-2.0
# The Python module `omnilines` (doc/python.md): a pybind11 extension over the installed
# library's public API, taking and returning numpy arrays as cv2 does. Built in
# build/python/package/, installed to OMNILINES_PYTHON_INSTALL_DIR (cmake/OmnilinesPython.cmake).
# The detection and calibration files are read and written by omnicalib's own code (the files
# of apps/omnicalib listed below, compiled in, as test/ does), so the two are interchangeable.
set(omnicalib_dir ${PROJECT_SOURCE_DIR}/apps/omnicalib)
pybind11_add_module(omnilines_python MODULE NO_EXTRAS
  src/module.cpp src/convert.cpp src/camera.cpp src/detector.cpp src/calibration.cpp
  src/barreto.cpp src/files.cpp src/hyper_focal.cpp
  src/distortion.cpp
  ${omnicalib_dir}/cli_common.cpp ${omnicalib_dir}/detection_yaml.cpp
  ${omnicalib_dir}/detect_choices.cpp ${omnicalib_dir}/calibration_yaml.cpp
  ${omnicalib_dir}/para_calibration_file.cpp ${omnicalib_dir}/yaml_guard.cpp
  ${omnicalib_dir}/output_files.cpp ${omnicalib_dir}/storage_document.cpp)
target_include_directories(omnilines_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${omnicalib_dir})
target_link_libraries(omnilines_python PRIVATE omnilines::omnilines ${OpenCV_LIBS}
                      omnilines_build_flags)
target_compile_definitions(omnilines_python PRIVATE OMNILINES_VERSION="${PROJECT_VERSION}")
set_target_properties(omnilines_python PROPERTIES
  OUTPUT_NAME omnilines
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/package
  INSTALL_RPATH_USE_LINK_PATH ON)
if(BUILD_SHARED_LIBS)
  # Installed, the module finds libomnilines through a RUNPATH relative to itself.
  file(RELATIVE_PATH omnilines_python_to_lib
       ${CMAKE_INSTALL_PREFIX}/${OMNILINES_PYTHON_INSTALL_DIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(omnilines_python PROPERTIES
                        INSTALL_RPATH "$ORIGIN/${omnilines_python_to_lib}")
endif()
install(TARGETS omnilines_python LIBRARY DESTINATION ${OMNILINES_PYTHON_INSTALL_DIR}
        COMPONENT python)

if(NOT OMNILINES_BUILD_TESTS)
  return()
endif()
# pytest through CTest: one CTest test per test file (ctest -j runs them in parallel).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_QUIET)
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
set(python_test_env
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/package"
    "OMNILINES_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "OMNILINES_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/test-work"
    "PYTHONDONTWRITEBYTECODE=1")
if(TARGET omnicalib)
  list(APPEND python_test_env "OMNICALIB=$<TARGET_FILE:omnicalib>")
endif()
foreach(t ${python_tests})
  get_filename_component(name ${t} NAME_WE)
  if(rc EQUAL 0)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_env}"
                         LABELS python TIMEOUT 900)
  else()
    add_test(NAME python_${name}
             COMMAND ${CMAKE_COMMAND} -E echo "skipped: ${Python3_EXECUTABLE} has no pytest (Debian: python3-pytest)")
    set_tests_properties(python_${name} PROPERTIES LABELS python
                         SKIP_REGULAR_EXPRESSION "skipped: ")
  endif()
endforeach()

# SPDX-License-Identifier: Apache-2.0
# Decides whether the Python module `omnilines` (python/, doc/python.md) is built.
# OMNILINES_PYTHON: AUTO (the default: built where a python3 with numpy and pybind11 are found,
# otherwise skipped with a status message saying why), ON (required: configuring fails when
# they are missing) or OFF. Sets omnilines_python_build (TRUE/FALSE) and, when TRUE,
# Python3_EXECUTABLE and the pybind11 targets.
set(OMNILINES_PYTHON AUTO CACHE STRING
    "Build the Python module omnilines: AUTO (where pybind11 and numpy are found), ON or OFF")
set_property(CACHE OMNILINES_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(omnilines_python_build FALSE)
set(omnilines_python_why "")

function(omnilines_python_off why)
  if(OMNILINES_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "OMNILINES_PYTHON=ON but ${why}")
  endif()
  set(omnilines_python_why "${why}" PARENT_SCOPE)
endfunction()

if(OMNILINES_PYTHON STREQUAL "OFF")
  set(omnilines_python_why "OMNILINES_PYTHON=OFF")
elseif(OMNILINES_SANITIZE)
  # The module would be instrumented and the interpreter is not: importing it needs libasan
  # preloaded, and LeakSanitizer then reports the interpreter's own lifetime allocations.
  omnilines_python_off("the sanitizer build (OMNILINES_SANITIZE) cannot load an ASan-instrumented module into an uninstrumented python3")
else()
  # The interpreter: Python3_EXECUTABLE when given, else the first python3 on PATH that has
  # numpy, else /usr/bin/python3 (a pyenv or venv python3 first on PATH often has no numpy).
  if(NOT Python3_EXECUTABLE)
    find_program(omnilines_path_python3 NAMES python3 NO_CACHE)
    foreach(candidate ${omnilines_path_python3} /usr/bin/python3)
      if(EXISTS "${candidate}")
        execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE rc
                        OUTPUT_QUIET ERROR_QUIET)
        if(rc EQUAL 0)
          set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "python3 of the omnilines module")
          break()
        endif()
      endif()
    endforeach()
  endif()
  if(NOT Python3_EXECUTABLE)
    omnilines_python_off("no python3 with numpy was found (Debian: python3-numpy)")
  else()
    find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module)
    if(NOT Python3_Development.Module_FOUND)
      omnilines_python_off("the Python headers of ${Python3_EXECUTABLE} were not found (Debian: python3-dev)")
    else()
      execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE rc
                      OUTPUT_QUIET ERROR_QUIET)
      find_package(pybind11 2.6 CONFIG QUIET)
      if(NOT rc EQUAL 0)
        omnilines_python_off("${Python3_EXECUTABLE} has no numpy (Debian: python3-numpy)")
      elseif(NOT pybind11_FOUND)
        omnilines_python_off("pybind11 was not found (Debian: pybind11-dev)")
      else()
        set(omnilines_python_build TRUE)
      endif()
    endif()
  endif()
endif()

if(omnilines_python_build)
  # Where cmake --install puts the module, relative to CMAKE_INSTALL_PREFIX: the interpreter's
  # platlib for that prefix (Debian's python3 searches PREFIX/lib/python3.X/dist-packages for
  # /usr/local, so Debian's name is used there; elsewhere site-packages).
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c "import os, sysconfig
p = sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '/P', 'platbase': '/P'})
if 'posix_local' in sysconfig.get_scheme_names(): p = p.replace('site-packages', 'dist-packages')
print(os.path.relpath(p, '/P'))"
    OUTPUT_VARIABLE omnilines_python_default_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(OMNILINES_PYTHON_INSTALL_DIR "${omnilines_python_default_dir}" CACHE STRING
      "Where the Python module is installed, relative to CMAKE_INSTALL_PREFIX")
  message(STATUS "omnilines: Python module ON (${Python3_EXECUTABLE} ${Python3_VERSION}, "
                 "pybind11 ${pybind11_VERSION}); installs to "
                 "${CMAKE_INSTALL_PREFIX}/${OMNILINES_PYTHON_INSTALL_DIR}")
else()
  message(STATUS "omnilines: Python module OFF: ${omnilines_python_why}")
endif()

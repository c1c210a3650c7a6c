# SPDX-License-Identifier: Apache-2.0
# An installed omnilines as its users meet it. Installs the build in BUILD_DIR into
# WORK_DIR/prefix, a folder the dynamic loader does not search, and with LD_LIBRARY_PATH unset:
#  1. runs the installed omnicalib --version (shared: it must find libomnilines through its
#     RUNPATH, in the prefix, not in the build tree);
#  2. builds CONSUMER_DIR (test/consumer) as a separate project through find_package(omnilines),
#     and the same program with a plain compiler command through pkg-config (omnilines.pc),
#     and runs both (a detection: with a static library this needs NLopt from the package);
#  3. if SAMPLES_DIR is given, builds samples/ unchanged against the package and runs one;
#  4. moves the prefix and runs omnicalib --version again (the RUNPATH is relative).
# Also in: LIBRARY_KIND (shared or static), LIBDIR (CMAKE_INSTALL_LIBDIR), CXX (the compiler),
# VERSION (the project's). Run with cmake -P; test/static_package.cmake includes it.
foreach(var BUILD_DIR WORK_DIR CONSUMER_DIR LIBRARY_KIND LIBDIR CXX VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "downstream_consumer: -D${var}=... is required")
  endif()
endforeach()

# Run a command with LD_LIBRARY_PATH unset; fail with its output unless it exits 0.
function(run_checked what)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(moved ${WORK_DIR}/prefix-moved)
file(REMOVE_RECURSE ${prefix} ${moved} ${WORK_DIR}/consumer-cmake ${WORK_DIR}/samples)
file(MAKE_DIRECTORY ${WORK_DIR})
run_checked("cmake --install ${BUILD_DIR} --prefix ${prefix}"
            ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# What a package holds: the library of the asked kind only, headers, both package files, the
# licence and the tool.
file(GLOB shared_libs ${prefix}/${LIBDIR}/libomnilines.so*)
file(GLOB static_libs ${prefix}/${LIBDIR}/libomnilines.a)
if(LIBRARY_KIND STREQUAL "shared")
  set(expect_shared TRUE)
else()
  set(expect_shared FALSE)
endif()
if((expect_shared AND (NOT shared_libs OR static_libs)) OR
   (NOT expect_shared AND (shared_libs OR NOT static_libs)))
  message(FATAL_ERROR "a ${LIBRARY_KIND} install should hold only the ${LIBRARY_KIND} library; "
          "found: ${shared_libs} ${static_libs}")
endif()
# The simulator is its own component (library, header, package files), installed with it.
if(expect_shared)
  file(GLOB sim_libs ${prefix}/${LIBDIR}/libomnilines_sim.so*)
else()
  file(GLOB sim_libs ${prefix}/${LIBDIR}/libomnilines_sim.a)
endif()
if(NOT sim_libs)
  message(FATAL_ERROR "the installed package lacks the ${LIBRARY_KIND} simulator library")
endif()
foreach(f include/opencv2/omnilines.hpp ${LIBDIR}/cmake/omnilines/omnilinesConfig.cmake
          ${LIBDIR}/pkgconfig/omnilines.pc share/licenses/omnilines/LICENSE bin/omnicalib
          include/opencv2/omnilines/simulation.hpp ${LIBDIR}/pkgconfig/omnilines-sim.pc
          ${LIBDIR}/cmake/omnilines/omnilinesSimTargets.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the installed package lacks ${f}")
  endif()
endforeach()

# 1. The installed tool.
run_checked("the installed omnicalib --version" ${prefix}/bin/omnicalib --version)
if(NOT run_output MATCHES "^omnicalib ${VERSION}")
  message(FATAL_ERROR "installed omnicalib --version printed '${run_output}'")
endif()
find_program(LDD ldd)
if(expect_shared AND LDD)
  run_checked("ldd omnicalib" ${LDD} ${prefix}/bin/omnicalib)
  # ldd prints the path as the RUNPATH spells it (prefix/bin/../lib/...).
  string(REGEX MATCH "libomnilines\\.so[^ ]* => ([^ \t\n]+)" found "${run_output}")
  get_filename_component(loaded "${CMAKE_MATCH_1}" DIRECTORY)
  get_filename_component(loaded "${loaded}" REALPATH)
  get_filename_component(expected "${prefix}/${LIBDIR}" REALPATH)
  if(NOT found OR NOT loaded STREQUAL expected)
    message(FATAL_ERROR "the installed omnicalib does not load libomnilines from ${prefix}:\n"
            "${run_output}")
  endif()
endif()

# 2a. The consumer through find_package(omnilines).
run_checked("configuring ${CONSUMER_DIR} with find_package(omnilines)"
            ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/consumer-cmake
            -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX})
run_checked("building the find_package consumer"
            ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer-cmake)
run_checked("the find_package consumer" ${WORK_DIR}/consumer-cmake/omnilines_consumer)
message(STATUS "find_package consumer: ${run_output}")

# 2b. The same program through pkg-config: c++ consumer.cpp $(pkg-config --cflags --libs
# omnilines-sim) (the simulator's .pc requires omnilines). A shared library in a non-system
# prefix needs a RUNPATH, as for any library.
find_program(PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${prefix}/${LIBDIR}/pkgconfig")
run_checked("pkg-config --modversion omnilines" ${PKG_CONFIG} --modversion omnilines)
string(STRIP "${run_output}" pc_version)
if(NOT pc_version STREQUAL VERSION)
  message(FATAL_ERROR "omnilines.pc says version '${pc_version}', the project is ${VERSION}")
endif()
run_checked("pkg-config --cflags --libs omnilines-sim"
            ${PKG_CONFIG} --cflags --libs omnilines-sim)
separate_arguments(pc_flags UNIX_COMMAND "${run_output}")
run_checked("pkg-config --variable=libdir omnilines" ${PKG_CONFIG} --variable=libdir omnilines)
string(STRIP "${run_output}" pc_libdir)
if(NOT pc_libdir STREQUAL "${prefix}/${LIBDIR}")
  message(FATAL_ERROR "omnilines.pc has libdir ${pc_libdir}, installed to ${prefix}/${LIBDIR}")
endif()
set(pc_consumer ${WORK_DIR}/consumer-pkgconfig)
run_checked("compiling the consumer with pkg-config's flags"
            ${CXX} -std=c++17 -O2 ${CONSUMER_DIR}/consumer.cpp -o ${pc_consumer} ${pc_flags}
            -Wl,-rpath,${pc_libdir})
run_checked("the pkg-config consumer" ${pc_consumer})
message(STATUS "pkg-config consumer: ${run_output}")

# 3. samples/, unchanged, against the package.
if(DEFINED SAMPLES_DIR)
  run_checked("configuring samples/ against the installed package"
              ${CMAKE_COMMAND} -S ${SAMPLES_DIR} -B ${WORK_DIR}/samples
              -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX})
  run_checked("building samples/ against the installed package"
              ${CMAKE_COMMAND} --build ${WORK_DIR}/samples -j2)
  run_checked("the installed camera-model sample" ${WORK_DIR}/samples/omnilines_sample_camera_models)
endif()

# 4. A moved prefix still works: the tool's RUNPATH is relative to it.
file(RENAME ${prefix} ${moved})
run_checked("omnicalib --version from the moved prefix" ${moved}/bin/omnicalib --version)
# 5. The Python module (when the build has it): imported from the moved prefix, off the build
# tree (its RUNPATH is relative to it too, or the static library is linked in).
if(DEFINED PYTHON AND DEFINED PYTHON_DIR)
  file(GLOB python_module ${moved}/${PYTHON_DIR}/omnilines*.so)
  if(NOT python_module)
    message(FATAL_ERROR "the installed package lacks the Python module in ${prefix}/${PYTHON_DIR}")
  endif()
  run_checked("importing the installed Python module from the moved prefix"
              ${CMAKE_COMMAND} -E env PYTHONPATH=${moved}/${PYTHON_DIR} ${PYTHON} -c
              "import omnilines; assert omnilines.__file__.startswith('${moved}'); print(omnilines.CameraModel('equiangular', 448, (512, 384)).pixel_to_ray([[700.0, 300.0]]))")
endif()
message(STATUS "installed ${LIBRARY_KIND} package OK: omnicalib runs from the prefix and after "
        "moving it; the consumer builds and runs through find_package and pkg-config")

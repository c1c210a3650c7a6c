# SPDX-License-Identifier: Apache-2.0
# omnicalib: the command-line tool. One cmd_*.cpp per subcommand; each registers itself with
# the command registry of command_registry.hpp, so adding a subcommand touches no other file.
file(GLOB omnicalib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(omnicalib ${omnicalib_sources})
target_link_libraries(omnicalib PRIVATE omnilines::omnilines omnilines::sim CLI11::CLI11 ${OpenCV_LIBS}
                      omnilines_build_flags)
target_include_directories(omnicalib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(omnicalib PRIVATE OMNILINES_VERSION="${PROJECT_VERSION}")
# Installed, omnicalib finds libomnilines through a RUNPATH relative to itself ($ORIGIN/../lib),
# so it runs from any prefix (cmake --install build --prefix P) without LD_LIBRARY_PATH, and
# the installed tree can be moved; libraries from non-system folders (a self-built OpenCV) are
# added as absolute paths. Packagers who want none: -DCMAKE_SKIP_INSTALL_RPATH=ON.
set_target_properties(omnicalib PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH omnicalib_libdir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(omnicalib PROPERTIES INSTALL_RPATH "$ORIGIN/${omnicalib_libdir_from_bindir}")
endif()
install(TARGETS omnicalib RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

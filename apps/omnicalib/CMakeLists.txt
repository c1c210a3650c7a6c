# SPDX-License-Identifier: Apache-2.0
# omnicalib: the command-line tool. One cmd_*.cpp per subcommand; each registers itself with
# the command registry of command_registry.hpp, so adding a subcommand touches no other file.
file(GLOB omnicalib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(omnicalib ${omnicalib_sources})
target_link_libraries(omnicalib PRIVATE omnilines::omnilines CLI11::CLI11 ${OpenCV_LIBS}
                      omnilines_build_flags)
target_include_directories(omnicalib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(omnicalib PRIVATE OMNILINES_VERSION="${PROJECT_VERSION}")
install(TARGETS omnicalib RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

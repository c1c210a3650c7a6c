# SPDX-License-Identifier: Apache-2.0
# Runs at install time (install(CODE) in modules/omnilines/CMakeLists.txt): writes omnilines.pc
# for the prefix being installed to, which is the one of `cmake --install --prefix P` rather
# than the CMAKE_INSTALL_PREFIX of the configure step, and installs it into <libdir>/pkgconfig.
# Absolute paths, as pkg-config users expect (a /usr install then gives -I/usr/include, which
# pkg-config drops as a system folder). DESTDIR is honoured by file(INSTALL).
# In: OMNILINES_PC_TEMPLATE, OMNILINES_PC_OUTPUT, OMNILINES_PC_LIBDIR and
# OMNILINES_PC_INCLUDEDIR (relative to the prefix, or absolute), OMNILINES_PC_VERSION,
# OMNILINES_PC_DESCRIPTION, OMNILINES_PC_REQUIRES.
set(pc_prefix "${CMAKE_INSTALL_PREFIX}")
foreach(kind libdir includedir)
  string(TOUPPER ${kind} upper)
  set(dir "${OMNILINES_PC_${upper}}")
  if(IS_ABSOLUTE "${dir}")
    set(pc_${kind} "${dir}")
    set(${kind}_absolute "${dir}")
  else()
    set(pc_${kind} "\${prefix}/${dir}")
    set(${kind}_absolute "${CMAKE_INSTALL_PREFIX}/${dir}")
  endif()
endforeach()
configure_file("${OMNILINES_PC_TEMPLATE}" "${OMNILINES_PC_OUTPUT}" @ONLY)
file(INSTALL "${OMNILINES_PC_OUTPUT}" DESTINATION "${libdir_absolute}/pkgconfig")

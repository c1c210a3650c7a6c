# SPDX-License-Identifier: Apache-2.0
# API reference: 'cmake --build build --target doc' runs Doxygen when it is installed.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "omnilines")
  set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
  set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # @cite needs bibtex (Debian: texlive-binaries); without it the keys stay as plain text.
  find_program(OMNILINES_BIBTEX bibtex)
  if(OMNILINES_BIBTEX)
    set(DOXYGEN_CITE_BIB_FILES ${PROJECT_SOURCE_DIR}/modules/omnilines/doc/omnilines.bib)
  else()
    message(STATUS "doc: bibtex not found (apt-get install texlive-binaries); citations stay unresolved")
  endif()
  set(DOXYGEN_EXTRACT_ALL NO)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_PREDEFINED "CV_EXPORTS=" "CV_EXPORTS_W=" "CV_EXPORTS_W_SIMPLE=" "CV_WRAP="
                         "CV_PROP_RW=" "CV_OUT=" "CV_IN_OUT=" "CV_EXPORTS_W_MAP=")
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE ${PROJECT_SOURCE_DIR}/README.md)
  doxygen_add_docs(doc ${PROJECT_SOURCE_DIR}/modules/omnilines/include ${PROJECT_SOURCE_DIR}/README.md
                   COMMENT "Building the omnilines API reference with Doxygen")
else()
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E echo "doxygen is not installed: apt-get install doxygen")
endif()

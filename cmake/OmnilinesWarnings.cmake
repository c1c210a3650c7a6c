# SPDX-License-Identifier: Apache-2.0
# Project-wide warning and sanitizer flags, applied through one interface target so that
# the module, the apps, the tests and the benchmarks are all built the same way.
add_library(omnilines_build_flags INTERFACE)
target_compile_options(omnilines_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor)
if(OMNILINES_WERROR)
  target_compile_options(omnilines_build_flags INTERFACE -Werror)
endif()
if(OMNILINES_SANITIZE)
  set(_omni_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_compile_options(omnilines_build_flags INTERFACE ${_omni_san})
  target_link_options(omnilines_build_flags INTERFACE ${_omni_san})
  # GCC 12 reports -Wmaybe-uninitialized false positives inside libstdc++ (std::regex,
  # std::function) when instrumenting; the Release build keeps the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(omnilines_build_flags INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

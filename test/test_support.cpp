// SPDX-License-Identifier: Apache-2.0
// Test helpers that need more than a header.
#include "test_support.hpp"

#include <sys/stat.h>

#include <cstdlib>

namespace omnilines_test {

std::string sharedDataDir() {
    const char* env = std::getenv("OMNILINES_REAL_DATA");
    const std::string dir = env ? env : OMNILINES_SHARED_DATA_DIR;
    struct stat st;
    if (stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return dir;
    return "";
}

}  // namespace omnilines_test

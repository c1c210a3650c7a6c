// SPDX-License-Identifier: Apache-2.0
// The Catch2 runner of the omnilines test suite.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

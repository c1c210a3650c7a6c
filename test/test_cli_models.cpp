// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib models, --help and the exit-code conventions shared by every command.
#include <catch2/catch.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

using omnilines_test::runOmnicalib;

TEST_CASE("omnicalib --help lists the commands and exits 0", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const auto r = runOmnicalib({"--help"});
    CHECK(r.exitCode == 0);
    CHECK(r.out.find("models") != std::string::npos);
    CHECK(r.out.find("Exit codes") != std::string::npos);
}

TEST_CASE("omnicalib models converts r_vl both ways", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    auto r = runOmnicalib({"models", "--model", "equisolid", "--rvl", "420"});
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("own_parameter: 296.98") != std::string::npos);  // 420 / sqrt(2)
    r = runOmnicalib({"models", "--model", "equiangular", "--native", "200", "--radius", "200"});
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("r_vl: 314.159") != std::string::npos);                        // 200 pi / 2
    CHECK(r.out.find("field_of_view_at_radius_deg: 114.59") != std::string::npos);  // 2 rad
}

TEST_CASE("bad input to omnicalib exits 2 with one line naming the problem", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    struct Case {
        std::vector<std::string> args;
        std::string mention;
    };
    const Case cases[] = {
        {{}, "subcommand"},
        {{"nosuchcommand"}, "nosuchcommand"},
        {{"models", "--model", "fisheye", "--rvl", "3"}, "fisheye"},
        {{"models", "--model", "para", "--rvl", "nan"}, "rvl"},
        {{"models", "--model", "para", "--rvl", "-3"}, "--rvl"},
        {{"models", "--model", "para", "--rvl", "1e308"}, "--rvl"},
        {{"models", "--model", "hyper", "--rvl", "300"}, "hyper-focal"},
        {{"models", "--model", "para"}, "--rvl"},
    };
    for (const Case& c : cases) {
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        INFO("omnicalib " << joined);
        const auto r = runOmnicalib(c.args);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() >= 1);
        CHECK(r.errLines() <= 3);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK(r.err.find("terminate") == std::string::npos);
        CHECK(r.err.find("OpenCV(") == std::string::npos);
    }
}

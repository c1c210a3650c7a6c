// SPDX-License-Identifier: Apache-2.0
// The progress printer of omnicalib (apps/omnicalib/progress.hpp): the terminal bar ends with
// one final state, and a log (stderr not a terminal) gets a plain line every few seconds. The
// clock is a variable of the test: no real time is measured. The end-to-end checks through the
// binary, with stderr a pseudo-terminal and a pipe, are in test_cli_conventions.cpp.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "cli_runner.hpp"
#include "progress.hpp"

namespace {

//! Everything written to @p f so far.
std::string contents(std::FILE* f) {
    std::fflush(f);
    std::string s;
    std::rewind(f);
    for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) s += static_cast<char>(c);
    return s;
}

}  // namespace

TEST_CASE("progress on a terminal: the final bar once, then a line break", "[progress]") {
    std::FILE* f = std::tmpfile();
    REQUIRE(f);
    double now = 0;
    omnicalib::Progress p("detect", 4, f, true, 5, [&] { return now; });
    for (long i = 1; i <= 4; ++i) {
        now += 1;
        p.update(i);
    }
    p.finish();
    const std::string text = contents(f);
    INFO(text);
    CHECK(omnilines_test::countOf(text, "4/4") == 1);  // the old printer drew the last state twice
    CHECK(omnilines_test::countOf(text, "\r") == 4);
    CHECK(text.back() == '\n');
    CHECK(omnilines_test::countOf(text, "\n") == 1);
    std::fclose(f);
}

TEST_CASE("progress in a log: a plain line per interval and the end", "[progress]") {
    std::FILE* f = std::tmpfile();
    REQUIRE(f);
    double now = 0;
    omnicalib::Progress p("rendering", 10, f, false, 5, [&] { return now; });
    for (long i = 1; i <= 10; ++i) {
        now += 2;  // 2 s a step: a line at 6 s (step 3), 12 s (6) and 18 s (9)
        p.update(i);
    }
    p.finish();
    const std::string text = contents(f);
    INFO(text);
    CHECK(omnilines_test::countOf(text, "\r") == 0);
    CHECK(omnilines_test::countOf(text, "\n") == 4);
    CHECK(text.find("rendering: 3/10 (30 %)") != std::string::npos);
    CHECK(text.find("rendering: 9/10 (90 %)") != std::string::npos);
    CHECK(text.find("rendering: 10 done in 20.0 s") != std::string::npos);
    std::fclose(f);
}

TEST_CASE("progress in a log: a short job prints nothing", "[progress]") {
    std::FILE* f = std::tmpfile();
    REQUIRE(f);
    double now = 0;
    omnicalib::Progress p("video", 0, f, false, 5, [&] { return now; });
    for (long i = 1; i <= 3; ++i) {
        now += 1;
        p.update(i);
    }
    p.finish();
    CHECK(contents(f).empty());
    std::fclose(f);
}

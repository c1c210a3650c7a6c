// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib simulate para-points, calibrate and fit [BA §3-§5]: results, exit codes,
// one-line messages naming the input, and no output file left behind on failure.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "test_support.hpp"

using omnilines_test::listDir;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;
using omnilines_test::scratchDir;
using omnilines_test::writeFile;

namespace {

//! Runs a command that must fail: exit code, <= 3 lines naming @p what, no output file.
void expectFailure(const std::vector<std::string>& args, int code, const std::string& what,
                   const std::string& outputDir, size_t filesBefore) {
    const auto r = runOmnicalib(args);
    INFO("stderr: " << r.err);
    CHECK(r.exitCode == code);
    CHECK(r.errLines() >= 1);
    CHECK(r.errLines() <= 3);
    CHECK(r.err.find(what) != std::string::npos);
    CHECK(listDir(outputDir).size() == filesBefore);  // no output, no temporary
}

double yamlReal(const std::string& path, const char* key) {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    return static_cast<double>(fs[key]);
}

}  // namespace

TEST_CASE("omnicalib simulate para-points | calibrate recovers H_c", "[cli][para]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_calibrate_ok");
    const std::string pts = dir + "/points.csv", truth = dir + "/truth.yaml";
    auto r = runOmnicalib({"simulate", "para-points", "--rc",     "1.1", "--fc",  "400",
                           "--sk",     "3",           "--cx",     "500", "--cy",  "380",
                           "--lines",  "5",           "--points", "60",  "--arc", "120",
                           "--min-nz", "0.1",         "--seed",   "4",   "-o",    pts,
                           "--truth",  truth});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(yamlReal(truth, "f_c") == 400);
    // Noise-free points: the general path recovers all five parameters.
    const std::string calib = dir + "/calib.yaml";
    r = runOmnicalib({"calibrate", pts, "-o", calib});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(yamlReal(calib, "r_c") == Approx(1.1).epsilon(1e-6));
    CHECK(yamlReal(calib, "f_c") == Approx(400).epsilon(1e-6));
    CHECK(yamlReal(calib, "s_k") == Approx(3).margin(1e-4));
    CHECK(yamlReal(calib, "c_x") == Approx(500).epsilon(1e-7));
    CHECK(yamlReal(calib, "r_vl") == yamlReal(calib, "f_c"));
    cv::FileStorage fs(calib, cv::FileStorage::READ);
    CHECK(static_cast<std::string>(fs["model"]) == "para");
    cv::Mat H;
    fs["H_c"] >> H;
    CHECK(H.rows == 3);
    CHECK(fs["conics"].size() == 5u);
    CHECK(fs["conics"][0]["conic"].size() == 6u);
    // fit: CATPARB on one line with that calibration gives its conic and plane normal.
    const std::string one = dir + "/one.csv", out = dir + "/fit.yaml";
    REQUIRE(runOmnicalib({"simulate", "para-points", "--rc",     "1.1", "--fc",  "400",
                          "--sk",     "3",           "--cx",     "500", "--cy",  "380",
                          "--lines",  "1",           "--points", "20",  "--arc", "40",
                          "--min-nz", "0.3",         "--seed",   "9",   "-o",    one,
                          "--truth",  truth})
                .exitCode == 0);
    for (const char* method : {"catparb", "dle", "ams", "ortho"}) {
        r = runOmnicalib({"fit", one, "--calibration", calib, "--method", method, "-o", out});
        INFO(method << ": " << r.err);
        REQUIRE(r.exitCode == 0);
        cv::FileStorage f(out, cv::FileStorage::READ);
        CHECK(static_cast<std::string>(f["method"]) == method);
        CHECK(f["conic"].size() == 6u);
        CHECK(static_cast<double>(f["rms_distance"]) < 1e-4);
        const bool para = std::string(method) == "catparb" || std::string(method) == "dle";
        CHECK(f["normal"].empty() == !para);
        if (para) {
            cv::FileStorage t(truth, cv::FileStorage::READ);
            const cv::FileNode tn = t["lines"][0]["normal"], fn = f["normal"];
            double dot = 0;
            for (int i = 0; i < 3; ++i)
                dot += static_cast<double>(tn[i]) * static_cast<double>(fn[i]);
            CHECK(std::abs(dot) == Approx(1).epsilon(1e-6));
        }
    }
    // The closed-form path: skewless, aspect ratio known.
    REQUIRE(runOmnicalib({"simulate", "para-points", "--rc", "1.21", "--lines", "3", "--points",
                          "100", "--arc", "150", "--min-nz", "0.1", "-o", pts})
                .exitCode == 0);
    r = runOmnicalib({"calibrate", pts, "--zero-skew", "--aspect-ratio", "1.4641", "-o", calib});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(yamlReal(calib, "f_c") == Approx(245).epsilon(1e-7));
    CHECK(yamlReal(calib, "s_k") == Approx(0).margin(1e-9));
}

TEST_CASE("omnicalib calibrate and fit reject bad input with one line and no output",
          "[cli][para]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_calibrate_bad");
    const std::string good = dir + "/good.csv";
    REQUIRE(runOmnicalib({"simulate", "para-points", "--lines", "4", "--points", "30", "-o", good})
                .exitCode == 0);
    std::stringstream ss;
    ss << std::ifstream(good).rdbuf();
    const std::string text = ss.str();
    const std::string outDir = scratchDir("cli_calibrate_bad_out");
    const std::string calib = outDir + "/c.yaml";

    auto variant = [&](const std::string& name, const std::string& body) {
        writeFile(dir + "/" + name, body);
        return dir + "/" + name;
    };
    // Two lines only.
    std::string two;
    {
        std::stringstream in(text);
        for (std::string l; std::getline(in, l);)
            if (l.rfind("2,", 0) != 0 && l.rfind("3,", 0) != 0) two += l + "\n";
    }
    expectFailure({"calibrate", variant("two.csv", two), "-o", calib}, 2, "two.csv", outDir, 0);
    // A line with 4 points.
    expectFailure(
        {"calibrate", variant("four.csv", text + "9,1,2\n9,3,4\n9,5,7\n9,2,9\n"), "-o", calib}, 2,
        "line 9", outDir, 0);
    // Collinear points.
    std::string col = text;
    for (int i = 0; i < 8; ++i)
        col += "7," + std::to_string(i) + "," + std::to_string(2 * i) + "\n";
    expectFailure({"calibrate", variant("col.csv", col), "-o", calib}, 2, "collinear", outDir, 0);
    // Non-finite and overflowing numbers, with the line number.
    expectFailure({"calibrate", variant("nan.csv", "line,u,v\n0,1,nan\n"), "-o", calib}, 2,
                  "nan.csv:2", outDir, 0);
    expectFailure({"calibrate", variant("big.csv", "line,u,v\n0,1,2\n0,1e308,2\n"), "-o", calib}, 2,
                  "big.csv:3", outDir, 0);
    expectFailure({"calibrate", variant("inf.csv", "line,u,v\n0,inf,2\n"), "-o", calib}, 2,
                  "inf.csv:2", outDir, 0);
    // Malformed CSV: header, column count, text in a number, empty file.
    expectFailure({"calibrate", variant("hdr.csv", "id,x,y\n0,1,2\n"), "-o", calib}, 2, "hdr.csv:1",
                  outDir, 0);
    expectFailure({"calibrate", variant("cols.csv", "line,u,v\n0,1,2,3\n"), "-o", calib}, 2,
                  "cols.csv:2", outDir, 0);
    expectFailure({"calibrate", variant("txt.csv", "line,u,v\n0,1,abc\n"), "-o", calib}, 2,
                  "txt.csv:2", outDir, 0);
    expectFailure({"calibrate", variant("empty.csv", ""), "-o", calib}, 2, "empty.csv", outDir, 0);
    expectFailure({"calibrate", dir + "/missing.csv", "-o", calib}, 2, "missing.csv", outDir, 0);
    // Negative aspect ratio.
    expectFailure({"calibrate", good, "--zero-skew", "--aspect-ratio", "-1", "-o", calib}, 2,
                  "--aspect-ratio", outDir, 0);
    // All line-images through one point: circles through a common pair of points are not
    // line-images of one camera; the calibration cannot be done (exit 1).
    std::string same = "line,u,v\n";
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 30; ++i) {
            const double r = 100 + 30 * k, a = -1.2 + 0.08 * i;
            same += std::to_string(k) + "," + std::to_string(300 + r * std::cos(a) - r) + "," +
                    std::to_string(200 + r * std::sin(a)) + "\n";
        }
    expectFailure(
        {"calibrate", variant("same.csv", same), "--zero-skew", "--aspect-ratio", "1", "-o", calib},
        1, "same.csv", outDir, 0);
    // fit: malformed calibration, missing calibration, unknown method, several lines.
    const std::string one = dir + "/one.csv";
    REQUIRE(runOmnicalib({"simulate", "para-points", "--lines", "1", "-o", one}).exitCode == 0);
    const std::string out = outDir + "/f.yaml";
    expectFailure(
        {"fit", one, "--calibration", variant("bad.yaml", "%YAML:1.0\nf_c: [1, 2\n"), "-o", out}, 2,
        "bad.yaml", outDir, 0);
    expectFailure(
        {"fit", one, "--calibration",
         variant("neg.yaml", "%YAML:1.0\nr_c: 1\nf_c: -3\ns_k: 0\nc_x: 1\nc_y: 2\n"), "-o", out},
        2, "neg.yaml", outDir, 0);
    expectFailure({"fit", one, "-o", out}, 2, "--calibration", outDir, 0);
    expectFailure({"fit", one, "--method", "taubin", "-o", out}, 2, "taubin", outDir, 0);
    expectFailure({"fit", good, "--method", "ams", "-o", out}, 2, "--line", outDir, 0);
    auto r = runOmnicalib({"fit", good, "--method", "ams", "--line", "2", "-o", out});
    CHECK(r.exitCode == 0);
    CHECK(pathExists(out));
}

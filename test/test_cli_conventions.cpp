// SPDX-License-Identifier: Apache-2.0
// CLI conventions of issue 14: output folders with a trailing slash (item 4), one rule for the
// principal point in detect, calibrate-images and video, recorded in every output (item 5),
// model names and summary lines (item 7), the progress on a terminal and in a log (item 7), and
// the image size of calibrate (item 3).
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "multi_image_scenes.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

const cv::Size kSize(320, 240);

//! Two rendered equiangular images of one camera in @p dir/shots (principal point off-centre).
void renderShots(const std::string& dir) {
    REQUIRE(::mkdir((dir + "/shots").c_str(), 0755) == 0);
    const CameraModel camera(MODEL_EQUIANGULAR, rvlForImage(kSize, 0.7), cv::Point2d(163, 118));
    for (int i = 0; i < 2; ++i)
        REQUIRE(cv::imwrite(dir + "/shots/s" + std::to_string(i) + ".png",
                            omnilines_test::renderCorridorImage(camera, kSize, i + 1)));
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream f(path);
    for (std::string line; std::getline(f, line);) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

}  // namespace

TEST_CASE("output folders are accepted with a trailing slash", "[cli][conventions]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_trailing_slash");
    renderShots(dir);
    // New folders given as "results/" and "per/" (the README's spelling).
    auto r = runOmnicalib({"detect", dir + "/shots/", "--model", "equiangular", "-o",
                           dir + "/results/", "--jobs", "2"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(pathExists(dir + "/results/summary.csv"));
    CHECK(pathExists(dir + "/results/s0.yaml"));
    // And again into the existing folder.
    r = runOmnicalib(
        {"detect", dir + "/shots/", "--model", "equiangular", "-o", dir + "/results/"});
    CHECK(r.exitCode == 0);
    r = runOmnicalib({"calibrate-images", dir + "/shots/", "--model", "equiangular", "-o",
                      dir + "/calib.yaml", "--per-image", dir + "/per/"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(pathExists(dir + "/per/s1.yaml"));
    r = runOmnicalib({"simulate", "sequence", "--model", "para", "--size", "64x48", "--frames", "1",
                      "-o", dir + "/seq/"});
    CHECK(r.exitCode == 0);
    CHECK(pathExists(dir + "/seq/frames/0000.png"));
}

TEST_CASE("detect, calibrate-images and video estimate the principal point and record it",
          "[cli][conventions][principal_point]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_principal_point_rule");
    renderShots(dir);
    const cv::Point2d truth(163, 118);
    const auto pointOf = [](const cv::FileNode& n) {
        return cv::Point2d(static_cast<double>(n[0]), static_cast<double>(n[1]));
    };
    // detect: estimated, and said so on stdout.
    auto r = runOmnicalib(
        {"detect", dir + "/shots/s0.png", "--model", "equiangular", "-o", dir + "/d.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find(") estimated") != std::string::npos);
    r = runOmnicalib({"detect", dir + "/shots/s0.png", "--model", "equiangular",
                      "--principal-point", "163,118", "-o", dir + "/g.yaml"});
    CHECK(r.out.find("(163.0, 118.0) given") != std::string::npos);

    // calibrate-images: estimated (not refined from the image centre), recorded with its start.
    r = runOmnicalib({"calibrate-images", dir + "/shots", "--model", "equiangular", "-o",
                      dir + "/c.yaml", "--per-image", dir + "/per"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    {
        cv::FileStorage fs(dir + "/c.yaml", cv::FileStorage::READ);
        CHECK(fs["principal_point_status"].string() == "estimated");
        CHECK(fs["principal_point_start_name"].string().find("shots/s0.png") != std::string::npos);
        CHECK(cv::norm(pointOf(fs["principal_point"]) - truth) < 1.5);
        cv::FileStorage per(dir + "/per/s1.yaml", cv::FileStorage::READ);
        CHECK(per["principal_point_status"].string() == "estimated");
        // The second detection pass ran at the first joint estimate; the file says which.
        CHECK(cv::norm(pointOf(per["principal_point"]) - pointOf(fs["principal_point"])) < 0.5);
    }

    // video: estimated once, in frame 0, then fixed; every row and the summary record it.
    REQUIRE(::mkdir((dir + "/frames").c_str(), 0755) == 0);
    for (int i = 0; i < 3; ++i) {
        const cv::Mat im = cv::imread(dir + "/shots/s" + std::to_string(i % 2) + ".png");
        REQUIRE(cv::imwrite(dir + "/frames/000" + std::to_string(i) + ".png", im));
    }
    r = runOmnicalib({"video", dir + "/frames/%04d.png", "--model", "equiangular", "-o",
                      dir + "/v.csv", "--summary", dir + "/v.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const auto rows = readCsv(dir + "/v.csv");
    REQUIRE(rows.size() == 4u);
    CHECK(rows[0] == std::vector<std::string>{"frame", "r_vl", "lines", "status", "u0", "v0",
                                              "principal_point_status"});
    for (size_t i = 1; i < rows.size(); ++i) {
        REQUIRE(rows[i].size() == 7u);
        CHECK(rows[i][6] == "estimated");
        CHECK(rows[i][4] == rows[1][4]);  // fixed after the first frame
        CHECK(std::abs(std::stod(rows[i][4]) - truth.x) < 1.5);
        CHECK(std::abs(std::stod(rows[i][5]) - truth.y) < 1.5);
    }
    cv::FileStorage fs(dir + "/v.yaml", cv::FileStorage::READ);
    CHECK(fs["principal_point_status"].string() == "estimated");
    CHECK(static_cast<int>(fs["principal_point_frame"]) == 0);
    CHECK(std::abs(static_cast<double>(fs["principal_point"][0]) - std::stod(rows[1][4])) < 1e-3);
}

TEST_CASE("model names: equidistant, and each command lists what it takes", "[cli][conventions]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_model_names");
    renderShots(dir);
    auto r = runOmnicalib(
        {"detect", dir + "/shots/s0.png", "--model", "equidistant", "-o", dir + "/d.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(cv::FileStorage(dir + "/d.yaml", cv::FileStorage::READ)["model"].string() ==
          "equiangular");
    r = runOmnicalib({"models", "--model", "equidistant", "--rvl", "420"});
    CHECK(r.exitCode == 0);
    CHECK(r.out.find("model: equiangular") != std::string::npos);

    r = runOmnicalib(
        {"detect", dir + "/shots/s0.png", "--model", "fisheye", "-o", dir + "/x.yaml"});
    CHECK(r.exitCode == 2);
    CHECK(r.errLines() == 1);
    CHECK(r.err.find("auto") != std::string::npos);
    CHECK(r.err.find("equidistant") != std::string::npos);
    CHECK(r.err.find("perspective") == std::string::npos);  // detect refuses it: not listed
    r = runOmnicalib({"video", dir + "/shots/s%d.png", "--model", "auto", "-o", dir + "/v.csv"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("auto") != std::string::npos);
    r = runOmnicalib(
        {"calibrate-images", dir + "/shots", "--model", "fisheye", "-o", dir + "/c.yaml"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(", auto") == std::string::npos);
    CHECK(r.err.find("perspective") == std::string::npos);
}

TEST_CASE("calibrate: a summary line, and the image size given or recorded as unknown",
          "[cli][conventions][para]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_calibrate_size");
    const std::string pts = dir + "/points.csv";
    REQUIRE(runOmnicalib({"simulate", "para-points", "--fc", "300", "--cx", "512", "--cy", "384",
                          "--lines", "4", "--points", "40", "-o", pts})
                .exitCode == 0);
    REQUIRE(cv::imwrite(dir + "/img.png", cv::Mat(768, 1024, CV_8UC1, cv::Scalar(90))));

    // Without --image-size: said on stderr, written as unknown, never as the points' box.
    auto r = runOmnicalib({"calibrate", pts, "-o", dir + "/c.yaml"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("c.yaml: f_c 300.00 px") != std::string::npos);
    CHECK(r.err.find("image size is unknown") != std::string::npos);
    cv::FileStorage fs(dir + "/c.yaml", cv::FileStorage::READ);
    CHECK(fs["image_size"].string() == "unknown");
    // export asks for it; rectify takes the image's (and says so).
    r = runOmnicalib({"export", dir + "/c.yaml", "--to", "opencv-omnidir", "-o", dir + "/o.yaml"});
    CHECK(r.exitCode == 2);
    CHECK(r.errLines() == 1);
    CHECK(r.err.find("--image-size") != std::string::npos);
    CHECK_FALSE(pathExists(dir + "/o.yaml"));
    r = runOmnicalib({"export", dir + "/c.yaml", "--to", "opencv-omnidir", "--image-size",
                      "1024x768", "-o", dir + "/o.yaml"});
    REQUIRE(r.exitCode == 0);
    CHECK(static_cast<int>(
              cv::FileStorage(dir + "/o.yaml", cv::FileStorage::READ)["image_width"]) == 1024);
    r = runOmnicalib(
        {"rectify", dir + "/img.png", "--calibration", dir + "/c.yaml", "-o", dir + "/r.png"});
    CHECK(r.exitCode == 0);
    CHECK(r.err.find("does not record the size") != std::string::npos);

    // With --image-size: written, checked by rectify and export.
    r = runOmnicalib({"calibrate", pts, "--image-size", "1024x768", "-o", dir + "/s.yaml"});
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.empty());
    cv::FileStorage fsz(dir + "/s.yaml", cv::FileStorage::READ);
    CHECK(static_cast<int>(fsz["image_size"][0]) == 1024);
    CHECK(static_cast<int>(fsz["image_size"][1]) == 768);
    r = runOmnicalib({"export", dir + "/s.yaml", "--to", "opencv-omnidir", "--image-size",
                      "640x480", "-o", dir + "/o2.yaml"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("disagrees") != std::string::npos);
    // Points outside the given size.
    r = runOmnicalib({"calibrate", pts, "--image-size", "200x100", "-o", dir + "/t.yaml"});
    CHECK(r.exitCode == 2);
    CHECK(r.err.find("outside the --image-size") != std::string::npos);
}

TEST_CASE("progress: one final bar on a terminal, plain lines in a log", "[cli][conventions]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_progress");
    const std::vector<std::string> args = {"simulate", "sequence", "--model", "para", "--size",
                                           "64x48",    "--frames", "3",       "-o"};
    omnilines_test::RunOptions terminal;
    terminal.stderrTerminal = true;
    std::vector<std::string> a = args;
    a.push_back(dir + "/tty");
    auto r = omnilines_test::runProgram(omnilines_test::omnicalibPath(), a, terminal);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(omnilines_test::countOf(r.err, "3/3") == 1);  // the last state of the bar, drawn once
    CHECK(omnilines_test::countOf(r.err, "\r") >= 1);

    // A log: a line at every step with a zero interval, then the end.
    omnilines_test::RunOptions log;
    log.environment = {"OMNICALIB_PROGRESS_SECONDS=0"};
    a = args;
    a.push_back(dir + "/log");
    r = omnilines_test::runProgram(omnilines_test::omnicalibPath(), a, log);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.err.find("\r") == std::string::npos);
    CHECK(r.err.find("rendering: 1/3 (33 %)") != std::string::npos);
    CHECK(r.err.find("rendering: 3/3 (100 %)") != std::string::npos);
    CHECK(r.err.find("rendering: 3 done in") != std::string::npos);
}

// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib video — one CSV row per frame, bad frames never end the run or poison later
// frames, clear errors for bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "test_support.hpp"

using namespace omnilines_test;

namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream f(path);
    std::string line;
    while (std::getline(f, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

//! Renders a short equiangular sequence; frame 2 is made black, frame 4 comes from another
//! camera (para, other r_vl), frame 5 is a truncated PNG.
std::string makeSequence(double rvl) {
    const std::string dir = scratchDir("video_sequence");
    const auto r = runOmnicalib({"simulate", "sequence", "--model", "equiangular", "--rvl",
                                 std::to_string(rvl), "--size", "640x480", "--frames", "8",
                                 "--seed", "4", "-o", dir});
    REQUIRE(r.exitCode == 0);
    const std::string frames = dir + "/frames/";
    cv::imwrite(frames + "0002.png", cv::Mat::zeros(480, 640, CV_8U));
    const auto other =
        runOmnicalib({"simulate", "render", "--model", "para", "--rvl", "150", "--size", "640x480",
                      "--seed", "9", "-o", frames + "0004.png"});
    REQUIRE(other.exitCode == 0);
    std::ifstream in(frames + "0005.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    writeFile(frames + "0005.png", bytes.substr(0, bytes.size() / 3));
    return dir;
}

}  // namespace

TEST_CASE("omnicalib video: one row per frame, bad frames are rows, later frames unharmed",
          "[cli][video]") {
    if (omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const double rvl = 0.7 * 400;  // 0.7 of the half-diagonal of 640x480
    const std::string dir = makeSequence(rvl);
    const std::string csv = dir + "/frames.csv", summary = dir + "/summary.yaml",
                      avi = dir + "/overlay.avi";
    const auto r = runOmnicalib({"video", dir + "/frames/%04d.png", "--model", "equiangular", "-o",
                                 csv, "--summary", summary, "--overlay-video", avi},
                                300);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const auto rows = readCsv(csv);
    REQUIRE(rows.size() == 9u);
    CHECK(rows[0] == std::vector<std::string>{"frame", "r_vl", "lines", "status", "u0", "v0",
                                              "principal_point_status"});
    for (size_t i = 1; i < rows.size(); ++i) {
        INFO("frame " << i - 1);
        REQUIRE(rows[i].size() == 7u);
        CHECK(rows[i][0] == std::to_string(i - 1));
        const std::string status = rows[i][3];
        if (i - 1 == 2) {
            CHECK(status == "no_lines");
        } else if (i - 1 == 5) {
            CHECK(status == "unreadable");
        } else if (i - 1 == 4) {
            CHECK(status == "ok");  // the other camera's frame: a valid frame, its own r_vl
        } else {
            REQUIRE(status == "ok");
            // Frames before and after the bad ones keep the sequence's r_vl: within 2 %
            // (measured: under 0.5 % on this sequence).
            CHECK(std::abs(std::stod(rows[i][1]) - rvl) / rvl < 0.02);
        }
    }
    cv::FileStorage fs(summary, cv::FileStorage::READ);
    REQUIRE(fs.isOpened());
    CHECK(static_cast<int>(fs["frames"]) == 8);
    CHECK(static_cast<int>(fs["frames_unreadable"]) == 1);
    CHECK(static_cast<int>(fs["frames_no_lines"]) == 1);
    // The sequence estimate ignores the other camera's frame: within 1 %.
    CHECK(std::abs(static_cast<double>(fs["r_vl_sequence"]) - rvl) / rvl < 0.01);
    CHECK(static_cast<double>(fs["frames_per_second"]) > 0);
    CHECK(pathExists(avi));
    for (const std::string& name : listDir(dir)) CHECK(name.find(".tmp") == std::string::npos);
}

TEST_CASE("omnicalib video: missing or non-video input exits 2 and writes nothing",
          "[cli][video]") {
    if (omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("video_bad_input");
    writeFile(dir + "/noise.avi", std::string(5000, '\x5a'));
    const std::vector<std::vector<std::string>> cases = {
        {"video", dir + "/missing.avi", "--model", "equiangular", "-o", dir + "/out.csv"},
        {"video", dir, "--model", "equiangular", "-o", dir + "/out.csv"},
        {"video", dir + "/noise.avi", "--model", "equiangular", "-o", dir + "/out.csv"},
        {"video", dir + "/none/%04d.png", "--model", "equiangular", "-o", dir + "/out.csv"},
        {"video", dir + "/noise.avi", "--model", "fisheye", "-o", dir + "/out.csv"},
        {"video", dir + "/noise.avi", "--model", "hyper", "-o", dir + "/out.csv"},
        {"video", dir + "/noise.avi", "--model", "equiangular", "--solver", "4pt", "-o",
         dir + "/out.csv"},
        {"video", dir + "/noise.avi", "--model", "equiangular", "-o", dir + "/nofolder/out.csv"},
    };
    for (const auto& args : cases) {
        INFO(args[1] << " " << args[3]);
        const auto r = runOmnicalib(args);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK_FALSE(pathExists(dir + "/out.csv"));
    }
}

TEST_CASE("omnicalib video: the same rows for every --threads", "[cli][video]") {
    if (omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("video_threads");
    // 14 frames: the r_vl prior and the cached valid area come from 8 frames back
    // (VideoSequence::kFrameLag), so the last frames run with both; frame 3 is unreadable and
    // passes through the frames in flight as a row of its own.
    const auto sim = runOmnicalib({"simulate", "sequence", "--model", "equiangular", "--size",
                                   "640x480", "--frames", "14", "--seed", "6", "-o", dir});
    REQUIRE(sim.exitCode == 0);
    writeFile(dir + "/frames/0003.png", "not a png");
    std::vector<std::string> outputs;
    for (const char* threads : {"1", "2", "3"}) {
        const std::string csv = dir + "/t" + threads + ".csv";
        const auto r = runOmnicalib({"video", dir + "/frames/%04d.png", "--model", "equiangular",
                                     "--threads", threads, "-o", csv},
                                    300);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        std::ifstream in(csv);
        outputs.emplace_back((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
    }
    const auto rows = readCsv(dir + "/t1.csv");
    REQUIRE(rows.size() == 15u);
    CHECK(rows[4][3] == "unreadable");
    CHECK(rows[14][3] == "ok");
    CHECK(outputs[1] == outputs[0]);
    CHECK(outputs[2] == outputs[0]);
}

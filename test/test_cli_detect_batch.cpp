// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib detect on several images or a folder: one result per image, the summary CSV
// (a non-image file is a row with its status), --jobs, --shard partitions, and bad input that
// exits 2 with one line and writes nothing.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "multi_image_scenes.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

const cv::Size kSize(384, 288);

//! A folder "in" with img0..img2.png of one equiangular camera and a text file "notes.txt".
std::string batchInput(const std::string& name, double* rvl) {
    const std::string dir = omnilines_test::scratchDir(name);
    const std::string in = dir + "/in";
    REQUIRE(::system(("mkdir -p '" + in + "'").c_str()) == 0);
    *rvl = rvlForImage(kSize, 0.7);
    const CameraModel cam(MODEL_EQUIANGULAR, *rvl, cv::Point2d(191.5, 143.5));
    for (int i = 0; i < 3; ++i)
        REQUIRE(cv::imwrite(in + "/img" + std::to_string(i) + ".png",
                            omnilines_test::renderSetImage(cam, kSize, i)));
    omnilines_test::writeFile(in + "/notes.txt", "not an image\n");
    return dir;
}

std::vector<std::vector<std::string> > readCsv(const std::string& path) {
    std::ifstream f(path);
    std::vector<std::vector<std::string> > rows;
    std::string line;
    while (std::getline(f, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

}  // namespace

TEST_CASE("omnicalib detect on a folder: one result per image and a summary row per file",
          "[cli][batch]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    double rvl = 0;
    const std::string dir = batchInput("cli_batch_folder", &rvl);
    const auto r = runOmnicalib(
        {"detect", dir + "/in", "--model", "equiangular", "-o", dir + "/out", "--jobs", "2"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    std::vector<std::string> names = listDir(dir + "/out");
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"img0.yaml", "img1.yaml", "img2.yaml", "summary.csv"});
    const auto rows = readCsv(dir + "/out/summary.csv");
    REQUIRE(rows.size() == 5);
    CHECK(rows[0] == std::vector<std::string>{"image", "r_vl", "lines", "status"});
    for (int i = 0; i < 3; ++i) {
        REQUIRE(rows[1 + i].size() == 4);
        CHECK(rows[1 + i][0] == dir + "/in/img" + std::to_string(i) + ".png");
        CHECK(rows[1 + i][3] == "ok");
        CHECK(std::abs(std::stod(rows[1 + i][1]) / rvl - 1) < 0.02);  // measured 0.63 %
        CHECK(std::stoi(rows[1 + i][2]) > 3);
    }
    CHECK(rows[4] == std::vector<std::string>{dir + "/in/notes.txt", "", "0", "unreadable"});
    // The per-image file is the single-image detection file.
    cv::FileStorage fs(dir + "/out/img1.yaml", cv::FileStorage::READ);
    CHECK(static_cast<std::string>(fs["format"]) == "omnilines-detection");
    CHECK(static_cast<std::string>(fs["image"]) == dir + "/in/img1.png");

    // The same images listed one by one, on one worker, give the same results.
    const auto r2 =
        runOmnicalib({"detect", dir + "/in/img2.png", dir + "/in/img0.png", dir + "/in/img1.png",
                      "--model", "equiangular", "-o", dir + "/out2"});
    REQUIRE(r2.exitCode == 0);
    const auto rows2 = readCsv(dir + "/out2/summary.csv");
    REQUIRE(rows2.size() == 4);
    for (int i = 0; i < 3; ++i) CHECK(rows2[1 + i][1] == rows[1 + i][1]);
}

TEST_CASE("omnicalib detect --shard I/N partitions the sorted list", "[cli][batch]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    double rvl = 0;
    const std::string dir = batchInput("cli_batch_shard", &rvl);
    std::vector<std::string> seen;
    for (int s = 0; s < 3; ++s) {
        const auto r = runOmnicalib({"detect", dir + "/in", "--model", "equiangular", "-o",
                                     dir + "/out", "--shard", std::to_string(s) + "/3"});
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const auto rows = readCsv(dir + "/out/summary-" + std::to_string(s) + "-of-3.csv");
        // Sorted: img0, img1, img2, notes.txt; shard s holds entries s, s + 3, ...
        const size_t expected = s == 0 ? 2 : 1;
        REQUIRE(rows.size() == expected + 1);
        for (size_t k = 1; k < rows.size(); ++k) seen.push_back(rows[k][0]);
    }
    const std::vector<std::string> all{dir + "/in/img0.png", dir + "/in/img1.png",
                                       dir + "/in/img2.png", dir + "/in/notes.txt"};
    CHECK(seen == std::vector<std::string>{all[0], all[3], all[1], all[2]});
}

TEST_CASE("omnicalib detect batch: bad input exits 2 with one line and writes nothing",
          "[cli][batch]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    double rvl = 0;
    const std::string dir = batchInput("cli_batch_bad", &rvl);
    const std::vector<std::string> base{"detect", dir + "/in", "--model", "equiangular"};
    const std::vector<std::vector<std::string> > cases{
        {"-o", dir + "/out", "--shard", "3/2"},
        {"-o", dir + "/out", "--shard", "0/0"},
        {"-o", dir + "/out", "--shard", "one/two"},
        {"-o", dir + "/out", "--shard", "1"},
        {"-o", dir + "/out", "--shard", "-1/2"},
        {"-o", dir + "/out", "--jobs", "0"},
        {"-o", dir + "/out", "--jobs", "-2"},
        {"-o", dir + "/missing/out"},
        {"-o", dir + "/out.yaml"},
        {"-o", dir + "/out", "--model", "perspective"},
        {"-o", dir + "/out", dir + "/in/absent.png"},
        {"-o", dir + "/in"},
        {"-o", dir + "/out", dir + "/dup/img0.png"},  // two inputs would write img0.yaml
    };
    REQUIRE(
        ::system(("mkdir -p '" + dir + "/dup' && cp '" + dir + "/in/img0.png' '" + dir + "/dup/'")
                     .c_str()) == 0);
    for (const auto& extra : cases) {
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = runOmnicalib(args);
        std::string shown;
        for (const std::string& a : extra) shown += " " + a;
        INFO(shown << "\n" << r.err);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK_FALSE(pathExists(dir + "/out"));
        CHECK_FALSE(pathExists(dir + "/out.yaml"));
        CHECK(listDir(dir + "/in").size() == 4);
    }
}

TEST_CASE("omnicalib detect batch without any result exits 1 and writes nothing", "[cli][batch]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_batch_none");
    omnilines_test::writeFile(dir + "/a.txt", "text\n");
    omnilines_test::writeFile(dir + "/b.png", "not a png\n");
    const auto r = runOmnicalib(
        {"detect", dir + "/a.txt", dir + "/b.png", "--model", "para", "-o", dir + "/out"});
    CHECK(r.exitCode == 1);
    CHECK(r.errLines() == 1);
    // The statuses are in the one-line message; a failed run writes no file (and creates no
    // output folder).
    CHECK(r.err.find("unreadable 2") != std::string::npos);
    CHECK_FALSE(pathExists(dir + "/out"));
}

TEST_CASE("omnicalib detect batch with --model auto records the choice per image", "[cli][batch]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    double rvl = 0;
    const std::string dir = batchInput("cli_batch_auto", &rvl);
    const auto r = runOmnicalib({"detect", dir + "/in/img0.png", dir + "/in/img1.png", "--model",
                                 "auto", "-o", dir + "/out", "--jobs", "2"});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    for (const char* name : {"/out/img0.yaml", "/out/img1.yaml"}) {
        cv::FileStorage fs(dir + name, cv::FileStorage::READ);
        REQUIRE(fs.isOpened());
        // Which family wins on these small images is the selection's business (its own tests);
        // here: the choice is recorded as by the single-image command.
        CHECK_FALSE(static_cast<std::string>(fs["model_selection"]["family"]).empty());
        CHECK_FALSE(static_cast<std::string>(fs["model"]).empty());
        CHECK_FALSE(static_cast<std::string>(fs["principal_point_status"]).empty());
    }
}

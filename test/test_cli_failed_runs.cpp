// SPDX-License-Identifier: Apache-2.0
// CLI (issue 14, item 1): a run that fails leaves every file that was there exactly as it was,
// for every command and every output it has; no temporary is left behind.
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>

#include "cli_runner.hpp"
#include "multi_image_scenes.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::runOmnicalib;
using omnilines_test::writeFile;

namespace {

//! Files standing at the output paths before the run, with distinct contents.
class StaleOutputs {
  public:
    void add(const std::string& path) {
        const std::string text = "stale " + path + "\n";
        writeFile(path, text);
        files_[path] = text;
    }
    //! Every file is still there, byte for byte.
    void checkUntouched() const {
        for (const auto& f : files_) {
            INFO(f.first);
            CHECK(omnilines_test::readFile(f.first) == f.second);
        }
    }

  private:
    std::map<std::string, std::string> files_;
};

std::vector<std::string> sortedNames(const std::string& dir) {
    std::vector<std::string> names = listDir(dir);
    std::sort(names.begin(), names.end());
    return names;
}

//! Runs a command that must fail with @p code, and checks @p dir holds exactly what it held.
void runFailing(const std::vector<std::string>& args, int code, const std::string& dir) {
    const std::vector<std::string> before = sortedNames(dir);
    const auto r = runOmnicalib(args, 300);
    std::string shown;
    for (const std::string& a : args) shown += " " + a;
    INFO("omnicalib" << shown << "\n" << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exitCode == code);
    CHECK(r.errLines() == 1);
    CHECK(sortedNames(dir) == before);  // nothing added, nothing removed, no temporary
}

//! A rendered equiangular corridor of @p size (pose varied by @p seed).
void renderImage(const std::string& path, cv::Size size, int seed) {
    const CameraModel camera(MODEL_EQUIANGULAR, rvlForImage(size, 0.7),
                             cv::Point2d(size.width / 2.0, size.height / 2.0));
    REQUIRE(cv::imwrite(path, omnilines_test::renderCorridorImage(camera, size, seed)));
}

}  // namespace

TEST_CASE("a failed detect leaves the older result and overlay as they were", "[cli][failed-run]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("failed_detect");
    REQUIRE(cv::imwrite(dir + "/black.png", cv::Mat::zeros(240, 320, CV_8UC1)));
    writeFile(dir + "/text.png", "not an image\n");
    StaleOutputs stale;
    stale.add(dir + "/out.yaml");
    stale.add(dir + "/ov.png");
    // No line-image (exit 1), and an input that is not an image (exit 2).
    runFailing({"detect", dir + "/black.png", "--model", "equiangular", "-o", dir + "/out.yaml",
                "--overlay", dir + "/ov.png"},
               1, dir);
    runFailing({"detect", dir + "/text.png", "--model", "equiangular", "-o", dir + "/out.yaml",
                "--overlay", dir + "/ov.png"},
               2, dir);
    stale.checkUntouched();
}

TEST_CASE("a failed batch detect leaves the summary and the per-image files as they were",
          "[cli][failed-run][batch]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("failed_batch");
    REQUIRE(::mkdir((dir + "/in").c_str(), 0755) == 0);
    REQUIRE(::mkdir((dir + "/out").c_str(), 0755) == 0);
    REQUIRE(cv::imwrite(dir + "/in/a.png", cv::Mat::zeros(240, 320, CV_8UC1)));
    writeFile(dir + "/in/b.png", "not a png\n");
    StaleOutputs stale;
    stale.add(dir + "/out/summary.csv");
    stale.add(dir + "/out/a.yaml");
    stale.add(dir + "/out/b.yaml");
    runFailing({"detect", dir + "/in", "--model", "para", "-o", dir + "/out/"}, 1, dir + "/out");
    stale.checkUntouched();
    // A new output folder is not left behind either.
    runFailing({"detect", dir + "/in", "--model", "para", "-o", dir + "/new"}, 1, dir);
}

TEST_CASE("a failed calibrate-images leaves the calibration and the per-image files",
          "[cli][failed-run][multi_image]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("failed_calibrate_images");
    REQUIRE(::mkdir((dir + "/in").c_str(), 0755) == 0);
    REQUIRE(::mkdir((dir + "/black").c_str(), 0755) == 0);
    REQUIRE(::mkdir((dir + "/per").c_str(), 0755) == 0);
    const cv::Size size(320, 240);
    renderImage(dir + "/in/img0.png", size, 1);
    renderImage(dir + "/in/img1.png", size, 2);
    for (const char* name : {"/black/k0.png", "/black/k1.png"})
        REQUIRE(cv::imwrite(dir + name, cv::Mat::zeros(size, CV_8UC1)));
    StaleOutputs stale;
    stale.add(dir + "/calib.yaml");
    stale.add(dir + "/per/img0.yaml");
    // No calibration (exit 1).
    runFailing({"calibrate-images", dir + "/black", "--model", "equiangular", "-o",
                dir + "/calib.yaml", "--per-image", dir + "/per"},
               1, dir);
    // The calibration succeeds, but a per-image output cannot be written (a folder stands at
    // per/img1.yaml): the calibration, computed first, must not replace the older one.
    REQUIRE(::mkdir((dir + "/per/img1.yaml").c_str(), 0755) == 0);
    runFailing({"calibrate-images", dir + "/in", "--model", "equiangular", "-o",
                dir + "/calib.yaml", "--per-image", dir + "/per"},
               2, dir + "/per");
    stale.checkUntouched();
}

TEST_CASE("a failed video leaves the CSV and the summary as they were", "[cli][failed-run]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("failed_video");
    REQUIRE(::mkdir((dir + "/frames").c_str(), 0755) == 0);
    for (const char* name : {"/frames/0000.png", "/frames/0001.png", "/frames/0002.png"})
        REQUIRE(cv::imwrite(dir + name, cv::Mat::zeros(240, 320, CV_8UC1)));
    StaleOutputs stale;
    stale.add(dir + "/frames.csv");
    stale.add(dir + "/summary.yaml");
    runFailing({"video", dir + "/frames/%04d.png", "--model", "para", "-o", dir + "/frames.csv",
                "--summary", dir + "/summary.yaml"},
               1, dir);
    stale.checkUntouched();
}

TEST_CASE("a failed simulate sequence leaves the older frames as they were",
          "[cli][failed-run][simulate]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("failed_sequence");
    REQUIRE(::mkdir((dir + "/seq").c_str(), 0755) == 0);
    REQUIRE(::mkdir((dir + "/seq/frames").c_str(), 0755) == 0);
    StaleOutputs stale;
    stale.add(dir + "/seq/frames/0000.png");
    stale.add(dir + "/seq/poses.csv");
    stale.add(dir + "/seq/sequence.yaml");
    // Frame 1 cannot be written (a folder stands there): the run fails after frame 0.
    REQUIRE(::mkdir((dir + "/seq/frames/0001.png").c_str(), 0755) == 0);
    runFailing({"simulate", "sequence", "--model", "equiangular", "--size", "160x120", "--frames",
                "3", "-o", dir + "/seq/"},
               2, dir + "/seq/frames");
    stale.checkUntouched();
}

TEST_CASE("failed rectify export fit calibrate and simulate runs leave their outputs",
          "[cli][failed-run]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("failed_others");
    REQUIRE(cv::imwrite(dir + "/img.png", cv::Mat::zeros(240, 320, CV_8UC1)));
    {
        cv::FileStorage fs(dir + "/calib.yaml", cv::FileStorage::WRITE);
        CameraModel(MODEL_EQUISOLID, 300, cv::Point2d(511.5, 383.5)).write(fs);
        fs << "image_size" << std::vector<int>{1024, 768};
    }
    REQUIRE(runOmnicalib({"simulate", "para-points", "--lines", "4", "--points", "30", "-o",
                          dir + "/points.csv"})
                .exitCode == 0);
    StaleOutputs stale;
    for (const char* name :
         {"/out.png", "/out.yaml", "/line.yaml", "/c.yaml", "/sim.png", "/pts.csv"})
        stale.add(dir + name);
    // The calibration is for 1024x768 images.
    runFailing(
        {"rectify", dir + "/img.png", "--calibration", dir + "/calib.yaml", "-o", dir + "/out.png"},
        2, dir);
    // No model can follow the camera within 1e-300 px: the fit fails (exit 1).
    runFailing({"export", dir + "/calib.yaml", "--to", "opencv-omnidir", "--tolerance", "1e-300",
                "-o", dir + "/out.yaml"},
               1, dir);
    runFailing(
        {"fit", dir + "/points.csv", "--method", "ams", "--line", "77", "-o", dir + "/line.yaml"},
        2, dir);
    runFailing({"calibrate", dir + "/img.png", "-o", dir + "/c.yaml"}, 2, dir);
    runFailing({"simulate", "render", "--model", "para", "--size", "64x48", "-o", dir + "/sim.png",
                "--truth", dir + "/nofolder/truth.yaml"},
               2, dir);
    runFailing({"simulate", "points", "--model", "para", "--arc", "0", "-o", dir + "/pts.csv"}, 2,
               dir);
    stale.checkUntouched();
}

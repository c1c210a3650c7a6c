// SPDX-License-Identifier: Apache-2.0
// CLI: omnicalib simulate render / points / sequence: outputs, ground truth, bad input.
#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines.hpp>
#include <opencv2/omnilines/simulation.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "test_support.hpp"

using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;
using omnilines_test::scratchDir;

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
}

}  // namespace

TEST_CASE("omnicalib simulate render writes the image and its ground truth", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_simulate_render");
    const std::string png = dir + "/hyper.png", yaml = dir + "/hyper.yaml";
    const auto r = runOmnicalib({"simulate", "render", "--model", "hyper", "--size", "320x240",
                                 "--hyper-focal", "120", "--view", "vertical", "--seed", "3",
                                 "--circle", "150", "-o", png, "--truth", yaml});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("r_vl 140.00") != std::string::npos);  // 0.7 of the half-diagonal 200
    const cv::Mat img = cv::imread(png, cv::IMREAD_UNCHANGED);
    REQUIRE(img.type() == CV_8UC1);
    CHECK(img.size() == cv::Size(320, 240));
    CHECK(img.at<uchar>(0, 0) == 0);  // 200 px from the principal point, beyond the circle
    CHECK(img.at<uchar>(120, 160) > 0);
    const cv::omnilines::SyntheticImage t = cv::omnilines::loadSyntheticTruth(yaml);
    CHECK(t.camera.type() == cv::omnilines::MODEL_HYPER);
    CHECK(t.camera.rvl() == 140.0);
    CHECK(t.camera.hyperFocal() == 120.0);
    CHECK(t.camera.principalPoint() == cv::Point2d(160, 120));
    CHECK(t.imageSize == cv::Size(320, 240));
    CHECK(t.params.imageCircleRadius == 150.0);
    CHECK(t.lines.size() > 10u);
    for (const auto& l : t.lines) {
        CHECK(std::abs(cv::norm(l.normal) - 1) < 1e-12);
        CHECK(l.imageLength > 0);
    }
    // The same command gives the same bytes.
    const std::string png2 = dir + "/again.png";
    REQUIRE(runOmnicalib({"simulate", "render", "--model", "hyper", "--size", "320x240",
                          "--hyper-focal", "120", "--view", "vertical", "--seed", "3", "--circle",
                          "150", "-o", png2})
                .exitCode == 0);
    CHECK(readText(png) == readText(png2));
    CHECK(omnilines_test::listDir(dir).size() == 3u);  // no temporaries left
}

TEST_CASE("omnicalib simulate render paints distractors and optics", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_simulate_hard");
    const std::string png = dir + "/para.png", yaml = dir + "/para.yaml";
    const auto r = runOmnicalib({"simulate",
                                 "render",
                                 "--model",
                                 "para",
                                 "--size",
                                 "320x240",
                                 "--rvl",
                                 "100",
                                 "--max-elevation",
                                 "100",
                                 "--distractors",
                                 "0.5",
                                 "--distractor-seed",
                                 "7",
                                 "--rim-band",
                                 "--reflection",
                                 "-o",
                                 png,
                                 "--truth",
                                 yaml});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("curved non-lines") != std::string::npos);
    const cv::Mat img = cv::imread(png, cv::IMREAD_UNCHANGED);
    REQUIRE(img.type() == CV_8UC1);
    CHECK(img.at<uchar>(120, 160) < 45);  // the dark reflection at the principal point
    const cv::omnilines::SyntheticImage t = cv::omnilines::loadSyntheticTruth(yaml);
    CHECK(t.params.rimBand);
    CHECK(t.params.reflection);
    int painted = 0, optics = 0;
    for (const auto& d : t.distractors) (d.face >= 0 ? painted : optics)++;
    CHECK(painted > 5);
    CHECK(optics == 4);  // reflection, halo, rim, field-of-view circle
    // Without the new flags, the same render as before they existed: no distractors but the
    // field-of-view circle, no optics.
    const auto plain = runOmnicalib({"simulate", "render", "--model", "para", "--size", "320x240",
                                     "--rvl", "100", "--max-elevation", "100", "-o",
                                     dir + "/plain.png", "--truth", dir + "/plain.yaml"});
    REQUIRE(plain.exitCode == 0);
    const cv::omnilines::SyntheticImage tp = cv::omnilines::loadSyntheticTruth(dir + "/plain.yaml");
    REQUIRE(tp.distractors.size() == 1u);
    CHECK(tp.distractors[0].label == "fov");
    CHECK(!tp.params.rimBand);
    CHECK(!tp.params.reflection);
}

TEST_CASE("omnicalib simulate points writes the calibrate CSV", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_simulate_points");
    const std::string csv = dir + "/points.csv", yaml = dir + "/truth.yaml";
    const auto r =
        runOmnicalib({"simulate", "points",   "--model", "para",  "--rvl",   "300",     "--lines",
                      "4",        "--points", "25",      "--arc", "60",      "--sigma", "0",
                      "--seed",   "5",        "-o",      csv,     "--truth", yaml});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const std::vector<std::string> rows = lines(readText(csv));
    REQUIRE(rows.size() == 101u);
    CHECK(rows[0] == "line,u,v,gu,gv");
    CHECK(rows[1].rfind("0,", 0) == 0);
    CHECK(rows[100].rfind("3,", 0) == 0);
    // Noise-free points lie on the line-image of their true normal.
    cv::FileStorage fs(yaml, cv::FileStorage::READ);
    REQUIRE(fs.isOpened());
    cv::omnilines::CameraModel cam;
    cam.read(fs.root());
    CHECK(cam.principalPoint() == cv::Point2d(512, 384));
    const cv::FileNode normals = fs["lines"];
    REQUIRE(normals.size() == 4u);
    std::vector<double> n;
    normals[2]["normal"] >> n;
    const cv::omnilines::LineImage li(cam, cv::Vec3d(n[0], n[1], n[2]));
    double u, v;
    REQUIRE(std::sscanf(rows[60].c_str(), "2,%lf,%lf", &u, &v) == 2);
    CHECK(std::abs(li.algebraicDistance(cv::Point2d(u, v))) < 1e-6);
}

TEST_CASE("omnicalib simulate sequence writes frames and per-frame poses", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_simulate_sequence") + "/walk";
    const auto r =
        runOmnicalib({"simulate", "sequence", "--model", "equisolid", "--size", "160x120",
                      "--frames", "3", "--step", "0.1", "--frame-truth", "-o", dir});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    for (const char* f : {"/frames/0000.png", "/frames/0002.png", "/frames/0002.yaml", "/poses.csv",
                          "/sequence.yaml"})
        CHECK(pathExists(dir + f));
    const std::vector<std::string> rows = lines(readText(dir + "/poses.csv"));
    REQUIRE(rows.size() == 4u);
    CHECK(rows[0].rfind("frame,file,x,y,z,r00", 0) == 0);
    cv::FileStorage fs(dir + "/sequence.yaml", cv::FileStorage::READ);
    REQUIRE(fs["frames"].size() == 3u);
    std::vector<double> p0, p2;
    fs["frames"][0]["position"] >> p0;
    fs["frames"][2]["position"] >> p2;
    CHECK(p2[1] - p0[1] == Approx(0.2));  // forward 0.1 m per frame
    const auto t2 = cv::omnilines::loadSyntheticTruth(dir + "/frames/0002.yaml");
    CHECK(t2.pose.position[1] == Approx(p2[1]));
}

TEST_CASE("omnicalib simulate rejects bad input with exit 2 and leaves nothing", "[cli]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = scratchDir("cli_simulate_bad");
    const std::string png = dir + "/out.png";
    struct Case {
        std::vector<std::string> args;
        std::string mention;
    };
    const std::vector<std::string> render = {"simulate", "render", "--size", "320x240"};
    const auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = render;
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    const Case cases[] = {
        {with({"--model", "fisheye", "-o", png}), "fisheye"},
        {with({"--model", "para", "--rvl", "0", "-o", png}), "--rvl"},
        {with({"--model", "para", "--rvl", "-4", "-o", png}), "--rvl"},
        {with({"--model", "para", "--rvl", "nan", "-o", png}), "rvl"},
        {with({"--model", "para", "--rvl", "inf", "-o", png}), "rvl"},
        {with({"--model", "para", "--principal-point", "400,10", "-o", png}), "--principal-point"},
        {with({"--model", "para", "--principal-point", "12", "-o", png}), "--principal-point"},
        {with({"--model", "para", "--supersample", "0", "-o", png}), "--supersample"},
        {with({"--model", "para", "--noise", "nan", "-o", png}), "noise"},
        {with({"--model", "para", "--view", "sideways", "-o", png}), "--view"},
        {with({"--model", "perspective", "--rvl", "100", "-o", png}), "--focal"},
        {with({"--model", "para", "--focal", "100", "-o", png}), "--focal"},
        {with({"--model", "para", "--hyper-focal", "100", "-o", png}), "--hyper-focal"},
        {with({"--model", "para", "-o", "/nonexistent/dir/out.png"}), "/nonexistent/dir"},
        {with({"--model", "para", "-o", png, "--truth", dir + "/t.txt"}), "--truth"},
        {with({"--model", "para", "-o", dir + "/out.xyz"}), "out.xyz"},
        {{"simulate", "render", "--model", "para", "--size", "0x240", "-o", png}, "--size"},
        {{"simulate", "points", "--model", "para", "--lines", "0", "-o", dir + "/p.csv"},
         "--lines"},
        {{"simulate", "points", "--model", "para", "--arc", "170", "--max-elevation", "30", "-o",
          dir + "/p.csv"},
         "arc"},
        {{"simulate", "sequence", "--model", "para", "--frames", "0", "-o", dir + "/seq"},
         "--frames"},
        {with({"--model", "equiangular", "--reflection", "-o", png}), "--reflection"},
        {with({"--model", "para", "--rim-band", "-o", png}), "--rim-band"},
        {with({"--model", "para", "--distractors", "-1", "-o", png}), "--distractors"},
        {with({"--model", "para", "--rim-band", "--max-elevation", "100", "--rim-width", "0", "-o",
               png}),
         "--rim-width"},
        {{"simulate", "sequence", "--model", "stereographic", "--rim-band", "-o", dir + "/seq"},
         "--rim-band"},
        {{"simulate", "sequence", "--model", "para", "-o", "/nonexistent/seq"}, "/nonexistent"},
    };
    for (const Case& c : cases) {
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        INFO("omnicalib " << joined);
        const auto r = runOmnicalib(c.args);
        INFO(r.err);
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK(omnilines_test::listDir(dir).empty());
    }
}

// SPDX-License-Identifier: Apache-2.0
// The README's examples run as written (issue 14, item 6): every command of the "Command line"
// block of README.md, in its order and in one folder as a user would type them, on generated
// inputs named as the block names them (IMAGE, shots/, frames/%04d.png, points.csv). Optional
// parts in [brackets] are left out.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <set>

#include "cli_runner.hpp"
#include "multi_image_scenes.hpp"
#include "test_support.hpp"

using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

namespace {

//! The lines of the first ```sh block after "## Command line" in README.md.
std::vector<std::string> commandBlock() {
    std::ifstream f(std::string(OMNILINES_SOURCE_DIR) + "/README.md");
    REQUIRE(f.good());
    std::vector<std::string> lines;
    bool inSection = false, inBlock = false;
    for (std::string line; std::getline(f, line);) {
        if (line.rfind("## ", 0) == 0) inSection = line == "## Command line";
        if (!inSection) continue;
        if (line.rfind("```", 0) == 0) {
            if (inBlock) break;
            inBlock = true;
            continue;
        }
        if (inBlock && line.rfind("omnicalib", 0) == 0) lines.push_back(line);
    }
    return lines;
}

/** The arguments of one command line as a POSIX shell splits it: single quotes group, an
    unquoted '#' after a space starts the comment, an unquoted [...] is an optional part. */
std::vector<std::string> splitCommand(const std::string& line) {
    std::vector<std::string> args;
    std::string current;
    bool quoted = false, inWord = false;
    int optional = 0;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '\'')
                quoted = false;
            else if (optional == 0)
                current += c;
            continue;
        }
        if (c == '\'') {
            quoted = inWord = true;
        } else if (c == '[') {
            ++optional;
        } else if (c == ']' && optional > 0) {
            --optional;
        } else if (c == '#' && !inWord) {
            break;
        } else if (c == ' ') {
            if (inWord && optional == 0) args.push_back(current);
            current.clear();
            inWord = false;
        } else if (optional == 0) {
            current += c;
            inWord = true;
        }
    }
    if (inWord && optional == 0) args.push_back(current);
    return args;
}

//! A rendered corridor image of @p model at @p path.
void render(const std::string& path, int model, cv::Size size, double rvl, int seed) {
    const cv::omnilines::CameraModel camera(model, rvl,
                                            cv::Point2d(size.width / 2.0, size.height / 2.0));
    REQUIRE(cv::imwrite(path, omnilines_test::renderCorridorImage(camera, size, seed)));
}

}  // namespace

TEST_CASE("the README's command-line examples run as written", "[cli][readme]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::vector<std::string> lines = commandBlock();
    // The block shows every command: a parse that found less would test nothing.
    std::set<std::string> commands;
    for (const std::string& l : lines) {
        const std::vector<std::string> a = splitCommand(l);
        if (a.size() > 1) commands.insert(a[1]);
    }
    for (const char* c : {"detect", "calibrate-images", "video", "calibrate", "fit", "rectify",
                          "export", "simulate", "models", "--help"})
        CHECK(commands.count(c) == 1);
    REQUIRE(lines.size() >= 12u);

    // The inputs the block names: IMAGE (a 1024x768 fisheye, the size the block's calibrate
    // gives), shots/ (two images of one equisolid camera), frames/ (a short para sequence) and
    // points.csv (paracatadioptric line-images of a 1024x768 camera).
    const std::string dir = omnilines_test::scratchDir("readme_commands");
    using namespace cv::omnilines;
    render(dir + "/image.png", MODEL_EQUIANGULAR, cv::Size(1024, 768), 448, 1);
    REQUIRE(::mkdir((dir + "/shots").c_str(), 0755) == 0);
    REQUIRE(::mkdir((dir + "/frames").c_str(), 0755) == 0);
    for (int i = 0; i < 2; ++i)
        render(dir + "/shots/shot" + std::to_string(i) + ".png", MODEL_EQUISOLID,
               cv::Size(320, 240), 140, i + 2);
    for (int i = 0; i < 3; ++i)
        render(dir + "/frames/000" + std::to_string(i) + ".png", MODEL_PARA, cv::Size(320, 240),
               140, i + 5);
    REQUIRE(runOmnicalib({"simulate", "para-points", "--fc", "300", "--cx", "512", "--cy", "384",
                          "--lines", "4", "--points", "50", "--sigma", "0.3", "-o",
                          dir + "/points.csv"})
                .exitCode == 0);

    omnilines_test::RunOptions options;
    options.workingDir = dir;
    options.timeoutSeconds = 600;
    for (const std::string& line : lines) {
        std::vector<std::string> args = splitCommand(line);
        args.erase(args.begin());  // "omnicalib"
        for (std::string& a : args)
            if (a == "IMAGE") a = "image.png";
        INFO(line);
        const auto r = omnilines_test::runProgram(omnilines_test::omnicalibPath(), args, options);
        INFO("stderr: " << r.err);
        CHECK(r.signal == 0);
        REQUIRE(r.exitCode == 0);
        // What it says it writes is there.
        for (size_t i = 0; i + 1 < args.size(); ++i)
            if (args[i] == "-o" || args[i] == "--overlay" || args[i] == "--summary" ||
                args[i] == "--truth")
                CHECK(pathExists(dir + "/" + args[i + 1]));
    }
}

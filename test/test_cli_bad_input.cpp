// SPDX-License-Identifier: Apache-2.0
// CLI: the bad-input suite of issue 7, end to end on the real binary. Every case exits 1 or 2,
// dies by no signal, prints at most three lines on stderr naming the input and the problem
// (no raw exception or assertion text), and leaves no output file (nor a temporary) behind.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/omnilines/synthetic_scene.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <sstream>

#include "cli_runner.hpp"
#include "test_support.hpp"

using namespace cv::omnilines;
using omnilines_test::listDir;
using omnilines_test::runOmnicalib;
using omnilines_test::writeFile;

namespace {

const cv::Size kSize(320, 240);

std::string readBytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

//! @p count seeded random bytes.
std::string randomBytes(size_t count, unsigned seed) {
    std::mt19937 rng(seed);
    std::string s(count, '\0');
    for (char& c : s) c = static_cast<char>(rng() & 0xff);
    return s;
}

//! The fixtures every case reads, in folder @p dir (the cases write only into out/).
void writeInputs(const std::string& dir) {
    const CameraModel camera(MODEL_EQUIANGULAR, rvlForImage(kSize, 0.8), cv::Point2d(159.5, 119.5));
    const Scene scene = Scene::corridor();
    const SyntheticImage img =
        renderSyntheticImage(camera, kSize, scene, presetPose(scene, VIEW_CORRIDOR));
    REQUIRE(cv::imwrite(dir + "/img.png", img.image));
    const std::string png = readBytes(dir + "/img.png");
    writeFile(dir + "/truncated.png", png.substr(0, png.size() / 3));
    writeFile(dir + "/random.png", randomBytes(4096, 7));
    writeFile(dir + "/empty.png", "");
    REQUIRE(cv::imwrite(dir + "/tiny.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(200))));
    REQUIRE(cv::imwrite(dir + "/black.png", cv::Mat::zeros(kSize, CV_8UC1)));
    writeFile(dir + "/notadir", "a file where a folder is expected\n");
    {
        cv::FileStorage fs(dir + "/calib.yaml", cv::FileStorage::WRITE);
        camera.write(fs);
        fs << "image_size" << std::vector<int>{kSize.width, kSize.height};
    }
    const std::string good =
        "model: equiangular\nimage_size: [320, 240]\n"
        "principal_point: [159.5, 119.5]\n";
    writeFile(dir + "/negfocal.yaml", good + "r_vl: -200\n");
    writeFile(dir + "/negpersp.yaml",
              "model: perspective\nimage_size: [320, 240]\n"
              "principal_point: [159.5, 119.5]\nfocal: -200\n");
    writeFile(dir + "/negpara.yaml", "%YAML:1.0\nr_c: 1\nf_c: -300\ns_k: 0\nc_x: 1\nc_y: 2\n");
    writeFile(dir + "/malformed.yaml", "%YAML:1.0\nmodel: [equiangular\nr_vl: {300\n");
    // Found by fuzz_calibration_yaml: a matrix whose rows is not a number made the reader
    // allocate 51 GB (cv::FileNode >> Mat trusts rows and cols).
    writeFile(dir + "/hc_rows.yaml",
              "%YAML:1.0\n---\nmodel: para\nH_c: !!opencv-matrix\n   rows: $\n   cols: 3\n"
              "   dt: d\n   data: [ 440., 3., 500., 0., 400., 380., 0., 0., 1. ]\n");
    // Found by fuzz_calibration_yaml: OpenCV 4.6's YAML parser throws std::length_error on this
    // file; it escaped the readers' cv::Exception handlers (exit 1, "basic_string::_M_create").
    writeFile(dir + "/length_error.yaml",
              "%YAML:1.0\n"
              "---\n"
              "model: para\n"
              "r_c: 1.1\n"
              "f_c5c00_y: 380\n"
              "H_c: !!opencv-matrix\n"
              "   rows: 3\n"
              "   cocols: 3\n"
              "   : d\n"
              "   data: [ 440.,\xdf"
              "3., 500., 0., 40ara\n"
              "r_c: 1.1, 0., 1. ]\n");
    // Found by fuzz_calibration_yaml: OpenCV 4.6's YAML parser never returns on this file.
    writeFile(dir + "/never_ends.yaml", " -c\nc\n-");
    writeFile(dir + "/hc_big.yaml",
              "%YAML:1.0\n---\nmodel: para\nH_c: !!opencv-matrix\n   rows: 100000\n"
              "   cols: 100000\n   dt: d\n   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n");
    // Points: a good file of four circle arcs, then its broken variants.
    std::string pts = "line,u,v\n";
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 20; ++i) {
            const double r = 150 + 40 * k, a = 0.3 * k + 0.05 * i;
            pts += std::to_string(k) + "," + std::to_string(300 + r * std::cos(a)) + "," +
                   std::to_string(200 + r * std::sin(a) - 60 * k) + "\n";
        }
    writeFile(dir + "/good.csv", pts);
    writeFile(dir + "/header.csv", "line,x,y\n0,1,2\n");
    writeFile(dir + "/extra.csv", "line,u,v\n0,1,2,3\n");
    writeFile(dir + "/missing_col.csv", "line,u,v\n0,1\n");
    writeFile(dir + "/text.csv", "line,u,v\n0,1,two\n");
    writeFile(dir + "/nan.csv", "line,u,v\n0,1,2\n0,NaN,3\n");
    writeFile(dir + "/huge.csv", "line,u,v\n0,1e308,1e308\n");
    writeFile(dir + "/single_point.csv", "line,u,v\n0,10,20\n");
    std::string oneLine = "line,u,v\n", collinear = "line,u,v\n";
    for (int i = 0; i < 20; ++i) {
        oneLine += "0," + std::to_string(100 + 80 * std::cos(0.1 * i)) + "," +
                   std::to_string(100 + 80 * std::sin(0.1 * i)) + "\n";
        for (int k = 0; k < 3; ++k)
            collinear += std::to_string(k) + "," + std::to_string(5 * i) + "," +
                         std::to_string(3 * i + 40 * k) + "\n";
    }
    writeFile(dir + "/one_line.csv", oneLine);
    writeFile(dir + "/collinear.csv", collinear);
    writeFile(dir + "/noise.avi", randomBytes(8192, 11));
}

/** An MJPG video of @p frames black 64x64 frames whose frame 1 has its JPEG data overwritten
    with random bytes (the container is intact; the frame cannot be decoded). */
bool writeVideoWithBadFrame(const std::string& path, int frames) {
    {
        cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 64),
                          false);
        if (!w.isOpened()) return false;
        for (int i = 0; i < frames; ++i) w.write(cv::Mat::zeros(64, 64, CV_8UC1));
    }
    std::string bytes = readBytes(path);
    // JPEG frames start with FF D8 (start of image): corrupt the second one after its marker.
    const size_t first = bytes.find("\xff\xd8");
    const size_t second = first == std::string::npos ? first : bytes.find("\xff\xd8", first + 2);
    if (second == std::string::npos || second + 200 > bytes.size()) return false;
    const std::string garbage = randomBytes(150, 3);
    bytes.replace(second + 2, garbage.size(), garbage);
    writeFile(path, bytes);
    return true;
}

struct Case {
    std::string what;               //!< the issue's case
    std::vector<std::string> args;  //!< omnicalib arguments
    int code;                       //!< expected exit code
    std::string mention;            //!< stderr must contain this
};

//! Raw library / runtime text that a one-line message must not contain.
const char* const kRawText[] = {"terminate called", "what():",       "OpenCV(", "error: (-",
                                "Assertion",        "cv::Exception", "std::",   "Segmentation"};

void check(const Case& c, const std::string& outDir) {
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    INFO(c.what << ": omnicalib " << joined);
    const auto r = runOmnicalib(c.args);
    INFO("exit " << r.exitCode << ", stderr: " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exitCode == c.code);
    CHECK(r.errLines() >= 1);
    CHECK(r.errLines() <= 3);
    CHECK(r.err.find(c.mention) != std::string::npos);
    for (const char* raw : kRawText) CHECK(r.err.find(raw) == std::string::npos);
    CHECK(listDir(outDir).empty());  // no output, no temporary
}

}  // namespace

TEST_CASE("CLI bad-input suite: images, numbers, files, videos", "[cli][bad-input]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string in = omnilines_test::scratchDir("cli_bad_input");
    const std::string out = omnilines_test::scratchDir("cli_bad_input_out");
    writeInputs(in);
    const std::string yaml = out + "/r.yaml", png = out + "/r.png", csv = out + "/r.csv";
    const std::string img = in + "/img.png", calib = in + "/calib.yaml";
    // detect IMAGE, with --model equiangular and -o unless @p extra gives them.
    auto detect = [&](const std::string& image, std::vector<std::string> extra = {}) {
        std::vector<std::string> a{"detect", image};
        auto has = [&](const char* o) {
            return std::find(extra.begin(), extra.end(), o) != extra.end();
        };
        if (!has("--model")) a.insert(a.end(), {"--model", "equiangular"});
        if (!has("-o")) a.insert(a.end(), {"-o", yaml});
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    auto rectify = [&](const std::string& image, const std::string& calibration) {
        return std::vector<std::string>{"rectify", image, "--calibration", calibration, "-o", png};
    };
    auto calibrate = [&](const std::string& points, std::vector<std::string> extra = {}) {
        std::vector<std::string> a{"calibrate", points, "-o", yaml};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    const std::vector<Case> cases = {
        // Image files.
        {"missing file", detect(in + "/nothere.png"), 2, "nothere.png"},
        {"directory", rectify(in, calib), 2, "directory"},
        {"empty file", detect(in + "/empty.png"), 2, "empty"},
        {"truncated PNG", detect(in + "/truncated.png"), 2, "truncated.png"},
        {"random bytes named .png", detect(in + "/random.png"), 2, "random.png"},
        {"2x2 image", detect(in + "/tiny.png"), 2, "2x2"},
        {"all-black image", detect(in + "/black.png"), 1, "no line-image"},
        {"rectify: truncated PNG", rectify(in + "/truncated.png", calib), 2, "truncated.png"},
        {"rectify: random bytes", rectify(in + "/random.png", calib), 2, "random.png"},
        {"rectify: 2x2 image", rectify(in + "/tiny.png", calib), 2, "2x2"},
        {"rectify: empty file", rectify(in + "/empty.png", calib), 2, "empty"},
        // Names.
        {"unknown model", detect(img, {"--model", "fisheye"}), 2, "fisheye"},
        {"unknown solver", detect(img, {"--solver", "7pt"}), 2, "7pt"},
        {"unknown fit method",
         {"fit", in + "/one_line.csv", "--method", "taubin", "-o", yaml},
         2,
         "taubin"},
        {"unknown view",
         {"rectify", img, "--calibration", calib, "--view", "fish", "-o", png},
         2,
         "fish"},
        {"unknown export format", {"export", calib, "--to", "matlab", "-o", yaml}, 2, "matlab"},
        // Numbers in options.
        {"principal point NaN", detect(img, {"--principal-point", "nan,100"}), 2,
         "--principal-point"},
        {"principal point inf", detect(img, {"--principal-point", "100,inf"}), 2,
         "--principal-point"},
        {"principal point 1e308", detect(img, {"--principal-point", "1e308,100"}), 2,
         "--principal-point"},
        {"principal point outside", detect(img, {"--principal-point", "-5,100"}), 2,
         "--principal-point"},
        {"hyper focal NaN", detect(img, {"--model", "hyper", "--hyper-focal", "nan"}), 2,
         "--hyper-focal"},
        {"hyper focal negative", detect(img, {"--model", "hyper", "--hyper-focal", "-300"}), 2,
         "--hyper-focal"},
        // detect, calibrate-images and models cap the focal at 1e7 px.
        {"params file the YAML parser never finishes",
         detect(img, {"--params", in + "/never_ends.yaml"}), 2, "--params"},
        {"hyper focal 1e308", detect(img, {"--model", "hyper", "--hyper-focal", "1e308"}), 2,
         "--hyper-focal"},
        {"hyper focal 1e308 (models)",
         {"models", "--model", "hyper", "--rvl", "300", "--hyper-focal", "1e308"},
         2,
         "--hyper-focal"},
        {"aspect ratio NaN", calibrate(in + "/good.csv", {"--zero-skew", "--aspect-ratio", "nan"}),
         2, "--aspect-ratio"},
        {"aspect ratio inf", calibrate(in + "/good.csv", {"--zero-skew", "--aspect-ratio", "inf"}),
         2, "--aspect-ratio"},
        {"aspect ratio 0", calibrate(in + "/good.csv", {"--zero-skew", "--aspect-ratio", "0"}), 2,
         "--aspect-ratio"},
        {"aspect ratio 1e308",
         calibrate(in + "/good.csv", {"--zero-skew", "--aspect-ratio", "1e308"}), 2,
         "--aspect-ratio"},
        {"simulated focal NaN", {"simulate", "para-points", "--fc", "nan", "-o", csv}, 2, "fc"},
        {"simulated focal negative",
         {"simulate", "para-points", "--fc", "-245", "-o", csv},
         2,
         "--fc"},
        {"simulated focal 1e308",
         {"simulate", "para-points", "--fc", "1e308", "-o", csv},
         2,
         "--fc"},
        {"perspective focal NaN",
         {"simulate", "render", "--model", "perspective", "--focal", "nan", "--size", "64x48", "-o",
          png},
         2,
         "focal"},
        {"r_vl 1e308", {"models", "--model", "para", "--rvl", "1e308"}, 2, "--rvl"},
        // Points CSV.
        {"CSV wrong header", calibrate(in + "/header.csv"), 2, "header.csv:1"},
        {"CSV extra column", calibrate(in + "/extra.csv"), 2, "extra.csv:2"},
        {"CSV missing column", calibrate(in + "/missing_col.csv"), 2, "missing_col.csv:2"},
        {"CSV text in a number", calibrate(in + "/text.csv"), 2, "text.csv:2"},
        {"CSV NaN", calibrate(in + "/nan.csv"), 2, "nan.csv:3"},
        {"CSV 1e308 coordinates", calibrate(in + "/huge.csv"), 2, "huge.csv:2"},
        {"CSV single point", calibrate(in + "/single_point.csv"), 2, "single_point.csv"},
        {"fit: single point",
         {"fit", in + "/single_point.csv", "--method", "ams", "-o", yaml},
         2,
         "single_point.csv"},
        {"calibrate: a single line", calibrate(in + "/one_line.csv"), 2, "one_line.csv"},
        {"calibrate: collinear points", calibrate(in + "/collinear.csv"), 2, "collinear"},
        {"fit: collinear points",
         {"fit", in + "/collinear.csv", "--line", "1", "--method", "ams", "-o", yaml},
         2,
         "collinear"},
        {"CSV is a directory", calibrate(in), 2, "directory"},
        // Calibration files.
        {"malformed YAML (fit)",
         {"fit", in + "/one_line.csv", "--calibration", in + "/malformed.yaml", "-o", yaml},
         2,
         "malformed.yaml"},
        {"malformed YAML (rectify)", rectify(img, in + "/malformed.yaml"), 2, "malformed.yaml"},
        {"malformed YAML (export)",
         {"export", in + "/malformed.yaml", "--to", "colmap", "-o", yaml},
         2,
         "malformed.yaml"},
        {"H_c rows not a number (fit)",
         {"fit", in + "/one_line.csv", "--calibration", in + "/hc_rows.yaml", "-o", yaml},
         2,
         "H_c"},
        {"H_c of 100000x100000 (fit)",
         {"fit", in + "/one_line.csv", "--calibration", in + "/hc_big.yaml", "-o", yaml},
         2,
         "H_c"},
        {"YAML that makes the parser throw std::length_error (export)",
         {"export", in + "/length_error.yaml", "--to", "colmap", "-o", yaml},
         2,
         "malformed"},
        {"YAML that makes the parser throw std::length_error (fit)",
         {"fit", in + "/one_line.csv", "--calibration", in + "/length_error.yaml", "-o", yaml},
         2,
         "length_error.yaml"},
        {"YAML the parser never finishes (export)",
         {"export", in + "/never_ends.yaml", "--to", "colmap", "-o", yaml},
         2,
         "never_ends.yaml"},
        {"YAML the parser never finishes (fit)",
         {"fit", in + "/one_line.csv", "--calibration", in + "/never_ends.yaml", "-o", yaml},
         2,
         "never_ends.yaml"},
        {"YAML the parser never finishes (rectify)", rectify(img, in + "/never_ends.yaml"), 2,
         "never_ends.yaml"},
        {"negative focal (fit)",
         {"fit", in + "/one_line.csv", "--calibration", in + "/negpara.yaml", "-o", yaml},
         2,
         "negpara.yaml"},
        {"negative r_vl (rectify)", rectify(img, in + "/negfocal.yaml"), 2, "r_vl"},
        {"negative perspective focal (export)",
         {"export", in + "/negpersp.yaml", "--to", "colmap", "-o", yaml},
         2,
         "focal"},
        // Outputs.
        {"output under a file", detect(img, {"-o", in + "/notadir/r.yaml"}), 2, "notadir"},
        {"output is a directory", rectify(img, calib), 2, "is a directory"},
        {"calibrate output in a missing folder",
         {"calibrate", in + "/good.csv", "-o", out + "/none/c.yaml"},
         2,
         "none"},
        // Videos.
        {"missing video",
         {"video", in + "/nothere.avi", "--model", "equiangular", "-o", csv},
         2,
         "nothere.avi"},
        {"not a video",
         {"video", in + "/noise.avi", "--model", "equiangular", "-o", csv},
         2,
         "noise.avi"},
    };
    for (const Case& c : cases) {
        Case k = c;
        if (c.what == "output is a directory") k.args.back() = out;
        check(k, out);
    }
    // The inputs are untouched.
    CHECK(!cv::imread(img).empty());
}

TEST_CASE("CLI bad-input suite: a video with an undecodable frame", "[cli][bad-input][video]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string in = omnilines_test::scratchDir("cli_bad_video");
    const std::string out = omnilines_test::scratchDir("cli_bad_video_out");
    const std::string avi = in + "/bad_frame.avi";
    if (!writeVideoWithBadFrame(avi, 4)) OMNILINES_SKIP("OpenCV cannot write MJPG videos here");
    // Black frames and one undecodable frame: nothing to detect, exit 1, no CSV left.
    check({"video with an undecodable frame",
           {"video", avi, "--model", "equiangular", "-o", out + "/r.csv"},
           1,
           "no line-image"},
          out);
}

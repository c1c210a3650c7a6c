// SPDX-License-Identifier: Apache-2.0
// CLI (issue 14, item 9): every YAML and JSON output of every command reads the same in
// cv::FileStorage and in an independent reader: PyYAML (python3-yaml) for YAML, Python's json for
// JSON, both through the system python /usr/bin/python3. The inputs have the names other
// readers trip over: an apostrophe (FileStorage writes the invalid escape \') and "yes" (a YAML
// 1.1 boolean when left plain).
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "storage_crosscheck.hpp"
#include "test_support.hpp"

using omnilines_test::runOmnicalib;

namespace {

void run(const std::vector<std::string>& args) {
    const auto r = runOmnicalib(args, 300);
    std::string shown;
    for (const std::string& a : args) shown += " " + a;
    INFO("omnicalib" << shown << "\n" << r.err);
    REQUIRE(r.exitCode == 0);
}

//! Both readers read @p path, and read the same.
void checkBothRead(const std::string& path) {
    const bool json = path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0;
    const std::string fs = omnilines_test::canonicalFileStorage(path);
    const omnilines_test::PythonReading py = omnilines_test::canonicalPython(path, json);
    INFO(path << "\nFileStorage: " << fs << "\nPython: " << py.text);
    REQUIRE(py.available);
    CHECK(fs.rfind("error", 0) != 0);
    CHECK(py.ok);
    CHECK(py.text == fs);
}

void copyFile(const std::string& from, const std::string& to) {
    std::ifstream in(from, std::ios::binary);
    std::ofstream out(to, std::ios::binary);
    out << in.rdbuf();
}

}  // namespace

TEST_CASE("every YAML and JSON output reads the same in FileStorage, PyYAML and json",
          "[cli][file-formats][python]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string missing = omnilines_test::pythonYamlMissing();
    if (!missing.empty()) OMNILINES_SKIP(missing);
    const std::string d = omnilines_test::scratchDir("cli_file_formats");
    REQUIRE(::mkdir((d + "/in").c_str(), 0755) == 0);
    std::vector<std::string> outputs;
    const auto out = [&](const std::string& name) {
        outputs.push_back(d + "/" + name);
        return d + "/" + name;
    };

    // simulate render, points, para-points, sequence (with its per-frame truth).
    run({"simulate", "render", "--model", "equiangular", "--size", "320x240", "--sampling",
         "adaptive", "-o", d + "/in/it's.png", "--truth", out("truth.yaml")});
    run({"simulate", "render", "--model", "equiangular", "--size", "320x240", "--sampling",
         "adaptive", "--seed", "2", "-o", d + "/in/r2.png", "--truth", out("truth.json")});
    copyFile(d + "/in/it's.png", d + "/in/yes");
    omnilines_test::writeFile(d + "/in/notes.txt", "not an image\n");
    run({"simulate", "points", "--model", "equisolid", "--rvl", "200", "--lines", "3", "--points",
         "20", "-o", d + "/sp.csv", "--truth", out("points_truth.yaml")});
    run({"simulate", "para-points", "--rc",        "1.05",    "--fc",
         "100",      "--sk",        "5",           "--cx",    "160",
         "--cy",     "120",         "--lines",     "4",       "--points",
         "40",       "-o",          d + "/pp.csv", "--truth", out("para_truth.yaml")});
    run({"simulate", "para-points", "-o", d + "/pp2.csv", "--truth", out("para_truth.json")});
    run({"simulate", "sequence", "--model", "equiangular", "--size", "320x240", "--frames", "2",
         "--frame-truth", "-o", d + "/seq"});
    outputs.push_back(d + "/seq/sequence.yaml");
    outputs.push_back(d + "/seq/frames/0001.yaml");

    // detect: YAML and JSON, --model auto, and the image names other readers misread.
    run({"detect", d + "/in/it's.png", "--model", "equiangular", "-o", out("d.yaml")});
    run({"detect", d + "/in/it's.png", "--model", "equiangular", "-o", out("d.json")});
    run({"detect", d + "/in/yes", "--model", "equiangular", "-o", out("d_yes.yaml")});
    run({"detect", d + "/in/r2.png", "--model", "auto", "-o", out("auto.yaml")});
    run({"detect", d + "/in", "--model", "equiangular", "-o", d + "/batch"});
    outputs.push_back(d + "/batch/it's.yaml");
    outputs.push_back(d + "/batch/yes.yaml");

    // calibrate-images (rejected and per_image lists), with its per-image files.
    run({"calibrate-images", d + "/in", "--model", "equiangular", "-o", out("ci.yaml"),
         "--per-image", d + "/per"});
    run({"calibrate-images", d + "/in", "--model", "equiangular", "-o", out("ci.json")});
    outputs.push_back(d + "/per/r2.yaml");

    // video summary.
    run({"video", d + "/seq/frames/%04d.png", "--model", "equiangular", "-o", d + "/v.csv",
         "--summary", out("v.yaml")});
    run({"video", d + "/seq/frames/%04d.png", "--model", "equiangular", "-o", d + "/v2.csv",
         "--summary", out("v.json")});

    // calibrate (H_c), fit, export.
    run({"calibrate", d + "/pp.csv", "--image-size", "320x240", "-o", out("c.yaml")});
    run({"calibrate", d + "/pp.csv", "-o", out("c_unknown.yaml")});
    run({"calibrate", d + "/pp.csv", "--image-size", "320x240", "-o", out("c.json")});
    run({"fit", d + "/pp.csv", "--calibration", d + "/c.yaml", "--line", "0", "-o", out("f.yaml")});
    run({"fit", d + "/pp.csv", "--method", "ams", "--line", "1", "-o", out("f.json")});
    run({"export", d + "/c.yaml", "--to", "opencv-omnidir", "-o", out("omnidir.yaml")});
    run({"export", d + "/c.yaml", "--to", "opencv-fisheye", "-o", out("fisheye.json")});
    run({"export", d + "/c.json", "--to", "opencv-fisheye", "-o", out("fisheye.yaml")});

    for (const std::string& path : outputs) checkBothRead(path);

    // What the strings became: read as written.
    cv::FileStorage yes(d + "/d_yes.yaml", cv::FileStorage::READ);
    CHECK(yes["image"].string() == d + "/in/yes");
    cv::FileStorage it(d + "/d.yaml", cv::FileStorage::READ);
    CHECK(it["image"].string() == d + "/in/it's.png");
    cv::FileStorage unknown(d + "/c_unknown.yaml", cv::FileStorage::READ);
    CHECK(unknown["image_size"].string() == "unknown");

    // Kalibr's camchain is plain YAML for Kalibr's own reader, PyYAML.
    run({"export", d + "/c.yaml", "--to", "kalibr", "-o", d + "/camchain.yaml"});
    const omnilines_test::PythonReading kalibr =
        omnilines_test::canonicalPython(d + "/camchain.yaml", false);
    INFO(kalibr.text);
    CHECK(kalibr.ok);
    CHECK(kalibr.text.rfind("{s:63616d30:{", 0) == 0);  // {cam0: {...
}

// SPDX-License-Identifier: Apache-2.0
// The strict calibration reader of omnicalib (apps/omnicalib/calibration_yaml.cpp), through
// omnicalib export: every missing, mistyped, non-finite or negative key exits 2 naming it, and
// malformed files never crash.
#include <catch2/catch.hpp>
#include <string>

#include "cli_runner.hpp"
#include "test_support.hpp"

using omnilines_test::pathExists;
using omnilines_test::runOmnicalib;

TEST_CASE("calibration files are read strictly", "[cli][export]") {
    if (omnilines_test::omnicalibPath().empty()) OMNILINES_SKIP("no omnicalib in this build");
    const std::string dir = omnilines_test::scratchDir("cli_calibration_yaml");
    const std::string good =
        "%YAML:1.0\n---\nmodel: equiangular\nimage_size: [640, 480]\n"
        "principal_point: [320.5, 240]\nr_vl: 300\n";
    struct Case {
        std::string text;
        std::string mention;  //!< what the message must name
    };
    const Case cases[] = {
        {"model: equiangular\nprincipal_point: [320, 240]\nr_vl: 300\n", "image_size"},
        {"model: equiangular\nimage_size: [640, 480]\nr_vl: 300\n", "principal_point"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, 240]\n", "r_vl"},
        {"image_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n", "model"},
        {"model: 3\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n", "model"},
        {"model: fisheye\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n",
         "fisheye"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: -300\n",
         "r_vl"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: 0\n",
         "r_vl"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: .nan\n",
         "r_vl"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: .inf\n",
         "r_vl"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: big\n",
         "r_vl"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320, -1]\nr_vl: 300\n",
         "principal_point"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: [320]\nr_vl: 300\n",
         "principal_point"},
        {"model: equiangular\nimage_size: [640, 480]\nprincipal_point: 320\nr_vl: 300\n",
         "principal_point"},
        {"model: equiangular\nimage_size: [640.5, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n",
         "image_size"},
        {"model: equiangular\nimage_size: [0, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n",
         "image_size"},
        {"model: equiangular\nimage_size: [a, b]\nprincipal_point: [320, 240]\nr_vl: 300\n",
         "image_size"},
        {"model: hyper\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n",
         "hyper_focal"},
        {"model: hyper\nimage_size: [640, 480]\nprincipal_point: [320, 240]\nr_vl: 300\n"
         "hyper_focal: -2\n",
         "hyper_focal"},
        {"model: perspective\nimage_size: [640, 480]\nprincipal_point: [320, 240]\n", "focal"},
        {"- just\n- a list\n", "map"},
        {"model: [unclosed\n", "c.yaml"},
        {"%YAML:1.0\n---\nmodel: \"equiangular\n  : : :\n", "c.yaml"},
        {"{\"model\": \"equiangular\", ", "c.yaml"},
        {"<?xml version=\"1.0\"?><opencv_storage><model>", "c.yaml"},
        {std::string("\x00\x01\x02\xff\xfe binary", 12), "c.yaml"},
        {"   \n\n", "c.yaml"},
    };
    for (const Case& c : cases) {
        INFO("calibration file:\n" << c.text);
        omnilines_test::writeFile(dir + "/c.yaml", c.text);
        const auto r =
            runOmnicalib({"export", dir + "/c.yaml", "--to", "colmap", "-o", dir + "/out.txt"});
        CHECK(r.signal == 0);
        CHECK(r.exitCode == 2);
        CHECK(r.errLines() == 1);
        CHECK(r.err.find(c.mention) != std::string::npos);
        CHECK(r.err.find("OpenCV(") == std::string::npos);
        CHECK_FALSE(pathExists(dir + "/out.txt"));
    }
    // The good file, with and without the %YAML directive, and as JSON.
    for (const std::string& text :
         {good, good.substr(good.find("model")),
          std::string("{\"model\": \"equiangular\", \"image_size\": [640, 480], "
                      "\"principal_point\": [320.5, 240], \"r_vl\": 300, \"extra\": 1}")}) {
        INFO(text);
        omnilines_test::writeFile(dir + "/c.yaml", text);
        const auto r =
            runOmnicalib({"export", dir + "/c.yaml", "--to", "colmap", "-o", dir + "/out.txt"});
        CHECK(r.exitCode == 0);
        CHECK(pathExists(dir + "/out.txt"));
    }
}

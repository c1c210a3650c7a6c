// SPDX-License-Identifier: Apache-2.0
// The portable cv::FileStorage text of omnicalib's outputs (apps/omnicalib/storage_document.hpp):
// what FileStorage writes is rewritten so that PyYAML and Python's json read what FileStorage
// reads, and FileStorage still reads it.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "cli_runner.hpp"
#include "storage_crosscheck.hpp"
#include "storage_document.hpp"
#include "test_support.hpp"

using omnicalib::portableStorageText;
using omnicalib::storageDocument;

namespace {

//! Every kind of entry omnicalib writes, with the strings other readers misread.
void writeTrickyDocument(cv::FileStorage& fs) {
    fs << "model"
       << "para";
    fs << "answer"
       << "yes";  // a YAML 1.1 boolean if left plain
    fs << "switch"
       << "Off";
    fs << "nothing"
       << "null";
    fs << "image"
       << "it's a \"test\" c:\\d.png";  // FileStorage writes \' (no such escape in YAML, JSON)
    fs << "empty"
       << "";
    fs << "solver"
       << "3pt";
    fs << "count" << 3 << "one" << 1.0 << "r_vl" << 448.4 << "negative" << -1.5e-300;
    fs << "not_a_number" << std::nan("") << "infinite" << -HUGE_VAL;
    fs << "H_c" << cv::Mat(cv::Matx33d(327.7, 28.4, 512, 0, 309.0, 384, 0, 0, 1));
    fs << "pair"
       << "[:" << 1.5 << 2.5 << "]";
    fs << "per_image"
       << "[";
    for (int i = 0; i < 3; ++i)
        fs << "{:"
           << "image"
           << "in/b" + std::to_string(i) + ".png"
           << "reason"
           << "not a readable image"
           << "flag"
           << "no"
           << "r_vl" << 250.5 + i << "lines" << i << "}";
    fs << "]";
    fs << "block"
       << "{"
       << "family"
       << "on"
       << "scores"
       << "{:"
       << "para_stereographic" << 0.25 << "equiangular" << 3.1e-3 << "}"
       << "}";
}

std::string write(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
    return path;
}

}  // namespace

TEST_CASE("portable YAML: the header, flow maps, tags, strings and NaN", "[storage]") {
    const std::string text = storageDocument(cv::FileStorage::FORMAT_YAML, writeTrickyDocument);
    INFO(text);
    CHECK(text.rfind("%YAML 1.2\n---\n", 0) == 0);
    CHECK(text.find("%YAML:1.0") == std::string::npos);
    CHECK(text.find("!!") == std::string::npos);
    CHECK(text.find("\\'") == std::string::npos);
    CHECK(text.find("answer: \"yes\"") != std::string::npos);
    CHECK(text.find("switch: \"Off\"") != std::string::npos);
    CHECK(text.find("nothing: \"null\"") != std::string::npos);
    CHECK(text.find("flag: \"no\"") != std::string::npos);
    CHECK(text.find("model: para") != std::string::npos);  // other plain strings stay plain
    CHECK(text.find("{ image: \"in/b0.png\", reason: not a readable image") != std::string::npos);
    CHECK(text.find(".nan") != std::string::npos);
    CHECK(text.back() == '\n');

    // cv::FileStorage reads every value back as it was written.
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    REQUIRE(fs.isOpened());
    CHECK(fs["answer"].string() == "yes");
    CHECK(fs["image"].string() == "it's a \"test\" c:\\d.png");
    CHECK(fs["empty"].string().empty());
    CHECK(static_cast<int>(fs["count"]) == 3);
    CHECK(static_cast<double>(fs["r_vl"]) == 448.4);
    CHECK(std::isnan(static_cast<double>(fs["not_a_number"])));
    CHECK(static_cast<double>(fs["infinite"]) == -HUGE_VAL);
    cv::Mat h;
    fs["H_c"] >> h;
    REQUIRE(h.size() == cv::Size(3, 3));
    CHECK(h.at<double>(0, 1) == 28.4);
    REQUIRE(fs["per_image"].size() == 3);
    CHECK(fs["per_image"][2]["image"].string() == "in/b2.png");
    CHECK(static_cast<double>(fs["per_image"][1]["r_vl"]) == 251.5);
    CHECK(fs["block"]["family"].string() == "on");
    CHECK(static_cast<double>(fs["block"]["scores"]["equiangular"]) == 3.1e-3);
}

TEST_CASE("portable YAML and JSON read the same in PyYAML, json and FileStorage",
          "[storage][python]") {
    const std::string missing = omnilines_test::pythonYamlMissing();
    if (!missing.empty()) OMNILINES_SKIP(missing);
    const std::string dir = omnilines_test::scratchDir("storage_document");
    for (int format : {cv::FileStorage::FORMAT_YAML, cv::FileStorage::FORMAT_JSON}) {
        const bool json = format == cv::FileStorage::FORMAT_JSON;
        const std::string path = write(dir + (json ? "/doc.json" : "/doc.yaml"),
                                       storageDocument(format, writeTrickyDocument));
        const omnilines_test::PythonReading py = omnilines_test::canonicalPython(path, json);
        REQUIRE(py.available);
        INFO(path << ": " << py.text);
        REQUIRE(py.ok);
        CHECK(py.text == omnilines_test::canonicalFileStorage(path));
        // JSON has no NaN: the numbers that are not finite are strings there ("nan").
        if (json) CHECK(py.text.find("s:6e616e,") != std::string::npos);
    }
}

TEST_CASE("what FileStorage writes raw is what other readers misread", "[storage][python]") {
    // The defect the portable text removes, shown on the raw FileStorage output: PyYAML
    // rejects the %YAML:1.0 line, and without it reads per_image entries as one string each.
    const std::string missing = omnilines_test::pythonYamlMissing();
    if (!missing.empty()) OMNILINES_SKIP(missing);
    const std::string dir = omnilines_test::scratchDir("storage_document_raw");
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    writeTrickyDocument(fs);
    const std::string raw = fs.releaseAndGetString();
    CHECK_FALSE(omnilines_test::canonicalPython(write(dir + "/raw.yaml", raw), false).ok);
    const std::string body = raw.substr(raw.find('\n') + 1);
    const omnilines_test::PythonReading noHeader =
        omnilines_test::canonicalPython(write(dir + "/noheader.yaml", body), false);
    CHECK(noHeader.text !=
          omnilines_test::canonicalFileStorage(write(
              dir + "/portable.yaml", portableStorageText(raw, cv::FileStorage::FORMAT_YAML))));
}

TEST_CASE("portable text refuses what it cannot make portable", "[storage]") {
    // A key that YAML 1.1 reads as a boolean: a programming error of the writer.
    CHECK_THROWS_AS(storageDocument(cv::FileStorage::FORMAT_YAML,
                                    [](cv::FileStorage& fs) { fs << "yes" << 1; }),
                    std::logic_error);
    // JSON keeps its keys quoted: fine there.
    CHECK_NOTHROW(storageDocument(cv::FileStorage::FORMAT_JSON,
                                  [](cv::FileStorage& fs) { fs << "yes" << 1; }));
    // XML is left as FileStorage writes it.
    const std::string xml =
        storageDocument(cv::FileStorage::FORMAT_XML, [](cv::FileStorage& fs) { fs << "a" << 1; });
    CHECK(xml.find("<a>1</a>") != std::string::npos);
    CHECK(omnicalib::storageFormatFor("out/x.JSON") == cv::FileStorage::FORMAT_JSON);
    CHECK(omnicalib::storageFormatFor("x.xml") == cv::FileStorage::FORMAT_XML);
    CHECK(omnicalib::storageFormatFor("x.yml") == cv::FileStorage::FORMAT_YAML);
    CHECK(omnicalib::storageFormatFor("camchain") == cv::FileStorage::FORMAT_YAML);
}

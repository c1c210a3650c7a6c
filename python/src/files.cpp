// SPDX-License-Identifier: Apache-2.0
// The project's YAML files for Python, read and written by omnicalib's own code
// (apps/omnicalib/detection_yaml.cpp, calibration_yaml.cpp), so that files are interchangeable.
#include <pybind11/stl.h>

#include <opencv2/core.hpp>

#include "bindings.hpp"
#include "calibration_yaml.hpp"
#include "cli_common.hpp"
#include "convert.hpp"
#include "detection.hpp"
#include "detection_yaml.hpp"
#include "output_files.hpp"

namespace omnipy {

using namespace cv::omnilines;

namespace {

bool endsWith(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

Detection readDetectionFile(const std::string& path) {
    Detection d;
    d.result = omnicalib::loadDetection(path);  // checks and parses the file (guarded)
    cv::FileStorage fs(path, cv::FileStorage::READ);
    const cv::FileNode root = fs.root();
    PrincipalPointEstimate& e = d.choices.principalPoint;
    e.principalPoint = e.start = d.result.principalPoint;
    const std::string status = root["principal_point_status"].isString()
                                   ? root["principal_point_status"].string()
                                   : std::string();
    for (int s :
         {PRINCIPAL_POINT_GIVEN, PRINCIPAL_POINT_ESTIMATED, PRINCIPAL_POINT_ILL_CONDITIONED})
        if (status == principalPointStatusName(s)) e.status = s;
    const cv::FileNode start = root["principal_point_start"];
    if (start.isSeq() && start.size() == 2)
        e.start = cv::Point2d(static_cast<double>(start[0]), static_cast<double>(start[1]));
    if (root["principal_point_start_name"].isString())
        e.startName = root["principal_point_start_name"].string();
    if (root["principal_point_sd"].isReal())
        e.standardDeviationPx = root["principal_point_sd"].real();
    if (root["principal_point_note"].isString()) e.reason = root["principal_point_note"].string();
    if (root["solver"].isString()) d.solver = omnicalib::parseSolver(root["solver"].string());
    if (root["seed"].isInt()) d.seed = static_cast<int>(root["seed"]);
    return d;
}

void writeDetectionFile(const std::string& path, const Detection& d, const std::string& image,
                        bool inlierPoints) {
    if (!endsWith(path, ".yaml") && !endsWith(path, ".yml") && !endsWith(path, ".json") &&
        !endsWith(path, ".xml"))
        omnicalib::badInput("'" + path + "' must end in .yaml, .yml, .json or .xml");
    omnicalib::requireWritable(path);
    omnicalib::DetectionProvenance prov;
    prov.image = image;
    prov.solver = omnicalib::solverName(d.solver);
    prov.seed = d.seed;
    prov.inlierPoints = inlierPoints;
    // omnicalib's own writer: the same text (YAML 1.2, JSON or XML by the extension), written
    // to a temporary beside the file and renamed over it.
    omnicalib::OutputFiles out;
    out.writeStorage(path, [&](cv::FileStorage& fs) {
        omnicalib::writeDetection(fs, d.result, prov);
        omnicalib::writeDetectionChoices(fs, d.choices);
    });
    out.commit();
}

}  // namespace

void bindFiles(py::module_& m) {
    m.def("read_detection", &readDetectionFile, py::arg("path"),
          "Reads a detection file written by omnicalib detect or write_detection() "
          "(doc/file-formats.md) as a DetectionResult. Inlier pixels are read when the file has "
          "them (--inlier-points); otherwise each line's inliers are empty. ValueError naming "
          "the first missing or invalid field.");
    m.def(
        "write_detection",
        [](const std::string& path, const Detection& d, py::object image, bool inlierPoints) {
            writeDetectionFile(path, d, image.is_none() ? "" : image.cast<std::string>(),
                               inlierPoints);
        },
        py::arg("path"), py::arg("result"), py::arg("image") = py::none(),
        py::arg("inlier_points") = false,
        "Writes a DetectionResult as omnicalib detect does (the same fields, YAML or by the "
        "extension JSON/XML), atomically. image: the image path to record; inlier_points: also "
        "store every inlier pixel. The file is a calibration for read_calibration() and "
        "omnicalib rectify/export.");
    m.def(
        "read_calibration",
        [](const std::string& path) {
            const omnicalib::CalibrationFile f = omnicalib::readCalibrationYaml(path);
            py::object size = py::none();
            if (!f.imageSize.empty()) size = py::make_tuple(f.imageSize.width, f.imageSize.height);
            return py::make_tuple(f.camera, size);
        },
        py::arg("path"),
        "read_calibration(path) -> (CameraModel, image_size or None): the strict reader of "
        "omnicalib's --calibration files (detect, calibrate-images, calibrate). ValueError "
        "naming the file and the missing or invalid key.");
}

}  // namespace omnipy

// SPDX-License-Identifier: Apache-2.0
// Detection result files: cv::FileStorage YAML of a cv::omnilines::DetectionResult.
#include "detection_yaml.hpp"

#include <cmath>
#include <fstream>

#include "cli_common.hpp"
#include "yaml_guard.hpp"

namespace omnicalib {

using namespace cv::omnilines;

const char* const kDetectionFormat = "omnilines-detection";

std::string solverName(int solver) {
    switch (solver) {
        case SOLVER_3PT:
            return "3pt";
        case SOLVER_2PT_FIRST:
            return "2pt";
        case SOLVER_2PT_SECOND:
            return "2pt2";
        default:
            return "unknown";
    }
}

int parseSolver(const std::string& name) {
    for (int s : {SOLVER_3PT, SOLVER_2PT_FIRST, SOLVER_2PT_SECOND})
        if (name == solverName(s)) return s;
    badInput("unknown solver '" + name + "' (valid: 3pt, 2pt, 2pt2)");
}

std::string unreliableReason(const DetectionResult& r) {
    if (r.calibrationLineCount < 3)
        return cv::format("only %d line-image%s constrain r_vl", r.calibrationLineCount,
                          r.calibrationLineCount == 1 ? "" : "s");
    if (!(r.rvlSigma <= 0.05 * r.rvl))
        return cv::format("r_vl %.1f px is uncertain by %.0f %% (sigma %.1f px)", r.rvl,
                          100 * r.rvlSigma / r.rvl, r.rvlSigma);
    return "";
}

std::string validAreaSourceName(int source) {
    switch (source) {
        case VALID_AREA_MASK:
            return "mask";
        case VALID_AREA_MASK_INVERTED:
            return "mask_inverted";
        default:
            return "automatic";
    }
}

void writeValidArea(cv::FileStorage& fs, const ValidArea& a) {
    fs << "valid_area"
       << "{";
    fs << "source" << validAreaSourceName(a.source);
    if (a.outerFound) {
        fs << "outer_centre"
           << "[:" << a.outerCentre.x << a.outerCentre.y << "]";
        fs << "outer_radius" << a.outerRadius;
    }
    if (a.innerFound) {
        fs << "inner_centre"
           << "[:" << a.innerCentre.x << a.innerCentre.y << "]";
        fs << "inner_radius" << a.innerRadius;
    }
    fs << "margin_px" << a.marginPx;
    fs << "valid_fraction" << a.validFraction;
    fs << "}";
}

void writeDetection(cv::FileStorage& fs, const DetectionResult& r,
                    const DetectionProvenance& provenance) {
    fs << "format" << kDetectionFormat;
    fs << "version" << kDetectionFormatVersion;
    if (!provenance.image.empty()) fs << "image" << provenance.image;
    fs << "model" << cameraModelName(r.model);
    fs << "image_size"
       << "[" << r.imageSize.width << r.imageSize.height << "]";
    fs << "principal_point"
       << "[" << r.principalPoint.x << r.principalPoint.y << "]";
    fs << "r_vl" << r.rvl;
    if (cameraModelNeedsHyperFocal(r.model)) fs << "hyper_focal" << r.hyperFocal;
    if (!r.distortion.empty()) fs << "distortion" << r.distortion;
    fs << "native_parameter" << r.nativeParameter;
    fs << "xi" << r.xi;
    if (!provenance.jointResult) fs << "r_vl_sigma" << r.rvlSigma;
    fs << "r_vl_median" << r.rvlMedian;
    fs << "refined" << static_cast<int>(r.refined);
    if (r.workingScale != 1) fs << "working_scale" << r.workingScale;
    if (!provenance.jointResult) {
        writeValidArea(fs, r.validArea);
        fs << "rejected"
           << "{";
        fs << "concentric_chains" << r.rejected.concentricChains;
        fs << "concentric" << r.rejected.concentric;
        fs << "curved" << r.rejected.curved;
        fs << "too_short" << r.rejected.tooShort;
        fs << "rvl_outliers" << r.rejected.rvlOutliers;
        fs << "}";
    }
    fs << "solver" << provenance.solver;
    fs << "seed" << provenance.seed;
    fs << "chains" << r.chainCount;
    fs << "selected_chains" << r.selectedChainCount;
    fs << "calibration_lines" << r.calibrationLineCount;
    fs << "lines"
       << "[";
    for (const DetectedLineImage& l : r.lines) {
        fs << "{";
        fs << "normal"
           << "[:" << l.normal[0] << l.normal[1] << l.normal[2] << "]";
        fs << "inliers" << static_cast<int>(l.inliers.size());
        fs << "r_vl" << l.rvl;
        fs << "residual" << l.residual;
        fs << "extent_deg" << l.extentDegrees;
        fs << "chain" << l.chain;
        fs << "used_for_calibration" << static_cast<int>(l.usedForCalibration);
        if (provenance.inlierPoints) {
            fs << "inlier_points"
               << "[:";
            for (const cv::Point2f& p : l.inliers) fs << p.x << p.y;
            fs << "]";
        }
        fs << "}";
    }
    fs << "]";
}

namespace {

double realField(const cv::FileNode& node, const std::string& name) {
    const cv::FileNode f = node[name];
    if (f.empty()) badInput("detection file: missing field '" + name + "'");
    if (!f.isReal() && !f.isInt()) badInput("detection file: '" + name + "' must be a number");
    const double v = static_cast<double>(f);
    if (!std::isfinite(v)) badInput("detection file: '" + name + "' must be finite");
    return v;
}

std::vector<double> numberList(const cv::FileNode& node, const std::string& name, size_t n) {
    const cv::FileNode f = node[name];
    if (f.empty()) badInput("detection file: missing field '" + name + "'");
    if (!f.isSeq() || (n > 0 && f.size() != n))
        badInput("detection file: '" + name + "' must be a list of " + std::to_string(n) +
                 " numbers");
    std::vector<double> out;
    for (const cv::FileNode& e : f) {
        if (!e.isReal() && !e.isInt())
            badInput("detection file: '" + name + "' must hold numbers only");
        out.push_back(static_cast<double>(e));
    }
    return out;
}

}  // namespace

DetectionResult readDetection(const cv::FileNode& root, std::vector<int>* inlierCounts) {
    if (!root.isMap()) badInput("detection file: expected a map at the top level");
    if (static_cast<std::string>(root["format"]) != kDetectionFormat)
        badInput(std::string("detection file: 'format' is not '") + kDetectionFormat + "'");
    DetectionResult r;
    const cv::FileNode model = root["model"];
    if (!model.isString()) badInput("detection file: missing field 'model'");
    r.model = parseModel(static_cast<std::string>(model));
    const std::vector<double> size = numberList(root, "image_size", 2);
    r.imageSize = cv::Size(static_cast<int>(size[0]), static_cast<int>(size[1]));
    const std::vector<double> pp = numberList(root, "principal_point", 2);
    r.principalPoint = cv::Point2d(pp[0], pp[1]);
    r.rvl = realField(root, "r_vl");
    if (cameraModelNeedsHyperFocal(r.model)) r.hyperFocal = realField(root, "hyper_focal");
    std::string why;
    if (!readDistortionTerms(root["distortion"], r.distortion, why))
        badInput("detection file: 'distortion' " + why);
    if (!root["native_parameter"].empty()) r.nativeParameter = realField(root, "native_parameter");
    if (!root["xi"].empty()) r.xi = realField(root, "xi");
    if (!root["r_vl_median"].empty()) r.rvlMedian = realField(root, "r_vl_median");
    if (!root["refined"].empty()) r.refined = realField(root, "refined") != 0;
    const cv::FileNode lines = root["lines"];
    if (!lines.isSeq()) badInput("detection file: 'lines' must be a list");
    if (inlierCounts) inlierCounts->clear();
    for (const cv::FileNode& ln : lines) {
        if (!ln.isMap()) badInput("detection file: every entry of 'lines' must be a map");
        DetectedLineImage l;
        const std::vector<double> n = numberList(ln, "normal", 3);
        l.normal = cv::Vec3d(n[0], n[1], n[2]);
        const double len = cv::norm(l.normal);
        if (!(len > 0) || !std::isfinite(len))
            badInput("detection file: a line's 'normal' must be finite and non-zero");
        l.normal /= len;
        l.rvl = realField(ln, "r_vl");
        if (!ln["residual"].empty()) l.residual = realField(ln, "residual");
        if (!ln["extent_deg"].empty()) l.extentDegrees = realField(ln, "extent_deg");
        if (!ln["chain"].empty()) l.chain = static_cast<int>(realField(ln, "chain"));
        if (!ln["used_for_calibration"].empty())
            l.usedForCalibration = realField(ln, "used_for_calibration") != 0;
        const int count = static_cast<int>(realField(ln, "inliers"));
        if (!ln["inlier_points"].empty()) {
            const std::vector<double> pts = numberList(ln, "inlier_points", 0);
            if (pts.size() != 2 * static_cast<size_t>(count))
                badInput("detection file: 'inlier_points' must hold 2 * inliers numbers");
            for (size_t i = 0; i + 1 < pts.size(); i += 2)
                l.inliers.emplace_back(static_cast<float>(pts[i]), static_cast<float>(pts[i + 1]));
        }
        if (inlierCounts) inlierCounts->push_back(count);
        r.lines.push_back(l);
    }
    return r;
}

DetectionResult loadDetection(const std::string& path, std::vector<int>* inlierCounts) {
    // FileStorage logs its own message on a missing file: check first.
    if (!std::ifstream(path).good()) badInput("cannot open detection file '" + path + "'");
    if (!fileStorageParsesInTime(path, cv::FileStorage::READ))
        badInput("cannot parse detection file '" + path + "' (the parser does not end)");
    cv::FileStorage fs;
    try {
        fs.open(path, cv::FileStorage::READ);
    } catch (const std::exception&) {  // cv::Exception, or std::length_error from the parser
        badInput("cannot parse detection file '" + path + "'");
    }
    if (!fs.isOpened()) badInput("cannot open detection file '" + path + "'");
    return readDetection(fs.root(), inlierCounts);
}

}  // namespace omnicalib

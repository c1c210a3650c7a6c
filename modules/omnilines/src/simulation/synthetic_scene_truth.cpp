// SPDX-License-Identifier: Apache-2.0
// Ground truth of the synthetic images: RenderParams and truth files through cv::FileStorage,
// and the "long, curved" selection of the detector benchmarks.
#include <cmath>

#include "opencv2/omnilines/synthetic_scene.hpp"

namespace cv {
namespace omnilines {

namespace {

std::vector<double> vec3(const Vec3d& v) {
    return {v[0], v[1], v[2]};
}
std::vector<double> vec3(const Point3d& v) {
    return {v.x, v.y, v.z};
}

std::vector<double> readNumbers(const FileNode& node, const std::string& key, size_t count) {
    const FileNode n = node[key];
    if (!n.isSeq() || n.size() != count)
        CV_Error_(Error::StsParseError, ("synthetic truth: '%s' must be a sequence of %d numbers",
                                         key.c_str(), static_cast<int>(count)));
    std::vector<double> v;
    for (const FileNode& x : n) {
        if (!x.isReal() && !x.isInt())
            CV_Error_(Error::StsParseError,
                      ("synthetic truth: '%s' holds a non-number", key.c_str()));
        const double d = static_cast<double>(x);
        if (!std::isfinite(d))
            CV_Error_(Error::StsParseError, ("synthetic truth: '%s' is not finite", key.c_str()));
        v.push_back(d);
    }
    return v;
}

double readNumber(const FileNode& node, const std::string& key) {
    const FileNode n = node[key];
    if (!n.isReal() && !n.isInt())
        CV_Error_(Error::StsParseError,
                  ("synthetic truth: missing or non-numeric '%s'", key.c_str()));
    return static_cast<double>(n);
}

Point3d point3(const std::vector<double>& v) {
    return Point3d(v[0], v[1], v[2]);
}

}  // namespace

void RenderParams::write(FileStorage& fs) const {
    fs << "supersampling" << supersampling << "adaptive" << static_cast<int>(adaptive)
       << "max_elevation_deg" << maxElevationDegrees << "image_circle_radius" << imageCircleRadius
       << "noise_sigma" << noiseSigma << "blur_sigma" << blurSigma << "noise_seed"
       << static_cast<double>(noiseSeed) << "truth_step_px" << truthStepPixels << "rim_band"
       << static_cast<int>(rimBand) << "rim_band_width" << rimBandWidth << "rim_band_softness"
       << rimBandSoftness << "rim_band_intensity" << rimBandIntensity << "reflection"
       << static_cast<int>(reflection) << "reflection_radius" << reflectionRadius
       << "reflection_intensity" << reflectionIntensity << "halo_width" << haloWidth
       << "halo_intensity" << haloIntensity;
}

void RenderParams::read(const FileNode& node) {
    if (!node.isMap()) CV_Error(Error::StsParseError, "RenderParams: expected a map");
    const auto get = [&](const char* key, double def) {
        const FileNode n = node[key];
        return n.empty() ? def : static_cast<double>(n);
    };
    supersampling = static_cast<int>(get("supersampling", supersampling));
    adaptive = get("adaptive", adaptive ? 1 : 0) != 0;
    maxElevationDegrees = get("max_elevation_deg", maxElevationDegrees);
    imageCircleRadius = get("image_circle_radius", imageCircleRadius);
    noiseSigma = get("noise_sigma", noiseSigma);
    blurSigma = get("blur_sigma", blurSigma);
    noiseSeed = static_cast<uint64>(get("noise_seed", static_cast<double>(noiseSeed)));
    truthStepPixels = get("truth_step_px", truthStepPixels);
    rimBand = get("rim_band", rimBand ? 1 : 0) != 0;
    rimBandWidth = get("rim_band_width", rimBandWidth);
    rimBandSoftness = get("rim_band_softness", rimBandSoftness);
    rimBandIntensity = get("rim_band_intensity", rimBandIntensity);
    reflection = get("reflection", reflection ? 1 : 0) != 0;
    reflectionRadius = get("reflection_radius", reflectionRadius);
    reflectionIntensity = get("reflection_intensity", reflectionIntensity);
    haloWidth = get("halo_width", haloWidth);
    haloIntensity = get("halo_intensity", haloIntensity);
}

std::vector<int> SyntheticImage::longCurvedLines(double minLengthPixels,
                                                 double minChordDeviationPixels) const {
    std::vector<int> idx;
    for (size_t i = 0; i < lines.size(); ++i)
        if (lines[i].imageLength >= minLengthPixels &&
            lines[i].chordDeviation >= minChordDeviationPixels)
            idx.push_back(static_cast<int>(i));
    return idx;
}

void writeSyntheticTruth(FileStorage& fs, const SyntheticImage& t) {
    t.camera.write(fs);
    fs << "image_size" << std::vector<int>{t.imageSize.width, t.imageSize.height};
    std::vector<double> R(9);
    for (int i = 0; i < 9; ++i) R[i] = t.pose.rotation.val[i];
    fs << "pose"
       << "{"
       << "rotation" << R << "position" << vec3(t.pose.position) << "}";
    fs << "render"
       << "{";
    t.params.write(fs);
    fs << "}";
    fs << "normal_convention"
       << "n = p0_camera x p1_camera / |p0_camera x p1_camera|; camera frame x right, y down, "
          "z along the axis; camera = rotation^T (world - position)";
    fs << "lines"
       << "[";
    for (const SyntheticSegment& l : t.lines) {
        fs << "{"
           << "normal" << vec3(l.normal) << "p0" << vec3(l.p0) << "p1" << vec3(l.p1) << "p0_camera"
           << vec3(l.p0Camera) << "p1_camera" << vec3(l.p1Camera) << "image_length" << l.imageLength
           << "chord_deviation" << l.chordDeviation << "label" << l.label << "}";
    }
    fs << "]";
    fs << "distractors"
       << "[";
    for (const SyntheticDistractor& d : t.distractors)
        fs << "{"
           << "label" << d.label << "face" << d.face << "index" << d.index << "radius" << d.radius
           << "image_length" << d.imageLength << "}";
    fs << "]";
}

SyntheticImage readSyntheticTruth(const FileNode& node) {
    if (!node.isMap()) CV_Error(Error::StsParseError, "synthetic truth: expected a map");
    SyntheticImage t;
    t.camera.read(node);
    const std::vector<double> size = readNumbers(node, "image_size", 2);
    t.imageSize = Size(static_cast<int>(size[0]), static_cast<int>(size[1]));
    const FileNode pose = node["pose"];
    if (!pose.isMap()) CV_Error(Error::StsParseError, "synthetic truth: missing 'pose'");
    const std::vector<double> R = readNumbers(pose, "rotation", 9);
    for (int i = 0; i < 9; ++i) t.pose.rotation.val[i] = R[i];
    const std::vector<double> c = readNumbers(pose, "position", 3);
    t.pose.position = Vec3d(c[0], c[1], c[2]);
    const FileNode render = node["render"];
    if (render.isMap()) t.params.read(render);
    const FileNode lines = node["lines"];
    if (!lines.isSeq()) CV_Error(Error::StsParseError, "synthetic truth: missing 'lines'");
    for (const FileNode& l : lines) {
        SyntheticSegment s;
        const std::vector<double> n = readNumbers(l, "normal", 3);
        s.normal = Vec3d(n[0], n[1], n[2]);
        s.p0 = point3(readNumbers(l, "p0", 3));
        s.p1 = point3(readNumbers(l, "p1", 3));
        s.p0Camera = point3(readNumbers(l, "p0_camera", 3));
        s.p1Camera = point3(readNumbers(l, "p1_camera", 3));
        s.imageLength = readNumber(l, "image_length");
        s.chordDeviation = readNumber(l, "chord_deviation");
        const FileNode label = l["label"];
        if (label.isString()) s.label = label.string();
        t.lines.push_back(s);
    }
    const FileNode distractors = node["distractors"];  // absent in older files
    if (!distractors.empty() && !distractors.isNone()) {
        if (!distractors.isSeq())
            CV_Error(Error::StsParseError, "synthetic truth: 'distractors' must be a sequence");
        for (const FileNode& d : distractors) {
            SyntheticDistractor x;
            const FileNode label = d["label"];
            if (!label.isString())
                CV_Error(Error::StsParseError, "synthetic truth: a distractor without a label");
            x.label = label.string();
            x.face = static_cast<int>(readNumber(d, "face"));
            x.index = static_cast<int>(readNumber(d, "index"));
            x.radius = readNumber(d, "radius");
            x.imageLength = readNumber(d, "image_length");
            t.distractors.push_back(x);
        }
    }
    return t;
}

void saveSyntheticTruth(const std::string& path, const SyntheticImage& truth) {
    FileStorage fs(path, FileStorage::WRITE);
    if (!fs.isOpened()) CV_Error(Error::StsError, "cannot write '" + path + "'");
    writeSyntheticTruth(fs, truth);
    fs.release();
}

SyntheticImage loadSyntheticTruth(const std::string& path) {
    FileStorage fs(path, FileStorage::READ);
    if (!fs.isOpened()) CV_Error(Error::StsError, "cannot read '" + path + "'");
    return readSyntheticTruth(fs.root());
}

}  // namespace omnilines
}  // namespace cv

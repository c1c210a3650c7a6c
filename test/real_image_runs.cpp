// SPDX-License-Identifier: Apache-2.0
// Real-image measurements through the omnicalib binary (real_image_runs.hpp).
#include "real_image_runs.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "cli_runner.hpp"

namespace omnilines_test {

namespace {

//! The table of ../shared/data/real-calibrated/README.md: reference r_vl and principal point
//! (0-based) from the chessboard calibrations, and the closest ideal model with its r_vl.
struct CalibratedReference {
    const char* folder;
    const char* model;
    double rvl;
    double u0, v0;
    double idealRvl;
};

const CalibratedReference kCalibrated[] = {
    {"kaidan-omni", "equiangular", 139.2, 325.2, 246.6, 142.3},
    {"fisheye190", "equiangular", 327.5, 360.5, 245.4, 322.7},
    {"gopro-hd2", "equisolid", 2705, 1948, 1411, 2709},
};

std::string fmt(double v) {
    return cv::format("%.3f", v);
}

double cpuSecondsOfChildren() {
    rusage u;
    getrusage(RUSAGE_CHILDREN, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

//! Runs omnicalib and measures it: wall time and the CPU time of the process.
CliResult runTimed(const std::string& exe, const std::vector<std::string>& args, int timeout,
                   double& wall, double& cpu) {
    RunOptions o;
    o.timeoutSeconds = timeout;
    const double c0 = cpuSecondsOfChildren(), t0 = nowSeconds();
    CliResult r = runProgram(exe, args, o);
    wall = nowSeconds() - t0;
    cpu = cpuSecondsOfChildren() - c0;
    return r;
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const size_t dot = name.find_last_of('.');
    return dot == std::string::npos ? name : name.substr(0, dot);
}

std::string pointArg(cv::Point2d p) {
    return fmt(p.x) + "," + fmt(p.y);
}

void commonArgs(const CameraSet& set, int threads, std::vector<std::string>& args) {
    args.insert(args.end(), {"--model", set.model, "--threads", std::to_string(threads)});
    if (set.hyperFocal > 0) args.insert(args.end(), {"--hyper-focal", fmt(set.hyperFocal)});
}

std::string firstLine(const std::string& text) {
    return text.substr(0, text.find('\n'));
}

}  // namespace

bool isBorderArc(const std::vector<cv::Point2f>& inliers, const BorderCircles& c) {
    if (inliers.empty() || !(c.outerRadius > 0)) return false;
    const double band = kBorderBand * c.outerRadius;
    for (int side = 0; side < 2; ++side) {
        const double radius = side == 0 ? c.outerRadius : c.innerRadius;
        if (!(radius > 0)) continue;
        const cv::Point2d centre = side == 0 ? c.outerCentre : c.innerCentre;
        std::vector<double> r;
        size_t near = 0;
        for (const cv::Point2f& p : inliers) {
            r.push_back(cv::norm(cv::Point2d(p) - centre));
            near += side == 0 ? r.back() >= radius - band : r.back() <= radius + band;
        }
        const auto mm = std::minmax_element(r.begin(), r.end());
        double mean = 0;
        for (double v : r) mean += v / r.size();
        if (near >= kBorderInlierShare * r.size() &&
            *mm.second - *mm.first <= kBorderRadiusVariation * mean)
            return true;
    }
    return false;
}

bool isBorderRing(const std::vector<cv::Point2f>& inliers, const BorderCircles& c,
                  double residualPx) {
    if (inliers.size() < 3 || !(c.outerRadius > 0) || !std::isfinite(residualPx)) return false;
    const double band = kBorderBand * c.outerRadius;
    for (int side = 0; side < 2; ++side) {
        const double radius = side == 0 ? c.outerRadius : c.innerRadius;
        if (!(radius > 0)) continue;
        const cv::Point2d centre = side == 0 ? c.outerCentre : c.innerCentre;
        double sum = 0, sum2 = 0;
        size_t near = 0;
        for (const cv::Point2f& p : inliers) {
            const double r = cv::norm(cv::Point2d(p) - centre);
            near += std::abs(r - radius) <= band;
            sum += r;
            sum2 += r * r;
        }
        const double n = static_cast<double>(inliers.size()), mean = sum / n;
        const double spread = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
        if (near >= kBorderInlierShare * n && spread <= kRingAmbiguity * residualPx + kRingFloorPx)
            return true;
    }
    return false;
}

double medianOf(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<CameraSet> calibratedSets(const std::string& dir) {
    std::vector<CameraSet> sets;
    for (const CalibratedReference& c : kCalibrated) {
        CameraSet s;
        s.name = c.folder;
        s.source = "real-calibrated";
        s.model = c.model;
        s.referenceRvl = c.rvl;
        s.idealModelRvl = c.idealRvl;
        s.referencePoint = cv::Point2d(c.u0, c.v0);
        s.givenPointSource = "reference";
        const std::string folder = dir + "/" + c.folder;
        std::vector<std::string> names = listDir(folder);
        std::sort(names.begin(), names.end());
        for (const std::string& n : names) {
            if (n.size() < 4 || n.compare(n.size() - 4, 4, ".jpg") != 0) continue;
            s.images.push_back(folder + "/" + n);
            s.masks.push_back("");
            s.givenPoints.push_back(s.referencePoint);
        }
        sets.push_back(s);
    }
    return sets;
}

bool readDetectionRun(const std::string& yamlPath, DetectionRun& run) {
    cv::FileStorage fs;
    try {
        if (!fs.open(yamlPath, cv::FileStorage::READ)) return false;
    } catch (const cv::Exception&) {
        return false;
    }
    const cv::FileNode root = fs.root();
    if (root["r_vl"].empty()) return false;
    run.rvl = static_cast<double>(root["r_vl"]);
    run.rvlSigma =
        root["r_vl_sigma"].empty() ? std::nan("") : static_cast<double>(root["r_vl_sigma"]);
    const cv::FileNode pp = root["principal_point"];
    if (pp.isSeq() && pp.size() == 2)
        run.principalPoint = cv::Point2d(static_cast<double>(pp[0]), static_cast<double>(pp[1]));
    run.principalPointStatus = static_cast<std::string>(root["principal_point_status"]);
    const cv::FileNode rej = root["rejected"];
    if (rej.isMap()) {
        run.rejectedConcentricChains = static_cast<int>(rej["concentric_chains"]);
        run.rejectedConcentric = static_cast<int>(rej["concentric"]);
        run.rejectedCurved = static_cast<int>(rej["curved"]);
        run.rejectedTooShort = static_cast<int>(rej["too_short"]);
        run.rejectedRvlOutliers = static_cast<int>(rej["rvl_outliers"]);
    }
    run.validAreaSource = static_cast<std::string>(root["valid_area"]["source"]);
    BorderCircles circles;
    const cv::FileNode va = root["valid_area"];
    if (!va["outer_radius"].empty()) {
        circles.outerCentre = cv::Point2d(static_cast<double>(va["outer_centre"][0]),
                                          static_cast<double>(va["outer_centre"][1]));
        circles.outerRadius = static_cast<double>(va["outer_radius"]);
    }
    if (!va["inner_radius"].empty()) {
        circles.innerCentre = cv::Point2d(static_cast<double>(va["inner_centre"][0]),
                                          static_cast<double>(va["inner_centre"][1]));
        circles.innerRadius = static_cast<double>(va["inner_radius"]);
    }
    const double axisCos = std::cos(kAxisNormalDegrees * CV_PI / 180);
    run.lines = run.axisNormalLines = run.borderLines = run.ringLines = 0;
    for (const cv::FileNode& l : root["lines"]) {
        ++run.lines;
        const cv::FileNode n = l["normal"];
        if (n.isSeq() && n.size() == 3) {
            const cv::Vec3d v(static_cast<double>(n[0]), static_cast<double>(n[1]),
                              static_cast<double>(n[2]));
            if (std::abs(v[2]) > axisCos * cv::norm(v)) ++run.axisNormalLines;
        }
        std::vector<cv::Point2f> inliers;
        const cv::FileNode pts = l["inlier_points"];
        for (size_t i = 0; pts.isSeq() && i + 1 < pts.size(); i += 2)
            inliers.emplace_back(static_cast<float>(pts[static_cast<int>(i)]),
                                 static_cast<float>(pts[static_cast<int>(i + 1)]));
        if (isBorderArc(inliers, circles)) ++run.borderLines;
        const double residual =
            l["residual"].empty() ? std::nan("") : static_cast<double>(l["residual"]);
        if (isBorderRing(inliers, circles, residual)) ++run.ringLines;
    }
    return true;
}

std::vector<DetectionRun> detectSet(const CameraSet& set, const DetectSetOptions& o) {
    std::vector<DetectionRun> runs;
    if (o.jobs > 1) {
        // One batch call: every image with the same point and no mask.
        for (size_t i = 0; i < set.images.size(); ++i)
            if (!set.masks[i].empty() || (o.givenPoint && set.givenPoints[i] != set.givenPoints[0]))
                throw std::runtime_error("detectSet: a batch needs one point and no masks");
        std::vector<std::string> args = {"detect"};
        args.insert(args.end(), set.images.begin(), set.images.end());
        commonArgs(set, o.threads, args);
        args.insert(args.end(),
                    {"--jobs", std::to_string(o.jobs), "-o", o.outputDir, "--inlier-points"});
        if (o.givenPoint && !set.images.empty())
            args.insert(args.end(), {"--principal-point", pointArg(set.givenPoints[0])});
        double wall = 0, cpu = 0;
        const CliResult r = runTimed(o.omnicalib, args, o.timeoutSeconds, wall, cpu);
        if (r.exitCode == 127 || r.exitCode == 126)
            throw std::runtime_error("cannot run " + o.omnicalib);
        for (const std::string& image : set.images) {
            DetectionRun run;
            run.image = image;
            if (readDetectionRun(o.outputDir + "/" + baseName(image) + ".yaml", run)) {
                run.exitCode = 0;
            } else {
                run.exitCode = r.exitCode == 0 ? 1 : r.exitCode;
                run.error = "no result in the batch: " + firstLine(r.err);
            }
            runs.push_back(run);
        }
        return runs;
    }
    for (size_t i = 0; i < set.images.size(); ++i) {
        DetectionRun run;
        run.image = set.images[i];
        const std::string yaml = o.outputDir + "/" + baseName(run.image) + ".yaml";
        std::vector<std::string> args = {"detect", run.image};
        commonArgs(set, o.threads, args);
        args.insert(args.end(), {"-o", yaml, "--inlier-points"});
        if (o.givenPoint)
            args.insert(args.end(), {"--principal-point", pointArg(set.givenPoints[i])});
        if (!set.masks[i].empty()) args.insert(args.end(), {"--mask", set.masks[i]});
        if (i < o.overlays.size() && !o.overlays[i].empty())
            args.insert(args.end(), {"--overlay", o.overlays[i]});
        const CliResult r =
            runTimed(o.omnicalib, args, o.timeoutSeconds, run.wallSeconds, run.cpuSeconds);
        if (r.exitCode == 127 || r.exitCode == 126)
            throw std::runtime_error("cannot run " + o.omnicalib);
        run.exitCode = r.exitCode;
        if (r.exitCode == 0 && !readDetectionRun(yaml, run)) {
            run.exitCode = 1;
            run.error = "cannot read " + yaml;
        } else if (r.exitCode != 0) {
            run.error = firstLine(r.err);
        }
        runs.push_back(run);
    }
    return runs;
}

CalibrationRun calibrateSet(const CameraSet& set, const std::string& omnicalib,
                            const std::string& outputYaml, bool givenPoint, int threads) {
    CalibrationRun c;
    if (set.images.size() < 2) {
        c.error = "one image";
        return c;
    }
    std::vector<std::string> args = {"calibrate-images"};
    args.insert(args.end(), set.images.begin(), set.images.end());
    commonArgs(set, threads, args);
    args.insert(args.end(), {"-o", outputYaml});
    if (givenPoint) args.insert(args.end(), {"--principal-point", pointArg(set.givenPoints[0])});
    // One mask for every image: only when all images have the same one.
    bool sameMask = !set.masks.empty() && !set.masks[0].empty();
    const std::string first = sameMask ? readFile(set.masks[0]) : "";
    for (size_t i = 1; sameMask && i < set.masks.size(); ++i)
        sameMask = !set.masks[i].empty() && readFile(set.masks[i]) == first;
    if (sameMask) args.insert(args.end(), {"--mask", set.masks[0]});
    const CliResult r = runTimed(omnicalib, args, 1800, c.wallSeconds, c.cpuSeconds);
    if (r.exitCode == 127 || r.exitCode == 126) throw std::runtime_error("cannot run " + omnicalib);
    c.exitCode = r.exitCode;
    if (r.exitCode != 0) {
        c.error = firstLine(r.err);
        return c;
    }
    cv::FileStorage fs(outputYaml, cv::FileStorage::READ);
    if (!fs.isOpened()) {
        c.exitCode = 1;
        c.error = "cannot read " + outputYaml;
        return c;
    }
    c.rvl = static_cast<double>(fs["r_vl"]);
    c.rvlSigma = static_cast<double>(fs["r_vl_sigma"]);
    const cv::FileNode pp = fs["principal_point"];
    if (pp.isSeq() && pp.size() == 2)
        c.principalPoint = cv::Point2d(static_cast<double>(pp[0]), static_cast<double>(pp[1]));
    c.principalPointStatus = static_cast<std::string>(fs["principal_point_status"]);
    c.imagesUsed = static_cast<int>(fs["images"]);
    c.inputImages = static_cast<int>(fs["input_images"]);
    return c;
}

SetStatistics setStatistics(const std::vector<DetectionRun>& runs, double referenceRvl,
                            const std::vector<cv::Point2d>& points) {
    SetStatistics s;
    s.images = static_cast<int>(runs.size());
    std::vector<double> rvl, sigma, lines, pointError, wall, cpu;
    for (size_t i = 0; i < runs.size(); ++i) {
        const DetectionRun& r = runs[i];
        wall.push_back(r.wallSeconds);
        cpu.push_back(r.cpuSeconds);
        if (!r.found()) continue;
        ++s.found;
        rvl.push_back(r.rvl);
        sigma.push_back(r.rvlSigma / r.rvl);
        lines.push_back(r.lines);
        s.keptLines += r.lines;
        s.axisNormalLines += r.axisNormalLines;
        s.axisNormalImages += r.axisNormalLines > 0;
        s.borderLines += r.borderLines;
        s.borderImages += r.borderLines > 0;
        s.ringLines += r.ringLines;
        s.ringImages += r.ringLines > 0;
        s.rejectedConcentricChains += r.rejectedConcentricChains;
        s.rejectedConcentric += r.rejectedConcentric;
        s.rejectedCurved += r.rejectedCurved;
        s.rejectedTooShort += r.rejectedTooShort;
        s.rejectedRvlOutliers += r.rejectedRvlOutliers;
        if (i < points.size()) pointError.push_back(cv::norm(r.principalPoint - points[i]));
    }
    s.medianRvl = medianOf(rvl);
    s.medianErrorPercent = 100 * (s.medianRvl / referenceRvl - 1);
    if (rvl.size() >= 2) {
        const auto mm = std::minmax_element(rvl.begin(), rvl.end());
        s.rangePercent = 100 * (*mm.second - *mm.first) / s.medianRvl;
        std::vector<double> dev;
        for (double v : rvl) dev.push_back(std::abs(v - s.medianRvl));
        s.robustSpreadPercent = 100 * 1.4826 * medianOf(dev) / s.medianRvl;
    }
    s.medianSigmaPercent = 100 * medianOf(sigma);
    s.medianLines = lines.empty() ? 0 : static_cast<int>(std::lround(medianOf(lines)));
    s.medianPointErrorPx = medianOf(pointError);
    if (!pointError.empty())
        s.maxPointErrorPx = *std::max_element(pointError.begin(), pointError.end());
    s.medianWallSeconds = medianOf(wall);
    s.medianCpuSeconds = medianOf(cpu);
    return s;
}

}  // namespace omnilines_test

// SPDX-License-Identifier: Apache-2.0
// The real-image benchmark of issue 13 (doc/real_images.md): the omnicalib binary, as users run
// it, on every camera of ../shared/data/real-calibrated (chessboard references, see its README)
// and of ../shared/data/real (no reference: the agreement across the images of one camera).
// Per camera: `detect` with the principal point given (the reference point; for
// ../shared/data/real the centre of the circle fitted to the rim of the image's .pbm mask, or
// the image centre without a mask), `detect` with the point estimated, and `calibrate-images`
// (point estimated, and given where there is a reference). The YAML results are read with
// cv::FileStorage (test/real_image_runs.cpp, shared with the CTest test test_real_calibrated).
//
// Usage: exp_real_images --omnicalib PATH [--calibrated DIR] [--real DIR] [--data DIR]
//                        [--figures DIR] [--work DIR] [--threads N] [--hyper-focal F]
// Writes DATA/real_images.csv (one row per camera), DATA/real_images_per_image.csv,
// FIGURES/real_images_<image>.jpg (overlays of the first image of a few cameras, 512 px wide) and
// prints the markdown tables. Rerun with tools/real_images.sh. The input images are read in place,
// never copied. Exit codes: 0 done, 1 no images found or a file could not be written, 2 bad
// arguments.
#include <sys/stat.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "exp_detect_common.hpp"
#include "real_image_runs.hpp"

using namespace omnilines_test;

namespace {

//! The first image of these cameras gets an overlay (512 px wide, JPEG).
const int kOverlayWidth = 512;
const char* const kOverlaySets[] = {"kaidan-omni", "fisheye190", "gopro-hd2",
                                    "paracatadioptric 1024x768", "equiangular fisheye 1024x768"};

bool wantsOverlay(const std::string& set) {
    for (const char* s : kOverlaySets)
        if (set == s) return true;
    return false;
}

/** The cameras of ../shared/data/real (detect_exp::kRealImages), one set per camera group, with
    their masks and the mask-circle centre (image centre without a mask) as the given point. */
std::vector<CameraSet> realSets(const std::string& dir, double hyperFocal) {
    std::vector<CameraSet> sets;
    for (const detect_exp::RealImage& ri : detect_exp::kRealImages) {
        const std::string path = dir + "/" + ri.name + ".jpg";
        const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (img.empty()) {
            std::fprintf(stderr, "cannot read %s: left out\n", path.c_str());
            continue;
        }
        if (sets.empty() || sets.back().name != ri.group) {
            CameraSet s;
            s.name = ri.group;
            s.source = "real";
            s.model = cv::omnilines::cameraModelName(ri.model);
            if (ri.model == cv::omnilines::MODEL_HYPER) s.hyperFocal = hyperFocal;
            sets.push_back(s);
        }
        CameraSet& s = sets.back();
        const std::string maskPath = dir + "/" + ri.name + ".pbm";
        cv::Point2d pp((img.cols - 1) / 2.0, (img.rows - 1) / 2.0);
        std::string source = "image centre";
        double radius = 0;
        if (detect_exp::exists(maskPath)) {
            const cv::Mat mask = detect_exp::readRealMask(maskPath);
            if (!mask.empty() && detect_exp::maskCircleCentre(mask, pp, radius))
                source = "mask circle";
        }
        if (s.givenPointSource.empty()) s.givenPointSource = source;
        if (s.givenPointSource != source) s.givenPointSource = "mask circle or image centre";
        s.images.push_back(path);
        s.masks.push_back(detect_exp::exists(maskPath) ? maskPath : "");
        s.givenPoints.push_back(pp);
    }
    return sets;
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    std::string n = slash == std::string::npos ? path : path.substr(slash + 1);
    return n.substr(0, n.find_last_of('.'));
}

//! A name usable in a file name: letters, digits, '-' and '_'; others become '-'.
std::string fileSafe(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '-';
    return s;
}

bool makeDir(const std::string& dir) {
    struct stat st;
    if (stat(dir.c_str(), &st) == 0) return S_ISDIR(st.st_mode);
    return mkdir(dir.c_str(), 0755) == 0;
}

//! "12.3" or "—" for NaN.
std::string num(double v, int decimals = 1) {
    return std::isfinite(v) ? cv::format("%.*f", decimals, v) : std::string("—");
}

//! "1.2 %" or "—".
std::string percent(double v, int decimals = 1) {
    return std::isfinite(v) ? cv::format("%.*f %%", decimals, v) : std::string("—");
}

//! "+1.2 %" or "—".
std::string pct(double v, int decimals = 1) {
    return std::isfinite(v) ? cv::format("%+.*f %%", decimals, v) : std::string("—");
}

//! CSV field: NaN as empty.
std::string csvNum(double v, int decimals = 3) {
    return std::isfinite(v) ? cv::format("%.*f", decimals, v) : std::string("");
}

struct SetResult {
    CameraSet set;
    std::vector<DetectionRun> given, estimated;
    SetStatistics givenStats, estimatedStats;
    double estimatedVsGivenPercent = std::nan("");  //!< median |r_est / r_given - 1| (%)
    int pointEstimated = 0;                         //!< principal_point_status: estimated
    CalibrationRun calibEstimated, calibGiven;
};

}  // namespace

int main(int argc, char** argv) {
    const detect_exp::Args args(argc, argv);
    const std::string omnicalib = args.get("omnicalib", "");
    const std::string calibratedDir = args.get("calibrated", "../shared/data/real-calibrated");
    const std::string realDir = args.get("real", "../shared/data/real");
    const std::string dataDir = args.get("data", "doc/data");
    const std::string figDir = args.get("figures", "doc/figures");
    const std::string workDir = args.get("work", "build/real-images");
    const int threads = args.getInt("threads", 1);
    // As in exp_detect_real: the hypercatadioptric camera comes without its focal f.
    const double hyperFocal = std::atof(args.get("hyper-focal", "1000").c_str());
    if (omnicalib.empty() || !detect_exp::exists(omnicalib)) {
        std::fprintf(stderr, "--omnicalib PATH: the omnicalib binary ('%s' not found)\n",
                     omnicalib.c_str());
        return 2;
    }
    if (threads < 0 || !(hyperFocal > 0)) {
        std::fprintf(stderr, "--threads must be >= 0 and --hyper-focal > 0\n");
        return 2;
    }
    std::vector<CameraSet> sets;
    for (const CameraSet& s : calibratedSets(calibratedDir))
        if (!s.images.empty()) sets.push_back(s);
    if (sets.empty())
        std::fprintf(stderr, "no images in '%s': the real-calibrated sets are left out\n",
                     calibratedDir.c_str());
    const size_t calibratedCount = sets.size();
    if (detect_exp::exists(realDir + "/README.md"))
        for (const CameraSet& s : realSets(realDir, hyperFocal)) sets.push_back(s);
    else
        std::fprintf(stderr, "no '%s/README.md': the sets of ../shared/data/real are left out\n",
                     realDir.c_str());
    if (sets.empty()) {
        std::fprintf(stderr, "no real images found (use --calibrated DIR and --real DIR)\n");
        return 1;
    }
    if (!makeDir(workDir)) {
        std::fprintf(stderr, "cannot create %s\n", workDir.c_str());
        return 1;
    }
    std::vector<SetResult> results;
    try {
        for (const CameraSet& set : sets) {
            SetResult r;
            r.set = set;
            const std::string dir = workDir + "/" + fileSafe(set.name);
            const std::string dirGiven = dir + "/given", dirEstimated = dir + "/estimated";
            if (!makeDir(dir) || !makeDir(dirGiven) || !makeDir(dirEstimated)) {
                std::fprintf(stderr, "cannot create the folders under %s\n", dir.c_str());
                return 1;
            }
            std::fprintf(stderr, "%s: %zu images\n", set.name.c_str(), set.images.size());
            DetectSetOptions o;
            o.omnicalib = omnicalib;
            o.threads = threads;
            o.outputDir = dirGiven;
            const std::string overlayPath = dir + "/overlay.png";
            std::remove(overlayPath.c_str());
            o.overlays.assign(set.images.size(), "");
            if (wantsOverlay(set.name)) o.overlays[0] = overlayPath;
            r.given = detectSet(set, o);
            o.givenPoint = false;
            o.outputDir = dirEstimated;
            o.overlays.clear();
            r.estimated = detectSet(set, o);
            const std::vector<cv::Point2d> truthPoints =
                set.hasReference() ? std::vector<cv::Point2d>(set.images.size(), set.referencePoint)
                                   : set.givenPoints;
            r.givenStats = setStatistics(r.given, set.referenceRvl, truthPoints);
            r.estimatedStats = setStatistics(r.estimated, set.referenceRvl, truthPoints);
            std::vector<double> diff;
            for (size_t i = 0; i < set.images.size(); ++i) {
                if (r.given[i].found() && r.estimated[i].found())
                    diff.push_back(100 * std::abs(r.estimated[i].rvl / r.given[i].rvl - 1));
                r.pointEstimated += r.estimated[i].principalPointStatus == "estimated";
            }
            r.estimatedVsGivenPercent = medianOf(diff);
            r.calibEstimated =
                calibrateSet(set, omnicalib, dir + "/calibration_estimated.yaml", false, threads);
            if (set.hasReference())
                r.calibGiven =
                    calibrateSet(set, omnicalib, dir + "/calibration_given.yaml", true, threads);
            // The overlay, 512 px wide.
            const cv::Mat overlay =
                detect_exp::exists(overlayPath) ? cv::imread(overlayPath) : cv::Mat();
            if (!overlay.empty()) {
                cv::Mat small;
                cv::resize(overlay, small,
                           cv::Size(kOverlayWidth, overlay.rows * kOverlayWidth / overlay.cols), 0,
                           0, cv::INTER_AREA);
                const std::string fig = figDir + "/real_images_" + baseName(set.images[0]) + ".jpg";
                if (!cv::imwrite(fig, small, {cv::IMWRITE_JPEG_QUALITY, 85})) {
                    std::fprintf(stderr, "cannot write %s\n", fig.c_str());
                    return 1;
                }
            }
            results.push_back(r);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }

    // Both CSV files are opened before anything is written.
    FILE* per = std::fopen((dataDir + "/real_images_per_image.csv").c_str(), "w");
    FILE* csv = std::fopen((dataDir + "/real_images.csv").c_str(), "w");
    if (!per || !csv) {
        std::fprintf(stderr, "cannot write the CSV files in %s\n", dataDir.c_str());
        return 1;
    }
    // Per-image CSV.
    std::fprintf(
        per,
        "camera,image,run,exit_code,r_vl,r_vl_sigma,u0,v0,principal_point_status,lines,"
        "axis_normal_lines,border_lines,ring_lines,rejected_concentric_chains,rejected_concentric,"
        "rejected_curved,rejected_too_short,rejected_rvl_outliers,wall_s,cpu_s\n");
    for (const SetResult& r : results)
        for (int k = 0; k < 2; ++k)
            for (const DetectionRun& d : k == 0 ? r.given : r.estimated)
                std::fprintf(per, "%s,%s,%s,%d,%s,%s,%s,%s,%s,%d,%d,%d,%d,%d,%d,%d,%d,%d,%s,%s\n",
                             r.set.name.c_str(), baseName(d.image).c_str(),
                             k == 0 ? "given" : "estimated", d.exitCode, csvNum(d.rvl).c_str(),
                             csvNum(d.rvlSigma).c_str(), csvNum(d.principalPoint.x, 2).c_str(),
                             csvNum(d.principalPoint.y, 2).c_str(), d.principalPointStatus.c_str(),
                             d.lines, d.axisNormalLines, d.borderLines, d.ringLines,
                             d.rejectedConcentricChains, d.rejectedConcentric, d.rejectedCurved,
                             d.rejectedTooShort, d.rejectedRvlOutliers,
                             csvNum(d.wallSeconds, 2).c_str(), csvNum(d.cpuSeconds, 2).c_str());
    std::fclose(per);

    // Per-camera CSV.
    std::fprintf(
        csv,
        "camera,source,model,images,reference_rvl,ideal_model_rvl,given_point,"
        "given_found,given_median_rvl,given_median_error_pct,given_range_pct,"
        "given_robust_spread_pct,given_median_sigma_pct,given_median_lines,given_kept_lines,"
        "given_axis_normal_images,given_axis_normal_lines,given_border_images,given_border_lines,"
        "given_ring_images,given_ring_lines,"
        "rejected_concentric_chains,rejected_concentric,"
        "rejected_curved,rejected_too_short,rejected_rvl_outliers,given_wall_s,given_cpu_s,"
        "est_found,est_median_rvl,est_median_error_pct,est_vs_given_pct,est_range_pct,"
        "est_robust_spread_pct,est_pp_error_median_px,est_pp_error_max_px,est_pp_estimated,"
        "est_axis_normal_images,est_border_images,est_ring_images,est_wall_s,est_cpu_s,calib_est_"
        "rvl,calib_est_"
        "error_pct,calib_est_u0,"
        "calib_est_v0,calib_est_pp_error_px,calib_est_images_used,calib_given_rvl,"
        "calib_given_error_pct\n");
    for (const SetResult& r : results) {
        const SetStatistics& g = r.givenStats;
        const SetStatistics& e = r.estimatedStats;
        const CameraSet& s = r.set;
        const double ce = 100 * (r.calibEstimated.rvl / s.referenceRvl - 1);
        const double cg = 100 * (r.calibGiven.rvl / s.referenceRvl - 1);
        const cv::Point2d cRef = s.hasReference() ? s.referencePoint : s.givenPoints[0];
        const double cpe = cv::norm(r.calibEstimated.principalPoint - cRef);
        std::fprintf(
            csv,
            "%s,%s,%s,%d,%s,%s,%s,%d,%s,%s,%s,%s,%s,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%s,%s,"
            "%d,%s,%s,%s,%s,%s,%s,%s,%d,%d,%d,%d,%s,%s,%s,%s,%s,%s,%s,%d,%s,%s\n",
            s.name.c_str(), s.source.c_str(), s.model.c_str(), g.images,
            csvNum(s.referenceRvl, 1).c_str(), csvNum(s.idealModelRvl, 1).c_str(),
            s.givenPointSource.c_str(), g.found, csvNum(g.medianRvl).c_str(),
            csvNum(g.medianErrorPercent).c_str(), csvNum(g.rangePercent).c_str(),
            csvNum(g.robustSpreadPercent).c_str(), csvNum(g.medianSigmaPercent).c_str(),
            g.medianLines, g.keptLines, g.axisNormalImages, g.axisNormalLines, g.borderImages,
            g.borderLines, g.ringImages, g.ringLines, g.rejectedConcentricChains,
            g.rejectedConcentric, g.rejectedCurved, g.rejectedTooShort, g.rejectedRvlOutliers,
            csvNum(g.medianWallSeconds, 2).c_str(), csvNum(g.medianCpuSeconds, 2).c_str(), e.found,
            csvNum(e.medianRvl).c_str(), csvNum(e.medianErrorPercent).c_str(),
            csvNum(r.estimatedVsGivenPercent).c_str(), csvNum(e.rangePercent).c_str(),
            csvNum(e.robustSpreadPercent).c_str(), csvNum(e.medianPointErrorPx, 2).c_str(),
            csvNum(e.maxPointErrorPx, 2).c_str(), r.pointEstimated, e.axisNormalImages,
            e.borderImages, e.ringImages, csvNum(e.medianWallSeconds, 2).c_str(),
            csvNum(e.medianCpuSeconds, 2).c_str(), csvNum(r.calibEstimated.rvl).c_str(),
            csvNum(ce).c_str(), csvNum(r.calibEstimated.principalPoint.x, 2).c_str(),
            csvNum(r.calibEstimated.principalPoint.y, 2).c_str(), csvNum(cpe, 2).c_str(),
            r.calibEstimated.imagesUsed, csvNum(r.calibGiven.rvl).c_str(), csvNum(cg).c_str());
    }
    std::fclose(csv);

    // Markdown.
    std::printf(
        "<!-- generated by tools/real_images.sh (bench/exp_real_images.cpp); do not edit -->\n\n"
        "**Principal point given** (real-calibrated: the reference point; real: %s). Error: "
        "median r_vl over the images / reference − 1. Spread: (max − min) / median of the "
        "per-image r_vl, and 1.4826 MAD / median (robust). σ: median of the reported "
        "r_vl_sigma / r_vl. Border arcs: images with a kept line-image hugging the rim or the "
        "occlusion circle (≥ %.0f %% of its inliers within %.0f %% of the outer radius of the "
        "valid area's circles, radius constant within %.0f %%: an upper bound, short arcs of real "
        "lines near the rim count too), and the lines. Rings: the border arcs that a circle "
        "about the border's centre fits within %.1f times the line-image's residual + %.1f px "
        "(concentric with the border; a real line near the rim is more curved there). Axis "
        "normal: "
        "images with a kept line-image whose plane normal is within %.0f° of the axis (an image "
        "nearly a circle about the principal point near the vanishing-line circle; a real line "
        "near the horizon is one too), and the lines. Rejected: totals over the images. Time: "
        "median CPU seconds "
        "per image of the omnicalib process (--threads %d).\n\n",
        results.size() > calibratedCount ? "the centre of the circle fitted to the mask's rim"
                                         : "—",
        100 * kBorderInlierShare, 100 * kBorderBand, 100 * kBorderRadiusVariation, kRingAmbiguity,
        kRingFloorPx, kAxisNormalDegrees, threads);
    std::printf(
        "| camera | model | images (found) | reference r_vl | median r_vl | error | spread "
        "(max−min) | robust spread | σ | line-images per image (median) | rejected: "
        "concentric chains / concentric / curved / too short / r_vl outliers | border arcs: "
        "images (lines) | rings: images (lines) | axis normal: images (lines) | s / image |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const SetResult& r : results) {
        const SetStatistics& g = r.givenStats;
        std::printf(
            "| %s | %s | %d (%d) | %s | %s | %s | %s | %s | %s | %d | %d / %d / %d / %d / "
            "%d | %d of %d (%d) | %d of %d (%d) | %d of %d (%d) | %s |\n",
            r.set.name.c_str(), r.set.model.c_str(), g.images, g.found,
            num(r.set.referenceRvl).c_str(), num(g.medianRvl).c_str(),
            pct(g.medianErrorPercent).c_str(), percent(g.rangePercent).c_str(),
            percent(g.robustSpreadPercent).c_str(), percent(g.medianSigmaPercent, 2).c_str(),
            g.medianLines, g.rejectedConcentricChains, g.rejectedConcentric, g.rejectedCurved,
            g.rejectedTooShort, g.rejectedRvlOutliers, g.borderImages, g.found, g.borderLines,
            g.ringImages, g.found, g.ringLines, g.axisNormalImages, g.found, g.axisNormalLines,
            num(g.medianCpuSeconds, 2).c_str());
    }
    std::printf(
        "\n**Principal point estimated** (`detect` without --principal-point). Δ given: median "
        "over the images of |r_vl estimated / r_vl given − 1|. Point error: distance to the "
        "reference point (real: to the given point, the mask-circle centre), median and max. "
        "Estimated: images whose principal_point_status is `estimated` (the others: "
        "ill_conditioned, the start kept).\n\n"
        "| camera | found | median r_vl | error | Δ given | spread (max−min) | robust spread | "
        "point error median / max (px) | estimated | border arcs: images | rings: images | axis "
        "normal: images | s / image |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const SetResult& r : results) {
        const SetStatistics& e = r.estimatedStats;
        std::printf(
            "| %s | %d of %d | %s | %s | %s | %s | %s | %s / %s | %d of %d | %d | %d | %d | %s "
            "|\n",
            r.set.name.c_str(), e.found, e.images, num(e.medianRvl).c_str(),
            pct(e.medianErrorPercent).c_str(), percent(r.estimatedVsGivenPercent, 2).c_str(),
            percent(e.rangePercent).c_str(), percent(e.robustSpreadPercent).c_str(),
            num(e.medianPointErrorPx).c_str(), num(e.maxPointErrorPx).c_str(), r.pointEstimated,
            e.images, e.borderImages, e.ringImages, e.axisNormalImages,
            num(e.medianCpuSeconds, 2).c_str());
    }
    std::printf(
        "\n**calibrate-images** on all images of a camera (one run; the masks of "
        "../shared/data/real differ per image, so the valid area is found automatically). "
        "Point estimated: r_vl, its error, the point and its distance to the reference (real: "
        "to the first image's mask-circle centre), images used of the input; point given: "
        "r_vl and its error.\n\n"
        "| camera | r_vl (point estimated) | error | principal point | point error (px) | "
        "images used | r_vl (point given) | error | s |\n|---|---|---|---|---|---|---|---|---|\n");
    for (const SetResult& r : results) {
        const CameraSet& s = r.set;
        const CalibrationRun& c = r.calibEstimated;
        const cv::Point2d ref = s.hasReference() ? s.referencePoint : s.givenPoints[0];
        if (c.exitCode != 0) {
            std::printf("| %s | — (%s) | | | | | | | |\n", s.name.c_str(),
                        c.error.empty() ? "failed" : c.error.c_str());
            continue;
        }
        std::printf(
            "| %s | %s | %s | (%s, %s) %s | %s | %d of %d | %s | %s | %s |\n", s.name.c_str(),
            num(c.rvl).c_str(), pct(100 * (c.rvl / s.referenceRvl - 1)).c_str(),
            num(c.principalPoint.x).c_str(), num(c.principalPoint.y).c_str(),
            c.principalPointStatus.c_str(), num(cv::norm(c.principalPoint - ref)).c_str(),
            c.imagesUsed, c.inputImages, num(r.calibGiven.rvl).c_str(),
            pct(100 * (r.calibGiven.rvl / s.referenceRvl - 1)).c_str(),
            num(c.cpuSeconds + (s.hasReference() ? r.calibGiven.cpuSeconds : 0), 1).c_str());
    }
    // Failed runs, so that nothing is hidden behind a median.
    bool header = false;
    for (const SetResult& r : results)
        for (int k = 0; k < 2; ++k)
            for (const DetectionRun& d : k == 0 ? r.given : r.estimated) {
                if (d.found()) continue;
                if (!header) std::printf("\nRuns without a result:\n\n");
                header = true;
                std::printf("- %s, %s, point %s: exit %d, %s\n", r.set.name.c_str(),
                            baseName(d.image).c_str(), k == 0 ? "given" : "estimated", d.exitCode,
                            d.error.c_str());
            }
    return 0;
}

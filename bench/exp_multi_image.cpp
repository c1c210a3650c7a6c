// SPDX-License-Identifier: Apache-2.0
// Joint calibration from several images of one camera (doc/multi-image.md): for every model, a
// rendered set of N images of one camera (different poses, same lens), the single-image r_vl
// errors of LineImageDetector against the joint r_vl of calibrateFromImages() over all N, and
// the spread of the joint r_vl over random subsets of K images against the single-image spread.
//
// Usage: exp_multi_image [--size 640x480] [--images 10] [--subsets 20] [--subset-size 5]
//                        [--pp-offset DX,DY] [--refine-pp] [--data DIR] [--tag NAME]
// Prints a markdown table; with --data writes DIR/multi_image[_TAG].csv (one row per model) and
// DIR/multi_image[_TAG]_images.csv (one row per image).
#include <cmath>
#include <cstdio>
#include <opencv2/omnilines/multi_image_calibration.hpp>
#include <random>

#include "exp_detect_common.hpp"

using namespace cv::omnilines;
using namespace detect_exp;

namespace {

double sampleStd(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    int n = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            s += (x - m) * (x - m);
            ++n;
        }
    return n > 1 ? std::sqrt(s / (n - 1)) : std::nan("");
}

//! 1.4826 times the median absolute deviation from the median (robust to a failed image).
double robustStd(const std::vector<double>& v) {
    const double m = median(v);
    std::vector<double> d;
    for (double x : v) d.push_back(std::abs(x - m));
    return 1.4826 * median(d);
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    cv::Size size(640, 480);
    std::sscanf(args.get("size", "640x480").c_str(), "%dx%d", &size.width, &size.height);
    const int n = args.getInt("images", 10);
    const int subsets = args.getInt("subsets", 20);
    const int k = args.getInt("subset-size", 5);
    cv::Point2d offset(0, 0);
    std::sscanf(args.get("pp-offset", "0,0").c_str(), "%lf,%lf", &offset.x, &offset.y);
    MultiImageCalibrationParams mp;
    mp.refinePrincipalPoint = args.has("refine-pp");
    const std::string data = args.get("data", "");
    const std::string tag = args.has("tag") ? "_" + args.get("tag", "") : "";
    if (n < k || k < 2 || subsets < 1) {
        std::fprintf(stderr, "need --images >= --subset-size >= 2 and --subsets >= 1\n");
        return 2;
    }
    FILE* sum = nullptr;
    FILE* per = nullptr;
    if (!data.empty()) {
        sum = std::fopen((data + "/multi_image" + tag + ".csv").c_str(), "w");
        per = std::fopen((data + "/multi_image" + tag + "_images.csv").c_str(), "w");
        if (!sum || !per) {
            std::fprintf(stderr, "cannot write in %s\n", data.c_str());
            return 1;
        }
        std::fprintf(
            sum,
            "model,images,single_found,single_median_abs_pct,single_std_pct,"
            "joint_all_pct,joint_all_used,joint_all_sigma_spread_pct,"
            "joint_all_sigma_curvature_pct,joint_all_pp_error_px,subsets,subset_size,"
            "subset_median_abs_pct,subset_std_pct,one_pass_median_abs_pct,one_pass_std_pct,"
            "single_robust_std_pct,subset_robust_std_pct,"
            "error_target_met,spread_target_met,seconds\n");
        std::fprintf(per, "model,image,true_rvl,single_rvl,single_rel_error_pct,lines\n");
    }
    std::printf("Images %dx%d, %d per model, %d subsets of %d; principal point %s%s\n\n",
                size.width, size.height, n, subsets, k,
                offset == cv::Point2d(0, 0) ? "true" : "offset from the truth",
                mp.refinePrincipalPoint ? ", refined jointly" : ", fixed");
    std::printf(
        "| model | single: median abs error | single: std | joint (all %d) | joint: sigma "
        "spread / curvature | subsets: median abs error | subsets: std | std ratio | "
        "one pass: median / std | targets |\n|---|---|---|---|---|---|---|---|---|---|\n",
        n);
    const cv::Point2d truePP((size.width - 1) / 2.0, (size.height - 1) / 2.0);
    for (int model : detectionModels()) {
        const double t0 = nowMs();
        const double rvl = rvlForImage(size, 0.7);
        const double hf = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
        const CameraModel camera(model, rvl, truePP, hf);
        std::vector<cv::Mat> images;
        for (int i = 0; i < n; ++i)
            images.push_back(perturbedCorridorImage(camera, size, model, i).image);
        LineImageDetector::Params dp;
        dp.hyperFocal = hf;
        cv::Ptr<LineImageDetector> det = LineImageDetector::create(dp);
        std::vector<double> single;
        std::vector<DetectionResult> firstPass(n);
        int found = 0;
        for (int i = 0; i < n; ++i) {
            DetectionResult& r = firstPass[i];
            det->detect(images[i], model, truePP + offset, r);
            const double e = r.found() ? r.rvl / rvl - 1 : std::nan("");
            found += r.found();
            single.push_back(e);
            if (per)
                std::fprintf(per, "%s,%d,%.4f,%.4f,%.4f,%zu\n", cameraModelName(model).c_str(), i,
                             rvl, r.rvl, 100 * e, r.lines.size());
        }
        MultiImageCalibration all;
        calibrateFromImages(images, model, truePP + offset, dp, all, mp);
        const double eAll = all.found() ? all.rvl / rvl - 1 : std::nan("");
        const double ppErr = cv::norm(all.principalPoint - truePP);
        std::mt19937 rng(12345u + static_cast<unsigned>(model));
        std::vector<double> joint, onePass;
        for (int s = 0; s < subsets; ++s) {
            std::vector<int> idx(n);
            for (int i = 0; i < n; ++i) idx[i] = i;
            std::shuffle(idx.begin(), idx.end(), rng);
            std::vector<cv::Mat> sub;
            std::vector<DetectionResult> subDet;
            for (int i = 0; i < k; ++i) {
                sub.push_back(images[idx[i]]);
                subDet.push_back(firstPass[idx[i]]);
            }
            MultiImageCalibration c1;
            calibrateFromDetections(subDet, c1, mp);
            onePass.push_back(c1.found() ? c1.rvl / rvl - 1 : std::nan(""));
            MultiImageCalibration c;
            calibrateFromImages(sub, model, truePP + offset, dp, c, mp);
            joint.push_back(c.found() ? c.rvl / rvl - 1 : std::nan(""));
        }
        const double singleMed = median(absolute(single)), singleStd = sampleStd(single);
        const double jointMed = median(absolute(joint)), jointStd = sampleStd(joint);
        const double oneMed = median(absolute(onePass)), oneStd = sampleStd(onePass);
        const bool errorMet = std::abs(eAll) < singleMed && jointMed < singleMed;
        const bool spreadMet = jointStd <= 0.5 * singleStd;
        const double seconds = (nowMs() - t0) / 1000;
        std::printf(
            "| %s | %.3f %% (%d/%d found) | %.3f %% | %+.3f %% (%d used) | %.3f / %.3f %% | %.3f "
            "%% | %.3f %% | %.2f | %.3f / %.3f %% | %s, %s |\n",
            cameraModelName(model).c_str(), 100 * singleMed, found, n, 100 * singleStd, 100 * eAll,
            all.usedImages, 100 * all.rvlSigmaSpread / rvl, 100 * all.rvlSigmaCurvature / rvl,
            100 * jointMed, 100 * jointStd, jointStd / singleStd, 100 * oneMed, 100 * oneStd,
            errorMet ? "error met" : "error MISSED", spreadMet ? "spread met" : "spread MISSED");
        std::fflush(stdout);
        if (sum)
            std::fprintf(sum,
                         "%s,%d,%d,%.4f,%.4f,%.4f,%d,%.4f,%.4f,%.3f,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,"
                         "%.4f,%d,%d,"
                         "%.1f\n",
                         cameraModelName(model).c_str(), n, found, 100 * singleMed, 100 * singleStd,
                         100 * eAll, all.usedImages, 100 * all.rvlSigmaSpread / rvl,
                         100 * all.rvlSigmaCurvature / rvl, ppErr, subsets, k, 100 * jointMed,
                         100 * jointStd, 100 * oneMed, 100 * oneStd, 100 * robustStd(single),
                         100 * robustStd(joint), errorMet, spreadMet, seconds);
    }
    if (sum) std::fclose(sum);
    if (per) std::fclose(per);
    return 0;
}

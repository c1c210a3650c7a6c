// SPDX-License-Identifier: Apache-2.0
// The principal point from the line-images (estimatePrincipalPoint): rendered 1024 x 768 images
// of every model with the true principal point 0-30 px off the image centre (uniform offset,
// uniform direction); measured: the principal-point error, the r_vl error, the status, and as
// baselines the r_vl error of the detector given the image centre and, for para, the principal
// point of the [BA Table 1] construction (ParacatadioptricCalibrator, zero skew, aspect 1) from
// the same line-images (the 12 longest of the final detection).
//
// Usage: exp_principal_point [--images N] [--rvl PX] [--circle PX] [--data DIR] [--tag NAME]
//                            [--model NAME]  (one model only; default: every model)
// --circle: black outside this radius about the principal point (an image circle; 0: none).
// Writes DIR/principal_point_TAG.csv (one row per image) and prints a markdown table.
// Rerun: tools/principal_point.sh.
#include <opencv2/omnilines/paracatadioptric_calibrator.hpp>
#include <opencv2/omnilines/principal_point.hpp>

#include "exp_detect_common.hpp"

using namespace detect_exp;

namespace {

double percentile(std::vector<double> v, double q) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

//! The [BA] principal point from the longest line-images of @p det, NaN if it fails.
cv::Point2d barretoPrincipalPoint(const DetectionResult& det) {
    std::vector<std::vector<cv::Point2d> > lines;
    for (const DetectedLineImage& l : det.lines) {
        if (lines.size() >= 12) break;
        std::vector<cv::Point2d> pts;
        const size_t stride = std::max<size_t>(1, l.inliers.size() / 200);
        for (size_t i = 0; i < l.inliers.size(); i += stride) pts.emplace_back(l.inliers[i]);
        lines.push_back(pts);
    }
    ParacatadioptricCalibrator::Params p;
    p.zeroSkew = true;
    p.aspectRatio = 1;
    ParacatadioptricCalibration cal;
    if (lines.size() < 3 || ParacatadioptricCalibrator::create(p)->calibrate(lines, cal) != 0)
        return cv::Point2d(std::nan(""), std::nan(""));
    return cv::Point2d(cal.intrinsics.cx, cal.intrinsics.cy);
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int images = args.getInt("images", 10);
    const double rvl = std::atof(args.get("rvl", "750").c_str());
    const double circle = std::atof(args.get("circle", "0").c_str());
    const std::string dataDir = args.get("data", "doc/data");
    const std::string tag = args.get("tag", circle > 0 ? "circle" : "frame");
    const cv::Size size(1024, 768);
    const cv::Point2d centre(511.5, 383.5);
    const std::string csvPath = dataDir + "/principal_point_" + tag + ".csv";
    FILE* csv = std::fopen(csvPath.c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s\n", csvPath.c_str());
        return 1;
    }
    std::fprintf(csv,
                 "model,image,offset_px,true_u0,true_v0,u0,v0,pp_error_px,status,start,sd_px,"
                 "rounds,rvl_rel_error_pct,centre_rvl_rel_error_pct,ba_pp_error_px,"
                 "refined_error_px,circle_error_px,ms,note\n");
    std::printf(
        "| model | images | ill-conditioned | median pp error | 90th pct | median abs r_vl "
        "error | with the image centre | [BA] pp error (median) | rim circle centre error (median) "
        "| "
        "ms |\n|---|---|---|---|---|---|---|---|---|---|\n");
    const Scene scene = Scene::corridor();
    std::vector<int> models = detectionModels();
    if (args.has("model")) models = {cameraModelFromName(args.get("model", ""))};
    for (int model : models) {
        const double hf = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
        std::vector<double> ppErr, rvlErr, centreErr, baErr, circErr, ms;
        int ill = 0;
        cv::RNG rng(static_cast<uint64>(model) * 977 + 13);
        for (int i = 0; i < images; ++i) {
            const double offset = rng.uniform(0.0, 30.0), angle = rng.uniform(0.0, 2 * CV_PI);
            const cv::Point2d truePP(centre.x + offset * std::cos(angle),
                                     centre.y + offset * std::sin(angle));
            const CameraModel camera(model, rvl, truePP, hf);
            const int view = i % 2 ? VIEW_VERTICAL : VIEW_CORRIDOR;
            const uint64 seed = 7919ull * static_cast<uint64>(model) + static_cast<uint64>(i) + 101;
            RenderParams rp;
            rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
            rp.imageCircleRadius = circle;
            rp.noiseSeed = seed;
            const SyntheticImage truth = renderSyntheticImage(
                camera, size, scene, presetPose(scene, view).perturbed(scene, 2.0, 0.1, seed), rp);
            LineImageDetector::Params dp;
            dp.hyperFocal = hf;
            const cv::Ptr<LineImageDetector> detector = LineImageDetector::create(dp);
            DetectionResult res, atCentre;
            PrincipalPointEstimate est;
            const double t0 = nowMs();
            estimatePrincipalPoint(detector, truth.image, model, res, est);
            ms.push_back(nowMs() - t0);
            detector->detect(truth.image, model, centre, atCentre);
            const double err = cv::norm(est.principalPoint - truePP);
            const double rerr = res.found() ? 100 * std::abs(res.rvl / rvl - 1) : std::nan("");
            const double cerr =
                atCentre.found() ? 100 * std::abs(atCentre.rvl / rvl - 1) : std::nan("");
            double baE = std::nan("");
            if (model == MODEL_PARA && res.found())
                baE = cv::norm(barretoPrincipalPoint(res) - truePP);
            if (est.status == PRINCIPAL_POINT_ESTIMATED) {
                ppErr.push_back(err);
                rvlErr.push_back(rerr);
            } else {
                ++ill;
            }
            centreErr.push_back(cerr);
            baErr.push_back(baE);
            circErr.push_back(est.validAreaCircleFound ? cv::norm(est.validAreaCentre - truePP)
                                                       : std::nan(""));
            std::fprintf(
                csv,
                "%s,%d,%.2f,%.3f,%.3f,%.3f,%.3f,%.3f,%s,%s,%.3g,%d,%.4f,%.4f,%.3f,%.3f,%.3f,%.0f,%"
                "s\n",
                cameraModelName(model).c_str(), i, offset, truePP.x, truePP.y, est.principalPoint.x,
                est.principalPoint.y, err, principalPointStatusName(est.status).c_str(),
                est.startName.c_str(), est.standardDeviationPx, est.rounds, rerr, cerr, baE,
                cv::norm(est.refinedPoint - truePP),
                est.validAreaCircleFound ? cv::norm(est.validAreaCentre - truePP) : std::nan(""),
                ms.back(), est.reason.c_str());
            std::fflush(csv);
            std::fprintf(stderr, "\r%s: %d/%d   ", cameraModelName(model).c_str(), i + 1, images);
        }
        const std::string circles = std::isfinite(median(circErr))
                                        ? cv::format("%.2f px", median(circErr))
                                        : std::string("no circle");
        std::printf("| %s | %d | %d | %.2f px | %.2f px | %.3f %% | %.3f %% | %s | %s | %.0f |\n",
                    cameraModelName(model).c_str(), images, ill, median(ppErr),
                    percentile(ppErr, 0.9), median(rvlErr), median(centreErr),
                    model == MODEL_PARA ? cv::format("%.2f px", median(baErr)).c_str() : "-",
                    circles.c_str(), median(ms));
        std::fflush(stdout);
    }
    std::fprintf(stderr, "\n");
    std::fclose(csv);
    return 0;
}

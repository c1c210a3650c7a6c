// SPDX-License-Identifier: Apache-2.0
// Accuracy of LineImageDetector on rendered corridors [BC §6.1, Fig. 17-18]: for every model,
// r_vl from 0.45 to 0.95 of the half-diagonal, both preset views (axis along the corridor,
// axis vertical) and N randomly perturbed poses per setting, 1024 x 768, principal point given:
// the r_vl error, the normal error of the line-images lying on a truth line, and the share of
// the long, curved truth lines found, for the three minimal solvers.
//
// Usage: exp_detect_accuracy [--images N] [--data DIR] [--figures DIR] [--solvers 3pt,2pt,2pt2]
// Writes DIR/detect_accuracy.csv (one row per image and solver),
// DIR/detect_accuracy_by_rvl.csv (per model, solver and r_vl) and
// DIR/detect_accuracy_summary.csv (per model and solver), prints the summary as a markdown
// table and writes FIGURES/detect_examples.jpg (one overlay per model). Rerun everything, with
// the plots, with tools/detect_accuracy.sh.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "exp_detect_common.hpp"

using namespace detect_exp;

namespace {

const cv::Size kSize(1024, 768);
const cv::Point2d kPrincipalPoint(517.0, 379.5);
const double kFractions[] = {0.45, 0.55, 0.65, 0.75, 0.85, 0.95};
const char* const kViewNames[] = {"corridor", "vertical"};

struct Row {
    int model, solver, view, image;
    double fraction;
    Evaluation eval;
    double rvlTrue, rvl, rvlMedian, ms;
    bool refined;
};

//! The render of one setting: perturbed pose, field of view 210 deg (ortho: its 180 deg).
SyntheticImage renderSetting(int model, double fraction, int view, int image, double* hf) {
    const double rvl = rvlForImage(kSize, fraction);
    *hf = model == MODEL_HYPER ? experimentHyperFocal(rvl) : 0;
    const CameraModel camera(model, rvl, kPrincipalPoint, *hf);
    const Scene scene = Scene::corridor();
    const uint64 seed = 1000003ull * static_cast<uint64>(model) +
                        1009ull * static_cast<uint64>(std::lround(fraction * 100)) +
                        31ull * static_cast<uint64>(view) + static_cast<uint64>(image) + 1;
    const CameraPose pose = presetPose(scene, view).perturbed(scene, 2.0, 0.1, seed);
    RenderParams rp;
    rp.maxElevationDegrees = model == MODEL_ORTHOGRAPHIC ? 0 : 105;
    rp.noiseSeed = seed;
    return renderSyntheticImage(camera, kSize, scene, pose, rp);
}

void writeSummaries(const std::vector<Row>& rows, const std::vector<int>& solvers,
                    const std::string& dataDir) {
    FILE* byRvl = std::fopen((dataDir + "/detect_accuracy_by_rvl.csv").c_str(), "w");
    FILE* sum = std::fopen((dataDir + "/detect_accuracy_summary.csv").c_str(), "w");
    if (!byRvl || !sum) {
        std::fprintf(stderr, "cannot write the summaries in %s\n", dataDir.c_str());
        std::exit(1);
    }
    std::fprintf(byRvl,
                 "model,solver,rvl_fraction,mean_rvl_estimate_fraction,median_abs_rel_error_pct,"
                 "median_angle_deg,recall_pct\n");
    std::fprintf(sum,
                 "model,solver,images,failures,median_abs_rel_error_pct,p90_abs_rel_error_pct,"
                 "median_angle_deg,recall_pct,recall_1deg_pct,correct_pct,median_ms\n");
    std::printf(
        "\n| model | solver | images | median abs r_vl error | 90th pct | median normal "
        "error | long curved lines found | found within 1 deg | detections on a "
        "truth line | median time |\n|---|---|---|---|---|---|---|---|---|---|\n");
    const double halfDiag = 0.5 * std::hypot(kSize.width, kSize.height);
    for (int model : detectionModels())
        for (int solver : solvers) {
            std::vector<double> err, angles, ms;
            int images = 0, failures = 0, lc = 0, found = 0, foundAcc = 0, det = 0, corr = 0;
            for (double f : kFractions) {
                std::vector<double> ferr, fangles, fest;
                int flc = 0, ffound = 0;
                for (const Row& r : rows) {
                    if (r.model != model || r.solver != solver || r.fraction != f) continue;
                    ++images;
                    if (!std::isfinite(r.eval.rvlRelativeError)) ++failures;
                    ferr.push_back(std::abs(r.eval.rvlRelativeError) * 100);
                    fest.push_back(r.rvl / halfDiag);
                    fangles.insert(fangles.end(), r.eval.angles.begin(), r.eval.angles.end());
                    flc += r.eval.longCurved;
                    ffound += r.eval.found;
                    foundAcc += r.eval.foundAccurate;
                    det += r.eval.detected;
                    corr += r.eval.correct;
                    ms.push_back(r.ms);
                }
                std::fprintf(byRvl, "%s,%s,%.2f,%.5f,%.4f,%.4f,%.1f\n",
                             cameraModelName(model).c_str(), solverName(solver), f, mean(fest),
                             median(ferr), median(fangles), flc ? 100.0 * ffound / flc : 0.0);
                err.insert(err.end(), ferr.begin(), ferr.end());
                angles.insert(angles.end(), fangles.begin(), fangles.end());
                lc += flc;
                found += ffound;
            }
            std::vector<double> sorted = err;
            for (double& x : sorted)
                if (!std::isfinite(x)) x = 1e9;  // a failure counts as the worst error
            std::sort(sorted.begin(), sorted.end());
            const double p90 = sorted.empty() ? 0 : sorted[(sorted.size() * 9) / 10];
            const double rec = lc ? 100.0 * found / lc : 0, recAcc = lc ? 100.0 * foundAcc / lc : 0;
            const double correctPct = det ? 100.0 * corr / det : 0;
            std::fprintf(sum, "%s,%s,%d,%d,%.4f,%.4f,%.4f,%.1f,%.1f,%.1f,%.1f\n",
                         cameraModelName(model).c_str(), solverName(solver), images, failures,
                         median(err), p90, median(angles), rec, recAcc, correctPct, median(ms));
            std::printf(
                "| %s | %s | %d%s | %.3f %% | %.3f %% | %.3f deg | %.1f %% | %.1f %% | "
                "%.1f %% | %.0f ms |\n",
                cameraModelName(model).c_str(), solverName(solver), images,
                failures ? (" (" + std::to_string(failures) + " failed)").c_str() : "", median(err),
                p90, median(angles), rec, recAcc, correctPct, median(ms));
        }
    std::fclose(byRvl);
    std::fclose(sum);
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argc, argv);
    const int images = args.getInt("images", 5);
    const std::string dataDir = args.get("data", "doc/data");
    const std::string figDir = args.get("figures", "doc/figures");
    const std::vector<int> solvers = parseSolvers(args.get("solvers", "3pt,2pt,2pt2"));
    FILE* csv = std::fopen((dataDir + "/detect_accuracy.csv").c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "cannot write %s/detect_accuracy.csv\n", dataDir.c_str());
        return 1;
    }
    std::fprintf(csv,
                 "model,solver,view,rvl_fraction,image,rvl_true,rvl,rvl_median,refined,rel_error,"
                 "detected,correct,median_angle_deg,long_curved,found,found_1deg,ms\n");
    std::vector<Row> rows;
    std::vector<cv::Mat> examples;
    const int total = static_cast<int>(detectionModels().size()) * 6 * 2 * images;
    int done = 0;
    for (int model : detectionModels())
        for (double fraction : kFractions)
            for (int view : {VIEW_CORRIDOR, VIEW_VERTICAL})
                for (int image = 0; image < images; ++image) {
                    double hf = 0;
                    const SyntheticImage truth = renderSetting(model, fraction, view, image, &hf);
                    for (int solver : solvers) {
                        double ms = 0;
                        const DetectionResult res =
                            detectTimed(truth.image, model, kPrincipalPoint, solver, hf, &ms);
                        Row r{model,       solver,     view,
                              image,       fraction,   evaluate(truth, res),
                              truth.rvl(), res.rvl,    res.rvlMedian,
                              ms,          res.refined};
                        std::fprintf(csv,
                                     "%s,%s,%s,%.2f,%d,%.3f,%.4f,%.4f,%d,%.6f,%d,%d,%.4f,%d,%d,"
                                     "%d,%.1f\n",
                                     cameraModelName(model).c_str(), solverName(solver),
                                     kViewNames[view], fraction, image, r.rvlTrue, r.rvl,
                                     r.rvlMedian, r.refined ? 1 : 0, r.eval.rvlRelativeError,
                                     r.eval.detected, r.eval.correct, median(r.eval.angles),
                                     r.eval.longCurved, r.eval.found, r.eval.foundAccurate, r.ms);
                        rows.push_back(r);
                        if (image == 0 && fraction == 0.75 && view == VIEW_VERTICAL &&
                            solver == solvers.front()) {
                            cv::Mat overlay = truth.image.clone();
                            drawDetection(overlay, res, 2);
                            cv::putText(overlay, cameraModelName(model), cv::Point(20, 60),
                                        cv::FONT_HERSHEY_SIMPLEX, 2.0, cv::Scalar(0, 0, 255), 4);
                            examples.push_back(overlay);
                        }
                    }
                    std::fprintf(stderr, "\r%d/%d images", ++done, total);
                }
    std::fprintf(stderr, "\n");
    std::fclose(csv);
    writeSummaries(rows, solvers, dataDir);
    if (examples.size() == 6) {
        // 3 x 2 montage, 512 px wide tiles.
        std::vector<cv::Mat> tiles;
        for (cv::Mat& e : examples) {
            cv::Mat t;
            cv::resize(e, t, cv::Size(512, 384), 0, 0, cv::INTER_AREA);
            tiles.push_back(t);
        }
        cv::Mat top, bottom, all;
        cv::hconcat(std::vector<cv::Mat>{tiles[0], tiles[1], tiles[2]}, top);
        cv::hconcat(std::vector<cv::Mat>{tiles[3], tiles[4], tiles[5]}, bottom);
        cv::vconcat(top, bottom, all);
        cv::imwrite(figDir + "/detect_examples.jpg", all, {cv::IMWRITE_JPEG_QUALITY, 85});
    }
    return 0;
}
